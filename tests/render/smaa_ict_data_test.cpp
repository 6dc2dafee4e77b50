// SMAA on the ICT-FaceKit head (issue 7): PSNR of no AA, SMAA 1x and T2x against a 16x16
// supersampled reference of the profile silhouette, and temporal stability on a slowly
// rotating head (flicker = mean absolute frame-to-frame change beyond the reference's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../face/ict_kit.h"
#include "ira/image/image_io.h"
#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "test_data.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SmaaIctTest = test::VulkanTest;
constexpr std::uint32_t kSize = 128;
constexpr int kSupersample = 16;

FrameInput profileFrame(const mesh::Mesh& head, float yawDeg) {
  FrameInput input;
  const float yaw = yawDeg * float(kPi) / 180.0f;
  input.camera = Camera::framing(head.bounds(), Vec3f(std::sin(yaw), 0.0f, std::cos(yaw)), 25.0f, 0.9f);
  input.lights = {shading::makeDirectionalLight(Vec3f(-0.5f, -0.6f, -0.8f).normalized(),
                                                Vec3f(1.0f, 0.96f, 0.9f), 6.0f)};
  input.ambient = Vec3f::Constant(0.15f);
  return input;
}

TEST_F(SmaaIctTest, HeadSilhouettePsnrAndTemporalStability) {
  const face::FaceModel& kit = face::ictKit();
  Material skin = test::diffuse({0.72f, 0.52f, 0.42f});
  const FrameInput input = profileFrame(kit.neutral, 70.0f);  // near profile: nose, lips, chin
  image::Image reference;
  {
    auto big = Renderer::create(ctx(), {kSize * kSupersample, kSize * kSupersample});
    ASSERT_TRUE(big) << big.error().message();
    ASSERT_TRUE((*big)->addMesh(kit.neutral, skin));
    ASSERT_TRUE((*big)->render(input));
    auto ldr = (*big)->readLdr();
    ASSERT_TRUE(ldr);
    reference = test::downsample(*ldr, kSupersample);
  }
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  ASSERT_TRUE((*renderer)->addMesh(kit.neutral, skin));
  auto& smaa = *dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  ASSERT_TRUE((*renderer)->render(input));
  auto none = (*renderer)->readLdr();
  (*renderer)->passes().setEnabled("smaa", true);
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1x = (*renderer)->readLdr();
  smaa.params().mode = SmaaMode::kT2x;
  for (int f = 0; f < 4; ++f) ASSERT_TRUE((*renderer)->render(input));
  auto t2x = (*renderer)->readLdr();
  ASSERT_TRUE(none && smaa1x && t2x);
  const double pNone = test::psnr(*none, reference);
  const double p1x = test::psnr(*smaa1x, reference);
  const double pT2x = test::psnr(*t2x, reference);
  std::printf("ICT head silhouette vs 16x16 supersampled, %ux%u (PSNR dB)\n", kSize, kSize);
  std::printf("  none %.2f | SMAA 1x %.2f (%+.2f) | SMAA T2x %.2f (%+.2f)\n", pNone, p1x,
              p1x - pNone, pT2x, pT2x - pNone);
  EXPECT_GE(p1x, pNone + 3.0);
  EXPECT_GT(pT2x, p1x);
  // The same without SMAA's diagonal patterns.
  smaa.params().diagonalDetection = false;
  smaa.params().mode = SmaaMode::k1x;
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1xNoDiagonals = (*renderer)->readLdr();
  smaa.params().mode = SmaaMode::kT2x;
  smaa.resetHistory();
  for (int f = 0; f < 4; ++f) ASSERT_TRUE((*renderer)->render(input));
  auto t2xNoDiagonals = (*renderer)->readLdr();
  smaa.params().diagonalDetection = true;
  ASSERT_TRUE(smaa1xNoDiagonals && t2xNoDiagonals);
  // Where the diagonal patterns act: the silhouette (pixels with background and head within
  // 1 px in the reference) and the face's interior (luma edges of the shading).
  auto regionPsnr = [&](const image::Image& a, bool silhouette) {
    double sum = 0.0;
    int n = 0;
    for (int y = 1; y < int(kSize) - 1; ++y) {
      for (int x = 1; x < int(kSize) - 1; ++x) {
        bool background = false, head = false;
        for (int j = -1; j <= 1; ++j) {
          for (int i = -1; i <= 1; ++i) {
            const float r = reference.at(x + i, y + j, 0) + reference.at(x + i, y + j, 1);
            background = background || r < 0.02f;
            head = head || r > 0.1f;
          }
        }
        if ((background && head) != silhouette) continue;
        for (int c = 0; c < 3; ++c) {
          const double d = std::clamp(double(a.at(x, y, c)), 0.0, 1.0) -
                           std::clamp(double(reference.at(x, y, c)), 0.0, 1.0);
          sum += d * d;
        }
        ++n;
      }
    }
    return 10.0 * std::log10(1.0 / std::max(sum / (3.0 * std::max(n, 1)), 1e-12));
  };
  // Predicated thresholding (off by default): the interior's shading edges need more contrast.
  smaa.params().predication = true;
  smaa.params().mode = SmaaMode::k1x;
  ASSERT_TRUE((*renderer)->render(input));
  auto smaa1xPredicated = (*renderer)->readLdr();
  smaa.params().mode = SmaaMode::kT2x;
  smaa.resetHistory();
  for (int f = 0; f < 4; ++f) ASSERT_TRUE((*renderer)->render(input));
  auto t2xPredicated = (*renderer)->readLdr();
  smaa.params().predication = false;
  ASSERT_TRUE(smaa1xPredicated && t2xPredicated);
  std::printf("  predicated thresholding: SMAA 1x %.2f (interior %.2f) | T2x %.2f (interior %.2f)\n",
              test::psnr(*smaa1xPredicated, reference), regionPsnr(*smaa1xPredicated, false),
              test::psnr(*t2xPredicated, reference), regionPsnr(*t2xPredicated, false));
  std::printf("  silhouette: 1x %.2f (no diagonals %.2f), T2x %.2f (%.2f); interior: 1x %.2f "
              "(%.2f), T2x %.2f (%.2f)\n",
              regionPsnr(*smaa1x, true), regionPsnr(*smaa1xNoDiagonals, true),
              regionPsnr(*t2x, true), regionPsnr(*t2xNoDiagonals, true),
              regionPsnr(*smaa1x, false), regionPsnr(*smaa1xNoDiagonals, false),
              regionPsnr(*t2x, false), regionPsnr(*t2xNoDiagonals, false));
  std::printf("  without diagonal patterns: SMAA 1x %.2f | SMAA T2x %.2f\n",
              test::psnr(*smaa1xNoDiagonals, reference), test::psnr(*t2xNoDiagonals, reference));
  (void)image::saveImage(::ira::test::outputDir("post") / "post_aa_ict.png",
                         test::cropStrip({&*none, &*smaa1x, &*t2x, &reference}, 24, 24, 80, 80, 3));

  // Temporal stability: the head turns 0.25 degrees per frame. Flicker = mean |I_t - (I_t-1 +
  // I_t+1) / 2|, the temporal second difference: ~0 for smooth motion, large for patterns that
  // alternate or pop from frame to frame.
  // Two measures over frames 2..11 (the first two let T2x converge):
  //  - the brief's flicker: mean |I_t(p) - I_t-1(p - v(p))|, the frame-to-frame change after
  //    motion compensation, with the previous frame read bilinearly at p - v and v the velocity
  //    target of the SMAA 1x run (unjittered; the same camera path in every run);
  //  - the temporal second difference mean |I_t - (I_t-1 + I_t+1) / 2| (no compensation): ~0
  //    for smooth motion, large for patterns that alternate or pop from frame to frame.
  struct Flicker {
    double compensated = 0.0;
    double secondDifference = 0.0;
  };
  std::vector<image::Image> velocities;
  auto flicker = [&](SmaaMode mode) {
    smaa.params().mode = mode;
    smaa.resetHistory();
    std::vector<image::Image> frames;
    const bool recordVelocity = velocities.empty();
    for (int f = 0; f < 12; ++f) {
      EXPECT_TRUE((*renderer)->render(profileFrame(kit.neutral, 70.0f + 0.25f * float(f))));
      auto ldr = (*renderer)->readLdr();
      if (!ldr) return Flicker{};
      if (recordVelocity) {
        auto velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
        if (!velocity) return Flicker{};
        velocities.push_back(*velocity);
      }
      if (f >= 2) frames.push_back(*ldr);
    }
    Flicker out;
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t t = 1; t < frames.size(); ++t) {
      const image::Image& v = velocities[t + 2];
      for (int y = 0; y < int(kSize); ++y) {
        for (int x = 0; x < int(kSize); ++x) {
          const float px = float(x) - v.at(x, y, 0), py = float(y) - v.at(x, y, 1);
          if (px < 0.0f || py < 0.0f || px > float(kSize - 1) || py > float(kSize - 1)) continue;
          const int x0 = std::min(int(px), int(kSize) - 2), y0 = std::min(int(py), int(kSize) - 2);
          const float fx = px - float(x0), fy = py - float(y0);
          for (int c = 0; c < 3; ++c) {
            const image::Image& p = frames[t - 1];
            const float previous =
                (1 - fy) * ((1 - fx) * p.at(x0, y0, c) + fx * p.at(x0 + 1, y0, c)) +
                fy * ((1 - fx) * p.at(x0, y0 + 1, c) + fx * p.at(x0 + 1, y0 + 1, c));
            sum += std::abs(frames[t].at(x, y, c) - previous);
            ++count;
          }
        }
      }
    }
    out.compensated = sum / double(std::max<std::size_t>(count, 1));
    sum = 0.0;
    for (std::size_t t = 1; t + 1 < frames.size(); ++t) {
      for (int y = 0; y < int(kSize); ++y) {
        for (int x = 0; x < int(kSize); ++x) {
          for (int c = 0; c < 3; ++c) {
            sum += std::abs(frames[t].at(x, y, c) -
                            0.5f * (frames[t - 1].at(x, y, c) + frames[t + 1].at(x, y, c)));
          }
        }
      }
    }
    out.secondDifference = sum / (double(frames.size() - 2) * kSize * kSize * 3);
    return out;
  };
  const Flicker flicker1x = flicker(SmaaMode::k1x);
  const Flicker flickerT2x = flicker(SmaaMode::kT2x);
  smaa.params().historyFilter = SmaaHistoryFilter::kBilinear;
  const Flicker flickerBilinear = flicker(SmaaMode::kT2x);
  smaa.params().historyFilter = SmaaHistoryFilter::kCatmullRom;
  smaa.params().diagonalDetection = false;
  const Flicker flicker1xNoDiagonals = flicker(SmaaMode::k1x);
  const Flicker flickerT2xNoDiagonals = flicker(SmaaMode::kT2x);
  smaa.params().diagonalDetection = true;
  smaa.params().enhancedReprojection = false;
  const Flicker flickerPlain = flicker(SmaaMode::kT2x);
  std::printf("  flicker, head turning 0.25 deg/frame (motion-compensated | second difference):\n");
  std::printf("    SMAA 1x                                   %.6f | %.6f\n",
              flicker1x.compensated, flicker1x.secondDifference);
  std::printf("    SMAA T2x (Catmull-Rom history)            %.6f | %.6f\n",
              flickerT2x.compensated, flickerT2x.secondDifference);
  std::printf("    SMAA T2x, bilinear history                %.6f | %.6f\n",
              flickerBilinear.compensated, flickerBilinear.secondDifference);
  std::printf("    SMAA T2x, without the slow-pixel weighting %.6f | %.6f\n",
              flickerPlain.compensated, flickerPlain.secondDifference);
  std::printf("    without diagonal patterns: SMAA 1x        %.6f | %.6f\n",
              flicker1xNoDiagonals.compensated, flicker1xNoDiagonals.secondDifference);
  std::printf("    without diagonal patterns: SMAA T2x       %.6f | %.6f\n",
              flickerT2xNoDiagonals.compensated, flickerT2xNoDiagonals.secondDifference);
  // The brief's measure: T2x changes less from frame to frame than 1x once the motion is
  // compensated.
  EXPECT_LT(flickerT2x.compensated, flicker1x.compensated);
  // The notes' improvement (w *= weight * velocity) removes most of T2x's extra flicker on
  // slow motion; T2x's second difference stays near 1x's (docs/post.md).
  EXPECT_LT(flickerT2x.secondDifference, 0.75 * flickerPlain.secondDifference);
  EXPECT_LT(flickerT2x.compensated, flickerPlain.compensated);
}

}  // namespace
}  // namespace ira::render
