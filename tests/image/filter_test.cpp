#include "ira/image/filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "ira/image/image_io.h"
#include "test_data.h"
#include "test_images.h"

namespace ira::image {
namespace {

TEST(Filter, GaussianKernelIsNormalisedSymmetricWithRadiusCeil3Sigma) {
  for (float sigma : {0.3f, 1.0f, 1.7f, 4.0f}) {
    const auto k = gaussianKernel(sigma);
    const int r = static_cast<int>(std::ceil(3.0f * sigma));
    ASSERT_EQ(k.size(), static_cast<std::size_t>(2 * r + 1)) << sigma;
    EXPECT_NEAR(std::accumulate(k.begin(), k.end(), 0.0), 1.0, 1e-6) << sigma;
    for (int i = 0; i < r; ++i) {
      EXPECT_EQ(k[i], k[k.size() - 1 - i]);
      EXPECT_LT(k[i], k[i + 1]);
    }
    // Ratio of neighbouring taps is the Gaussian's.
    EXPECT_NEAR(k[r + 1] / k[r], std::exp(-1.0 / (2.0 * sigma * sigma)), 1e-5);
  }
  EXPECT_EQ(gaussianKernel(0.0f), std::vector<float>{1.0f});
}

TEST(Filter, BlurOfAConstantStaysConstant) {
  const Image flat(23, 17, 3, 0.37f);
  for (const Image& out : {gaussianBlur(flat, 2.5f), boxBlur(flat, 3), sharpen(flat)}) {
    ASSERT_TRUE(out.sameShape(flat));
    EXPECT_LT(testing::maxAbsDiff(out, flat), 1e-6f);
  }
}

TEST(Filter, BlurPreservesTheMeanAwayFromTheBorder) {
  // Content only in the middle, zero border wider than the kernel: no mass is clamped.
  Image img(40, 40, 1);
  const Image spots = testing::randomImage(12, 12, 1, 0.0f, 5.0f, 7);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) img.at(14 + x, 14 + y) = spots.at(x, y);
  }
  const Image blurred = gaussianBlur(img, 2.0f);  // radius 6 < 14
  EXPECT_NEAR(testing::meanValue(blurred), testing::meanValue(img), 1e-6);
  EXPECT_GT(testing::maxAbsDiff(blurred, img), 0.1f);  // it did blur
  const Image boxed = boxBlur(img, 4);
  EXPECT_NEAR(testing::meanValue(boxed), testing::meanValue(img), 1e-6);
}

TEST(Filter, ImpulseResponseIsTheKernel) {
  Image img(15, 15, 1);
  img.at(7, 7) = 1.0f;
  const auto k = gaussianKernel(1.2f);  // radius 4
  const Image out = gaussianBlur(img, 1.2f);
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 9; ++x) EXPECT_NEAR(out.at(3 + x, 3 + y), k[x] * k[y], 1e-7f);
  }
  const std::vector<float> shift = {0.0f, 0.0f, 1.0f};  // out(x) = in(x + 1)
  const std::vector<float> id = {1.0f};
  const Image shifted = separableFilter(img, shift, id);
  EXPECT_EQ(shifted.at(6, 7), 1.0f);
  EXPECT_EQ(shifted.at(7, 7), 0.0f);
  const Image box = boxBlur(img, 1);
  EXPECT_NEAR(box.at(6, 8), 1.0f / 9.0f, 1e-7f);
  EXPECT_EQ(box.at(5, 7), 0.0f);
}

TEST(Filter, SharpenKeepsRampsAndOvershootsEdges) {
  const Image ramp = testing::functionImage(30, 30, 1, [](double x, double y, int) { return 0.1 * x + 0.05 * y; });
  const Image sharpRamp = sharpen(ramp, {.amount = 1.5f, .sigma = 1.0f});
  for (int y = 4; y < 26; ++y) {
    for (int x = 4; x < 26; ++x) EXPECT_NEAR(sharpRamp.at(x, y), ramp.at(x, y), 1e-5f);
  }
  const Image step = testing::functionImage(20, 4, 1, [](double x, double, int) { return x < 10 ? 0.2 : 0.8; });
  const Image sharpStep = sharpen(step, {.amount = 1.0f, .sigma = 1.0f});
  EXPECT_LT(sharpStep.at(9, 2), 0.2f - 0.05f);  // undershoot on the dark side
  EXPECT_GT(sharpStep.at(10, 2), 0.8f + 0.05f);
  EXPECT_EQ(sharpen(step, {.amount = 0.0f}).values(), step.values());
}

TEST(Filter, KeepsChannelNamesAndRejectsEvenKernels) {
  Image img(5, 5, 2);
  img.setChannelNames({"u", "v"});
  EXPECT_EQ(gaussianBlur(img, 1.0f).channelNames(), img.channelNames());
  const std::vector<float> even = {0.5f, 0.5f};
  EXPECT_THROW(separableFilter(img, even), ContractViolation);
}

TEST(Filter, SavesExamples) {
  const Image pic = testing::testPicture(256, 192);
  const auto dir = ira::test::outputDir("image");
  EXPECT_TRUE(saveImage(dir / "filter_gaussian_sigma3.png", gaussianBlur(pic, 3.0f)));
  EXPECT_TRUE(saveImage(dir / "filter_sharpen.png", sharpen(gaussianBlur(pic, 1.0f), {.amount = 2.0f})));
}

}  // namespace
}  // namespace ira::image
