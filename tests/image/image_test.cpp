#include "ira/image/image.h"

#include <gtest/gtest.h>

namespace ira::image {
namespace {

TEST(Image, LayoutIsRowMajorInterleaved) {
  Image img(3, 2, 2, 0.25f);
  EXPECT_EQ(img.width(), 3);
  EXPECT_EQ(img.height(), 2);
  EXPECT_EQ(img.valueCount(), 12u);
  EXPECT_EQ(img.pixelCount(), 6u);
  EXPECT_EQ(img.at(2, 1, 1), 0.25f);
  img.at(1, 1, 1) = 7.0f;
  EXPECT_EQ(img.values()[(1 * 3 + 1) * 2 + 1], 7.0f);
  EXPECT_EQ(img.pixel(1, 1)[1], 7.0f);
}

TEST(Image, ChannelNames) {
  EXPECT_EQ(Image(1, 1, 3).channelNames(), (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(defaultChannelNames(5).back(), "C4");
  Image img(1, 1, 2);
  img.setChannelNames({"u", "v"});
  EXPECT_EQ(img.channelNames()[1], "v");
  EXPECT_THROW(img.setChannelNames({"u"}), ContractViolation);
  EXPECT_THROW(Image(-1, 1, 1), ContractViolation);
  EXPECT_TRUE(Image().empty());
}

}  // namespace
}  // namespace ira::image
