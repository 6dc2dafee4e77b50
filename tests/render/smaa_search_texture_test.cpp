// The generated SMAA search texture (shading/smaa_search_texture.h; issue 7): every pair of edge
// texels decodes to its run length by definition, with margin for filtering error, and the
// blending weights searched two texels per fetch equal the texel-by-texel walk.
#include "ira/render/shading/smaa_search_texture.h"

#include <gtest/gtest.h>

#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

TEST(SmaaSearchTexture, EveryEdgePairDecodesToItsRunLength) {
  const shading::SmaaSearchTexture texture = shading::makeSmaaSearchTexture();
  ASSERT_EQ(int(texture.texels.size()), shading::kSmaaSearchEntries);
  float values[4];
  for (int a = 0; a <= 1; ++a) {
    for (int b = 0; b <= 1; ++b) {
      const float v = shading::smaaSearchFetch(a, b);
      values[2 * a + b] = v;
      const int expected = a == 0 ? 0 : (b == 0 ? 1 : 2);  // the definition
      EXPECT_EQ(shading::smaaSearchLength(a, b), expected);
      // The exact fetch and fetches off by up to 0.1 (filter precision) decode the same.
      for (float error : {0.0f, -0.1f, 0.1f}) {
        const float fetched = std::clamp(v + error, 0.0f, 1.0f);
        EXPECT_EQ(texture.decode(fetched), expected) << a << b << " " << error;
      }
    }
  }
  // The four pairs give four distinct fetches (a quarter-texel offset, not the midpoint).
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) EXPECT_GE(std::abs(values[i] - values[j]), 0.25f);
  // Only the counts 0, 1, 2 occur.
  for (float t : texture.texels) EXPECT_TRUE(t == 0.0f || t == 1.0f || t == 2.0f);
}

using SmaaSearchTextureGpuTest = test::VulkanTest;

TEST_F(SmaaSearchTextureGpuTest, PairSearchGivesTheSameWeightsAsTheTexelWalk) {
  constexpr std::uint32_t kSize = 128;
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  ASSERT_TRUE(test::addAntialiasingScene(**renderer));
  (*renderer)->passes().setEnabled("smaa", true);
  auto& smaa = *dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  auto weights = [&](bool searchTexture, int steps) {
    smaa.params().searchTexture = searchTexture;
    smaa.params().searchSteps = steps;
    EXPECT_TRUE((*renderer)->render(test::headOnFrame()));
    auto image = readbackToImage(ctx(), smaa.weightsImage());
    EXPECT_TRUE(image);
    return image ? *image : image::Image();
  };
  for (int steps : {32, 7}) {  // 7: the search limit falls inside a pair
    const image::Image walk = weights(false, steps);
    const image::Image pairs = weights(true, steps);
    ASSERT_EQ(walk.width(), int(kSize));
    int blended = 0, different = 0;
    for (int y = 0; y < int(kSize); ++y) {
      for (int x = 0; x < int(kSize); ++x) {
        for (int c = 0; c < 4; ++c) {
          blended += walk.at(x, y, c) > 0.0f;
          different += walk.at(x, y, c) != pairs.at(x, y, c);
        }
      }
    }
    EXPECT_GT(blended, 300) << steps;
    EXPECT_EQ(different, 0) << steps;
  }
}

}  // namespace
}  // namespace ira::render
