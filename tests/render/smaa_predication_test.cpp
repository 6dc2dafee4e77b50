// SMAA's predicated thresholding (issue 7; Jimenez et al. 2012, section 3.1): with it on, a luma
// step of the same contrast is an edge across a depth discontinuity and not on a flat surface;
// with it off (the default) both are edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SmaaPredicationTest = test::VulkanTest;
constexpr std::uint32_t kSize = 64;

TEST_F(SmaaPredicationTest, DepthEdgesKeepTheThresholdFlatEdgesNeedMore) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  // A flat background in two albedos (a luma step without depth change at world x = -8) and a
  // square 20 cm in front of the brighter half in the darker albedo (the same step across depth).
  const Material dark = test::diffuse({0.3f, 0.3f, 0.3f}), light = test::diffuse({0.4f, 0.4f, 0.4f});
  ASSERT_TRUE((*renderer)->addMesh(test::flatPolygon({{-60, -60}, {-8, -60}, {-8, 60}, {-60, 60}}, -20.0f), dark));
  ASSERT_TRUE((*renderer)->addMesh(test::flatPolygon({{-8, -60}, {60, -60}, {60, 60}, {-8, 60}}, -20.0f), light));
  ASSERT_TRUE((*renderer)->addMesh(test::flatPolygon({{4, -8}, {16, -8}, {16, 8}, {4, 8}}, 0.0f), dark));
  ASSERT_TRUE((*renderer)->render(test::headOnFrame()));
  auto ldr = (*renderer)->readLdr();
  ASSERT_TRUE(ldr);
  // The luma step in the tone-mapped image; threshold = step / 1.6, so the step passes the plain
  // threshold, fails the predicated 2x and passes the predicated 2 * 0.6 = 1.2x at depth edges.
  auto luma = [&](int x, int y) {
    return 0.2126f * ldr->at(x, y, 0) + 0.7152f * ldr->at(x, y, 1) + 0.0722f * ldr->at(x, y, 2);
  };
  const float step = std::abs(luma(4, 32) - luma(40, 4));
  ASSERT_GT(step, 0.02f);
  (*renderer)->passes().setEnabled("smaa", true);
  auto& smaa = *dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  EXPECT_FALSE(smaa.params().predication);  // off by default
  smaa.params().threshold = step / 1.6f;
  auto count = [&](bool predication, int& flat, int& depth) {
    smaa.params().predication = predication;
    EXPECT_TRUE((*renderer)->render(test::headOnFrame()));
    auto edges = readbackToImage(ctx(), smaa.edgesImage());
    EXPECT_TRUE(edges);
    flat = depth = 0;
    if (!edges) return;
    for (int y = 1; y < int(kSize); ++y) {
      for (int x = 1; x < int(kSize); ++x) {
        for (int c = 0; c < 2; ++c) {
          if (edges->at(x, y, c) < 0.5f) continue;
          const int nx = c == 0 ? x - 1 : x, ny = c == 0 ? y : y - 1;
          const float a = ldr->at(x, y, 3), b = ldr->at(nx, ny, 3);  // 1/depth
          (std::abs(a - b) > 0.05f * std::max(a, b) ? depth : flat) += 1;
        }
      }
    }
  };
  int flatOff = 0, depthOff = 0, flatOn = 0, depthOn = 0;
  count(false, flatOff, depthOff);
  count(true, flatOn, depthOn);
  std::printf("edges (flat luma step | across depth): predication off %d | %d, on %d | %d\n",
              flatOff, depthOff, flatOn, depthOn);
  EXPECT_GT(flatOff, 20);  // the step's column, 64 px high
  EXPECT_GT(depthOff, 20);
  EXPECT_EQ(flatOn, 0);
  EXPECT_GE(depthOn, depthOff * 9 / 10);
}

}  // namespace
}  // namespace ira::render
