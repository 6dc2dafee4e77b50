#pragma once
// Ira's own multichannel variational optical flow: coarse-to-fine, warping, robust (Charbonnier)
// brightness and gradient constancy summed over any number of channels, TV-like smoothness.
// Scans are stacks of maps (albedo, specular, normals, ...); grayscale flows see one of them,
// this one uses all of them at once, each with its own weight.
//
// Flow convention (all of ira::flow): a 2-channel Image (u, v) in pixels of image a; the flow at
// pixel p of a points to p + f(p) in b (Middlebury: frame10 -> frame11), so
// warpImage(b, f).image ≈ a (ira/image/warp.h).
//
// Based on:
//   T. Brox, A. Bruhn, N. Papenberg, J. Weickert, "High accuracy optical flow estimation based on
//     a theory for warping", ECCV 2004 (gradient constancy, nested fixed point, lagged
//     nonlinearity, SOR on the Euler-Lagrange equations of the linearised increment).
//   D. Sun, S. Roth, M. J. Black, "Secrets of optical flow estimation and their principles",
//     CVPR 2010 (Charbonnier penalties, derivative filter [1 -8 0 8 -1]/12 on the average of the
//     warped and reference images, 5×5 median filtering of the flow after each warp).
//   R. Ichikari, O. Alexander, P. Debevec, "Vuvuzela: a facial scan correspondence tool",
//     course notes lines 397-483 (dense flow between scan maps after a landmark pre-warp; this
//     refines such a pre-warp, passed as initialFlow).
#include <vector>

#include "ira/core/error.h"
#include "ira/image/image.h"

namespace ira::flow {

struct RefineFlowParams {
  // Pyramid levels including full resolution; 0 = add levels until the next one's smaller side
  // would be below minLevelSize pixels.
  int levels = 0;
  int minLevelSize = 16;  // pixels; only used when levels == 0
  // Size ratio between successive pyramid levels, in (0, 1): 0.5 halves each level (coarse
  // pyramid, few levels), 0.75 as Brox et al. / Liu's Coarse2Fine (more levels, slower).
  float pyramidScale = 0.75f;
  // Warps (re-linearisations around the current flow) at each level.
  int warpsPerLevel = 5;
  // Lagged-nonlinearity (IRLS) updates of the robust weights per warp; each is followed by
  // solverIterations red-black SOR sweeps.
  int fixedPointIterations = 1;
  int solverIterations = 30;
  float sorOmega = 1.8f;  // SOR relaxation, in (0, 2)
  // alpha: weight of the smoothness term relative to the data term. Data in the images' units
  // (the tests and Middlebury use [0, 1]); the weight scales with the image contrast and with
  // the sum of channelWeights. Defaults tuned on Middlebury RubberWhale / Hydrangea (tests/flow/
  // refine_flow_data_test.cpp): alpha 0.01-0.08 and gradientWeight 1-8 all lie within 0.02 px.
  float smoothness = 0.06f;
  // Charbonnier epsilon of the data term (image units) and of the smoothness term
  // (pixels of flow per pixel): psi(s²) = sqrt(s² + eps²).
  float robustEpsilon = 1e-3f;
  float smoothnessEpsilon = 1e-3f;
  // Per-channel weight of the data term (>= 0, one per channel of a); empty = all 1.
  std::vector<float> channelWeights;
  // Gradient constancy (Brox et al.): penalise changes of each channel's spatial gradient too,
  // with this weight relative to brightness constancy. Robust to smooth shading changes.
  bool useGradientConstancy = true;
  float gradientWeight = 4.0f;
  // 5×5 median filter of the flow after each warp (Sun et al.); removes outliers.
  bool medianFilter = true;
  // Weight of the data term where the current flow points outside b (its value there is the
  // clamped border, not evidence).
  float outsideWeight = 0.0f;
};

struct RefineFlowResult {
  image::Image flow;   // a's width × height × 2, (u, v) in pixels, channel names "u", "v"
  double seconds = 0;  // wall-clock time of refineFlow
  int levels = 0;      // pyramid levels used
};

// Dense flow from a to b, refined from initialFlow (nullptr = zero flow). initialFlow is given at
// full resolution (a's width × height × 2, pixels); it is downsampled to the coarsest level.
// Contract on inputs is checked and returned as Error::invalidInput: a and b non-empty, the same
// width, height and channel count; initialFlow (when given) a's size with 2 channels, finite;
// params in range (levels >= 0, minLevelSize >= 1, pyramidScale in [0.25, 0.95],
// warpsPerLevel, fixedPointIterations, solverIterations >= 1, sorOmega in (0, 2),
// smoothness, epsilons > 0, channelWeights empty or one >= 0 per channel with a positive sum,
// gradientWeight >= 0, outsideWeight in [0, 1]). Returns Error::cancelled when
// cancelRequested() between levels. Runs in parallel over rows.
Expected<RefineFlowResult> refineFlow(const image::Image& a, const image::Image& b,
                                      const image::Image* initialFlow,
                                      const RefineFlowParams& params = {});

}  // namespace ira::flow
