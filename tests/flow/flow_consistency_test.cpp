#include "ira/flow/flow_consistency.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_images.h"

namespace ira::flow {
namespace {

using testing::constantFlow;

TEST(FlowConsistency, FlagsAnOccludedRegionAndTheOutOfFrameBorder) {
  // A -> B moves everything right by 3 px. B -> A agrees (-3, 0) except inside a square of B
  // where an occluder moves differently: A's pixels that land there are inconsistent.
  const int w = 40, h = 30;
  const image::Image fab = constantFlow(w, h, 3.0f, 0.0f);
  image::Image fba = constantFlow(w, h, -3.0f, 0.0f);
  for (int y = 10; y < 20; ++y) {
    for (int x = 15; x < 25; ++x) {
      fba.at(x, y, 0) = 0.0f;
      fba.at(x, y, 1) = 2.0f;
    }
  }
  const ConsistencyResult r = forwardBackwardConsistency(fab, fba);
  ASSERT_EQ(r.mask.width(), w);
  ASSERT_EQ(r.mask.channels(), 1);
  // Consistent far from the square: error 0, mask 1, soft 1.
  EXPECT_EQ(r.mask.at(5, 5), 1.0f);
  EXPECT_NEAR(r.error.at(5, 5), 0.0f, 1e-6f);
  EXPECT_NEAR(r.soft.at(5, 5), 1.0f, 1e-6f);
  // A pixel whose target (x + 3) is well inside the square: error |(3,0) + (0,2)| = sqrt(13).
  EXPECT_EQ(r.mask.at(16, 15), 0.0f);
  EXPECT_NEAR(r.error.at(16, 15), std::sqrt(13.0f), 1e-5f);
  EXPECT_LT(r.soft.at(16, 15), 0.05f);
  int flagged = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w - 4; ++x) flagged += r.mask.at(x, y) == 0.0f;
  }
  // The square's 10×10 pixels (plus bilinear blending at its edges, at most one more ring).
  EXPECT_GE(flagged, 100);
  EXPECT_LE(flagged, 12 * 12);
  // Right border: p + 3 leaves B's domain [0, 40] for pixel centres x + 0.5 > 37.
  EXPECT_EQ(r.mask.at(w - 1, 5), 0.0f);
  EXPECT_TRUE(std::isinf(r.error.at(w - 1, 5)));
  EXPECT_EQ(r.soft.at(w - 1, 5), 0.0f);
  EXPECT_EQ(r.mask.at(w - 4, 5), 1.0f);
}

TEST(FlowConsistency, ThresholdGrowsWithMotion) {
  // A 1 px disagreement: inconsistent for a small flow (1 > 0.01·(0.25+2.25) + 0.5), consistent
  // for a large one (1 < 0.01·(2·20²) + 0.5).
  const ConsistencyResult small =
      forwardBackwardConsistency(constantFlow(8, 8, 0.5f, 0), constantFlow(8, 8, 0.5f, 0));
  EXPECT_EQ(small.mask.at(2, 2), 0.0f);
  const ConsistencyResult large = forwardBackwardConsistency(constantFlow(60, 8, 20.5f, 0),
                                                             constantFlow(60, 8, -19.5f, 0));
  EXPECT_EQ(large.mask.at(2, 2), 1.0f);
  EXPECT_NEAR(large.error.at(2, 2), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace ira::flow
