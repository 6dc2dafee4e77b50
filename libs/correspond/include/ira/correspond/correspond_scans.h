#pragma once
// Vuvuzela scan correspondence: the source (expression) scan's maps warped into the target
// (neutral) scan's UV layout by a landmark pre-warp refined with dense optical flow.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483:
//  (1) "construct a Delaunay triangulation between the user supplied points and apply affine
//      triangles to roughly pre-warp the source diffuse texture to the target" (delaunay_warp.h);
//  (2) "use ... optical flow to compute a dense warp field from the pre-warped source diffuse
//      texture to the target"; the textures are used "especially when over-sharpened"; "we paint
//      black masks around occlusion regions in both source and target diffuse textures" and
//      "pinned" points "are rasterized into small black dots at runtime";
//  (3) "apply the dense warp to each one of our source texture maps, including diffuse,
//      specular, specular normals, and point cloud".
//
// Conventions: pixels, centres at integer + 0.5, y down; displacements as image/warp.h
// (warpImage(src, D)(p) = src(p + D(p))); flow as flow/flow_field.h.

#include <cstddef>

#include "ira/core/error.h"
#include "ira/correspond/delaunay_warp.h"
#include "ira/correspond/landmarks.h"
#include "ira/correspond/occlusion_fill.h"
#include "ira/face/scan_distortion.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"
#include "ira/image/image.h"

