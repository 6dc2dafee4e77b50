#version 460
// Z pre-pass fragment stage (issue 7): writes the screen-space velocity target, in pixels,
// current - previous position of the surface point, both unjittered (temporal_data.h), for
// camera motion, rigid per-instance motion and mesh deformation (the previous world position
// comes from mesh_velocity.vert: the previous frame's model matrix and vertex stream).
#include "frame_data.h"

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inPreviousWorldPosition;

layout(location = 0) out vec2 outVelocity;

vec2 toPixels(vec4 clip) {
  vec2 ndc = clip.xy / clip.w;
  return (ndc * 0.5 + 0.5) * frame.viewport.xy;
}

void main() {
  vec2 current = toPixels(frame.temporal.viewProjection * vec4(inWorldPosition, 1.0));
  vec2 previous =
      toPixels(frame.temporal.previousViewProjection * vec4(inPreviousWorldPosition, 1.0));
  outVelocity = current - previous;
}
