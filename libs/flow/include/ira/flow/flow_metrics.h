#pragma once
// Flow accuracy against ground truth, as in the Middlebury benchmark.
// Based on: Baker, Scharstein, Lewis, Roth, Black, Szeliski, "A Database and Evaluation
// Methodology for Optical Flow", IJCV 92(1), 2011, section 4.1 (endpoint and angular error).
#include <cstddef>

#include "ira/image/image.h"

namespace ira::flow {

struct FlowError {
  double meanEpe = 0.0;         // mean endpoint error |f_est - f_true|, pixels
  double meanAngularDeg = 0.0;  // mean angular error between (u, v, 1) vectors, degrees:
                                // acos((1 + u_e u_t + v_e v_t) /
                                //      sqrt((1 + u_e² + v_e²)(1 + u_t² + v_t²)))
  double rms = 0.0;             // root mean square endpoint error, pixels
  double p99Epe = 0.0;          // 99th percentile of the endpoint error (nearest rank), pixels
  std::size_t pixels = 0;       // pixels evaluated
};

// Errors of estimate against truth over the pixels whose truth is known (isUnknownFlow false)
// and, when mask is given, whose mask value (channel 0) is > 0.5. Estimate pixels that are
// unknown/non-finite count as evaluated with their value taken as 0. All zero when no pixel
// is evaluated. Contract: estimate and truth are flow fields (2 channels) of the same size; mask,
// when not null, has that size and >= 1 channel.
FlowError flowError(const image::Image& estimate, const image::Image& truth,
                    const image::Image* mask = nullptr);

}  // namespace ira::flow
