#include "ira/face/performance_animation.h"

#include <gtest/gtest.h>

namespace ira::face {
namespace {

TEST(PerformanceAnimation, TakesTheFrameRangeOfWeightsAndHeadTurns) {
  FaceModel model;
  model.neutral.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  model.neutral.addFace({0, 1, 2});
  model.expressionNames = {"jawOpen"};
  model.expressions = {SparseDelta{{1}, {Vec3f(0, -1, 0)}}};
  Performance perf;
  perf.fps = 30;
  perf.weights = Eigen::MatrixXf::Zero(4, 1);
  perf.head = Eigen::MatrixXf::Zero(4, 3);
  perf.head(2, 0) = 0.5f;
  perf.leftEye = perf.rightEye = Eigen::MatrixXf::Zero(4, 3);
  MappedPerformance mapped;
  mapped.weights = Eigen::MatrixXf(4, 1);
  mapped.weights << 0.0f, 0.25f, 0.5f, 0.75f;
  const MorphAnimation a = makePerformanceAnimation(model, perf, mapped, 1, 3);
  ASSERT_EQ(a.weights.rows(), 2);
  EXPECT_FLOAT_EQ(a.weights(0, 0), 0.25f);
  EXPECT_FLOAT_EQ(a.weights(1, 0), 0.5f);
  ASSERT_EQ(a.targetDeltas.size(), 1u);
  EXPECT_EQ(a.targetDeltas[0][1], Vec3f(0, -1, 0));
  ASSERT_EQ(a.nodeTransforms.size(), 2u);
  EXPECT_TRUE(a.nodeTransforms[0].linear().isIdentity(1e-6f));
  EXPECT_FALSE(a.nodeTransforms[1].linear().isIdentity(1e-3f)) << "frame 2 turns the head";
}

}  // namespace
}  // namespace ira::face
