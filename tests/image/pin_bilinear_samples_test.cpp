#include "ira/image/pin_bilinear_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ira/image/sampling.h"

namespace ira::image {
namespace {

// A piecewise-linear "roof" |x - 8.3| + 0.5 y sampled at texel centres: bilinear lookups on the
// kink at x = 8.3 miss the true value.
Image roof(int w, int h) {
  Image img(w, h, 2);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.at(x, y, 0) = std::abs(x + 0.5f - 8.3f) + 0.5f * (y + 0.5f);
      img.at(x, y, 1) = -img.at(x, y, 0);
    }
  }
  return img;
}

float trueRoof(const Vec2f& p) { return std::abs(p.x() - 8.3f) + 0.5f * p.y(); }

TEST(PinBilinearSamples, LookupsAtKinksBecomeExactAndOtherTexelsStay) {
  Image img = roof(16, 12);
  const Image original = img;
  const std::vector<Vec2f> points = {{8.3f, 3.2f}, {8.3f, 7.9f}, {3.1f, 5.0f}};
  std::vector<float> values;
  for (const Vec2f& p : points) {
    values.push_back(trueRoof(p));
    values.push_back(-trueRoof(p));
  }
  float before[2];
  sample(img, points[0].x(), points[0].y(), before);
  ASSERT_GT(std::abs(before[0] - values[0]), 0.1f);  // the kink costs ~0.2 before

  const PinReport report = pinBilinearSamples(img, points, values);
  EXPECT_EQ(report.points, 3u);
  EXPECT_EQ(report.texels, 12u);
  EXPECT_GT(report.maxResidualBefore, 0.1);
  EXPECT_LT(report.maxResidualAfter, 1e-5);
  for (std::size_t j = 0; j < points.size(); ++j) {
    float got[2];
    sample(img, points[j].x(), points[j].y(), got);
    EXPECT_NEAR(got[0], values[2 * j], 1e-5f) << j;
    EXPECT_NEAR(got[1], values[2 * j + 1], 1e-5f) << j;
  }
  // A point already on a linear piece needs no change; texels outside every footprint keep their
  // values bit for bit.
  int changed = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const bool touched = (x == 7 || x == 8) && (y == 2 || y == 3 || y == 7 || y == 8);
      if (!touched) {
        EXPECT_EQ(img.at(x, y, 0), original.at(x, y, 0)) << x << "," << y;
      }
      if (img.at(x, y, 0) != original.at(x, y, 0)) ++changed;
    }
  }
  EXPECT_GT(changed, 0);
  // The least change spreads a miss r as r w_k / sum w^2 over the footprint: at most 4 r.
  EXPECT_LE(report.maxTexelChange, 4.0 * report.maxResidualBefore + 1e-6);
}

TEST(PinBilinearSamples, ConflictingPointsGetTheirLeastSquaresCompromise) {
  Image img(4, 4, 1, 0.0f);
  const std::vector<Vec2f> points = {{2.0f, 2.0f}, {2.0f, 2.0f}};
  const std::vector<float> values = {1.0f, 3.0f};
  const PinReport report = pinBilinearSamples(img, points, values);
  float got = 0.0f;
  sample(img, 2.0f, 2.0f, &got);
  EXPECT_NEAR(got, 2.0f, 1e-4f);
  EXPECT_NEAR(report.maxResidualAfter, 1.0, 1e-4);
}

TEST(PinBilinearSamples, BorderClampedFootprintsAndSkippedPoints) {
  Image img(5, 5, 1, 1.0f);
  const std::vector<Vec2f> points = {{0.1f, 0.2f}, {-3.0f, 2.0f}, {NAN, 1.0f}};
  const std::vector<float> values = {4.0f, 9.0f, 9.0f};
  const PinReport report = pinBilinearSamples(img, points, values);
  EXPECT_EQ(report.points, 1u);
  EXPECT_EQ(report.texels, 1u);  // all four taps clamp onto pixel (0, 0)
  EXPECT_NEAR(sampleChannel(img, 0.1f, 0.2f, 0), 4.0f, 1e-5f);
  EXPECT_FLOAT_EQ(img.at(4, 4), 1.0f);
}

}  // namespace
}  // namespace ira::image
