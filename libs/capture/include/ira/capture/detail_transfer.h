#pragma once
// High-resolution detail transfer: per-vertex weights w_i^pq of every static pose q for every
// dynamic frame p, and per-frame reflectance (albedo) and displacement maps blended from the static
// poses' maps with them.
//
// Based on: course notes lines 704-716 (Fyffe et al. 2014, section 7.3): "the transfer is a simple
// weighted blend using the cross-correlation-based confidence weights w_i^pq of each vertex,
// interpolated bilinearly between vertices. We also compute values for w_i^pq for any
// dynamic-to-static edge pq that was not present in the performance flow graph, to produce
// weights for every frame of the performance ... we also transfer geometric details in the form
// of a displacement map".
//
// Ira's reading (the notes give no formula for the weight itself):
//   * for frame p and pose q, in each chosen view: the flow from the dynamic frame to the static
//     image of q (flow::computeFlow at `scale`, cached) and its NCC confidence in the DYNAMIC
//     frame's domain (flow::nccConfidence(dynamic, static, flow)), so that the tracked vertex
//     positions of frame p say where to read it: vertex i's projection, bilinearly;
//   * only views where the vertex is visible count (its depth within occlusionToleranceCm of the
//     z-buffer of the occluder mesh posed at the tracked positions); the view weights are averaged;
//   * w_i^pq = mean confidence ^ confidencePower; normalised over q per vertex and frame. Where
//     every weight is below minTotal (vertex seen by no view, or nowhere confident) the neutral
//     pose (q = 0) gets weight 1;
//   * maps: the per-vertex weights are interpolated over the mesh in UV (mesh/uv_raster.h) and
//     the static maps blended texel by texel.
// For synthetic captures the static maps are the procedural skin maps of the capture's scene
// (face/skin_maps.h, the seed and size the capture used) in the pose's expression variant
// (makeExpressionSkinMaps: compression wrinkles in the height = displacement, blood in the
// albedo); a real capture brings its scans' maps in the artist mesh's UV layout.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "ira/capture/capture_folder.h"
#include "ira/capture/part_mesh.h"
#include "ira/core/error.h"
#include "ira/face/face_model.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"
#include "ira/mesh/uv_raster.h"

namespace ira::capture {

struct DetailTransferParams {
  std::vector<int> views;          // cameras used; empty = the primary camera only
  float scale = 1.0f;              // flow resolution relative to the cameras, (0, 1]
  flow::ComputeFlowParams flow = [] {
    flow::ComputeFlowParams p;
    p.backend.method = flow::FlowMethod::kDisMedium;
    return p;
  }();
  flow::ConfidenceParams confidence;
  // Contrast of the blend: NCC of renderings is ~0.8 where a flow fails and ~0.95 where it
  // succeeds, so raw NCC normalised over 7 poses is nearly uniform; a power sharpens it (the
  // same device as GraphBuildParams::confidencePower). 1 = the raw confidence.
  float confidencePower = 8.0f;
  // Also require the match in the frame's domain: the weight is the geometric mean of the
  // static-domain NCC at x_q and the frame-domain NCC (flow frame -> static) at x_p. The static
  // domain alone cannot see frame content the static lacks (closed lids over the open eyes of a
  // scan); false = the static-domain NCC only.
  bool symmetric = true;
  float minTotal = 1e-4f;            // below: the vertex falls back to the neutral pose
  float occlusionToleranceCm = 0.3f;
  // Resumable cache: <cacheDir>/<cam>/<pose>_<frame>.flo (dynamic -> static). Empty = none.
  std::filesystem::path cacheDir;
};

// Weights of one frame: pose-major, weights[q * V + i], each vertex's column sums to 1.
struct FrameDetailWeights {
  int frame = 0;
  int poseCount = 0, vertexCount = 0;
  std::vector<float> weights;
  std::vector<std::uint8_t> seenViews;  // per vertex: the number of views that saw it (0: neutral fallback)
  float at(int pose, int vertex) const { return weights[std::size_t(pose) * vertexCount + vertex]; }
};

class DetailTransfer {
 public:
  // Reads the capture's static images (resized to `scale`) of the chosen views and opens their
  // videos. Errors: bad params (invalidInput naming the field), unreadable files.
  static Expected<DetailTransfer> open(const Capture& capture, const DetailTransferParams& params = {});
  DetailTransfer(DetailTransfer&&) noexcept;
  DetailTransfer& operator=(DetailTransfer&&) noexcept;
  ~DetailTransfer();

  int poseCount() const;

  // The weights of dynamic frame `frame` from the tracked positions of that frame (all vertices
  // of the artist mesh, world cm, as ground_truth.h positions). `occluder` is the part of the
  // artist mesh that hides vertices (e.g. extractParts(model, syntheticCaptureParts())); its
  // vertices index `positions`. Computes (or reads from the cache) one flow per pose and view.
  // Errors: frame out of range, positions shorter than the occluder's vertices, flow/IO failures.
  Expected<FrameDetailWeights> frameWeights(int frame, std::span<const Vec3f> positions, const PartMesh& occluder);

 private:
  DetailTransfer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reflectance and displacement of one static pose (or one blended frame) in the artist mesh's UV
// layout: albedo W x H x 3 linear RGB, displacement W x H x 1 (mm along the normal).
struct DetailMaps {
  image::Image albedo;
  image::Image displacement;
};

// The static maps of a synthetic capture: per static pose (capture order), the expression skin
// maps of the model at the pose's weights, size x size, seed as SyntheticCaptureParams::seed
// (the capture's skin maps use seed + 6 and size skinMapSize). Errors: unknown expression names.
Expected<std::vector<DetailMaps>> syntheticStaticDetailMaps(const face::FaceModel& model, const Capture& capture,
                                                            int size, std::uint32_t seed);

// Blends `statics` (all the same size, one per pose) with the frame's weights interpolated over
// `mesh` (the artist mesh; the weights' vertices) by `raster` (rasterizeUvLayout of mesh at the
// maps' size). Texels outside the layout get the first static map's values.
// Contract: statics.size() == weights.poseCount, sizes match, mesh has #V == weights.vertexCount.
DetailMaps blendDetailMaps(const mesh::Mesh& mesh, const mesh::UvRaster& raster, const FrameDetailWeights& weights,
                           const std::vector<DetailMaps>& statics);

}  // namespace ira::capture
