#pragma once
// A picture of a flow graph like the paper's Fig. 5: per static pose a panel (top to bottom in
// pose order) with the twelve per-region curves the vote ran on (votingValues(graph.curves,
// graph.voting.floor): the confidence above the median over the poses by default, the confidence
// itself for VoteFloor::kNone) over time (colours of face::faceRegionPalette, lines between the
// frames where a flow was computed), the selected static-dynamic edges as vertical bars from the
// panel's bottom up to the selecting region's value (in that region's colour, with a black cap),
// the voting threshold as a dashed grey line, and optionally the true activation of the pose
// (ground truth) as a light grey area. Panels span 0 (bottom) to 1.1 x the largest voting value
// (1 for kNone) at the top; the activation spans 0 to 1. Time runs left to right, 3 pixels per
// frame (at least 640 pixels wide); faint vertical grid every second (fps frames) and a
// horizontal one at half the range.
#include <vector>

#include "ira/capture/flow_graph.h"
#include "ira/image/image.h"

namespace ira::capture {

// activation: empty, or one curve per pose (frameCount values in [0, 1], e.g. from
// poseActivation) drawn under the curves. Returns linear RGB.
image::Image plotFlowGraph(const FlowGraph& graph, const std::vector<std::vector<float>>& activation = {});

}  // namespace ira::capture
