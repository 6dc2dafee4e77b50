#pragma once
// Scoring a flow graph's static-dynamic edges against the ground truth of a synthetic capture:
// does the graph connect a static pose to the frames where the performer actually made it?
//
// Activation of static pose s at frame f: the projection of the true weights onto the pose's
// weights, a_s(f) = sum_k p_k w_k(f) / sum_k p_k^2 (p = the pose's expression weights; 1 when the
// frame reproduces the pose, 0 for neutral). Frames are "high" for s when
// a_s(f) >= highFraction * max_f a_s(f) and a_s(f) >= minActivation; events are maximal runs of
// high frames.
// Key edges of s: its edges selected by one of the pose's key_regions (the regions where it
// differs from neutral; an edge selected by the forehead of the eyes-closed scan says nothing
// about blinks).
//   precision  = key edges within `tolerance` frames of a high frame / key edges
//   recall     = events with a key edge within `tolerance` frames of the event / events
//   recallAny  = events with any edge of the pose within `tolerance` frames / events (the graph
//                connects the event's frames to the scan; which region won the vote aside)
//   chance     = the recallAny that the same number of edges placed at uniformly random frames
//                would reach on average: 1 - (1 - q)^edges, q = fraction of frames within
//                `tolerance` of some event (an event-level approximation)
//   precisionAny = edges of the pose (any region) within `tolerance` of a high frame / edges
//   precisionChance = q: the precision (key or any) of edges at uniformly random frames
//   recallChance = the expected key-edge recall of keyEdges uniformly random edges:
//                mean over events of 1 - (1 - n_e / F)^keyEdges, n_e = the event's frames
//                widened by `tolerance` on both sides (clipped to the sequence)
#include <string>
#include <vector>

#include "ira/capture/capture_folder.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/ground_truth.h"

namespace ira::capture {

struct EdgeScoreParams {
  float highFraction = 0.5f;
  float minActivation = 0.2f;
  int tolerance = 2;  // frames
};

struct PoseEdgeScore {
  std::string pose;
  int edges = 0;          // all static edges of the pose
  int keyEdges = 0;
  int keyEdgesHigh = 0;   // true positives
  int events = 0;
  int eventsFound = 0;     // by key edges
  int eventsFoundAny = 0;  // by any edge of the pose
  double chance = 0.0;
  float peakActivation = 0.0f;
  int edgesHigh = 0;              // edges of the pose within tolerance of a high frame
  double precisionChance = 0.0;   // q
  double recallChance = 0.0;      // of keyEdges random edges
  double precisionAny() const { return edges > 0 ? double(edgesHigh) / edges : 0.0; }
  double precision() const { return keyEdges > 0 ? double(keyEdgesHigh) / keyEdges : 0.0; }
  double recall() const { return events > 0 ? double(eventsFound) / events : 0.0; }
  double recallAny() const { return events > 0 ? double(eventsFoundAny) / events : 0.0; }
};

// a_s(f) for every frame of the truth (F values). Poses without weights give all zeros.
std::vector<float> poseActivation(const StaticPose& pose, const GroundTruth& truth);

// One score per static pose (pose order), frames of the graph = frames of the truth.
// Contract: graph.frameCount <= truth.frameCount; capture.statics matches graph.poseNames.
std::vector<PoseEdgeScore> scoreGraphEdges(const FlowGraph& graph, const Capture& capture, const GroundTruth& truth,
                                           const EdgeScoreParams& params = {});

}  // namespace ira::capture
