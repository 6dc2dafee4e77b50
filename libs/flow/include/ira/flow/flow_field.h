#pragma once
// Optical-flow fields in Ira. A flow field is an image::Image with exactly 2 channels (u, v),
// named "u", "v", in pixels of the images it relates. Convention (Middlebury, Baker et al. 2011):
// the flow stored at pixel p of image A points to the matching point p + f(p) in image B, with
// x to the right and y down (sampling.h positions), e.g. frame10 -> frame11 for flow10.flo.
// A flow field is therefore directly a backward-warp displacement for B:
// image::warpImage(B, f_AB) resamples B onto A's pixel grid.
#include "ira/image/image.h"

namespace ira::flow {

// Middlebury marks pixels without ground truth by a huge value; any |u| or |v| above this
// threshold (or a non-finite value) means "unknown".
inline constexpr float kUnknownFlowThreshold = 1e9f;
// The value writers use for unknown pixels (as the Middlebury tools do).
inline constexpr float kUnknownFlowValue = 1e10f;

// A zero flow field, width × height × 2, channels named "u", "v". Contract: sizes >= 0.
image::Image makeFlowField(int width, int height);

// True when (u, v) marks an unknown flow: |u| > 1e9, |v| > 1e9, or either is not finite.
bool isUnknownFlow(float u, float v);

// True when image is non-empty and has exactly 2 channels.
bool isFlowField(const image::Image& image);

}  // namespace ira::flow
