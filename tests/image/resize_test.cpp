#include "ira/image/resize.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ira/image/image_io.h"
#include "test_data.h"
#include "test_images.h"

namespace ira::image {
namespace {

TEST(Resize, ConstantStaysConstant) {
  const Image flat(17, 11, 2, -0.6f);
  for (auto [w, h] : {std::pair{5, 3}, {40, 29}, {17, 30}, {1, 1}, {9, 11}}) {
    for (Interpolation interp : {Interpolation::kNearest, Interpolation::kBilinear, Interpolation::kBicubic}) {
      const Image out = resize(flat, w, h, interp);
      ASSERT_EQ(out.width(), w);
      ASSERT_EQ(out.height(), h);
      EXPECT_LT(testing::maxAbsDiff(out, Image(w, h, 2, -0.6f)), 1e-6f);
    }
  }
}

TEST(Resize, ShrinkingByAnIntegerFactorIsTheBlockMean) {
  const Image img = testing::randomImage(12, 9, 3, 0.0f, 1.0f, 2);
  const Image out = resize(img, 4, 3);  // 3×3 blocks
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      for (int c = 0; c < 3; ++c) {
        double sum = 0.0;
        for (int j = 0; j < 3; ++j) {
          for (int i = 0; i < 3; ++i) sum += img.at(3 * x + i, 3 * y + j, c);
        }
        EXPECT_NEAR(out.at(x, y, c), sum / 9.0, 1e-6);
      }
    }
  }
}

TEST(Resize, AreaAveragingPreservesTheMeanForAnyFactor) {
  const Image img = testing::randomImage(37, 23, 1, 0.0f, 1.0f, 6);
  const Image out = resize(img, 10, 7);
  EXPECT_NEAR(testing::meanValue(out), testing::meanValue(img), 1e-5);
  // Odd factor: output pixel 0 covers source [0, 3.7): 3 whole pixels and 0.7 of the fourth.
  double expected = 0.0;
  for (int i = 0; i < 3; ++i) expected += img.at(i, 0);
  expected += 0.7 * img.at(3, 0);
  const Image row = resize(img, 10, 23);
  EXPECT_NEAR(row.at(0, 0), expected / 3.7, 1e-5);
}

TEST(Resize, EnlargingInterpolatesALinearRampExactlyInside) {
  const Image ramp = testing::functionImage(10, 8, 1, [](double x, double y, int) { return 0.5 * x - 0.25 * y; });
  for (Interpolation interp : {Interpolation::kBilinear, Interpolation::kBicubic}) {
    const Image big = resize(ramp, 30, 24, interp);
    for (int y = 6; y < 18; ++y) {
      for (int x = 6; x < 24; ++x) {
        const double sx = (x + 0.5) / 3.0, sy = (y + 0.5) / 3.0;  // same domain, scale 3
        EXPECT_NEAR(big.at(x, y), 0.5 * sx - 0.25 * sy, 1e-5) << x << "," << y;
      }
    }
  }
}

TEST(Resize, Downsample2OfA2x2BlockIsItsAverage) {
  Image block(2, 2, 1);
  block.at(0, 0) = 1.0f;
  block.at(1, 0) = 2.0f;
  block.at(0, 1) = 4.0f;
  block.at(1, 1) = 9.0f;
  const Image out = downsample2(block);
  ASSERT_EQ(out.width(), 1);
  ASSERT_EQ(out.height(), 1);
  EXPECT_FLOAT_EQ(out.at(0, 0), 4.0f);
  const Image img = testing::randomImage(8, 6, 2, 0.0f, 1.0f, 3);
  const Image half = downsample2(img);
  EXPECT_NEAR(half.at(2, 1, 1), (img.at(4, 2, 1) + img.at(5, 2, 1) + img.at(4, 3, 1) + img.at(5, 3, 1)) / 4.0f, 1e-6f);
  EXPECT_LT(testing::maxAbsDiff(half, resize(img, 4, 3)), 1e-6f);  // area averaging agrees
}

TEST(Resize, Downsample2OddSizesRoundUp) {
  const Image img = testing::randomImage(7, 5, 1, 0.0f, 1.0f, 4);
  const Image out = downsample2(img);
  EXPECT_EQ(out.width(), 4);
  EXPECT_EQ(out.height(), 3);
  EXPECT_FLOAT_EQ(out.at(3, 2), img.at(6, 4));  // the corner averages only the pixel that exists
  EXPECT_NEAR(out.at(3, 0), (img.at(6, 0) + img.at(6, 1)) / 2.0f, 1e-6f);
  const Image one = downsample2(Image(1, 1, 1, 3.0f));
  EXPECT_EQ(one.width(), 1);
  EXPECT_EQ(one.at(0, 0), 3.0f);
}

TEST(Resize, BinomialDownsampleKeepsConstantsAndRampsAndAttenuatesNyquist) {
  const Image flat(10, 10, 1, 0.4f);
  EXPECT_LT(testing::maxAbsDiff(downsample2(flat, Downsample2Filter::kBinomial), Image(5, 5, 1, 0.4f)), 1e-6f);
  const Image ramp = testing::functionImage(16, 16, 1, [](double x, double, int) { return x; });
  const Image half = downsample2(ramp, Downsample2Filter::kBinomial);
  for (int x = 1; x < 7; ++x) EXPECT_NEAR(half.at(x, 3), 2.0 * x + 1.0, 1e-5);  // centred like kBox
  // A one-pixel checkerboard vanishes under both; a 2-pixel-period stripe is smoothed by kBinomial.
  const Image stripes = testing::functionImage(16, 16, 1, [](double x, double, int) { return static_cast<int>(x / 2) % 2; });
  const Image boxed = downsample2(stripes, Downsample2Filter::kBox);
  const Image binom = downsample2(stripes, Downsample2Filter::kBinomial);
  EXPECT_FLOAT_EQ(boxed.at(4, 4) - boxed.at(5, 4), -1.0f);
  EXPECT_NEAR(std::fabs(binom.at(4, 4) - binom.at(5, 4)), 0.5f, 1e-6f);
}

TEST(Resize, Contracts) {
  EXPECT_THROW(resize(Image(), 2, 2), ContractViolation);
  EXPECT_THROW(resize(Image(2, 2, 1), 0, 2), ContractViolation);
  EXPECT_THROW(downsample2(Image()), ContractViolation);
}

TEST(Resize, SavesExamples) {
  const Image pic = testing::testPicture(96, 72);
  const auto dir = ira::test::outputDir("image");
  EXPECT_TRUE(saveImage(dir / "resize_up_bicubic.png", resize(pic, 384, 288)));
  EXPECT_TRUE(saveImage(dir / "resize_down_area.png", resize(testing::testPicture(512, 384), 96, 72)));
}

}  // namespace
}  // namespace ira::image
