#include "ira/capture/graph_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::capture {
namespace {

TEST(GraphEvaluation, PrecisionAndRecallOfKeyEdges) {
  GroundTruth truth;
  truth.frameCount = 60;
  truth.shapeNames = {"eyeBlink_L", "eyeBlink_R"};
  truth.weights = Eigen::MatrixXf::Zero(60, 2);
  for (int f : {10, 11, 12, 40, 41}) truth.weights.row(f).setConstant(1.0f);  // two blinks
  Capture capture;
  StaticPose neutral;
  neutral.name = "neutral";
  StaticPose closed;
  closed.name = "eyes_closed";
  closed.weights = {{"eyeBlink_L", 1.0f}, {"eyeBlink_R", 1.0f}};
  closed.keyRegions = {"eye_L", "eye_R"};
  capture.statics = {neutral, closed};
  FlowGraph graph;
  graph.frameCount = 60;
  graph.poseNames = {"neutral", "eyes_closed"};
  graph.staticEdges = {{1, 11, face::kRegionEyeL, 0.9f, 0, {}},
                       {1, 30, face::kRegionEyeR, 0.5f, 1, {}},     // a false key edge
                       {1, 50, face::kRegionForehead, 0.8f, 2, {}},  // not a key edge
                       {0, 5, face::kRegionMouth, 0.9f, 3, {}}};
  const std::vector<float> a = poseActivation(closed, truth);
  EXPECT_FLOAT_EQ(a[11], 1.0f);
  EXPECT_FLOAT_EQ(a[0], 0.0f);
  const auto scores = scoreGraphEdges(graph, capture, truth);
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[1].edges, 3);
  EXPECT_EQ(scores[1].keyEdges, 2);
  EXPECT_EQ(scores[1].keyEdgesHigh, 1);
  EXPECT_EQ(scores[1].events, 2);
  EXPECT_EQ(scores[1].eventsFound, 1);
  EXPECT_DOUBLE_EQ(scores[1].precision(), 0.5);
  EXPECT_DOUBLE_EQ(scores[1].recall(), 0.5);
  EXPECT_EQ(scores[0].events, 0);  // neutral has no activation
  // Chance levels: frames within 2 of a blink: 8..14 and 38..43 = 13 of 60.
  EXPECT_NEAR(scores[1].precisionChance, 13.0 / 60.0, 1e-12);
  EXPECT_EQ(scores[1].edgesHigh, 1);  // only the edge at 11; 30 and 50 are far from both blinks
  EXPECT_NEAR(scores[1].precisionAny(), 1.0 / 3.0, 1e-12);
  // 2 random key edges: blink 1 spans 7 frames, blink 2 spans 6.
  const double expected = 0.5 * ((1 - std::pow(1 - 7.0 / 60, 2)) + (1 - std::pow(1 - 6.0 / 60, 2)));
  EXPECT_NEAR(scores[1].recallChance, expected, 1e-12);
}

}  // namespace
}  // namespace ira::capture
