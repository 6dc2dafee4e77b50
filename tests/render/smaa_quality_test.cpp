// Antialiasing quality against a 16x16 supersampled reference (issue 7): PSNR of no AA,
// SMAA 1x and SMAA T2x on a static converged view of thin lines, near-horizontal, diagonal and
// near-vertical edges. Prints the table (also without corner detection and without diagonal
// patterns); asserts SMAA 1x >= no AA + 3 dB, T2x > 1x (same settings, and 1x's best) and that
// the diagonal patterns gain.
#include <gtest/gtest.h>

#include <cstdio>

#include "ira/image/image_io.h"
#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "test_data.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SmaaQualityTest = test::VulkanTest;
constexpr std::uint32_t kSize = 128;
constexpr int kSupersample = 16;

SmaaPass& smaaOf(Renderer& renderer) {
  return *dynamic_cast<SmaaPass*>(renderer.passes().find("smaa"));
}

TEST_F(SmaaQualityTest, SmaaBeatsNoAaAndT2xBeatsSmaa1x) {
  image::Image reference;
  {
    auto big = Renderer::create(ctx(), {kSize * kSupersample, kSize * kSupersample});
    ASSERT_TRUE(big) << big.error().message();
    ASSERT_TRUE(test::addAntialiasingScene(**big));
    ASSERT_TRUE((*big)->render(test::headOnFrame()));
    auto ldr = (*big)->readLdr();
    ASSERT_TRUE(ldr);
    reference = test::downsample(*ldr, kSupersample);
  }
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  ASSERT_TRUE(test::addAntialiasingScene(**renderer));
  const FrameInput input = test::headOnFrame();
  SmaaPass& smaa = smaaOf(**renderer);

  ASSERT_TRUE((*renderer)->render(input));
  auto none = (*renderer)->readLdr();
  ASSERT_TRUE(none);

  (*renderer)->passes().setEnabled("smaa", true);
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1x = (*renderer)->readLdr();
  ASSERT_TRUE(smaa1x);
  auto edges = readbackToImage(ctx(), smaa.edgesImage());
  ASSERT_TRUE(edges);

  smaa.params().mode = SmaaMode::kT2x;
  for (int frame = 0; frame < 4; ++frame) ASSERT_TRUE((*renderer)->render(input));
  auto t2x = (*renderer)->readLdr();
  ASSERT_TRUE(t2x);
  // The same without SMAA's corner detection (SmaaParams::cornerDetection = false).
  smaa.params().cornerDetection = false;
  smaa.resetHistory();
  for (int frame = 0; frame < 4; ++frame) ASSERT_TRUE((*renderer)->render(input));
  auto t2xNoCorners = (*renderer)->readLdr();
  smaa.params().mode = SmaaMode::k1x;
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1xNoCorners = (*renderer)->readLdr();
  ASSERT_TRUE(t2xNoCorners && smaa1xNoCorners);
  // The same without SMAA's diagonal patterns (SmaaParams::diagonalDetection = false).
  smaa.params().cornerDetection = true;
  smaa.params().diagonalDetection = false;
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1xNoDiagonals = (*renderer)->readLdr();
  smaa.params().mode = SmaaMode::kT2x;
  smaa.resetHistory();
  for (int frame = 0; frame < 4; ++frame) ASSERT_TRUE((*renderer)->render(input));
  auto t2xNoDiagonals = (*renderer)->readLdr();
  ASSERT_TRUE(smaa1xNoDiagonals && t2xNoDiagonals);
  smaa.params().diagonalDetection = true;
  // Thin lines (0.5-1 px bars, world x in [-8, 0], y in [-15, -4]): subpixel features that
  // morphological AA cannot rebuild and the second T2x sample resolves.
  auto crop = [](const image::Image& image) {
    image::Image out(20, 28, image.channels());
    for (int y = 0; y < 28; ++y) {
      for (int x = 0; x < 20; ++x) {
        for (int c = 0; c < image.channels(); ++c) out.at(x, y, c) = image.at(45 + x, 73 + y, c);
      }
    }
    return out;
  };
  const double lNone = test::psnr(crop(*none), crop(reference));
  const double l1x = test::psnr(crop(*smaa1x), crop(reference));
  const double lT2x = test::psnr(crop(*t2x), crop(reference));
  const double pNone = test::psnr(*none, reference);
  const double p1x = test::psnr(*smaa1x, reference);
  const double pT2x = test::psnr(*t2x, reference);
  std::printf("antialiasing vs 16x16 supersampled, %ux%u (PSNR dB)\n", kSize, kSize);
  std::printf("            whole image      thin lines\n");
  std::printf("  none      %6.2f            %6.2f\n", pNone, lNone);
  std::printf("  SMAA 1x   %6.2f (%+.2f)    %6.2f (%+.2f)\n", p1x, p1x - pNone, l1x, l1x - lNone);
  std::printf("  SMAA T2x  %6.2f (%+.2f)    %6.2f (%+.2f)\n", pT2x, pT2x - pNone, lT2x,
              lT2x - lNone);
  const double p1xNc = test::psnr(*smaa1xNoCorners, reference);
  const double pT2xNc = test::psnr(*t2xNoCorners, reference);
  const double l1xNc = test::psnr(crop(*smaa1xNoCorners), crop(reference));
  const double lT2xNc = test::psnr(crop(*t2xNoCorners), crop(reference));
  std::printf("  without corner detection:\n");
  std::printf("  SMAA 1x   %6.2f (%+.2f)    %6.2f (%+.2f)\n", p1xNc, p1xNc - pNone, l1xNc,
              l1xNc - lNone);
  std::printf("  SMAA T2x  %6.2f (%+.2f)    %6.2f (%+.2f)\n", pT2xNc, pT2xNc - pNone, lT2xNc,
              lT2xNc - lNone);
  const double p1xNd = test::psnr(*smaa1xNoDiagonals, reference);
  const double pT2xNd = test::psnr(*t2xNoDiagonals, reference);
  // The 45 degree edge of the diagonal triangle (screen x + y = 185.3 from (69, 116) to
  // (116, 69)): pixels within 2 px of it, 6 px from its ends.
  auto diagonalBand = [](const image::Image& image) {
    image::Image out(48 * 5, 1, image.channels());
    int n = 0;
    for (int x = 75; x < 111; ++x) {
      for (int y = 183 - x; y <= 188 - x && n < out.width(); ++y, ++n) {
        for (int c = 0; c < image.channels(); ++c) out.at(n, 0, c) = image.at(x, y, c);
      }
    }
    return out;
  };
  const double dNone = test::psnr(diagonalBand(*none), diagonalBand(reference));
  const double d1x = test::psnr(diagonalBand(*smaa1x), diagonalBand(reference));
  const double dT2x = test::psnr(diagonalBand(*t2x), diagonalBand(reference));
  const double d1xNd = test::psnr(diagonalBand(*smaa1xNoDiagonals), diagonalBand(reference));
  const double dT2xNd = test::psnr(diagonalBand(*t2xNoDiagonals), diagonalBand(reference));
  std::printf("  without diagonal patterns (corner detection on):\n");
  std::printf("  SMAA 1x   %6.2f (%+.2f)    %6.2f (%+.2f)\n", p1xNd, p1xNd - pNone,
              test::psnr(crop(*smaa1xNoDiagonals), crop(reference)),
              test::psnr(crop(*smaa1xNoDiagonals), crop(reference)) - lNone);
  std::printf("  SMAA T2x  %6.2f (%+.2f)    %6.2f (%+.2f)\n", pT2xNd, pT2xNd - pNone,
              test::psnr(crop(*t2xNoDiagonals), crop(reference)),
              test::psnr(crop(*t2xNoDiagonals), crop(reference)) - lNone);
  std::printf("  45-degree edge band: none %.2f, 1x %.2f (no diagonals %.2f), T2x %.2f (no "
              "diagonals %.2f)\n", dNone, d1x, d1xNd, dT2x, dT2xNd);
  int edgePixels = 0;
  for (int y = 0; y < edges->height(); ++y) {
    for (int x = 0; x < edges->width(); ++x) edgePixels += edges->at(x, y, 0) + edges->at(x, y, 1) > 0.0f;
  }
  EXPECT_GT(edgePixels, 300);  // the edges were found
  EXPECT_GE(p1x, pNone + 3.0);
  EXPECT_GE(pT2x, pNone + 3.0);
  EXPECT_GT(lT2x, l1x);  // subpixel features: the second sample
  // T2x with its defaults beats 1x with the same settings and 1x at its best (without corner
  // detection, which rounds less of the L shapes' blending away at this scene's corners).
  EXPECT_GT(pT2x, p1x);
  EXPECT_GT(pT2x, p1xNc);
  // SMAA's diagonal patterns (on by default) gain on this scene's sloped edges, 1x and T2x; the
  // exact 45 degree edge is unchanged (docs/post.md).
  EXPECT_GT(p1x, p1xNd);
  EXPECT_GT(pT2x, pT2xNd);
  EXPECT_NEAR(d1x, d1xNd, 0.05);
  // Docs image: none | SMAA 1x | SMAA T2x | 16x16 reference, thin lines and edges, 4x.
  (void)image::saveImage(::ira::test::outputDir("post") / "post_aa_crops.png",
                         test::cropStrip({&*none, &*smaa1x, &*t2x, &reference}, 40, 50, 48, 50, 4));
}

}  // namespace
}  // namespace ira::render
