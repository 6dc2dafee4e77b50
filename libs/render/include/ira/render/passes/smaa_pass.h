#pragma once
// SMAA 1x and SMAA T2x (notes 3800-4080; Jimenez et al., "SMAA: Enhanced Subpixel Morphological
// Antialiasing", EG 2012), the "smaa" slot of the renderer (after the tone map in the default
// "option 3" order). Filters `ldr` in place (ping-pong with ldrScratch).
//
//   1x:  edges (luma / colour / depth, smaa_edges.frag) -> blending weights from the generated
//        area texture (smaa_weights.frag, shading/smaa_area_texture.h) -> neighbourhood
//        blending (smaa_blend.frag).
//   T2x: the same on a frame rendered with the T2x subpixel jitter (the renderer jitters the
//        projection while this pass is enabled in kT2x mode, temporal_data.h), then the notes'
//        merged neighbourhood blending + temporal resolve against the previous frame,
//        reprojected by the velocity target, with the notes' velocity weighting disabled for
//        slow pixels (smaa_resolve.frag). The pass owns its history (colour and velocity,
//        ping-pong).
// In ToneMapOrder::kOption2 the blending (and the T2x resolve) works in linear light; edges
// come from the tone-mapped image in every order.
// Both antialias the data buffers too when `antialiasData` (notes 4020-4050): 1/depth in alpha
// takes the nearest blended pixel; T2x also antialiases the velocity it keeps.
// SMAA's corner detection / rounding is implemented (SmaaParams::cornerRounding); T2x reads the
// areas of its frame's subsample offset (smaa_area_texture.h layers) and the history by
// Catmull-Rom; the run search reads two edge texels per fetch through the generated search
// texture (SmaaParams::searchTexture); diagonal patterns are detected by a diagonal search and
// read from the diagonal half of the area texture (SmaaParams::diagonalDetection); predicated
// thresholding is selectable (SmaaParams::predication, off by default).

#include <cstdint>
#include <memory>

#include "ira/core/math.h"
#include "ira/render/pass_graph.h"
#include "ira/render/passes/post_order.h"
#include "ira/render/vk/gpu_image.h"

namespace ira::render {

enum class SmaaMode { k1x, kT2x };
enum class SmaaEdgeMode { kLuma, kColor, kDepth };
// How the T2x resolve reads the reprojected history colour (smaa_resolve.frag).
enum class SmaaHistoryFilter { kBilinear, kCatmullRom };

struct SmaaParams {
  SmaaMode mode = SmaaMode::k1x;
  SmaaEdgeMode edges = SmaaEdgeMode::kLuma;
  float threshold = 0.1f;       // luma / colour edge threshold (SMAA_THRESHOLD), in [0, 1]
  float localContrast = 2.0f;   // SMAA_LOCAL_CONTRAST_ADAPTATION_FACTOR, >= 1
  float depthThreshold = 0.1f;  // relative 1/depth difference of a depth edge
  // Predicated thresholding (paper section 3.1, SMAA_PREDICATION; luma and colour edges): the
  // threshold becomes predicationScale * threshold * (1 - predicationStrength) across a depth
  // discontinuity (relative 1/depth difference > predicationThreshold) and predicationScale *
  // threshold elsewhere. Off by default.
  bool predication = false;
  float predicationThreshold = 0.01f;  // SMAA_PREDICATION_THRESHOLD (relative 1/depth here)
  float predicationScale = 2.0f;       // SMAA_PREDICATION_SCALE, >= 1
  float predicationStrength = 0.4f;    // SMAA_PREDICATION_STRENGTH, in [0, 1]
  // SMAA's corner detection (paper section 3.2): at a real corner of the silhouette (the
  // crossing edge goes on beyond one pixel) the nearer end's area is scaled by cornerRounding
  // (SMAA_CORNER_ROUNDING / 100; 0 = sharp corners, 1 = as without detection).
  bool cornerDetection = true;
  float cornerRounding = 0.25f;
  int searchSteps = 32;
  // SMAA's diagonal patterns (paper section 3.2; shading/smaa_diagonal_area.h): a 45 degree
  // staircase of at least diagonalMinLength pixels (both diagonal directions) is rebuilt as one
  // line from the crossing edges at its ends, with the areas of the area texture's diagonal
  // half; the orthogonal search is then skipped for that pixel. false: diagonals are runs of
  // short orthogonal steps.
  bool diagonalDetection = true;
  int diagonalSteps = 14;      // pixels searched each way, in [1, kSmaaMaxDiagonalDistance - 2]
  int diagonalMinLength = 2;   // diagonal pixels in the run, >= 2 (1 would take square corners)
  // Search the runs two edge texels per bilinear fetch, decoded by the generated search texture
  // (shading/smaa_search_texture.h); false: one texelFetch per texel. Same weights either way
  // (smaa_search_texture_test).
  bool searchTexture = true;         // pixels searched each way, in [2, kSmaaMaxDistance]
  float reprojectionWeight = 30.0f;  // SMAA_REPROJECTION_WEIGHT_SCALE (notes 4055)
  // The notes' improvement (4060-4080): w *= enhancedWeight * speed (pixels per frame), which
  // turns velocity weighting off for slow pixels; SMAA_ENHANCED_REPROJECTION_WEIGHT. 0.1 keeps
  // full temporal blending below ~0.1 px/frame of speed difference (smaa_ict_data_test).
  float enhancedWeight = 0.1f;
  bool enhancedReprojection = true;  // false: plain SMAA T2x velocity weighting
  // Catmull-Rom (bicubic) history: the default, because a bilinear fetch blurs the previous
  // subsample by the fractional motion and the two jitter positions then no longer cancel
  // (measured flicker, smaa_ict_data_test / docs/post.md).
  SmaaHistoryFilter historyFilter = SmaaHistoryFilter::kCatmullRom;
  bool antialiasData = true;         // 1/depth (and T2x velocity) follow the blend
};

class SmaaPass : public PostPass {
 public:
  virtual SmaaParams& params() = 0;
  // The last frame's intermediate images (edges RG16F, weights RGBA16F), for tests.
  virtual GpuImage& edgesImage() = 0;
  virtual GpuImage& weightsImage() = 0;
  // Forgets the history (the next T2x frame is not blended with the previous one).
  virtual void resetHistory() = 0;
  // Records SMAA now (ToneMapOrder::kOption1: called by the "grain" pass; record() then does
  // nothing).
  virtual void recordNow(FrameContext& frame) = 0;
  // Disabled until enabled (renderer.passes().setEnabled("smaa", true)).
};

std::unique_ptr<SmaaPass> makeSmaaPass();

// True when the graph's "smaa" pass is an enabled SmaaPass in kT2x mode: the renderer then
// jitters the projection by t2xJitter(frameIndex).
bool wantsTemporalJitter(const PassGraph& graph);
// The T2x subpixel offset (pixels, x right, y down) of a frame: kT2xJitter{X,Y}{0,1} of
// temporal_data.h by frame parity.
Vec2f t2xJitter(std::uint64_t frameIndex);

}  // namespace ira::render
