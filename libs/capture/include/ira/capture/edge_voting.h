#pragma once
// The iterative greedy voting that selects the static-to-dynamic edges of the performance flow
// graph from per-region confidence curves.
//
// Based on: course notes lines 556-563 (Fyffe et al. 2014, section 4.1): "In each iteration we
// identify the maximum confidence value over all regions, all scans, and all frames. We add an
// edge between the identified dynamic pose and static pose to the graph. We then adjust the
// recorded confidence of the identified region by subtracting a hat function scaled by the
// maximum confidence and centered around the maximum frame ... All other regions are adjusted by
// subtracting similar hat functions, scaled by the (non-maximal) per-region confidence of the
// identified flow ... until all confidence values fall below a threshold ... a 4% reduction for
// every temporal flow and a threshold value that is 20% of the initial maximum confidence."
//
// Ira's reading, where the notes leave it open: the hat is h(d) = max(0, 1 - slope * |d|) over
// the dynamic-frame distance d; it is subtracted from the curves of the selected static scan only
// (an edge to scan s accounts for correspondences to s; those to other scans still need their
// own); the maximal region's hat is scaled by its current (adjusted) value, the other regions' by
// the flow's own value as it entered the vote (unadjusted). Curves are defined only at the frames
// where a flow was computed (NaN elsewhere); the hat applies at those frames.
//
// What the vote runs on (VotingParams::floor; Ira's, not in the notes). The notes want "dynamic
// poses [to] only connect to similar static poses" (line 556) and show in Fig. 5 (line 559)
// curves that are "active only when the mouth opens to its fullest extent". With statics that
// share everything but the expression (synthetic captures: same skin, light and session), the
// regions an expression does not move match EVERY scan at EVERY frame (measured on speech_8s:
// jaw_L NCC 0.88-0.94, spread over the seven scans <= 0.05 at every frame), so the literal vote
// (VoteFloor::kNone) is decided by those regions (51 of its 89 edges by jaw_L) and spreads each
// scan's edges evenly over time, wherever they happen to be highest. VoteFloor::kMedian votes on the confidence ABOVE the median
// over the static poses of the same region at the same frame, max(0, c(s, r, f) - m(r, f)): a
// region that matches all scans equally says nothing about which pose the frame resembles and
// gets 0; a scan gets a vote where it matches a region better than the typical scan does. Within
// one region and frame the order of the scans is unchanged (the same m is subtracted from all).
// m is known only at frames where every pose has a flow (every 5th); between them, where only the
// eyes-closed scan is flowed (every frame), m is the LARGER of the medians at the two nearest such
// frames (held, not interpolated: speech moves the mouth within 5 frames, and an interpolated m
// credits the eyes-closed scan with mouth shapes every closed-mouth scan would match as well).
#include <string>
#include <vector>

#include "ira/face/face_regions.h"

namespace ira::capture {

// curves(s, r, f): mean confidence over region r of the flow from static pose s to dynamic frame
// f (0..1), NaN where no flow was computed.
struct ConfidenceCurves {
  int poses = 0;
  int frames = 0;
  std::vector<float> values;  // poses * 12 * frames, NaN = not computed

  ConfidenceCurves() = default;
  ConfidenceCurves(int poseCount, int frameCount);
  float& at(int pose, int region, int frame) {
    return values[(std::size_t(pose) * face::kFaceRegionCount + region) * frames + frame];
  }
  float at(int pose, int region, int frame) const {
    return values[(std::size_t(pose) * face::kFaceRegionCount + region) * frames + frame];
  }
  bool computed(int pose, int frame) const;  // some region of (pose, frame) is not NaN
};

// What the vote runs on (header comment).
enum class VoteFloor {
  kNone,    // the confidences as they are (the notes' vote, literally)
  kMedian,  // the confidence above the median over the static poses (same region, same frame)
};

const char* voteFloorName(VoteFloor floor);  // "none", "median"
// Inverse of voteFloorName; false for an unknown name.
bool parseVoteFloor(const std::string& name, VoteFloor& out);

struct VotingParams {
  float hatSlope = 0.04f;      // confidence lost per temporal flow (notes: 4%); > 0
  float stopFraction = 0.2f;   // stop when every value < stopFraction * initial maximum; in (0, 1]
  VoteFloor floor = VoteFloor::kMedian;
  int maxEdges = 100000;       // safety bound on the number of selected edges
};

struct VotedEdge {
  int pose = 0;         // static pose index
  int frame = 0;        // dynamic frame
  int region = 0;       // the region whose (adjusted) voting value was the maximum
  float score = 0.0f;   // that adjusted maximum when it was selected (voting values, votingValues)
  int iteration = 0;    // selection order, 0 first
};

struct VotingResult {
  std::vector<VotedEdge> edges;  // in selection order; each (pose, frame) at most once
  float initialMaximum = 0.0f;   // of the voting values
  float threshold = 0.0f;        // stopFraction * initialMaximum
};

// The values the vote runs on (same layout and NaNs as curves). kNone: curves unchanged.
// kMedian: max(0, c - m) with m(r, f) the median (mean of the middle two for an even count) of the
// non-NaN c(., r, f) over the poses at frames where every pose has a flow; at other frames the
// larger m of the nearest such frame before and after (the nearest one at the ends). With fewer
// than 2 poses or no frame flowed for every pose, m = 0.
ConfidenceCurves votingValues(const ConfidenceCurves& curves, VoteFloor floor);

// Runs the voting on votingValues(curves, params.floor). Contract: params in range. All-NaN
// curves give no edges.
VotingResult voteStaticEdges(const ConfidenceCurves& curves, const VotingParams& params = {});

}  // namespace ira::capture
