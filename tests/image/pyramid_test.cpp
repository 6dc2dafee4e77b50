#include "ira/image/pyramid.h"

#include <gtest/gtest.h>

#include "ira/image/image_io.h"
#include "test_data.h"
#include "test_images.h"

namespace ira::image {
namespace {

TEST(Pyramid, LevelSizesRoundUpAndStopAtMinSize) {
  const Pyramid p(Image(100, 37, 1), {.minSize = 5});
  // 100×37, 50×19, 25×10, 13×5; next would be 7×3 (< 5).
  ASSERT_EQ(p.levelCount(), 4);
  const int expected[][2] = {{100, 37}, {50, 19}, {25, 10}, {13, 5}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(p.level(k).width(), expected[k][0]) << k;
    EXPECT_EQ(p.level(k).height(), expected[k][1]) << k;
  }
  EXPECT_DOUBLE_EQ(Pyramid::levelScale(3), 0.125);
}

TEST(Pyramid, MaxLevelsLimitsAndLevel0IsAlwaysKept) {
  EXPECT_EQ(Pyramid(Image(256, 256, 1), {.minSize = 1, .maxLevels = 3}).levelCount(), 3);
  EXPECT_EQ(Pyramid(Image(256, 256, 1), {.minSize = 1}).levelCount(), 9);  // down to 1×1
  EXPECT_EQ(Pyramid(Image(4, 4, 1), {.minSize = 16}).levelCount(), 1);
  EXPECT_THROW(Pyramid(Image(), {}), ContractViolation);
  EXPECT_THROW(Pyramid(Image(4, 4, 1)).level(1), ContractViolation);
}

TEST(Pyramid, LevelsAreBlurredAndKeepTheMean) {
  const Image flat(64, 48, 2, 0.3f);
  const Pyramid pf(flat, {.minSize = 4});
  for (const Image& level : pf.levels()) EXPECT_LT(testing::maxAbsDiff(level, Image(level.width(), level.height(), 2, 0.3f)), 1e-6f);
  // A one-pixel checkerboard (pure Nyquist) must not alias into level 1.
  const Image checker = testing::functionImage(64, 64, 1, [](double x, double y, int) {
    return (static_cast<int>(x) + static_cast<int>(y)) % 2;
  });
  const Pyramid pc(checker, {.minSize = 8});
  const Image& l1 = pc.level(1);
  for (int y = 4; y < 28; ++y) {
    for (int x = 4; x < 28; ++x) EXPECT_NEAR(l1.at(x, y), 0.5f, 1e-4f);
  }
}

TEST(Pyramid, SavesLevels) {
  const Pyramid p(testing::testPicture(256, 192), {.minSize = 16});
  const auto dir = ira::test::outputDir("image");
  for (int k = 0; k < p.levelCount(); ++k) {
    EXPECT_TRUE(saveImage(dir / ("pyramid_level" + std::to_string(k) + ".png"), p.level(k)));
  }
}

}  // namespace
}  // namespace ira::image
