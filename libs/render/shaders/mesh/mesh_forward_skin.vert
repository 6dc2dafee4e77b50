#version 460
// The forward pass's vertex stage: mesh_forward.vert plus the per-render-vertex data of the
// forward shading, read from storage buffers by gl_VertexIndex (SKIN: SH4 transmittance, binding
// 20, location 10; STRESS: vertex stress, binding 16, locations 8-9). The Z pre-pass, eyes and
// transparency passes keep mesh_forward.vert, so their layouts need none of these bindings.
// gl_Position is computed by the same expressions as mesh_forward.vert, so the forward pass's
// LESS_OR_EQUAL test against the pre-pass depth passes (tested: every covered pixel is shaded,
// skin_ambient_sss_test.cpp). KEEP main()'s first part IN STEP WITH mesh_forward.vert.
//   location 10 (skin_data.h kLocationShTransmittance): the SH4 transmittance of this vertex
//   (binding 20, indexed by gl_VertexIndex), band 1 rotated from object to world space; zero
//   when the draw has none. docs/skin.md "Ambient SSS from SH".
#include "frame_data.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };
layout(push_constant) uniform DrawPush { DrawConstants draw; };

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outTangent;

// [SKIN] locations 10-12, binding 20
layout(set = 0, binding = kBindingShTransmittance, std430) readonly buffer ShTransmittance {
  vec4 shTransmittance[];  // per render vertex: Y00, Y1-1 (y), Y10 (z), Y11 (x); object space
};
layout(location = kLocationShTransmittance) out vec4 outShTransmittance;

// [STRESS] per-render-vertex stress (stress_data.h, binding 16, by gl_VertexIndex): interpolated
// (location 8) and the buffer header's params (location 9, flat); forward_stress.glsl blends by it.
layout(std430, set = 0, binding = kBindingStressVertices) readonly buffer StressVertices {
  StressHeader stressHeader;
  float vertexStress[];
};
layout(location = 8) out float outStress;  // [STRESS] shrunk by the dead zone (stress_data.h)
layout(location = 9) flat out vec4 outStressParams;

void main() {
  vec4 world = draw.model * vec4(inPosition, 1.0);
  mat3 linear = mat3(draw.model);
  outWorldPosition = world.xyz;
  outNormal = linear * inNormal;
  outTangent = vec4(linear * inTangent.xyz, inTangent.w);
  outUv = vec2(inUv.x, 1.0 - inUv.y);  // OBJ v-up -> image row 0 at the top
  gl_Position = frame.viewProjection * world;
  outStressParams = stressHeader.params;  // [STRESS] z = 0: no per-vertex values to read
  float stress = stressHeader.params.z > 0.5 ? vertexStress[gl_VertexIndex] : 0.0;  // [STRESS] rest dead zone
  outStress = stress < 0.0 ? min(stress + stressHeader.deadZone.x, 0.0) : max(stress - stressHeader.deadZone.y, 0.0);

  // [SKIN] band 1 is a vector (x, y, z) = (c3, c1, c2): rotate it with the model's rotation.
  outShTransmittance = vec4(0.0);
  if ((uint(draw.skin.w + 0.5) & kSkinFlagShTransmittance) != 0u) {
    vec4 c = shTransmittance[gl_VertexIndex];
    vec3 band1 = linear * vec3(c.w, c.y, c.z) / max(length(linear[0]), 1e-20);
    outShTransmittance = vec4(c.x, band1.y, band1.z, band1.x);
  }
}
