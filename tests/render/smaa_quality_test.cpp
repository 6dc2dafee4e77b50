// Antialiasing quality against a 16x16 supersampled reference (issue 7): PSNR of no AA,
// SMAA 1x and SMAA T2x on a static converged view of thin lines, near-horizontal, diagonal and
// near-vertical edges. Prints the table (also without corner detection); asserts SMAA 1x >= no
// AA + 3 dB and T2x > 1x (same settings, and 1x's best).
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
  // Docs image: none | SMAA 1x | SMAA T2x | 16x16 reference, thin lines and edges, 4x.
  (void)image::saveImage(::ira::test::outputDir("post") / "post_aa_crops.png",
                         test::cropStrip({&*none, &*smaa1x, &*t2x, &reference}, 40, 50, 48, 50, 4));
}

}  // namespace
}  // namespace ira::render
