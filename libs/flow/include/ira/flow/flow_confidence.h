#pragma once
// Per-pixel confidence of a flow by normalised cross-correlation (NCC) between image A and
// image B warped onto A by the flow.
// Based on: the Digital Ira course notes (../shared/reference/digital-ira-course-notes.txt lines
// 547-566, Fyffe et al. "Driving High-Resolution Facial Scans with Video Performance Capture",
// section 4.1): "normalized cross correlation fields between the warped dynamic frames and each
// original static scan" evaluate the confidence of a correspondence; the tracking uses the
// "per-pixel confidence" (smoothed here by a Gaussian, Fig. 4d).
#include "ira/image/image.h"

namespace ira::flow {

struct ConfidenceParams {
  int radius = 3;           // NCC window (2 radius + 1)² pixels; >= 1
  float sigma = 2.0f;       // Gaussian smoothing of the confidence map, pixels; <= 0 = none
  float epsilon = 1e-7f;    // added to each window's variance (per value, linear units²) so that
                            // flat, textureless windows get low confidence instead of noise;
                            // small because skin albedo varies by ~1e-5 within a 7 x 7 window
};

// width × height × 1 confidence in [0, 1]. W = image::warpImage(b, flow) (bilinear, clamped
// border), i.e. W(p) = b(p + f(p)). At each pixel, over the window and over ALL channels
// stacked (each channel centred by its own window mean, covariances and variances summed over
// channels, so a channel with more contrast weighs more):
//   ncc = sum_c cov_c(A, W) / sqrt((sum_c var_c(A) + C·eps) · (sum_c var_c(W) + C·eps)),
// confidence = max(0, ncc) (anti-correlation counts as none), 0 where p + f(p) falls outside
// b's domain; then Gaussian-blurred with params.sigma. Window sums clamp at the image border
// (filter.h boxBlur). Contract: a and flow have the same width/height, flow 2 channels, b has
// a's channel count (b may differ in size), radius >= 1.
image::Image nccConfidence(const image::Image& a, const image::Image& b, const image::Image& flow,
                           const ConfidenceParams& params = {});

// The same from b already warped: warpedB = image::warpImage(b, flow).image and valid its
// .valid mask (W x H x 1, > 0.5 = inside b), e.g. when the caller warped b anyway. Contract:
// warpedB has a's size and channels; valid W x H x 1; radius >= 1.
image::Image nccConfidenceWarped(const image::Image& a, const image::Image& warpedB, const image::Image& valid,
                                 const ConfidenceParams& params = {});

}  // namespace ira::flow
