#pragma once
// The stress noise of a game rig: how far the vertex stress of its skinned frames is from the
// stress of the motion it approximates (the dense animation transferred onto the game mesh,
// rig::transferSequence), as one RMS value. The run-time blend uses it as its rest dead zone
// (render::StressMaterial::deadZone): stress within the rig's own error is not a signal, and
// blending by it brings in detail extracted at other frames.
//
// Based on: course notes lines 4452-4462 (stress per vertex and frame drives the blend) and
// 131-135 (the run-time blend).

#include "ira/stress/stress_sequence.h"

namespace ira::stress {

// sqrt(mean over frames f and vertices v of (rig.value - reference.value)²), log units (or cm
// for kDisplacement). rig: measureStressSequence of the rig; reference: the same measure of the
// transferred dense motion (same vertices, frames and measure).
// Contract: equal vertex and frame counts, frameCount() > 0, the same measure.
float stressNoiseRms(const StressSequence& rig, const StressSequence& reference);

}  // namespace ira::stress
