#include "ira/image/warp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ira/image/image_io.h"
#include "test_data.h"
#include "test_images.h"

namespace ira::image {
namespace {

Image constantField(int w, int h, float dx, float dy) {
  Image d(w, h, 2);
  for (std::size_t p = 0; p < d.pixelCount(); ++p) {
    d.data()[2 * p] = dx;
    d.data()[2 * p + 1] = dy;
  }
  return d;
}

TEST(Warp, IntegerTranslationShiftsExactly) {
  const Image src = testing::randomImage(20, 15, 3, -1.0f, 1.0f, 11);
  const int dx = 3, dy = -2;
  for (Interpolation interp : {Interpolation::kNearest, Interpolation::kBilinear, Interpolation::kBicubic}) {
    const WarpResult r = warpImage(src, constantField(20, 15, dx, dy), {.interpolation = interp});
    for (int y = 0; y < 15; ++y) {
      for (int x = 0; x < 20; ++x) {
        const bool inside = x + dx < 20 && y + dy >= 0;
        EXPECT_EQ(r.valid.at(x, y), inside ? 1.0f : 0.0f) << x << "," << y;
        if (!inside) continue;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(r.image.at(x, y, c), src.at(x + dx, y + dy, c));
      }
    }
  }
}

TEST(Warp, SubPixelFieldMatchesTheAnalyticFunction) {
  // Smooth f sampled on the grid; a smooth sub-pixel field d. The warp must match f(p + d(p))
  // to the interpolation error for this f. Bilinear: the classic bound (|fxx| + |fyy|) / 8 with
  // |fxx| <= 0.15², |fyy| <= 0.11² gives 4.3e-3 (attained: 4.2e-3). Bicubic is O(h³): 2e-4.
  const auto f = [](double x, double y) { return std::sin(0.15 * x) * std::cos(0.11 * y) + 0.02 * x; };
  const Image src = testing::functionImage(48, 40, 1, [&](double x, double y, int) { return f(x, y); });
  Image field(48, 40, 2);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 48; ++x) {
      field.at(x, y, 0) = static_cast<float>(1.3 * std::sin(0.1 * y) + 0.25);
      field.at(x, y, 1) = static_cast<float>(-0.7 * std::cos(0.13 * x));
    }
  }
  const std::pair<Interpolation, double> cases[] = {{Interpolation::kBicubic, 2e-4}, {Interpolation::kBilinear, 4.4e-3}};
  for (const auto& [interp, tolerance] : cases) {
    const WarpResult r = warpImage(src, field, {.interpolation = interp});
    double worst = 0.0;
    for (int y = 4; y < 36; ++y) {
      for (int x = 4; x < 44; ++x) {
        const double px = x + 0.5 + field.at(x, y, 0), py = y + 0.5 + field.at(x, y, 1);
        worst = std::max(worst, std::fabs(r.image.at(x, y) - f(px, py)));
        EXPECT_EQ(r.valid.at(x, y), 1.0f);
      }
    }
    EXPECT_LT(worst, tolerance) << static_cast<int>(interp);
  }
}

TEST(Warp, ZeroFieldIsIdentityAndOutputTakesTheFieldsSize) {
  Image src = testing::randomImage(9, 6, 2);
  src.setChannelNames({"u", "v"});
  const WarpResult same = warpImage(src, Image(9, 6, 2), {.interpolation = Interpolation::kBicubic});
  EXPECT_EQ(same.image.values(), src.values());
  EXPECT_EQ(same.image.channelNames(), src.channelNames());
  const WarpResult crop = warpImage(src, constantField(3, 2, 4.0f, 1.0f));
  ASSERT_EQ(crop.image.width(), 3);
  EXPECT_EQ(crop.image.at(0, 0, 1), src.at(4, 1, 1));
  EXPECT_THROW(warpImage(src, Image(9, 6, 3)), ContractViolation);
}

TEST(Warp, ValidityMaskFlagsNonFiniteAndOutsideSamples) {
  const Image src(4, 4, 1, 1.0f);
  Image field(4, 4, 2);
  field.at(0, 0, 0) = NAN;
  field.at(1, 0, 0) = -2.0f;  // x = 1.5 - 2 < 0
  field.at(2, 0, 0) = -2.5f;  // x = 0 exactly: on the edge, valid
  const WarpResult r = warpImage(src, field);
  EXPECT_EQ(r.valid.at(0, 0), 0.0f);
  EXPECT_EQ(r.valid.at(1, 0), 0.0f);
  EXPECT_EQ(r.valid.at(2, 0), 1.0f);
  EXPECT_EQ(r.valid.at(3, 3), 1.0f);
}

TEST(Warp, ComposingTranslationsAddsThem) {
  const Image c = composeDisplacements(constantField(10, 8, 1.5f, -2.0f), constantField(10, 8, 0.25f, 3.0f));
  for (std::size_t p = 0; p < c.pixelCount(); ++p) {
    EXPECT_FLOAT_EQ(c.data()[2 * p], 1.75f);
    EXPECT_FLOAT_EQ(c.data()[2 * p + 1], 1.0f);
  }
}

TEST(Warp, ComposedFieldWarpsLikeTwoWarps) {
  // Linear fields keep bilinear sampling exact, so both sides agree up to float rounding in the
  // interior (the second warp of an already warped image samples it bilinearly too).
  const auto g = [](double x, double y) { return 0.3 * x - 0.2 * y + 1.0; };
  const Image src = testing::functionImage(40, 40, 1, [&](double x, double y, int) { return g(x, y); });
  Image first(40, 40, 2), second(40, 40, 2);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      first.at(x, y, 0) = 0.05f * static_cast<float>(y) - 1.0f;
      first.at(x, y, 1) = 0.5f;
      second.at(x, y, 0) = 0.7f;
      second.at(x, y, 1) = -0.03f * static_cast<float>(x);
    }
  }
  const Image twice = warpImage(warpImage(src, first).image, second).image;
  const Image once = warpImage(src, composeDisplacements(first, second)).image;
  for (int y = 6; y < 34; ++y) {
    for (int x = 6; x < 34; ++x) EXPECT_NEAR(once.at(x, y), twice.at(x, y), 1e-4f) << x << "," << y;
  }
  EXPECT_THROW(composeDisplacements(Image(2, 2, 1), second), ContractViolation);
}

TEST(Warp, SavesExample) {
  const Image pic = testing::testPicture(256, 192);
  Image swirl(256, 192, 2);
  for (int y = 0; y < 192; ++y) {
    for (int x = 0; x < 256; ++x) {
      swirl.at(x, y, 0) = 12.0f * std::sin(static_cast<float>(y) / 15.0f);
      swirl.at(x, y, 1) = 8.0f * std::cos(static_cast<float>(x) / 20.0f);
    }
  }
  const WarpResult r = warpImage(pic, swirl, {.interpolation = Interpolation::kBicubic});
  const auto dir = ira::test::outputDir("image");
  EXPECT_TRUE(saveImage(dir / "warp_sine.png", r.image));
  EXPECT_TRUE(saveImage(dir / "warp_sine_valid.png", r.valid, {.colorSpace = ColorSpace::kLinear}));
}

}  // namespace
}  // namespace ira::image
