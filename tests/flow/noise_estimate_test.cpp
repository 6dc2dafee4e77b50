#include "ira/flow/noise_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ira::flow {
namespace {

// A smooth ramp plus a few sharp edges (real content) plus Gaussian noise of sigma s.
image::Image noisyImage(int w, int h, int c, float s, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  image::Image im(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k) {
        const float smooth = 0.3f + 0.002f * float(x) + 0.001f * float(y) + 0.05f * std::sin(0.05f * float(x + k));
        const float edge = (x / 40) % 2 == 0 ? 0.0f : 0.2f;
        im.at(x, y, k) = smooth + edge + s * n(rng);
      }
    }
  }
  return im;
}

TEST(NoiseEstimate, FindsTheNoiseSigmaDespiteSmoothContentAndEdges) {
  for (float s : {0.002f, 0.01f, 0.05f}) {
    const float e = estimateNoiseSigma(noisyImage(200, 150, 3, s, 3u));
    EXPECT_NEAR(e, s, 0.12f * s) << "sigma " << s;
  }
  // Noise-free smooth content with edges: far below any of the above.
  EXPECT_LT(estimateNoiseSigma(noisyImage(200, 150, 1, 0.0f, 1u)), 2e-4f);
}

TEST(NoiseEstimate, OnlyValidPixelsCount) {
  image::Image im = noisyImage(120, 100, 1, 0.004f, 5u);
  image::Image valid(120, 100, 1, 1.0f);
  std::mt19937 rng(9);
  std::normal_distribution<float> n(0.0f, 0.2f);
  for (int y = 0; y < 100; ++y) {
    for (int x = 60; x < 120; ++x) {
      im.at(x, y) += n(rng);  // very noisy right half, masked out
      valid.at(x, y) = 0.0f;
    }
  }
  EXPECT_NEAR(estimateNoiseSigma(im, valid), 0.004f, 0.0006f);
  EXPECT_GT(estimateNoiseSigma(im), 0.008f);  // the noisy half counts without the mask
  EXPECT_EQ(estimateNoiseSigma(image::Image(2, 2, 1, 0.5f)), 0.0f);
}

}  // namespace
}  // namespace ira::flow
