#pragma once
// Tracking error against a synthetic capture's ground truth (ground_truth.h): the world-space
// distance between each tracked vertex (R_p x_i^p + t_p) and its true position, in mm, over the
// evaluation vertices of the SolveMesh (the "Narrow face area" of the ICT face), pooled over
// frames (mean, 95th percentile) and per frame (the drift curve, with its least-squares slope).
#include <vector>

#include "ira/capture/ground_truth.h"
#include "ira/capture/solve_energy.h"

namespace ira::capture {

struct TrackingError {
  double meanMm = 0, p95Mm = 0;
  std::vector<double> perFrameMm;  // mean per frame (per pose)
  double slopeMmPerFrame = 0;      // least-squares slope of perFrameMm against the frame index
  // Mean after the best rigid alignment of each pose's evaluation vertices to the truth (the
  // non-rigid part of the error).
  double alignedMeanMm = 0;
  double slopeMmPerSecond(double fps) const { return slopeMmPerFrame * fps; }
};

// Errors of `states` (frames 0..F-1 in order) against truth/positions.f32.
Expected<TrackingError> frameErrors(const SolveInput& input, const GroundTruth& truth,
                                    const std::vector<PoseState>& states);
// Errors of the static poses against truth/static_positions.f32 (perFrameMm = per static pose).
Expected<TrackingError> staticErrors(const SolveInput& input, const GroundTruth& truth,
                                     const std::vector<PoseState>& states);

// Least-squares slope of y against 0, 1, 2, ...
double leastSquaresSlope(const std::vector<double>& y);

}  // namespace ira::capture
