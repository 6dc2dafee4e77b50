#pragma once
// Static images relit and rigidly posed to match the dynamic frames (the "uncontrolled" case).
//
// Based on: course notes lines 683-689 (Fyffe et al. 2014, section 6): "For every 5th performance
// frame, we compute a relighted rendering of each static scan with roughly similar rigid head
// motion and lighting environment as the dynamic performance. These renderings are used as the
// static expression imagery in our pipeline."
//
// For a synthetic capture the scan data are the rig's static poses and the capture's own scene:
// renderRelitStatics draws static pose s with a head transform of key frame k (every
// frameStride-th frame; eyes forward), under the capture's lighting, through the same scene and
// renderer as makeSyntheticCapture (capture_scene), from every camera, without camera noise. The
// head transform is RelitStaticsParams::heads[k] when given (e.g. the estimate of a first solve,
// head_transforms.h; notes 685: "we (roughly) rigidly posed the head by hand, though automated
// techniques could be employed"), else the truth's head of frame k. For a real capture the same
// step needs the scans' geometry and reflectance maps and a light probe of the performance's
// environment; Ira has no reader for those, so this function covers synthetic captures only.
//
// Files (under the capture folder):
//   static_relit/relit.json   {"version": 2, "frame_stride": 5, "frame_count": F,
//                              "frames": [0, 5, ...], "poses": ["neutral", ...],
//                              "views": ["cam0", ...], "rendered_views": [3],
//                              "head_source": "truth" | free text (e.g. the transforms.json path),
//                              "head_transforms": [[m00, m01, m02, m03, m10, ..., m23], ...]}
//        head_transforms: one row per entry of "frames", the 3 x 4 row-major head -> world
//        transform (cm) the statics of that key frame were drawn with (ground_truth.h layout).
//        Optional "rendered_pairs": [[pose index, key frame], ...]: only these statics were drawn
//        (RelitStaticsParams::pairs, e.g. those a graph's static edges use); absent = every pose
//        at every key frame.
//        Version 1 files (no head_source / head_transforms) still load: they were drawn with the
//        truth's heads (RelitStatics::heads empty).
//   static_relit/<pose>/<cam>_<frame, 5 digits>.png
// The flow graph uses them through GraphBuildParams::relitStatics, the solve through
// SolveLoadOptions::relitStatics (solve_problem.h).
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ira/capture/capture_folder.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/error.h"
#include "ira/face/face_model.h"

namespace ira::capture {

inline constexpr int kRelitStaticsVersion = 2;

struct RelitStatics {
  std::filesystem::path folder;        // absolute: <capture>/static_relit
  int frameStride = 5;
  int frameCount = 0;                  // of the capture
  std::vector<std::string> poseNames;  // capture order
  std::vector<std::string> viewNames;  // capture camera order
  std::vector<int> renderedViews;      // the views with images
  std::vector<int> frames;             // the key frames drawn (0, frameStride, ...)
  int version = kRelitStaticsVersion;  // of the relit.json read (1 or 2)
  std::string headSource;              // "truth" or what RelitStaticsParams::headSource said; v1: "truth"
  // Version 2: the head -> world transform (cm) each key frame was drawn with, heads[i] for
  // frames[i]. Empty for a version-1 file (drawn with the truth's heads).
  std::vector<Affine3f> heads;
  // (pose index, key frame) of each static drawn when only some were (sorted); empty = all.
  std::vector<std::pair<int, int>> renderedPairs;
  // 16 hex digits, 64-bit FNV-1a of the relit.json text read (empty for one not read from a
  // file): names the flow caches made from these images, so a re-render gets fresh caches.
  std::string contentHash;

  // The key frame whose relit statics stand for dynamic frame f: the nearest multiple of
  // frameStride (ties down), clamped to [0, frameCount - 1] on the stride grid.
  int keyFrame(int frame) const;
  // Image of pose `pose` (index) in view `view` (index) relit for key frame keyFrame(frame).
  std::filesystem::path image(int pose, int view, int frame) const;
  // The head transform the statics of keyFrame(frame) were drawn with, or nullptr for a version-1
  // file (then the truth's head of that key frame) or a key frame not in `frames`.
  const Affine3f* keyHead(int frame) const;
  // True when pose `pose` was drawn for keyFrame(frame) (always, unless renderedPairs is set).
  bool hasImage(int pose, int frame) const;
};

struct RelitStaticsParams {
  int frameStride = 5;     // >= 1 (notes: every 5th frame)
  std::vector<int> views;  // camera indices to render; empty = all (the graph needs only its view)
  // Head -> world transforms (cm, GroundTruth::head convention) to draw with, indexed by capture
  // frame (only the key frames are used; size >= the last key frame + 1, e.g. all frames of a
  // solve's transforms.json). Empty = the truth's heads (truth.head).
  std::vector<Affine3f> heads;
  std::string headSource;  // recorded in relit.json "head_source"; empty = "truth" / "given"
  // Only these (pose index, dynamic frame) statics, each drawn at the frame's key frame (e.g. the
  // static edges of a flow graph: relitPairsOfGraph); empty = every pose at every key frame.
  std::vector<std::pair<int, int>> pairs;
};

// The (pose index, frame) pairs of graph's static edges, for RelitStaticsParams::pairs.
std::vector<std::pair<int, int>> relitPairsOfGraph(const FlowGraph& graph);

// Renders every static pose of `capture` at every frameStride-th frame (key frames 0, stride,
// ...; only params.pairs' when given) with params.heads of that frame (or truth.head when params.heads is empty), under
// captureParams.lighting with captureParams.renderer, skinMapSize and seed (pass the parameters
// the capture was made with: the scene must be the same), and writes the files above (relit.json
// is removed first and written last, so an interrupted render leaves no relit.json). ctx may be
// null only with CaptureRenderer::kCpu. The static weights are the capture's StaticPose::weights.
// truth is read only when params.heads is empty. onImage(done, total), if set, after each image.
// Errors: no heads for a key frame (params.heads too short, or no heads given and the truth has
// fewer frames), unknown expression names, renderer and IO failures, cancellation.
Expected<RelitStatics> renderRelitStatics(render::VulkanContext* ctx, const face::FaceModel& model,
                                          const Capture& capture, const GroundTruth& truth,
                                          const SyntheticCaptureParams& captureParams,
                                          const RelitStaticsParams& params = {},
                                          const std::function<void(int, int)>& onImage = {});

// Writes relit.folder/relit.json (version 2) from relit's fields (atomically). Contract:
// relit.heads.size() == relit.frames.size(). renderRelitStatics calls it after the images.
Status saveRelitStatics(const RelitStatics& relit);

// Reads static_relit/relit.json (or the folder holding it), version 1 or 2. Errors name the file
// and field (e.g. head_transforms[2][11]); a version-2 file needs one head transform per frame.
Expected<RelitStatics> loadRelitStatics(const std::filesystem::path& folderOrJson);

}  // namespace ira::capture
