#version 460
// Z pre-pass vertex stage (issue 7). gl_Position is the same expression as mesh_forward.vert's
// on the same inputs (model * position, then FrameData::viewProjection with the T2x jitter), so
// the forward pass's LESS_OR_EQUAL test against this depth still holds; in addition the stage
// passes on the surface point's world position in the previous frame for the velocity
// (mesh_velocity.frag): previousModel * the vertex's previous object-space position, read by
// gl_VertexIndex from `previousVertices` (the vertex stream of the previous frame, kVertexStride
// bytes per vertex, position first; the current stream itself when the mesh did not deform).
// So the velocity holds camera motion, rigid instance motion and the deformation (GPU
// blendshapes / skinning) of the mesh.
#include "frame_data.h"

layout(location = 0) in vec3 inPosition;

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };
layout(std430, set = 0, binding = 1) readonly buffer PreviousVertices {
  float previousVertices[];
};
// The pre-pass's 128-byte push block (depth_prepass.cpp).
layout(push_constant) uniform VelocityPush {
  mat4 model;
  mat4 previousModel;
} velocityDraw;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outPreviousWorldPosition;

void main() {
  vec4 world = velocityDraw.model * vec4(inPosition, 1.0);
  outWorldPosition = world.xyz;
  uint base = uint(gl_VertexIndex) * (kVertexStride / 4u);
  vec3 previous = vec3(previousVertices[base], previousVertices[base + 1u],
                       previousVertices[base + 2u]);
  outPreviousWorldPosition = (velocityDraw.previousModel * vec4(previous, 1.0)).xyz;
  gl_Position = frame.viewProjection * world;
}
