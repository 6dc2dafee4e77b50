#version 460
// Scatters the per-source-vertex stress (deform_stress.comp) to the render vertices, after the
// header of the mesh's stress buffer (stress_data.h), one thread per render vertex.
#include "deform_data.h"
#include "stress_data.h"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer Stress { float stress[]; };      // V
layout(std430, set = 0, binding = 1) readonly buffer Source { uint sourceVertex[]; };  // W
layout(std430, set = 0, binding = 2) buffer Target { float target[]; };                // 4 + W
layout(push_constant) uniform Push { DeformConstants constants; };

void main() {
  uint w = gl_GlobalInvocationID.x;
  if (w >= constants.counts.x) return;
  target[kStressHeaderFloats + w] = stress[sourceVertex[w]];
}
