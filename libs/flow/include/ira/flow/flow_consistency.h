#pragma once
// Forward-backward consistency of a pair of flows, for occlusion and outlier detection.
// Based on: Sundaram, Brox, Keutzer, "Dense Point Trajectories by GPU-accelerated Large
// Displacement Optical Flow", ECCV 2010, section 4 (the forward-backward check, eq. 5; their
// motion-boundary test is not included).
#include "ira/image/image.h"

namespace ira::flow {

struct ConsistencyParams {
  // A pixel is consistent when, with w = f_ab(p) and w' = f_ba(p + w) (bilinear),
  //   |w + w'|² < relative · (|w|² + |w'|²) + absolute      (pixels²),
  // Sundaram et al.'s eq. 5 with their constants 0.01 and 0.5.
  float relative = 0.01f;
  float absolute = 0.5f;
};

struct ConsistencyResult {
  // width × height × 1: |f_ab(p) + f_ba(p + f_ab(p))| in pixels; +infinity where p + f_ab(p)
  // leaves B's domain [0, W] × [0, H] or either flow is unknown there (isUnknownFlow).
  image::Image error;
  // width × height × 1: 1 where consistent (inequality above holds), else 0.
  image::Image mask;
  // width × height × 1 in [0, 1]: exp(-|w + w'|² / threshold), threshold the right-hand side of
  // the inequality (so 1 for perfect agreement, e^-1 at the binary mask's boundary), 0 where
  // error is infinite.
  image::Image soft;
};

// Checks f_ab (flow from A to B, size of A) against f_ba (flow from B to A, size of B).
// Contract: both are non-empty 2-channel images (sizes may differ).
ConsistencyResult forwardBackwardConsistency(const image::Image& flowAb, const image::Image& flowBa,
                                             const ConsistencyParams& params = {});

}  // namespace ira::flow
