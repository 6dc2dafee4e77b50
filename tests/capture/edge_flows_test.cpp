#include "ira/capture/edge_flows.h"

#include <gtest/gtest.h>

#include "ira/capture/solve_energy.h"
#include "ira/flow/flow_field.h"

namespace ira::capture {
namespace {

TEST(EdgeFlows, SynchronisationMovesAlongTheCamerasOwnMotion) {
  image::Image flow = flow::makeFlowField(8, 6);
  image::Image temporal = flow::makeFlowField(8, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      flow.at(x, y, 0) = 1.0f;
      temporal.at(x, y, 0) = 2.0f;  // the face moves 2 px right per frame
      temporal.at(x, y, 1) = -1.0f;
    }
  }
  const image::Image same = synchronizeFlow(flow, temporal, 0.0);
  EXPECT_EQ(same.values(), flow.values());
  // The camera is 0.25 frames late: its image shows the face 0.25 * (2, -1) further along.
  const image::Image synced = synchronizeFlow(flow, temporal, 0.25);
  EXPECT_FLOAT_EQ(synced.at(3, 3, 0), 1.0f - 0.5f);
  EXPECT_FLOAT_EQ(synced.at(3, 3, 1), 0.25f);
  const image::Image early = synchronizeFlow(flow, temporal, -0.5);
  EXPECT_FLOAT_EQ(early.at(3, 3, 0), 2.0f);
}

// A mutually inverse affine pair F (static -> late camera's image) and B (its inverse), a smooth
// temporal flow T and an offset of a quarter frame: after synchronizing F forward and B by the
// reverse rule, p -> p + F_sync(p) -> + B_sync(.) returns to p; B left unsynchronized misses by
// d |T| (~0.55 px here).
TEST(EdgeFlows, ReverseSynchronisationKeepsTheFlowsInverse) {
  const int w = 40, h = 30;
  const double d = 0.25;
  const Eigen::Matrix2d a{{1.02, 0.01}, {0.0, 0.98}};
  const Eigen::Vector2d b(3.0, 1.0);
  const Eigen::Matrix2d ai = a.inverse();
  image::Image forward = flow::makeFlowField(w, h), backward = flow::makeFlowField(w, h), temporal = flow::makeFlowField(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d p(x, y);
      const Eigen::Vector2d f = a * p + b - p, r = ai * (p - b) - p;
      forward.at(x, y, 0) = float(f.x());
      forward.at(x, y, 1) = float(f.y());
      backward.at(x, y, 0) = float(r.x());
      backward.at(x, y, 1) = float(r.y());
      temporal.at(x, y, 0) = float(2.0 + 0.02 * y);
      temporal.at(x, y, 1) = float(-1.0 + 0.01 * x);
    }
  }
  EXPECT_EQ(synchronizeReverseFlow(backward, temporal, 0.0).values(), backward.values());
  const image::Image forwardSync = synchronizeFlow(forward, temporal, d);
  const image::Image backwardSync = synchronizeReverseFlow(backward, temporal, d);
  double worstSynced = 0.0, leastUnsynced = 1e9;
  for (int y = 6; y < h - 6; ++y) {
    for (int x = 6; x < w - 10; ++x) {
      const Vec2f q(float(x) + forwardSync.at(x, y, 0), float(y) + forwardSync.at(x, y, 1));
      Vec2f back, raw;
      ASSERT_TRUE(sampleKnownFlow(backwardSync, q.x() + 0.5f, q.y() + 0.5f, back));
      ASSERT_TRUE(sampleKnownFlow(backward, q.x() + 0.5f, q.y() + 0.5f, raw));
      worstSynced = std::max(worstSynced, double((q + back - Vec2f(float(x), float(y))).norm()));
      leastUnsynced = std::min(leastUnsynced, double((q + raw - Vec2f(float(x), float(y))).norm()));
    }
  }
  EXPECT_LT(worstSynced, 0.01);
  EXPECT_GT(leastUnsynced, 0.5);
}

TEST(EdgeFlows, ReverseSynchronisationKeepsUnknownPixelsUnknown) {
  image::Image backward = flow::makeFlowField(8, 6), temporal = flow::makeFlowField(8, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) temporal.at(x, y, 0) = 4.0f;  // d T = (1, 0) at d = 0.25
  }
  backward.at(4, 3, 0) = backward.at(4, 3, 1) = flow::kUnknownFlowValue;
  const image::Image synced = synchronizeReverseFlow(backward, temporal, 0.25);
  EXPECT_TRUE(flow::isUnknownFlow(synced.at(3, 3, 0), synced.at(3, 3, 1)));  // reads B at (4, 3)
  EXPECT_FALSE(flow::isUnknownFlow(synced.at(4, 3, 0), synced.at(4, 3, 1)));  // reads B at (5, 3)
  EXPECT_FLOAT_EQ(synced.at(1, 1, 0), 1.0f);
}

}  // namespace
}  // namespace ira::capture
