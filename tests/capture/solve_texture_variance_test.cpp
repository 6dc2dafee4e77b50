// The temporal texture variance metric (texture_variance.h; notes 747, Fig. 15): a texture that
// stays in place has zero variance; a sinusoid sliding through a full period has the variance of
// the contrast-normalised sinusoid, (A^2 / 2) / (A / sqrt(2) + eps)^2; texels not seen in every
// frame are not counted.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ira/capture/texture_variance.h"

namespace ira::capture {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TextureVariance, StaticTextureHasZeroVariance) {
  const int w = 48, h = 40;
  image::Image tex(w, h, 1, 0.0f), mask(w, h, 1, 1.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.2f, 0.8f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) tex.at(x, y) = u(rng);
  }
  TemporalTextureVariance acc(w, h);
  for (int k = 0; k < 5; ++k) acc.add(tex, mask);
  const TextureVarianceResult r = acc.result();
  EXPECT_EQ(r.frames, 5);
  EXPECT_EQ(r.texels, std::size_t(w * h));
  EXPECT_LT(r.meanVariance, 1e-10);
  // The normalised texture itself is not trivial (the variance is zero because it stays put).
  const image::Image n = contrastNormalize(tex, mask);
  double s2 = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) s2 += double(n.at(x, y)) * n.at(x, y);
  }
  EXPECT_GT(s2 / (w * h), 0.3);
}

TEST(TextureVariance, SlidingSinusoidHasTheNormalisedSinusoidsVariance) {
  const int w = 128, h = 24, period = 8, frames = 8;
  const float amplitude = 0.2f;
  TextureVarianceParams params;
  params.contrastSigmaTexels = 6.0f;  // >> period: the local mean is ~0.5, the local deviation A / sqrt(2)
  params.contrastEpsilon = 0.02f;
  TemporalTextureVariance acc(w, h, params);
  const image::Image mask(w, h, 1, 1.0f);
  for (int k = 0; k < frames; ++k) {  // one texel per frame: phases uniform over one period
    image::Image tex(w, h, 1, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) tex.at(x, y) = 0.5f + amplitude * float(std::sin(2 * kPi * (x - k) / period));
    }
    acc.add(tex, mask);
  }
  const TextureVarianceResult r = acc.result();
  const double a = amplitude;
  const double expected = (a * a / 2) / std::pow(a / std::sqrt(2.0) + params.contrastEpsilon, 2);
  for (int x = 24; x < w - 24; ++x) {
    EXPECT_NEAR(r.variance.at(x, h / 2), expected, 0.02 * expected) << "x " << x;
  }
  EXPECT_GT(r.meanVariance, 0.5 * expected);
  // Half the speed over the same frames: phases over half a period only, lower variance.
  TemporalTextureVariance slow(w, h, params);
  for (int k = 0; k < frames; ++k) {
    image::Image tex(w, h, 1, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) tex.at(x, y) = 0.5f + amplitude * float(std::sin(2 * kPi * (x - 0.5 * k) / period));
    }
    slow.add(tex, mask);
  }
  EXPECT_LT(slow.result().meanVariance, 0.8 * r.meanVariance);
}

TEST(TextureVariance, TexelsMissingInAFrameAreNotCounted) {
  const int w = 32, h = 32;
  image::Image tex(w, h, 1, 0.5f), mask(w, h, 1, 1.0f), partial(w, h, 1, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w / 2; ++x) partial.at(x, y) = 0.0f;
  }
  TemporalTextureVariance acc(w, h);
  acc.add(tex, mask);
  acc.add(tex, partial);
  acc.add(tex, mask);
  const TextureVarianceResult r = acc.result();
  EXPECT_EQ(r.texels, std::size_t(w * h / 2));
  EXPECT_EQ(r.counted.at(2, 5), 0.0f);
  EXPECT_EQ(r.counted.at(w - 2, 5), 1.0f);
}

}  // namespace
}  // namespace ira::capture
