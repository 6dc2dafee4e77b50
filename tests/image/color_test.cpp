#include "ira/image/color.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_images.h"

namespace ira::image {
namespace {

TEST(Color, KnownValues) {
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-6f);
  EXPECT_NEAR(linearToSrgb(0.214041f), 0.5f, 1e-6f);
  EXPECT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-7f);
  EXPECT_NEAR(linearToSrgb(1.0f), 1.0f, 1e-7f);
  // The linear segment of IEC 61966-2-1, not a pure power law.
  EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-9f);
  EXPECT_NEAR(linearToSrgb(0.003f), 0.003f * 12.92f, 1e-8f);
  EXPECT_NEAR(srgbToLinear(0.8f), std::pow((0.8 + 0.055) / 1.055, 2.4), 1e-6);
  // Middle grey: 18% linear is about 46% sRGB.
  EXPECT_NEAR(linearToSrgb(0.18f), 0.4613561f, 1e-6f);
}

TEST(Color, CurvesAreInverseAndMonotonic) {
  float prev = -1.0f;
  for (int i = 0; i <= 10000; ++i) {
    const float v = static_cast<float>(i) / 10000.0f;
    EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 1e-6f) << v;
    EXPECT_NEAR(srgbToLinear(linearToSrgb(v)), v, 1e-6f) << v;
    const float l = srgbToLinear(v);
    EXPECT_GT(l, prev) << v;
    prev = l;
  }
}

TEST(Color, ExtendsOutsideTheUnitRange) {
  EXPECT_LT(srgbToLinear(-0.1f), 0.0f);
  EXPECT_NEAR(srgbToLinear(-0.1f), -0.1f / 12.92f, 1e-9f);
  EXPECT_GT(srgbToLinear(2.0f), 1.0f);
  EXPECT_NEAR(linearToSrgb(srgbToLinear(3.0f)), 3.0f, 1e-5f);
  EXPECT_TRUE(std::isnan(srgbToLinear(std::nanf(""))));
}

TEST(Color, AlphaChannelIsFoundByName) {
  EXPECT_EQ(alphaChannel(Image(1, 1, 4)), 3);
  EXPECT_EQ(alphaChannel(Image(1, 1, 2)), 1);
  EXPECT_EQ(alphaChannel(Image(1, 1, 3)), -1);
  Image layered(1, 1, 3);
  layered.setChannelNames({"diffuse.alpha", "diffuse.R", "diffuse.G"});
  EXPECT_EQ(alphaChannel(layered), 0);
}

TEST(Color, WholeImageConversionLeavesAlphaAlone) {
  Image img = testing::randomImage(7, 5, 4, 0.0f, 1.0f, 9);
  const Image lin = srgbToLinear(img);
  for (std::size_t p = 0; p < img.pixelCount(); ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(lin.data()[4 * p + c], srgbToLinear(img.data()[4 * p + c]));
    }
    EXPECT_EQ(lin.data()[4 * p + 3], img.data()[4 * p + 3]);
  }
  EXPECT_LT(testing::maxAbsDiff(linearToSrgb(lin), img), 1e-6f);
  Image inPlace = img;
  srgbToLinearInPlace(inPlace);
  EXPECT_EQ(inPlace.values(), lin.values());
}

}  // namespace
}  // namespace ira::image
