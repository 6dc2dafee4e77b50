#include <gtest/gtest.h>

#include "ira/image/image_io.h"
#include "ira/image/image_stats.h"
#include "test_data.h"

namespace ira::image {
namespace {

void expectInfoMatchesImage(const std::filesystem::path& path, int w, int h, int c, const char* format) {
  auto info = readImageInfo(path);
  ASSERT_TRUE(info) << info.error().message();
  auto image = loadImage(path);
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width(), w);
  EXPECT_EQ(image->height(), h);
  EXPECT_EQ(image->channels(), c);
  EXPECT_EQ(info->width, image->width());
  EXPECT_EQ(info->height, image->height());
  EXPECT_EQ(info->channels, image->channels());
  EXPECT_EQ(info->channelNames, image->channelNames());
  EXPECT_EQ(info->format, format);
  EXPECT_EQ(info->pixelType, "uint8");
  EXPECT_TRUE(info->srgb);
  // Real photographs: values in [0, 1], not constant, no NaN.
  for (const ChannelStats& s : imageStats(*image).channels) {
    EXPECT_GE(s.min, 0.0f);
    EXPECT_LE(s.max, 1.0f);
    EXPECT_GT(s.stddev, 0.01);
    EXPECT_EQ(s.nanCount, 0u);
  }
}

TEST(ImageIoData, LeePerrySmithDiffuseJpeg) {
  expectInfoMatchesImage(ira::test::dataPath("lee-perry-smith-head/away3d/head_diffuse.jpg"), 2048, 2048, 3, "jpeg");
}

TEST(ImageIoData, MiddleburyRubberWhalePng) {
  const auto path = ira::test::dataPath("middlebury/RubberWhale/frame10.png");
  auto info = readImageInfo(path);
  ASSERT_TRUE(info) << info.error().message();
  expectInfoMatchesImage(path, 584, 388, info->channels, "png");
  EXPECT_GE(info->channels, 1);
}

}  // namespace
}  // namespace ira::image
