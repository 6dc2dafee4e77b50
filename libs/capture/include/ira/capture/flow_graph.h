#pragma once
// The performance flow graph (course notes lines 532-566; Fyffe et al. 2014, section 4): nodes
// are the static poses and the dynamic frames; edges are dense 2D correspondences with
// confidence. Construction (section 4.1), as buildFlowGraph does it:
//  1. In ONE view (the primary camera by default), at quarter resolution: optical flow from each
//     static scan to every 5th dynamic frame (every frame for the eyes-closed scan: its
//     frame_stride 1), "in parallel ... no sequential dependency".
//  2. Per-pixel confidence by normalised cross-correlation between the static image and the
//     dynamic image warped onto it by the flow (flow/flow_confidence.h).
//  3. Confidence averaged over the twelve facial regions (face_regions.h): the regions are given
//     on the neutral scan's image (capture region_maps) and "warped to all other static poses
//     using rough static-to-static optical flow".
//  4. The greedy voting with the hat function (edge_voting.h) selects static-dynamic edges, by
//     default on the confidence above the median over the static poses (VoteFloor::kMedian, Ira's,
//     edge_voting.h says why); all temporal edges (f, f+1) are kept.
// Full-resolution flows for the retained edges in every view are edge_flows.h.
//
// JSON (graph.json, version 1; issue 12 reads it):
//   {"version": 1, "capture": "<capture folder>", "fps": 30, "frame_count": F,
//    "graph_view": 2, "graph_size": [W/4, H/4], "flow_method": "dis-medium",
//    "voting": {"hat_slope": 0.04, "stop_fraction": 0.2, "floor": "median",
//               "initial_maximum": m, "threshold": t},     (m, t: of the voting values; a file
//                                                          without "floor" reads as "none")
//    "regions": ["forehead", ..., "jaw_R"],
//    "static_poses": [{"name": "neutral", "frame_stride": 5,
//                      "frames": [0, 5, ...],                      frames with a flow
//                      "curves": [[c_r0 at those frames], ... 12]}, ...],
//    "temporal_edges": F - 1,           (f, f+1) for every f, always all kept
//    "static_edges": [{"pose": "eyes_closed", "pose_index": 1, "frame": 21, "region": "eye_L",
//                      "score": 0.13, "iteration": 4, "confidence": [12 per-region values]}, ...]}
//   (score: the adjusted voting value when selected; confidence: the flow's curves, as measured)
// Curves hold NaN as null.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ira/capture/capture_folder.h"
#include "ira/capture/edge_voting.h"
#include "ira/core/error.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"

namespace ira::capture {

inline constexpr int kFlowGraphVersion = 1;

struct StaticEdge {
  int pose = 0;            // static pose index
  int frame = 0;           // dynamic frame
  int region = 0;          // region that selected it (edge_voting.h)
  float score = 0.0f;      // adjusted voting value when selected (edge_voting.h votingValues)
  int iteration = 0;
  std::vector<float> confidence;  // 12 per-region confidences of the quarter-resolution flow
};

struct FlowGraph {
  std::filesystem::path capture;  // capture folder
  double fps = 30.0;
  int frameCount = 0;
  int graphView = 0;
  int graphWidth = 0, graphHeight = 0;  // resolution of the construction flows
  std::string flowMethod;
  std::vector<std::string> poseNames;
  std::vector<int> frameStrides;
  ConfidenceCurves curves;
  VotingParams voting;
  float initialMaximum = 0.0f, threshold = 0.0f;
  std::vector<StaticEdge> staticEdges;  // selection order
  int temporalEdgeCount() const { return frameCount > 0 ? frameCount - 1 : 0; }
};

struct GraphBuildParams {
  float scale = 0.25f;   // construction resolution relative to the camera's (notes: quarter)
  // ... but at least this many pixels tall (the scale is raised, up to 1): the paper's quarter
  // resolution of 1080p video is 270 pixels; much below ~180 the eyes are a few pixels and blinks
  // cannot be seen. 0 = use scale as given.
  int minHeight = 180;
  int view = -1;         // -1 = the capture's primary camera
  // Flow for construction (and for the static-to-static region warps). DIS medium: fast and
  // robust at quarter resolution.
  flow::ComputeFlowParams flow = [] {
    flow::ComputeFlowParams p;
    p.backend.method = flow::FlowMethod::kDisMedium;
    return p;
  }();
  flow::ConfidenceParams confidence;
  // Per-pixel confidence used for the region curves: ncc^confidencePower. 1 = the paper's NCC.
  // (The first pass used 4 to give the literal vote contrast; with the median floor of
  // VotingParams the raw NCC selects better: docs/capture.md "Voting on what tells the poses
  // apart".) The tracking (issue 12) gets raw NCC either way.
  float confidencePower = 1.0f;
  VotingParams voting;
  // Folder of the resumable cache: <cacheDir>/quarter/<pose>_<frame>.flo (and <pose>_regions
  // flows). A file present is read instead of computed. Empty = no cache.
  std::filesystem::path cacheDir;
  // Relit statics (relit_statics.h; folder or relit.json), empty = the capture's statics. When
  // set, the flow to frame f starts from the static relit and posed for f's key frame (notes
  // 683-689), whose region map is the pose's map warped by the flow relit -> static at rest;
  // cached as <pose>_relit_<frame>.flo and <pose>_relit_<key>_to_rest.flo.
  std::filesystem::path relitStatics;
  // Called after each construction flow with (done, total) from worker threads (thread-safe
  // callee required, e.g. ira::Progress::advance).
  std::function<void(std::size_t, std::size_t)> onFlow;
};

struct GraphBuildStats {
  std::size_t flowsComputed = 0;
  std::size_t flowsCached = 0;
  double seconds = 0.0;
};

// Builds the graph of a capture (steps 1-4 above). Errors: those of reading the capture's
// frames, statics and region maps; flow failures; cancellation (Error::cancelled).
Expected<FlowGraph> buildFlowGraph(const Capture& capture, const GraphBuildParams& params = {},
                                   GraphBuildStats* stats = nullptr);

// The region maps of every static pose at construction resolution (12 channels each), pose
// order: the neutral map resized, the others warped by the static-to-neutral flow. Exposed for
// pictures and tests; buildFlowGraph uses it.
Expected<std::vector<image::Image>> staticRegionMaps(const Capture& capture, int view, int width, int height,
                                                     const std::vector<image::Image>& statics,
                                                     const flow::ComputeFlowParams& flowParams);

Status saveFlowGraph(const std::filesystem::path& path, const FlowGraph& graph);
// Errors name the file and field.
Expected<FlowGraph> loadFlowGraph(const std::filesystem::path& path);

}  // namespace ira::capture
