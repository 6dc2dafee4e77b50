#include "ira/image/sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_images.h"

namespace ira::image {
namespace {

constexpr Interpolation kSmooth[] = {Interpolation::kBilinear, Interpolation::kBicubic};

TEST(Sampling, PixelCentresReturnStoredValues) {
  const Image img = testing::randomImage(9, 7, 3, -1.0f, 1.0f, 4);
  for (Interpolation interp : {Interpolation::kNearest, Interpolation::kBilinear, Interpolation::kBicubic}) {
    for (BorderMode border : {BorderMode::kClamp, BorderMode::kZero, BorderMode::kWrap}) {
      for (int y = 0; y < 7; ++y) {
        for (int x = 0; x < 9; ++x) {
          float out[3];
          sample(img, x + 0.5f, y + 0.5f, out, interp, border);
          for (int c = 0; c < 3; ++c) EXPECT_EQ(out[c], img.at(x, y, c)) << x << "," << y;
        }
      }
    }
  }
}

TEST(Sampling, LinearRampIsReproducedBetweenCentres) {
  // f = 2 + 0.3 x - 0.7 y at pixel centres; interior samples (away from the clamped border, which
  // bends the ramp) must return f exactly up to float rounding.
  const Image ramp = testing::functionImage(12, 10, 1, [](double x, double y, int) { return 2.0 + 0.3 * x - 0.7 * y; });
  for (Interpolation interp : kSmooth) {
    for (float y = 2.5f; y <= 7.5f; y += 0.37f) {
      for (float x = 2.5f; x <= 9.5f; x += 0.41f) {
        const double expected = 2.0 + 0.3 * x - 0.7 * y;
        EXPECT_NEAR(sampleChannel(ramp, x, y, 0, interp), expected, 2e-5) << x << "," << y;
      }
    }
  }
}

TEST(Sampling, BicubicReproducesQuadraticsBilinearDoesNot) {
  const auto f = [](double x, double y) { return 0.05 * x * x + 0.02 * x * y - 0.03 * y * y; };
  const Image img = testing::functionImage(12, 12, 1, [&](double x, double y, int) { return f(x, y); });
  double bicubicErr = 0.0, bilinearErr = 0.0;
  for (float y = 3.0f; y < 9.0f; y += 0.3f) {
    for (float x = 3.0f; x < 9.0f; x += 0.3f) {
      bicubicErr = std::max(bicubicErr, std::fabs(sampleChannel(img, x, y, 0, Interpolation::kBicubic) - f(x, y)));
      bilinearErr = std::max(bilinearErr, std::fabs(sampleChannel(img, x, y, 0, Interpolation::kBilinear) - f(x, y)));
    }
  }
  EXPECT_LT(bicubicErr, 1e-4);
  EXPECT_GT(bilinearErr, 1e-3);
}

TEST(Sampling, BorderModes) {
  Image img(4, 1, 1);
  for (int x = 0; x < 4; ++x) img.at(x, 0) = static_cast<float>(x + 1);  // 1 2 3 4
  // 0.5 px left of the first centre: halfway between the virtual pixel -1 and pixel 0.
  EXPECT_FLOAT_EQ(sampleChannel(img, 0.0f, 0.5f, 0, Interpolation::kBilinear, BorderMode::kClamp), 1.0f);
  EXPECT_FLOAT_EQ(sampleChannel(img, 0.0f, 0.5f, 0, Interpolation::kBilinear, BorderMode::kZero), 0.5f);
  EXPECT_FLOAT_EQ(sampleChannel(img, 0.0f, 0.5f, 0, Interpolation::kBilinear, BorderMode::kWrap), 2.5f);
  EXPECT_FLOAT_EQ(sampleChannel(img, -3.5f, 0.5f, 0, Interpolation::kNearest, BorderMode::kWrap), 1.0f);
  EXPECT_FLOAT_EQ(sampleChannel(img, 100.0f, 0.5f, 0, Interpolation::kBicubic, BorderMode::kClamp), 4.0f);
  EXPECT_FLOAT_EQ(sampleChannel(img, 100.0f, 0.5f, 0, Interpolation::kBicubic, BorderMode::kZero), 0.0f);
  // Wrap: sampling a full period away gives the same value.
  for (Interpolation interp : kSmooth) {
    EXPECT_NEAR(sampleChannel(img, 1.3f, 0.5f, 0, interp, BorderMode::kWrap),
                sampleChannel(img, 1.3f + 4.0f, 0.5f - 3.0f, 0, interp, BorderMode::kWrap), 1e-5);
  }
  EXPECT_EQ(sampleChannel(img, NAN, 0.5f, 0), 0.0f);
  EXPECT_FLOAT_EQ(sampleChannel(img, 1e30f, 0.5f, 0), 4.0f);
}

TEST(Sampling, NearestPicksTheContainingPixel) {
  const Image img = testing::randomImage(5, 5, 1);
  EXPECT_EQ(sampleChannel(img, 2.01f, 3.99f, 0, Interpolation::kNearest), img.at(2, 3));
  EXPECT_EQ(sampleChannel(img, 2.99f, 3.0f, 0, Interpolation::kNearest), img.at(2, 3));
}

TEST(Sampling, CubicKernel) {
  EXPECT_EQ(cubicWeight(0.0f), 1.0f);
  EXPECT_EQ(cubicWeight(1.0f), 0.0f);
  EXPECT_EQ(cubicWeight(2.0f), 0.0f);
  EXPECT_EQ(cubicWeight(-2.5f), 0.0f);
  EXPECT_FLOAT_EQ(cubicWeight(0.5f), 0.5625f);   // Catmull-Rom at half a pixel
  EXPECT_FLOAT_EQ(cubicWeight(1.5f), -0.0625f);
  for (float t = 0.0f; t < 1.0f; t += 0.05f) {  // partition of unity
    EXPECT_NEAR(cubicWeight(t + 1) + cubicWeight(t) + cubicWeight(1 - t) + cubicWeight(2 - t), 1.0f, 1e-6f);
  }
}

TEST(Sampling, InsideImage) {
  const Image img(4, 3, 1);
  EXPECT_TRUE(insideImage(img, 0.0f, 0.0f));
  EXPECT_TRUE(insideImage(img, 4.0f, 3.0f));
  EXPECT_FALSE(insideImage(img, -0.01f, 1.0f));
  EXPECT_FALSE(insideImage(img, 1.0f, 3.01f));
}

TEST(Sampling, ContractViolations) {
  float out[1];
  EXPECT_THROW(sample(Image(), 0.5f, 0.5f, out), ContractViolation);
  EXPECT_THROW(sampleChannel(Image(2, 2, 1), 0.5f, 0.5f, 1), ContractViolation);
}

}  // namespace
}  // namespace ira::image
