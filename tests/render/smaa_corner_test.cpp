// SMAA corner detection / rounding (Jimenez et al. 2012, section 3.2; issue 7): at a real
// corner of the silhouette (the crossing edge goes on beyond one pixel) the blending areas of
// the run are scaled by the corner rounding; the one-pixel steps of a sloped edge are not
// corners and keep their areas.
#include <gtest/gtest.h>

#include <cmath>

#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SmaaCornerTest = test::VulkanTest;
constexpr std::uint32_t kSize = 64;

// Blending weights of the scene with corner detection off, rounding 0.25 and rounding 0.
struct Weights {
  image::Image off, quarter, sharp;
};

Weights weightsOf(VulkanContext& ctx, const mesh::Mesh& shape) {
  Weights out;
  auto renderer = Renderer::create(ctx, {kSize, kSize});
  EXPECT_TRUE(renderer);
  if (!renderer) return out;
  EXPECT_TRUE((*renderer)->addMesh(shape, test::diffuse({0.8f, 0.8f, 0.8f})));
  (*renderer)->passes().setEnabled("smaa", true);
  auto& smaa = *dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  auto run = [&](bool detect, float rounding) {
    smaa.params().cornerDetection = detect;
    smaa.params().cornerRounding = rounding;
    EXPECT_TRUE((*renderer)->render(test::headOnFrame()));
    auto weights = readbackToImage(ctx, smaa.weightsImage());
    EXPECT_TRUE(weights);
    return weights ? *weights : image::Image();
  };
  out.off = run(false, 0.25f);
  out.quarter = run(true, 0.25f);
  out.sharp = run(true, 0.0f);
  return out;
}

TEST_F(SmaaCornerTest, RealCornersAreRoundedByTheCornerRounding) {
  // An axis-aligned square (24 px at 64 px) off the pixel grid: four real corners.
  const Weights w = weightsOf(ctx(), test::flatPolygon({{-9.7f, -9.7f}, {10.3f, -9.7f},
                                                         {10.3f, 10.3f}, {-9.7f, 10.3f}}));
  ASSERT_EQ(w.off.width(), int(kSize));
  int blended = 0;
  for (int y = 0; y < int(kSize); ++y) {
    for (int x = 0; x < int(kSize); ++x) {
      for (int c = 0; c < 4; ++c) {
        const float off = w.off.at(x, y, c);
        if (off < 0.02f) continue;
        ++blended;
        // Every run of a square ends in corners at both ends: factor 1 - (1 - rounding).
        EXPECT_NEAR(w.quarter.at(x, y, c), 0.25f * off, 2e-3f) << x << "," << y << " " << c;
        EXPECT_EQ(w.sharp.at(x, y, c), 0.0f) << x << "," << y << " " << c;
      }
    }
  }
  EXPECT_GT(blended, 40);  // the L shapes at the corners were blended without detection
}

TEST_F(SmaaCornerTest, StepsOfASlopedEdgeAreNotCorners) {
  // A near-horizontal edge (slope 1/8) across the whole image: one-pixel steps only. The long
  // runs (top edges, channels r, g) keep their areas. (The one-pixel vertical runs at the
  // steps, channels b, a, meet a long top edge at both ends, which SMAA's test counts as a
  // corner too: they are not checked here.)
  const Weights w =
      weightsOf(ctx(), test::flatPolygon({{-40, -3}, {40, 7}, {40, 40}, {-40, 40}}));
  ASSERT_EQ(w.off.width(), int(kSize));
  int blended = 0, kept = 0;
  for (int y = 0; y < int(kSize); ++y) {
    for (int x = 2; x < int(kSize) - 2; ++x) {  // the image border ends runs too
      for (int c = 0; c < 2; ++c) {
        const float off = w.off.at(x, y, c);
        if (off < 0.02f) continue;
        ++blended;
        kept += w.sharp.at(x, y, c) == off && w.quarter.at(x, y, c) == off;
      }
    }
  }
  EXPECT_GT(blended, 40);
  EXPECT_EQ(kept, blended);
}

}  // namespace
}  // namespace ira::render
