#pragma once
// Soft segmentation of the head against the background from the optical flow, for captures in
// uncontrolled environments.
//
// Based on: course notes lines 690-697 (Fyffe et al. 2014, section 6): "Since head motion is
// largely rigid, we fit a 2D affine transform to the optical flow vectors in the region of the
// current head estimate. Then, we weight optical flow vectors by how well they agree with the
// fitted transform. We also assign high weight to the region deep inside the current head
// estimate using a simple image-space erosion algorithm, to prevent large jaw motions from being
// discarded." The tracking multiplies its flow confidence by the weight.
//
// Ira's choices (the notes give no numbers): the affine fit is robust — RANSAC over 3-pixel
// samples (deterministic seed) to find the dominant motion, then iteratively reweighted least
// squares with Tukey biweights (c = 2 ransacThreshold); the soft weight is
// exp(-r^2 / (2 sigma^2)) of the residual r = |flow(p) - (A p + b)| in pixels; the interior is the
// mask eroded by a square of erosionRadius pixels, where the weight is raised to 1.
#include <cstdint>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/image/image.h"

namespace ira::capture {

struct BackgroundSegmentationParams {
  float sigmaPixels = 0.75f;     // residual at which the weight is exp(-1/2); > 0
  int erosionRadius = 6;         // pixels (square); 0 = no interior boost
  float maskThreshold = 0.5f;    // mask value above which a pixel is in the head estimate
  int ransacIterations = 200;    // >= 1
  float ransacThreshold = 1.0f;  // pixels: inlier residual of RANSAC; Tukey c = 2x this
  int irlsIterations = 8;        // >= 0
  std::uint32_t seed = 1;
};

struct BackgroundSegmentation {
  // Displacement model, pixel units, pixel centres at (x + 0.5, y + 0.5):
  // flow(p) ~ motion * (p.x, p.y, 1).
  Eigen::Matrix<double, 2, 3> motion = Eigen::Matrix<double, 2, 3>::Zero();
  double inlierFraction = 0.0;   // mask pixels with residual < ransacThreshold
  image::Image weight;           // W x H x 1 soft foreground weight in [0, 1] (all pixels)
  image::Image residual;         // W x H x 1 residual r, pixels (NaN where the flow is unknown)
};

// flow: W x H x 2 displacements (unknown = flow_field.h's marker, or non-finite: weight 0);
// headMask: W x H x 1, the projection of the current head estimate (soft allowed). Errors
// (invalidInput): sizes differ, fewer than 3 known flow vectors inside the mask, params out of
// range.
Expected<BackgroundSegmentation> segmentHeadFromBackground(const image::Image& flow, const image::Image& headMask,
                                                           const BackgroundSegmentationParams& params = {});

}  // namespace ira::capture
