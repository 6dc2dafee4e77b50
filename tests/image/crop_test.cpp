#include "ira/image/crop.h"

#include <gtest/gtest.h>

#include "test_images.h"

namespace ira::image {
namespace {

TEST(Crop, CopiesTheRectangleAndUncropPutsItBack) {
  const Image img = testing::randomImage(13, 9, 2, -1.0f, 1.0f, 7);
  const PixelRect rect{3, 2, 6, 5};
  const Image part = crop(img, rect);
  ASSERT_EQ(part.width(), 6);
  ASSERT_EQ(part.height(), 5);
  ASSERT_EQ(part.channels(), 2);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 6; ++x) {
      for (int c = 0; c < 2; ++c) EXPECT_EQ(part.at(x, y, c), img.at(x + 3, y + 2, c));
    }
  }
  const Image back = uncrop(part, rect, 13, 9, 42.0f);
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 13; ++x) {
      for (int c = 0; c < 2; ++c) EXPECT_EQ(back.at(x, y, c), rect.contains(x, y) ? img.at(x, y, c) : 42.0f);
    }
  }
}

TEST(Crop, KeepsChannelNames) {
  Image flow(8, 8, 2);
  flow.setChannelNames({"u", "v"});
  const PixelRect rect{0, 0, 8, 3};
  EXPECT_EQ(crop(flow, rect).channelNames(), flow.channelNames());
  EXPECT_EQ(uncrop(crop(flow, rect), rect, 8, 8, 0.0f).channelNames(), flow.channelNames());
}

}  // namespace
}  // namespace ira::image
