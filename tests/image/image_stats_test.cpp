#include "ira/image/image_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_images.h"

namespace ira::image {
namespace {

TEST(ImageStats, MinMaxMeanStddevPerChannel) {
  Image img(2, 2, 2);
  const float a[] = {1.0f, 2.0f, 3.0f, 6.0f};     // channel 0
  const float b[] = {-1.0f, -1.0f, -1.0f, -1.0f};  // channel 1
  for (int p = 0; p < 4; ++p) {
    img.data()[2 * p] = a[p];
    img.data()[2 * p + 1] = b[p];
  }
  img.setChannelNames({"u", "v"});
  const ImageStats s = imageStats(img);
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.channels[0].name, "u");
  EXPECT_EQ(s.channels[0].min, 1.0f);
  EXPECT_EQ(s.channels[0].max, 6.0f);
  EXPECT_DOUBLE_EQ(s.channels[0].mean, 3.0);
  EXPECT_NEAR(s.channels[0].stddev, std::sqrt(14.0 / 4.0), 1e-12);
  EXPECT_EQ(s.channels[1].min, -1.0f);
  EXPECT_DOUBLE_EQ(s.channels[1].stddev, 0.0);
}

TEST(ImageStats, NonFiniteValuesAreCountedNotAveraged) {
  Image img(3, 1, 1);
  img.at(0, 0) = 2.0f;
  img.at(1, 0) = std::numeric_limits<float>::quiet_NaN();
  img.at(2, 0) = -std::numeric_limits<float>::infinity();
  const ChannelStats s = imageStats(img).channels[0];
  EXPECT_EQ(s.nanCount, 1u);
  EXPECT_EQ(s.infCount, 1u);
  EXPECT_EQ(s.min, 2.0f);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
}

TEST(ImageStats, LargeImageAgreesWithASerialSum) {
  const Image img = testing::randomImage(513, 257, 3, -1.0f, 3.0f, 12);
  const ImageStats s = imageStats(img);
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    float lo = 1e9f, hi = -1e9f;
    for (std::size_t p = 0; p < img.pixelCount(); ++p) {
      const float v = img.data()[3 * p + c];
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    EXPECT_NEAR(s.channels[c].mean, sum / static_cast<double>(img.pixelCount()), 1e-9);
    EXPECT_EQ(s.channels[c].min, lo);
    EXPECT_EQ(s.channels[c].max, hi);
  }
  EXPECT_EQ(imageStats(Image(0, 0, 2)).channels.size(), 2u);
}

}  // namespace
}  // namespace ira::image
