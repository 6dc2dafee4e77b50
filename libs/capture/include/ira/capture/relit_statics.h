#pragma once
// Static images relit and rigidly posed to match the dynamic frames (the "uncontrolled" case).
//
// Based on: course notes lines 683-689 (Fyffe et al. 2014, section 6): "For every 5th performance
// frame, we compute a relighted rendering of each static scan with roughly similar rigid head
// motion and lighting environment as the dynamic performance. These renderings are used as the
// static expression imagery in our pipeline."
//
// For a synthetic capture the scan data are the rig's static poses and the capture's own scene:
// renderRelitStatics draws static pose s with the TRUE head transform of frame k (every
// frameStride-th frame; eyes forward), under the capture's lighting, through the same scene and
// renderer as makeSyntheticCapture (capture_scene), from every camera, without camera noise. For
// a real capture the same step needs the scans' geometry and reflectance maps and a light probe
// of the performance's environment, plus a head-pose estimate (the paper posed the head by hand);
// Ira has no reader for those yet, so this function covers synthetic captures only.
//
// Files (under the capture folder):
//   static_relit/relit.json   {"version": 1, "frame_stride": 5, "frame_count": F,
//                              "frames": [0, 5, ...], "poses": ["neutral", ...],
//                              "views": ["cam0", ...], "rendered_views": [3]}
//   static_relit/<pose>/<cam>_<frame, 5 digits>.png
// The flow graph uses them through GraphBuildParams::relitStatics.
#include <filesystem>
#include <string>
#include <vector>

#include "ira/capture/capture_folder.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/error.h"
#include "ira/face/face_model.h"

namespace ira::capture {

inline constexpr int kRelitStaticsVersion = 1;

struct RelitStatics {
  std::filesystem::path folder;        // absolute: <capture>/static_relit
  int frameStride = 5;
  int frameCount = 0;                  // of the capture
  std::vector<std::string> poseNames;  // capture order
  std::vector<std::string> viewNames;  // capture camera order
  std::vector<int> renderedViews;      // the views with images

  // The key frame whose relit statics stand for dynamic frame f: the nearest multiple of
  // frameStride (ties down), clamped to [0, frameCount - 1] on the stride grid.
  int keyFrame(int frame) const;
  // Image of pose `pose` (index) in view `view` (index) relit for key frame keyFrame(frame).
  std::filesystem::path image(int pose, int view, int frame) const;
};

struct RelitStaticsParams {
  int frameStride = 5;     // >= 1 (notes: every 5th frame)
  std::vector<int> views;  // camera indices to render; empty = all (the graph needs only its view)
};

// Renders every static pose of `capture` at every frameStride-th frame (key frames 0, stride,
// ...) with truth.head of that frame, under captureParams.lighting with captureParams.renderer,
// skinMapSize and seed (pass the parameters the capture was made with: the scene must be the
// same), and writes the files above. ctx may be null only with CaptureRenderer::kCpu. The static
// weights are the capture's StaticPose::weights. Errors: a capture without truth or whose truth
// has fewer frames, unknown expression names, renderer and IO failures, cancellation.
Expected<RelitStatics> renderRelitStatics(render::VulkanContext* ctx, const face::FaceModel& model,
                                          const Capture& capture, const GroundTruth& truth,
                                          const SyntheticCaptureParams& captureParams,
                                          const RelitStaticsParams& params = {});

// Reads static_relit/relit.json (or the folder holding it). Errors name the file and field.
Expected<RelitStatics> loadRelitStatics(const std::filesystem::path& folderOrJson);

}  // namespace ira::capture
