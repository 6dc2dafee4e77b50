// graph.json: the voting floor is written and read back; files of the first passes (no
// "voting.floor") read as the literal vote; an unknown floor is an error naming the field. And the
// plot draws the values the vote ran on.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ira/capture/flow_graph.h"
#include "ira/capture/graph_plot.h"
#include "ira/core/atomic_file.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

FlowGraph smallGraph(VoteFloor floor) {
  FlowGraph g;
  g.capture = "/tmp/some_capture";
  g.frameCount = 12;
  g.graphWidth = 32;
  g.graphHeight = 18;
  g.flowMethod = "dis-medium";
  g.poseNames = {"neutral", "jaw_open", "smile"};
  g.frameStrides = {5, 5, 5};
  g.curves = ConfidenceCurves(3, 12);
  for (int s = 0; s < 3; ++s) {
    for (int r = 0; r < face::kFaceRegionCount; ++r) {
      for (int f = 0; f < 12; f += 5) g.curves.at(s, r, f) = 0.9f;
    }
  }
  g.curves.at(1, face::kRegionMouth, 5) = 0.95f;
  g.curves.at(0, face::kRegionMouth, 5) = 0.5f;
  g.curves.at(2, face::kRegionMouth, 5) = 0.6f;
  g.voting.floor = floor;
  const VotingResult vote = voteStaticEdges(g.curves, g.voting);
  g.initialMaximum = vote.initialMaximum;
  g.threshold = vote.threshold;
  for (const VotedEdge& e : vote.edges) {
    StaticEdge edge{e.pose, e.frame, e.region, e.score, e.iteration, {}};
    for (int r = 0; r < face::kFaceRegionCount; ++r) edge.confidence.push_back(g.curves.at(e.pose, r, e.frame));
    g.staticEdges.push_back(std::move(edge));
  }
  return g;
}

TEST(FlowGraphJson, VotingFloorRoundTripsAndOldFilesReadAsTheLiteralVote) {
  const fs::path dir = test::scratchDir() / "flow_graph_json";
  fs::create_directories(dir);
  const FlowGraph median = smallGraph(VoteFloor::kMedian);
  // Median floor: mouth at frame 5 is 0.95 - median(0.5, 0.95, 0.6) = 0.35, everything else 0.
  ASSERT_EQ(median.staticEdges.size(), 1u);
  EXPECT_EQ(median.staticEdges[0].pose, 1);
  EXPECT_EQ(median.staticEdges[0].frame, 5);
  EXPECT_EQ(median.staticEdges[0].region, face::kRegionMouth);
  EXPECT_NEAR(median.initialMaximum, 0.35f, 1e-6f);
  ASSERT_TRUE(saveFlowGraph(dir / "median.json", median));
  auto loaded = loadFlowGraph(dir / "median.json");
  ASSERT_TRUE(loaded) << loaded.error().message();
  EXPECT_EQ(loaded->voting.floor, VoteFloor::kMedian);
  EXPECT_NEAR(loaded->threshold, median.threshold, 1e-6f);

  const FlowGraph literal = smallGraph(VoteFloor::kNone);
  EXPECT_GT(literal.staticEdges.size(), median.staticEdges.size());  // the flat 0.9s vote too
  ASSERT_TRUE(saveFlowGraph(dir / "literal.json", literal));
  loaded = loadFlowGraph(dir / "literal.json");
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->voting.floor, VoteFloor::kNone);

  // A file of the first passes: no "floor" key.
  std::ifstream in(dir / "median.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"floor\"");
  ASSERT_NE(at, std::string::npos);
  std::string old = text;
  old.erase(at, text.find(',', at) + 1 - at);
  ASSERT_TRUE(writeTextAtomic(dir / "old.json", old));
  loaded = loadFlowGraph(dir / "old.json");
  ASSERT_TRUE(loaded) << loaded.error().message();
  EXPECT_EQ(loaded->voting.floor, VoteFloor::kNone);

  std::string bad = text;
  bad.replace(bad.find("\"median\"", at), 8, "\"mean\"");
  ASSERT_TRUE(writeTextAtomic(dir / "bad.json", bad));
  loaded = loadFlowGraph(dir / "bad.json");
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().message().find("voting.floor"), std::string::npos) << loaded.error().message();
}

TEST(FlowGraphPlot, DrawsTheVotingValues) {
  // With the median floor every curve is 0 except the jaw-open mouth at frame 5, so the panels of
  // neutral and smile hold no curve above their bottom rows; with the literal vote all panels do.
  auto inkAbove = [](const image::Image& img, int panel) {
    constexpr int kMargin = 16, kPanel = 110, kGap = 12;
    const int top = kMargin + panel * (kPanel + kGap);
    int ink = 0;
    for (int y = top + 2; y < top + kPanel - 8; ++y) {
      for (int x = kMargin + 2; x < img.width() - kMargin - 2; ++x) {
        const float r = img.at(x, y, 0), g = img.at(x, y, 1), b = img.at(x, y, 2);
        ink += std::abs(r - g) + std::abs(g - b) > 0.15f;  // coloured (curves), not grey grid
      }
    }
    return ink;
  };
  const image::Image median = plotFlowGraph(smallGraph(VoteFloor::kMedian));
  const image::Image literal = plotFlowGraph(smallGraph(VoteFloor::kNone));
  EXPECT_EQ(inkAbove(median, 0), 0);
  EXPECT_EQ(inkAbove(median, 2), 0);
  EXPECT_GT(inkAbove(median, 1), 0);  // the peak and its edge bar
  EXPECT_GT(inkAbove(literal, 0), 0);
  EXPECT_GT(inkAbove(literal, 2), 0);
}

}  // namespace
}  // namespace ira::capture
