#pragma once
// CPU reference of the run-time stress blend (forward_stress.glsl, shaders/shared/stress_data.h):
// the weights of the rest, compression and stretch map sets at one vertex stress value, and the
// header the renderer puts in front of a mesh's per-vertex stress buffer.
//
// Based on: course notes lines 131-135 (blend by vertex stress) and 4416-4444 (edge-length
// stress: negative = compression, positive = stretch).

#include "ira/core/math.h"
#include "ira/render/stress_material.h"
#include "stress_data.h"

namespace ira::render::shading {

// (w_rest, w_compression, w_stretch), summing to 1: with s' = stress shrunk toward 0 by the dead
// zone (s' = min(stress + deadZone, 0) for stress < 0, max(stress - deadZone, 0) otherwise),
// w_compression = clamp(-s' * compressionGain, 0, 1), w_stretch = clamp(s' * stretchGain, 0, 1)
// (gains >= 0; at most one of the two is non-zero). stress and deadZone in log units (ln L /
// L_rest). The shader does the same (mesh_forward_skin.vert, forward_stress.glsl).
Vec3f stressBlendWeights(float stress, float compressionGain, float stretchGain, float deadZone = 0.0f);

// The buffer header of a mesh with `material`: gains 1 / (range - deadZone) (0 when !enabled),
// z = 1 when it has maps, w = 1 for parallax (with displacement maps); deadZone.xy = the
// material's dead zone. Contract: ranges > 0, 0 <= deadZone < both ranges.
gpu::StressHeader stressHeader(const StressMaterial& material);

}  // namespace ira::render::shading
