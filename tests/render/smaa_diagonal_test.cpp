// SMAA's diagonal patterns on the GPU (issue 7): straight edges at 45 degrees and near 30 / 35 /
// 60 degrees, both diagonal directions, SMAA 1x with and without diagonal detection against an
// 8x8 supersampled reference (the blended image is the weights' coverage estimate: white on
// black). Prints the table; zero validation messages (fixture). Saves no AA | without | with
// diagonal patterns | reference | error x 8 without | with crops (post_smaa_diagonal_{35,60}.png).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ira/image/image_io.h"
#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "test_data.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SmaaDiagonalTest = test::VulkanTest;
constexpr std::uint32_t kSize = 64;
constexpr int kSupersample = 8;

// A half-plane whose edge runs at `degrees` from the screen's x axis (up-right for positive
// angles, down-right for negative), through a point off the pixel grid.
mesh::Mesh halfPlane(float degrees) {
  const float a = degrees * float(M_PI) / 180.0f;
  const Vec2f d(std::cos(a), std::sin(a));  // world y up = screen up
  const Vec2f n(-d.y(), d.x());
  const Vec2f c(0.37f, -0.23f);
  return test::flatPolygon({c - 100.0f * d, c + 100.0f * d, c + 100.0f * d + 100.0f * n,
                            c - 100.0f * d + 100.0f * n});
}

struct EdgeErrors {
  double withDiagonals = 0, without = 0;  // RMS luminance error over the edge pixels
  int edgePixels = 0;
  int diagonalPixels = 0;  // pixels whose weights changed with diagonal detection
  image::Image none, off, on, reference;  // no AA, SMAA 1x without / with diagonals
};

EdgeErrors measure(VulkanContext& ctx, float degrees) {
  EdgeErrors out;
  const mesh::Mesh shape = halfPlane(degrees);
  const Material white = test::diffuse({0.8f, 0.8f, 0.8f});
  image::Image reference;
  {
    auto big = Renderer::create(ctx, {kSize * kSupersample, kSize * kSupersample});
    EXPECT_TRUE(big);
    if (!big) return out;
    auto added = (*big)->addMesh(shape, white);
    EXPECT_TRUE(added) << (added ? "" : added.error().message());
    EXPECT_TRUE((*big)->render(test::headOnFrame()));
    auto ldr = (*big)->readLdr();
    EXPECT_TRUE(ldr);
    if (!ldr) return out;
    reference = test::downsample(*ldr, kSupersample);
  }
  auto renderer = Renderer::create(ctx, {kSize, kSize});
  EXPECT_TRUE(renderer);
  if (!renderer) return out;
  EXPECT_TRUE((*renderer)->addMesh(shape, white));
  EXPECT_TRUE((*renderer)->render(test::headOnFrame()));
  if (auto ldr = (*renderer)->readLdr()) out.none = *ldr;
  (*renderer)->passes().setEnabled("smaa", true);
  auto& smaa = *dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  auto run = [&](bool diagonals, image::Image& weights) {
    smaa.params().diagonalDetection = diagonals;
    EXPECT_TRUE((*renderer)->render(test::headOnFrame()));
    auto w = readbackToImage(ctx, smaa.weightsImage());
    EXPECT_TRUE(w);
    if (w) weights = *w;
    auto ldr = (*renderer)->readLdr();
    EXPECT_TRUE(ldr);
    return ldr ? *ldr : image::Image();
  };
  image::Image weightsOn, weightsOff;
  const image::Image on = run(true, weightsOn), off = run(false, weightsOff);
  if (on.width() != int(kSize) || off.width() != int(kSize)) return out;
  // Edge pixels: partly covered in the reference (1-99 % of white), or next to one; 4 px from
  // the image border.
  float full = 0.0f;
  for (int y = 0; y < int(kSize); ++y) {
    for (int x = 0; x < int(kSize); ++x) full = std::max(full, reference.at(x, y, 1));
  }
  double sumOn = 0, sumOff = 0;
  for (int y = 4; y < int(kSize) - 4; ++y) {
    for (int x = 4; x < int(kSize) - 4; ++x) {
      bool edge = false;
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) {
          const float r = reference.at(x + i, y + j, 1);
          edge = edge || (r > 0.01f * full && r < 0.99f * full);
        }
      }
      if (!edge) continue;
      ++out.edgePixels;
      const double eOn = double(on.at(x, y, 1)) - reference.at(x, y, 1);
      const double eOff = double(off.at(x, y, 1)) - reference.at(x, y, 1);
      sumOn += eOn * eOn;
      sumOff += eOff * eOff;
      bool changed = false;
      for (int c = 0; c < 4; ++c) changed = changed || weightsOn.at(x, y, c) != weightsOff.at(x, y, c);
      out.diagonalPixels += changed;
    }
  }
  out.on = on;
  out.off = off;
  out.reference = reference;
  out.withDiagonals = std::sqrt(sumOn / std::max(out.edgePixels, 1));
  out.without = std::sqrt(sumOff / std::max(out.edgePixels, 1));
  return out;
}

TEST_F(SmaaDiagonalTest, DiagonalEdgesMatchCoverageBetter) {
  std::printf("SMAA 1x edge RMS error vs %dx%d supersampled (%ux%u, green channel)\n",
              kSupersample, kSupersample, kSize, kSize);
  std::printf("  angle   edge px  changed px  without diagonals  with diagonals\n");
  for (float degrees : {45.0f, -45.0f, 30.0f, -30.0f, 35.0f, -60.0f}) {
    const EdgeErrors e = measure(ctx(), degrees);
    std::printf("  %6.1f  %7d  %10d  %17.4f  %14.4f\n", degrees, e.edgePixels, e.diagonalPixels,
                e.without, e.withDiagonals);
    EXPECT_GT(e.edgePixels, 150) << degrees;
    if (degrees == 35.0f || degrees == -60.0f) {  // docs images, 6x crops
      const std::string name = degrees > 0 ? "post_smaa_diagonal_35.png" : "post_smaa_diagonal_60.png";
      auto error = [&](const image::Image& a) {  // |a - reference| x 8
        image::Image out(a.width(), a.height(), a.channels());
        for (int y = 0; y < a.height(); ++y) {
          for (int x = 0; x < a.width(); ++x) {
            for (int c = 0; c < a.channels(); ++c) {
              out.at(x, y, c) = std::min(1.0f, 8.0f * std::abs(a.at(x, y, c) - e.reference.at(x, y, c)));
            }
          }
        }
        return out;
      };
      const image::Image errorOff = error(e.off), errorOn = error(e.on);
      (void)image::saveImage(::ira::test::outputDir("post") / name,
                             test::cropStrip({&e.none, &e.off, &e.on, &e.reference, &errorOff,
                                              &errorOn},
                                             16, 16, 32, 32, 4));
    }
    if (std::abs(degrees) == 45.0f) {
      // A 45 degree staircase: the one-pixel orthogonal Z shapes already follow the diagonal
      // base line, so the middle of the edge is unchanged; not worse.
      EXPECT_LE(e.withDiagonals, e.without + 1e-3) << degrees;
    } else {
      // Runs of one and two pixels: the diagonal line through the steps' half-way corners.
      EXPECT_GT(e.diagonalPixels, 10) << degrees;
      EXPECT_LT(e.withDiagonals, 0.85 * e.without) << degrees;
    }
  }
}

}  // namespace
}  // namespace ira::render
