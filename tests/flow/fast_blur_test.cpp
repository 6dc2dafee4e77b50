#include "ira/flow/fast_blur.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ira/image/filter.h"

namespace ira::flow {
namespace {

image::Image randomImage(int w, int h, int c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  image::Image im(w, h, c);
  for (std::size_t i = 0; i < im.valueCount(); ++i) im.data()[i] = u(rng);
  return im;
}

double maxAbsDiff(const image::Image& a, const image::Image& b) {
  EXPECT_EQ(a.valueCount(), b.valueCount());
  double m = 0.0;
  for (std::size_t i = 0; i < a.valueCount(); ++i) m = std::max(m, double(std::abs(a.data()[i] - b.data()[i])));
  return m;
}

TEST(FastBlur, GaussianEqualsTheImageModuleBlurForEveryChannelCount) {
  for (int c : {1, 3, 4, 7}) {
    const image::Image im = randomImage(37, 23, c, unsigned(c));
    for (float sigma : {0.8f, 3.0f, 6.0f}) {  // 6: the kernel (radius 18) is wider than the height
      const image::Image fast = fastGaussianBlur(im, sigma);
      EXPECT_LT(maxAbsDiff(fast, image::gaussianBlur(im, sigma)), 2e-6) << c << " channels, sigma " << sigma;
      EXPECT_GT(maxAbsDiff(fast, im), 0.05);  // it did blur
    }
  }
}

TEST(FastBlur, BoxEqualsTheImageModuleBoxBlur) {
  for (int c : {1, 2, 15}) {
    const image::Image im = randomImage(29, 31, c, 7u + unsigned(c));
    for (int r : {1, 3, 10}) {
      EXPECT_LT(maxAbsDiff(fastBoxBlur(im, r), image::boxBlur(im, r)), 2e-6) << c << " channels, radius " << r;
    }
  }
}

TEST(FastBlur, NonPositiveSizesCopy) {
  const image::Image im = randomImage(8, 5, 3, 1u);
  EXPECT_EQ(maxAbsDiff(fastGaussianBlur(im, 0.0f), im), 0.0);
  EXPECT_EQ(maxAbsDiff(fastBoxBlur(im, 0), im), 0.0);
}

}  // namespace
}  // namespace ira::flow
