#include "ira/capture/head_region.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::capture {
namespace {

// Ideal pinhole at the origin looking down +z: pixel (u, v) = (cx + fx x / z, cy + fy y / z).
CaptureCamera pinhole() {
  CaptureCamera c;
  c.name = "cam0";
  c.width = 640, c.height = 360;
  c.fx = c.fy = 1000.0;
  c.cx = 319.5, c.cy = 179.5;
  return c;
}

TEST(HeadRegion, BoxOfTheProjectionGrownByTheMargin) {
  const CaptureCamera camera = pinhole();
  // A 10 x 8 cm square at 100 cm, posed by a shift of (1, -2, 0) cm: it projects to
  // u in [319.5 + 10 * (-5 + 1), 319.5 + 10 * (5 + 1)] = [279.5, 379.5], v in [119.5, 199.5].
  const std::vector<Vec3d> points = {{-5, -4, 0}, {5, -4, 0}, {5, 4, 0}, {-5, 4, 0}, {0, 0, 0}};
  const Vec3d shift(1, -2, 100);
  HeadRegionParams params;
  params.marginFraction = 0.1;  // 10 px of the 100 px side
  params.marginPixels = 5;
  const image::PixelRect r = headRegion(points, Mat3d::Identity(), shift, camera, params);
  // Grown by 15 px: u from 264.5 to 394.5, v from 104.5 to 214.5; pixel i covers [i - 0.5, i + 0.5),
  // so columns 265..395 and rows 105..215.
  EXPECT_EQ(r.x, 265);
  EXPECT_EQ(r.width, 395 - 265 + 1);
  EXPECT_EQ(r.y, 105);
  EXPECT_EQ(r.height, 215 - 105 + 1);
  // The pose's rotation is applied: a quarter turn about z swaps the box's sides.
  const Mat3d quarter = Eigen::AngleAxisd(kPi / 2, Vec3d::UnitZ()).toRotationMatrix();
  const image::PixelRect turned = headRegion(points, quarter, Vec3d(0, 0, 100), camera, params);
  EXPECT_NEAR(turned.width, 80 + 30 + 1, 1);
  EXPECT_NEAR(turned.height, 100 + 30 + 1, 1);
}

TEST(HeadRegion, ClippedToTheImageAndEmptyWhenNothingProjects) {
  const CaptureCamera camera = pinhole();
  const std::vector<Vec3d> points = {{-5, -5, 0}, {5, 5, 0}};
  // Near the left edge: clipped at column 0.
  const image::PixelRect left = headRegion(points, Mat3d::Identity(), Vec3d(-30, 0, 100), camera);
  EXPECT_EQ(left.x, 0);
  EXPECT_GT(left.width, 0);
  EXPECT_LE(left.x + left.width, camera.width);
  // Behind the camera, or entirely off the image: empty.
  EXPECT_TRUE(headRegion(points, Mat3d::Identity(), Vec3d(0, 0, -100), camera).empty());
  EXPECT_TRUE(headRegion(points, Mat3d::Identity(), Vec3d(500, 0, 100), camera).empty());
  EXPECT_TRUE(headRegion({}, Mat3d::Identity(), Vec3d(0, 0, 100), camera).empty());
}

}  // namespace
}  // namespace ira::capture
