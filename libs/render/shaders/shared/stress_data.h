// Stress-driven detail at run time (docs/stress.md): the bindings 16-19 of the mesh passes' set 0
// (frame_data.h kBindingFirstStress) and the per-mesh stress buffer, shared by C++
// (ira::render::gpu::StressHeader) and GLSL.
//
// Per render vertex w the buffer at kBindingStressVertices holds the vertex stress s_w (ln of the
// mean neighbour-edge length over its rest value: < 0 compression, > 0 stretch; written every
// frame by GpuStressDeformer from the skinned positions). mesh_forward_skin.vert reads it by
// gl_VertexIndex, shrinks it toward 0 by the rest dead zone (s' = -max(-s - deadZone.x, 0) for
// s < 0, max(s - deadZone.y, 0) for s > 0: stress within the rig's stress noise blends nothing)
// and passes s' on interpolated (location 8) with the header's gains (flat, location 9). The
// forward shader (forward_stress.glsl) blends the three map sets per pixel:
//   w_compression = clamp(-s' * params.x, 0, 1),  w_stretch = clamp(s' * params.y, 0, 1),
//   w_rest = 1 - w_compression - w_stretch
// for the normal, albedo and displacement (parallax offset mapping) maps.
//
// Based on: course notes lines 75 and 131-135 (run-time blend of the maps by vertex stress),
// 4416-4444 (stress by the average neighbour-edge length).
#ifndef IRA_RENDER_STRESS_DATA_H
#define IRA_RENDER_STRESS_DATA_H

#include "glsl_cpp.h"

IRA_SHARED_BEGIN

// Storage buffer (vertex stage): StressHeader, then one float per render vertex.
IRA_CONST(uint, kBindingStressVertices, 16)
// sampler2DArray, RGBA8 UNORM: tangent-space normal * 0.5 + 0.5 (glTF: +x = +u, +y = +v),
// layers kStressLayer*.
IRA_CONST(uint, kBindingStressNormal, 17)
// sampler2DArray, RGBA8 sRGB: linear albedo (the compression set carries the redder,
// blood-filled skin of the extraction's expression variants), layers kStressLayer*.
IRA_CONST(uint, kBindingStressAlbedo, 18)
// sampler2DArray, RG16F: r = displacement along the normal in cm, times the material's
// parallax scale; layers kStressLayer*.
IRA_CONST(uint, kBindingStressDisplacement, 19)

IRA_CONST(uint, kStressLayerRest, 0)
IRA_CONST(uint, kStressLayerCompression, 1)
IRA_CONST(uint, kStressLayerStretch, 2)
IRA_CONST(uint, kStressLayers, 3)

// Floats before the per-vertex values in the buffer (sizeof(StressHeader) / 4).
IRA_CONST(uint, kStressHeaderFloats, 8)

struct StressHeader {
  // x: compression gain (1 / log units of full compression; 0 = blend off, rest maps only),
  // y: stretch gain (likewise), z: 1 = the mesh has stress maps (0: nothing is read or blended,
  // the buffer may hold no per-vertex values), w: 1 = parallax offset mapping by the blended
  // displacement (relative to the rest set's).
  vec4 params;
  // x: compression dead zone, y: stretch dead zone (log units of stress, >= 0; the gains above
  // are 1 / (range - dead zone), so the full set is still reached at the range); zw: 0.
  vec4 deadZone;
};

IRA_SHARED_END

#endif  // IRA_RENDER_STRESS_DATA_H
