#pragma once
// The whole performance solve of section 5.7 (course notes lines 679-681): keyframes (frames with
// a static edge, plus the first and last frame) and the static poses are solved jointly, with
// the temporal flows concatenated between consecutive keyframes; then every span of in-between
// frames is solved independently (ira::parallelFor over spans) with the keyframes fixed, without
// shrink-wrap and ground terms. Also the all-frames-at-once solve (no keyframes) and the
// chained-temporal-flow baseline that the drift comparison needs.
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>

#include "ira/capture/solve_minimize.h"

namespace ira::capture {

struct TrackingParams {
  SolveParams solve;              // keyframe (or all-frames) solve
  int tweenOuterIterations = 3;   // in-betweens "require only a few iterations" (notes 681)
  bool keyframes = true;          // false: every frame and static pose in one solve
  // Optional folder of per-pose results (frame_<f>.pose, static_<s>.pose, atomic writes): a stage
  // whose results are all present is read back instead of solved (resumable).
  std::filesystem::path stateDir;
  std::function<void(const char* stage, std::size_t done, std::size_t total)> onProgress;
  bool tweens = true;             // false: stop after the keyframe stage (in-betweens stay at the start)
  // Initial head -> world transforms of the frames (size = frame count; empty = the neutral's,
  // notes 677). Used by diagnostics (ira_bench_capture_solve_drift: the true transforms).
  std::vector<std::pair<Mat3d, Vec3d>> initialTransforms;
};

struct TrackingResult {
  std::vector<PoseState> frames;   // per dynamic frame
  std::vector<PoseState> statics;  // per static pose
  std::vector<int> keyframes;
  SolveStats keyStats;             // the keyframe (or all-frames) solve
  double keySeconds = 0, tweenSeconds = 0;
  bool keyFromCache = false;
  int tweenSpansSolved = 0, tweenSpansCached = 0;
};

// Keyframes of a frame count and static edges: every frame with a static edge, 0 and F - 1.
std::vector<int> selectKeyframes(const SolveInput& input);

// The temporal flows of frames a -> b (a < b) composed per view: at every pixel of frame a the
// flows are followed through the frames, confidences multiplied; unknown where the path leaves
// the image or meets an unknown flow.
std::vector<SolveEdgeView> concatenateTemporalFlows(const SolveInput& input, int a, int b);

// Initial estimate of a pose: the artist mesh with the neutral's (identity) transform.
PoseState artistPose(const SolveInput& input);

Expected<TrackingResult> trackPerformance(const SolveInput& input, const TrackingParams& params = {});

// The baseline that chains only temporal flows: frame 0 = `start`, then each frame f solved
// alone from frame f - 1 (fixed) with the temporal edge f-1 -> f, shape from that neighbour.
std::vector<PoseState> chainTemporalFlows(const SolveInput& input, const PoseState& start, const SolveParams& params,
                                          const std::function<void(std::size_t, std::size_t)>& onFrame = {});

// Per-pose result files (binary: V, then V x 3 doubles x, 9 doubles R row-major, 3 doubles t).
Status writePoseState(const std::filesystem::path& path, const PoseState& state);
Expected<PoseState> readPoseState(const std::filesystem::path& path, std::size_t vertexCount);

}  // namespace ira::capture
