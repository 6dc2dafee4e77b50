#include "ira/capture/edge_voting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace ira::capture {
namespace {

constexpr int kR = face::kFaceRegionCount;

TEST(EdgeVoting, PicksTheGlobalMaximumFirstAndStopsBelowTheThreshold) {
  ConfidenceCurves curves(2, 100);
  for (int s = 0; s < 2; ++s) {
    for (int r = 0; r < kR; ++r) {
      for (int f = 0; f < 100; f += 5) curves.at(s, r, f) = 0.1f;  // below 20% of 0.9
    }
  }
  curves.at(1, 4, 35) = 0.9f;  // one sharp peak: pose 1, region 4, frame 35
  VotingParams literal;
  literal.floor = VoteFloor::kNone;  // the notes' vote on the confidences as they are
  const VotingResult result = voteStaticEdges(curves, literal);
  ASSERT_EQ(result.edges.size(), 1u);
  EXPECT_EQ(result.edges[0].pose, 1);
  EXPECT_EQ(result.edges[0].region, 4);
  EXPECT_EQ(result.edges[0].frame, 35);
  EXPECT_FLOAT_EQ(result.initialMaximum, 0.9f);
  EXPECT_FLOAT_EQ(result.threshold, 0.18f);
}

TEST(EdgeVoting, HatSuppressesNeighboursAndOtherRegionsOfTheSameFlow) {
  // A constant, high curve in every region of one pose, sampled at every frame: edges end up
  // spaced so that the summed hats cover the curve; each one suppresses all regions at once.
  ConfidenceCurves curves(1, 200);
  for (int r = 0; r < kR; ++r) {
    for (int f = 0; f < 200; ++f) curves.at(0, r, f) = 0.8f;
  }
  VotingParams literal;
  literal.floor = VoteFloor::kNone;
  const VotingResult result = voteStaticEdges(curves, literal);
  ASSERT_GE(result.edges.size(), 4u);
  std::set<int> frames;
  for (const VotedEdge& e : result.edges) EXPECT_TRUE(frames.insert(e.frame).second) << "duplicate frame";
  // Far fewer edges than frames, and no two selected edges closer than the hat's half width
  // at which the residual could exceed the threshold: 0.8 * 0.04 d >= 0.16 -> d >= 5.
  EXPECT_LT(result.edges.size(), 200u / 10);
  std::vector<int> sorted(frames.begin(), frames.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) EXPECT_GE(sorted[i] - sorted[i - 1], 5);
  // Coverage: the largest gap is bounded by the hat's full width (1 / 0.04 = 25 each side).
  for (std::size_t i = 1; i < sorted.size(); ++i) EXPECT_LE(sorted[i] - sorted[i - 1], 50);
}

TEST(EdgeVoting, TwoSeparatedPeaksOfDifferentPosesBothGetEdges) {
  ConfidenceCurves curves(3, 120);
  for (int s = 0; s < 3; ++s) {
    for (int r = 0; r < kR; ++r) {
      for (int f = 0; f < 120; ++f) curves.at(s, r, f) = 0.05f;
    }
  }
  // Pose 1 (eyes closed) blinks at 20 in the eye regions; pose 2 (jaw open) peaks at 80 in the mouth.
  for (int f = 18; f <= 22; ++f) curves.at(1, 3, f) = curves.at(1, 4, f) = 0.9f - 0.1f * std::abs(f - 20);
  for (int f = 70; f <= 90; ++f) curves.at(2, 8, f) = 0.7f - 0.02f * std::abs(f - 80);
  for (const VoteFloor floor : {VoteFloor::kNone, VoteFloor::kMedian}) {
    VotingParams params;
    params.floor = floor;
    const VotingResult result = voteStaticEdges(curves, params);
    bool blink = false, jaw = false;
    for (const VotedEdge& e : result.edges) {
      blink = blink || (e.pose == 1 && std::abs(e.frame - 20) <= 1 && (e.region == 3 || e.region == 4));
      jaw = jaw || (e.pose == 2 && std::abs(e.frame - 80) <= 2 && e.region == 8);
      EXPECT_NE(e.pose, 0) << "the flat pose stays below the threshold";
    }
    EXPECT_TRUE(blink) << voteFloorName(floor);
    EXPECT_TRUE(jaw) << voteFloorName(floor);
  }
}

TEST(EdgeVoting, MedianFloorSubtractsTheMedianOverPosesAndHoldsItBetweenFullFrames) {
  // Poses 0-2 flowed every 5th frame, pose 3 (eyes closed) every frame.
  ConfidenceCurves curves(4, 11);
  for (int f = 0; f <= 10; ++f) {
    for (int r = 0; r < kR; ++r) curves.at(3, r, f) = 0.5f + 0.01f * f;
    if (f % 5 != 0) continue;
    for (int r = 0; r < kR; ++r) {
      curves.at(0, r, f) = 0.9f;
      curves.at(1, r, f) = 0.2f + 0.01f * f;  // the median of {0.9, 0.2+, 0.7, 0.5+} at f = 0: 0.6
      curves.at(2, r, f) = 0.7f;
    }
  }
  curves.at(2, 5, 10) = std::numeric_limits<float>::quiet_NaN();  // one region not visible
  const ConfidenceCurves v = votingValues(curves, VoteFloor::kMedian);
  // Frame 0: sorted {0.2, 0.5, 0.7, 0.9}, median 0.6.
  EXPECT_NEAR(v.at(0, 0, 0), 0.3f, 1e-6f);
  EXPECT_NEAR(v.at(2, 0, 0), 0.1f, 1e-6f);
  EXPECT_FLOAT_EQ(v.at(1, 0, 0), 0.0f);  // below the median: 0, not negative
  // Frame 5: {0.25, 0.55, 0.7, 0.9} -> 0.625; frame 10: {0.3, 0.6, 0.7, 0.9} -> 0.65.
  EXPECT_NEAR(v.at(0, 0, 5), 0.9f - 0.625f, 1e-6f);
  EXPECT_NEAR(v.at(0, 0, 10), 0.9f - 0.65f, 1e-6f);
  // Frame 10, region 5 without pose 2: {0.3, 0.6, 0.9} -> 0.6.
  EXPECT_NEAR(v.at(0, 5, 10), 0.3f, 1e-6f);
  // Frames 6-9 (only pose 3 flowed): the larger of the medians at 5 and 10 (0.65), not the
  // interpolation; pose 3 is 0.56-0.59 there, below it.
  for (int f = 6; f <= 9; ++f) EXPECT_FLOAT_EQ(v.at(3, 0, f), 0.0f) << f;
  curves.at(3, 0, 7) = 0.8f;  // a blink-like peak between full frames
  EXPECT_NEAR(votingValues(curves, VoteFloor::kMedian).at(3, 0, 7), 0.8f - 0.65f, 1e-6f);
  // Not flowed stays NaN; kNone and a single pose leave the curves unchanged.
  EXPECT_TRUE(std::isnan(v.at(0, 0, 3)));
  EXPECT_EQ(votingValues(curves, VoteFloor::kNone).values.size(), curves.values.size());
  EXPECT_FLOAT_EQ(votingValues(curves, VoteFloor::kNone).at(1, 0, 0), curves.at(1, 0, 0));
  ConfidenceCurves one(1, 5);
  one.at(0, 0, 2) = 0.7f;
  EXPECT_FLOAT_EQ(votingValues(one, VoteFloor::kMedian).at(0, 0, 2), 0.7f);
}

// The failure the median floor is for (docs/capture.md "Voting on what tells the poses apart"):
// five scans that match the frames' nose, eyes and forehead equally well (the performance does
// not move them; 0.9 with small per-scan noise), and a jaw-open scan whose mouth matches only at
// three jaw openings (0.85 against 0.6 otherwise; the other scans' mouths match the closed mouth).
TEST(EdgeVoting, MedianFloorVotesForTheRegionsThatTellThePosesApart) {
  constexpr int kPoses = 5, kFrames = 150, kJaw = 2;
  const int peaks[] = {30, 75, 120};
  ConfidenceCurves curves(kPoses, kFrames);
  auto isPeak = [&](int f) {
    for (int p : peaks) {
      if (std::abs(f - p) <= 2) return true;
    }
    return false;
  };
  for (int s = 0; s < kPoses; ++s) {
    for (int f = 0; f < kFrames; f += 5) {
      for (int r = 0; r < kR; ++r) {
        // Deterministic small differences between scans and frames in the regions nothing moves.
        curves.at(s, r, f) = 0.9f + 0.02f * std::sin(float(7 * s + 3 * r + f));
      }
      const bool open = isPeak(f);
      const float mouth = s == kJaw ? (open ? 0.85f : 0.6f) : (open ? 0.6f : 0.8f);
      curves.at(s, face::kRegionMouth, f) = mouth;
      curves.at(s, face::kRegionChin, f) = mouth + 0.05f;
    }
  }
  auto jawEdges = [&](VoteFloor floor, int& atPeaks, int& total, int& all) {
    VotingParams params;
    params.floor = floor;
    const VotingResult result = voteStaticEdges(curves, params);
    atPeaks = total = 0;
    all = int(result.edges.size());
    for (const VotedEdge& e : result.edges) {
      if (e.pose != kJaw) continue;
      ++total;
      atPeaks += isPeak(e.frame) && (e.region == face::kRegionMouth || e.region == face::kRegionChin);
    }
  };
  int literalAt = 0, literalTotal = 0, literalAll = 0, medianAt = 0, medianTotal = 0, medianAll = 0;
  jawEdges(VoteFloor::kNone, literalAt, literalTotal, literalAll);
  jawEdges(VoteFloor::kMedian, medianAt, medianTotal, medianAll);
  std::printf("jaw-open edges at openings / jaw-open edges / all edges: literal %d/%d/%d, median floor %d/%d/%d\n",
              literalAt, literalTotal, literalAll, medianAt, medianTotal, medianAll);
  // The literal vote gives every scan edges spread over time by the flat regions; the jaw-open
  // scan's are mostly not at the openings.
  EXPECT_GT(literalTotal, 3);
  EXPECT_LT(literalAt, literalTotal / 2);
  // On the confidence above the median: the jaw-open scan's edges are its three openings, by the
  // mouth or chin, and no others; far fewer edges overall.
  EXPECT_EQ(medianAt, 3);
  EXPECT_EQ(medianTotal, 3);
  EXPECT_LT(medianAll, literalAll);
}

TEST(EdgeVoting, NoComputedValuesGiveNoEdges) {
  const ConfidenceCurves curves(2, 10);
  EXPECT_TRUE(voteStaticEdges(curves).edges.empty());
  EXPECT_FALSE(curves.computed(0, 3));
}

}  // namespace
}  // namespace ira::capture
