#pragma once
// The scene file's post-effect parameters (settings.post, docs/scene-format.md, docs/post.md):
// which antialiasing the "smaa" pass runs and the parameters of bloom, grain and DoF beyond the
// camera's lens. On/off of each pass is settings.passes.{smaa,dof,bloom,grain}; the tone-map
// placement is settings.tone_map_placement.

namespace ira::render {

// JSON "smaa", "t2x", "auto": SMAA T2x when more than one frame is rendered (sequences, and
// repeated renders of a still, which then converge), SMAA 1x for a single frame.
enum class PostAa { kSmaa1x, kT2x, kAuto };
enum class PostEdges { kLuma, kColor, kDepth };       // JSON "luma", "color", "depth"

struct PostSettings {
  PostAa aa = PostAa::kAuto;            // "aa"
  PostEdges edges = PostEdges::kLuma;   // "edge_detection"
  bool smaaDiagonals = true;            // "smaa_diagonals": SmaaParams::diagonalDetection [POST]
  float bloomThreshold = 0.8f;          // "bloom_threshold", >= 0 (BloomParams)
  float bloomSigmaPx = 6.0f;            // "bloom_sigma_px", (0, 16]
  float bloomIntensity = 0.3f;          // "bloom_intensity", >= 0
  float grainIntensity = 0.03f;         // "grain_intensity", >= 0 (GrainParams)
  float dofMaxRadiusPx = 16.0f;         // "dof_max_radius_px", > 0 (DofParams)

  bool operator==(const PostSettings&) const = default;
};

}  // namespace ira::render
