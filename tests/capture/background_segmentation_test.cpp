// Background soft segmentation by an affine fit of the flow in the head region (notes 690-697):
// a synthetic head (ellipse) moving rigidly over a differently moving background, with a jaw that
// moves on its own and a head estimate that overlaps the background.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ira/capture/background_segmentation.h"

namespace ira::capture {
namespace {

constexpr int kW = 96, kH = 80;

bool inHead(double x, double y, double grow = 0.0) {
  const double dx = (x - 48.0) / (22.0 + grow), dy = (y - 38.0) / (28.0 + grow);
  return dx * dx + dy * dy <= 1.0;
}
bool inJaw(double x, double y) { return inHead(x, y) && y > 56.0; }

struct Scene {
  image::Image flow{kW, kH, 2};
  image::Image mask{kW, kH, 1};
  Eigen::Matrix<double, 2, 3> head;
};

// Head: 4 degree rotation about its centre + (1.5, -0.8) px; background: (-2, 0.6) px (or the
// head's own motion when `backgroundMovesWithHead`); jaw: head motion + 2.5 px down; noise
// 0.1 px; the head estimate is the head grown by 4 px.
Scene makeScene(bool backgroundMovesWithHead) {
  Scene s;
  const double a = 4.0 * 3.14159265358979 / 180.0;
  Eigen::Matrix2d rot;
  rot << std::cos(a) - 1.0, -std::sin(a), std::sin(a), std::cos(a) - 1.0;
  const Eigen::Vector2d c(48.0, 38.0);
  s.head.leftCols<2>() = rot;
  s.head.col(2) = -rot * c + Eigen::Vector2d(1.5, -0.8);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      Eigen::Vector2d f = s.head * Eigen::Vector3d(px, py, 1.0);
      if (inJaw(px, py)) f.y() += 2.5;
      if (!inHead(px, py) && !backgroundMovesWithHead) f = Eigen::Vector2d(-2.0, 0.6);
      s.flow.at(x, y, 0) = float(f.x() + noise(rng));
      s.flow.at(x, y, 1) = float(f.y() + noise(rng));
      s.mask.at(x, y) = inHead(px, py, 4.0) ? 1.0f : 0.0f;
    }
  }
  return s;
}

TEST(BackgroundSegmentation, CutsTheMovingHeadOutOfTheBackground) {
  const Scene s = makeScene(false);
  auto seg = segmentHeadFromBackground(s.flow, s.mask);
  ASSERT_TRUE(seg) << seg.error().message();
  // The fitted motion is the head's, not a blend with the background or the jaw.
  double maxError = 0.0;
  for (double y = 15; y <= 60; y += 5) {
    for (double x = 30; x <= 66; x += 6) {
      const Eigen::Vector2d d = (seg->motion - s.head) * Eigen::Vector3d(x, y, 1.0);
      maxError = std::max(maxError, d.norm());
    }
  }
  EXPECT_LT(maxError, 0.1);
  double headSum = 0, jawSum = 0, bgSum = 0;
  int headN = 0, jawN = 0, bgN = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const float wgt = seg->weight.at(x, y);
      EXPECT_GE(wgt, 0.0f);
      EXPECT_LE(wgt, 1.0f);
      if (inJaw(px, py) && !inJaw(px, py - 8) && inHead(px, py + 8) && inHead(px - 8, py) && inHead(px + 8, py)) {
        jawSum += wgt;  // jaw pixels deep inside the estimate
        ++jawN;
      } else if (inHead(px, py) && !inJaw(px, py)) {
        headSum += wgt;
        ++headN;
      } else if (!inHead(px, py) && s.mask.at(x, y) > 0.5f) {
        bgSum += wgt;  // background inside the (too large) head estimate
        ++bgN;
      }
    }
  }
  std::printf("affine fit max error %.3f px, inliers %.2f; mean weight: head %.3f, jaw (interior) %.3f, background "
              "inside the estimate %.3f\n", maxError, seg->inlierFraction, headSum / headN, jawSum / jawN, bgSum / bgN);
  ASSERT_GT(headN, 100);
  ASSERT_GT(jawN, 10);
  ASSERT_GT(bgN, 50);
  EXPECT_GT(headSum / headN, 0.9);
  EXPECT_GT(jawSum / jawN, 0.9);  // kept by the erosion although its flow disagrees
  EXPECT_LT(bgSum / bgN, 0.05);
  EXPECT_GT(seg->inlierFraction, 0.6);
}

TEST(BackgroundSegmentation, WithoutTheInteriorBoostTheJawIsDiscarded) {
  const Scene s = makeScene(false);
  BackgroundSegmentationParams params;
  params.erosionRadius = 0;
  auto seg = segmentHeadFromBackground(s.flow, s.mask, params);
  ASSERT_TRUE(seg);
  double jaw = 0;
  int n = 0;
  for (int y = 60; y < 64; ++y) {
    for (int x = 44; x < 52; ++x) {
      jaw += seg->weight.at(x, y);
      ++n;
    }
  }
  EXPECT_LT(jaw / n, 0.05);
}

TEST(BackgroundSegmentation, StaticBackgroundAgreeingWithTheHeadKeepsEverything) {
  // "When the head is not moving against the background the segmentation is poor, but ... the
  // optical flow vectors of the face and background agree and pollution is not damaging."
  const Scene s = makeScene(true);
  auto seg = segmentHeadFromBackground(s.flow, s.mask);
  ASSERT_TRUE(seg);
  double bg = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!inHead(x + 0.5, y + 0.5) && s.mask.at(x, y) > 0.5f) {
        bg += seg->weight.at(x, y);
        ++n;
      }
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_GT(bg / n, 0.9);
}

TEST(BackgroundSegmentation, RejectsBadInput) {
  EXPECT_FALSE(segmentHeadFromBackground(image::Image(8, 8, 2), image::Image(8, 7, 1)));
  EXPECT_FALSE(segmentHeadFromBackground(image::Image(8, 8, 2), image::Image(8, 8, 1, 0.0f)));  // empty mask
}

}  // namespace
}  // namespace ira::capture