namespace ira::correspond {

struct CorrespondParams {
  // Dense flow of step 2: DIS variational (flow_method.h) with a smoother, longer variational
  // refinement than OpenCV's defaults (alpha 60, 10 iterations per scale); values are taken as
  // display range (clamped to [0, 1] before the 8-bit conversion; albedo lies in (0, 1)).
  // Tuned on the ICT data test (correspond_scans_data_test.cpp, 1024^2 neutral vs
  // jawOpen 0.3 + mouthSmile_L 0.7): mean 0.31 / p99 2.1 texels vs 1.55 / 22 with OpenCV's
  // defaults, sharpen 1 / sigma 1.5 and joint intensity stretching.
  flow::ComputeFlowParams flow = [] {
    flow::ComputeFlowParams p;
    p.backend.method = flow::FlowMethod::kDisVariational;
    p.backend.disVariationalAlpha = 60.0f;
    p.backend.disVariationalIterations = 10;
    p.backend.normalizeIntensity = false;
    return p;
  }();
  // Step 1 corner handling; 7 points per image edge besides the corners (borderPointsPerEdge).
  PiecewiseAffineParams prewarp = [] {
    PiecewiseAffineParams p;
    p.borderPointsPerEdge = 7;
    return p;
  }();
  // Over-sharpening (unsharp mask, filter.h) of both diffuse inputs of the flow, 0 = off. Strong
  // on purpose: skin albedo has little contrast, and the notes find "plenty of naturally occurring
  // texture in the face, especially when over-sharpened" (on ICT: amount 1 -> mean 1.2 texels,
  // amount 5 / sigma 3 -> 0.31).
  float sharpenAmount = 5.0f;
  float sharpenSigma = 3.0f;      // pixels (see scaleSigmasWithSize)
  // Local contrast normalisation of both flow inputs after sharpening, 0 = off: per channel
  // (I - G_s * I) / sqrt(G_s * (I - G_s * I)^2 + 1e-4), mapped to 0.5 + 0.15 x, with G_s a
  // Gaussian of this sigma (pixels). Removes what brightness constancy cannot explain between
  // expressions: blood-flow colour shifts and shading at scales above sigma.
  float localNormalizeSigma = 4.0f;  // pixels (see scaleSigmasWithSize)
  // Noise-adaptive flow inputs, 0 = off. Each flow input's pixel noise s is estimated from the
  // image itself (flow/noise_estimate.h: median absolute Laplacian-of-Laplacian response), so no
  // per-dataset setting is needed. noiseFloor: the local normalisation's energy floor becomes
  // 1e-4 + (noiseFloor * (1 + sharpenAmount) * s)^2, so that texture-less regions whose only
  // content is (sharpened) noise stay flat instead of being stretched to full contrast.
  // noiseCoring: the unsharp detail (in - G * in) is soft-thresholded by noiseCoring * s before it
  // is multiplied by sharpenAmount (sharpen only above the noise). Off by default: measured on ICT
  // mouthFunnel at 2048 px it costs 0.12 -> 0.18 mm (the procedural skin's finest texture is at the
  // level of its s ~ 2e-5 estimate), and on Lee Perry-Smith (s ~ 7.5e-4) it gained only 1.03 ->
  // 1.02 texels (docs/correspondence.md).
  float noiseCoring = 0.0f;
  float noiseFloor = 3.0f;
  // Texture-less regions, 0 = off (needs localNormalizeSigma > 0): after each flow pass, target
  // pixels whose albedo has no detail above its own noise (local energy G_s * (A - G_s * A)^2 below
  // (textureFill x noise sigma)^2, s = localNormalizeSigma, noise as above) give the flow no data:
  // there it only repeats its initialisation (the pre-warp, wrong outside the landmarks' hull) or
  // follows noise. Their displacement is replaced by a smooth fill from the textured pixels
  // (fill_unknown.h); texels outside the target mask keep the flow. With prewarp.corners ==
  // kIdentity (layouts whose edges map onto themselves, as ScanDistortion's) the displacement's
  // component normal to the image edge is fixed to 0 on the outermost pixels (the tangential one
  // slides and is filled).
  float textureFill = 3.0f;
  // true: the last pass's flow is also computed backwards (source -> target) and the pixels that
  // fail the forward-backward check (flow_consistency.h, Sundaram et al.'s constants) are filled
  // like the texture-less ones (texels outside the target mask keep the flow). One more flow.
  // Measured at 2048 px (docs/correspondence.md): ICT mouthFunnel 0.120 -> 0.084 mm, jawOpen
  // 0.094 -> 0.059 mm, Lee Perry-Smith 0.268 -> 0.255 texels. Off in the preview (its time).
  bool consistencyFill = true;
  // true: sharpenSigma and localNormalizeSigma are scaled by max(W, H) / 1024, so they cover the
  // same skin area at every scan size. false (default): they are pixels as given. Measured on six
  // ICT expressions at 2048 px (docs/correspondence.md): scaling helps jawOpen (0.44 vs 0.56
  // texels mean) but loses on the other five, so it is off.
  bool scaleSigmasWithSize = false;
  // Flow passes, >= 1. Pass k > 1 computes a residual flow between the target and the source
  // albedo warped by the displacement so far (prepared like pass 1: masks, pins, sharpening) and
  // composes it: D <- composeDisplacements(D, f_k).
  int flowPasses = 2;
  // > 0: the flows are computed on the flow inputs resized to at most this many pixels along the
  // longer side and upsampled (bilinear, vectors scaled) before composing: how a 4096^2 scan keeps
  // the 2-minute budget (bench/correspond) and the defaults tuned at 1024-2048 px. The
  // displacement, the warps and the outputs stay full size. 0 = flows at full size. Measured on
  // ICT jawOpen at 4096 px: 2048 -> 79 s, warp error mean 1.09 texels; 0 -> 265 s, 1.70.
  int flowMaxSize = 2048;
  int pinRadius = 2;              // pixels: pinned landmarks become black discs of this radius
  bool usePrewarp = true;         // false: no landmark pre-warp (zero displacement), flow alone
  bool useFlow = true;            // false: the pre-warp alone (landmarks only)
  bool paintMasks = true;         // paint texels with mask < 0.5 black in both flow inputs
  bool rasterisePins = true;      // draw pinned landmarks as black dots in both flow inputs
  flow::ConfidenceParams confidence;  // NCC of the result (flow_confidence.h)
  // false: only the albedo and the mask are warped (specular, normal, position stay empty in the
  // result): the interactive preview, which shows albedo, difference and confidence only.
  bool warpAllMaps = true;
  // Masks around the mouth interior and the nostrils from the landmarks (occlusion_fill.h):
  // painted black in both flow inputs, and the flow residual inside replaced by a membrane fill.
  OcclusionFillParams occlusionFill;
  bool computeConfidence = true;  // false: result.confidence stays empty
  // true: the NCC confidence of the linear Rec. 709 luma of both albedos (one channel, ~3x
  // cheaper) instead of all channels stacked; the preview's choice.
  bool greyConfidence = false;
};

// One scan as UV-space images of one size W x H (DESIGN.md section 3). Only albedo is required;
// an empty map is skipped (stays empty in the result).
struct ScanMaps {
  image::Image albedo;    // W x H x 3 (or 1), linear diffuse albedo: the only map the flow sees
  image::Image specular;  // W x H x 1
  image::Image normal;    // W x H x 3, unit normals (renormalised after warping)
  image::Image position;  // W x H x 3, point cloud in cm
  image::Image mask;      // W x H x 1: 1 = valid, 0 = outside the scan or painted black around an
                          // occlusion; empty = all valid
};

struct CorrespondResult {
  // Target-size W x H x 2 ("u","v"), pixels: target pixel p shows source pixel p + D(p).
  // D(p) = f(p) + d(p + f(p)) with d the pre-warp and f the flow (composeDisplacements(d, f)).
  image::Image displacement;
  image::Image prewarp;  // d alone (W x H x 2), for diagnostics
  image::Image flow;     // f alone (W x H x 2; zero when useFlow = false), first pass
  ScanMaps warped;       // every non-empty source map warped by D (bilinear, clamped border); mask
                         // = warped source mask >= 0.5 and inside the source image
  image::Image difference;  // W x H x C: |warped albedo - target albedo| per channel
  image::Image confidence;  // W x H x 1 in [0, 1]: NCC of target albedo vs warped source albedo
  double seconds = 0.0;     // wall time of correspondScans
  // Where the time went (seconds, wall): pre-warp displacement, flow inputs (masks, pins,
  // sharpening, normalisation, the warps of the source between passes), the flow backend, the final
  // warps of every map (and the difference), the NCC confidence.
  struct Timings {
    double prewarp = 0, flowInputs = 0, flow = 0, warp = 0, confidence = 0;
  } timings;
};

// Warps source into target's layout (steps 1-3 above):
//  1. d = piecewiseAffineDisplacement(pairs, W, H) (zero when !usePrewarp).
//  2. P = warpImage(source.albedo, d); T = target.albedo. With paintMasks, P *= [warp(source.mask,
//     d) >= 0.5] and T *= [target.mask >= 0.5]; with rasterisePins, every pinned pair's TARGET
//     position (where the pre-warp puts the source landmark too) becomes a black disc of radius
//     pinRadius in both; both are then sharpened (amount, sigma). The flow f = computeFlow(T', P')
//     is defined on target pixels: p in the target matches p + f(p) in the pre-warped source.
//  3. D = composeDisplacements(d, f), i.e. D(p) = f(p) + d(p + f(p)); with flowPasses > 1 the
//     residual flows of the later passes are composed onto D; every source map warped by D;
//     difference and NCC confidence against the target albedo.
// Contract (checked): albedos non-empty with equal channel counts; target maps (and source maps)
// share their scan's albedo size; masks, when present, 1 channel; pairs as piecewiseAffineDisplacement.
// Errors: the flow backend's (e.g. unsupported channel counts).
Expected<CorrespondResult> correspondScans(const ScanMaps& source, const ScanMaps& target, const LandmarkPairs& pairs,
                                           const CorrespondParams& params = {});

// The same with the target's flow input prepared once (prepareTargetFlowInput with the same
// target, pairs' pinned target positions and params): what the interactive tool reuses between
// Updates while only source landmarks move. Contract: targetFlowInput has the flow size (the
// target's, or reduced by flowMaxSize), as prepareTargetFlowInput makes it.
Expected<CorrespondResult> correspondScans(const ScanMaps& source, const ScanMaps& target, const LandmarkPairs& pairs,
                                           const CorrespondParams& params, const image::Image& targetFlowInput);

// Step 2's target input: target albedo with its mask painted black, pinned pairs' target positions
// as black dots, over-sharpened and contrast-normalised (as correspondScans does internally).
image::Image prepareTargetFlowInput(const ScanMaps& target, const LandmarkPairs& pairs, const CorrespondParams& params);

// Error of a correspondence against ground truth, in texels (pixels of the source image).
struct WarpError {
  double mean = 0.0;
  double p99 = 0.0;         // 99th percentile (nearest rank)
  std::size_t pixels = 0;   // target pixels evaluated
};

// For every target pixel p (centre (x + 0.5, y + 0.5)) with targetMask >= 0.5: c =
// targetCanonicalUv(p) (the canonical UV the target shows there, face/synthetic_scan.h), s =
// sourceDistortion.apply(c) (where the source scan shows it), true source pixel t = (s_u W,
// (1 - s_v) H) with W x H the displacement's size (source and target scans of one size);
// error = |p + D(p) - t|. Contract: displacement 2 ch; canonical UV 2 ch and mask 1 ch of the
// displacement's size (mask may be empty = all pixels).
WarpError warpErrorAgainstTruth(const image::Image& displacement, const image::Image& targetCanonicalUv,
                                const face::ScanDistortion& sourceDistortion, const image::Image& targetMask);

}  // namespace ira::correspond
