#include "ira/flow/flow_confidence.h"

#include <gtest/gtest.h>

#include "flow_test_images.h"
#include "ira/image/image_io.h"
#include "ira/image/warp.h"
#include "test_data.h"

namespace ira::flow {
namespace {

using testing::constantFlow;
using testing::texturedImage;

double interiorMean(const image::Image& im, int border) {
  double sum = 0.0;
  int n = 0;
  for (int y = border; y < im.height() - border; ++y) {
    for (int x = border; x < im.width() - border; ++x) {
      sum += im.at(x, y);
      ++n;
    }
  }
  return sum / n;
}

TEST(FlowConfidence, HighForTheTrueFlowLowForAWrongOne) {
  const float u = 2.3f, v = -1.7f;
  const image::Image a = texturedImage(96, 80, 3, 0, 0);
  const image::Image b = texturedImage(96, 80, 3, u, v);
  const image::Image right = nccConfidence(a, b, constantFlow(96, 80, u, v));
  const image::Image wrong = nccConfidence(a, b, constantFlow(96, 80, -u, 2.0f));
  ASSERT_EQ(right.channels(), 1);
  ASSERT_EQ(right.width(), 96);
  const double good = interiorMean(right, 8);
  const double bad = interiorMean(wrong, 8);
  std::cout << "NCC confidence: true flow " << good << ", wrong flow " << bad << "\n";
  EXPECT_GT(good, 0.97);
  EXPECT_LT(bad, 0.6);
  for (float c : right.values()) {
    EXPECT_GE(c, 0.0f);
    EXPECT_LE(c, 1.0f);
  }
  (void)image::saveImage(test::outputDir("flow") / "confidence_true_flow.png", right);
  (void)image::saveImage(test::outputDir("flow") / "confidence_wrong_flow.png", wrong);
}

TEST(FlowConfidence, ZeroWhereTheWarpLeavesTheImageAndFlatWindowsAreLow) {
  const image::Image a = texturedImage(40, 30, 1, 0, 0);
  // Shift left by 5: pixels with x + 0.5 - 5 < 0 sample outside b.
  const image::Image c = nccConfidence(a, a, constantFlow(40, 30, -5.0f, 0.0f), {.sigma = 0.0f});
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(c.at(x, y), 0.0f);
  }
  const image::Image flat(20, 20, 1, 0.5f);
  const image::Image f = nccConfidence(flat, flat, constantFlow(20, 20, 0, 0));
  EXPECT_LT(interiorMean(f, 0), 0.01);
}

TEST(FlowConfidence, IdentityOnTheSameImageIsOne) {
  const image::Image a = texturedImage(40, 30, 2, 0, 0);
  // With a negligible epsilon NCC of an image with itself is 1; the default epsilon (1e-4)
  // lowers it to var / (var + eps) per window, still near 1 on this texture.
  const image::Image c = nccConfidence(a, a, constantFlow(40, 30, 0, 0), {.epsilon = 1e-9f});
  EXPECT_GT(interiorMean(c, 0), 0.999);
  EXPECT_GT(interiorMean(nccConfidence(a, a, constantFlow(40, 30, 0, 0)), 0), 0.95);
}

TEST(FlowConfidence, FromAPreWarpedImageEqualsTheFlowForm) {
  const image::Image a = texturedImage(64, 48, 3, 0, 0);
  const image::Image b = texturedImage(64, 48, 3, 1.5f, -0.5f);
  const image::Image f = constantFlow(64, 48, 1.5f, -0.5f);
  const image::Image direct = nccConfidence(a, b, f);
  const image::WarpResult w = image::warpImage(b, f);
  const image::Image pre = nccConfidenceWarped(a, w.image, w.valid);
  ASSERT_EQ(pre.valueCount(), direct.valueCount());
  double maxDiff = 0.0;
  for (std::size_t i = 0; i < pre.valueCount(); ++i) maxDiff = std::max(maxDiff, double(std::abs(pre.data()[i] - direct.data()[i])));
  EXPECT_EQ(maxDiff, 0.0);
  EXPECT_GT(interiorMean(pre, 8), 0.9);  // the true flow: high confidence
}

}  // namespace
}  // namespace ira::flow
