#include "ira/capture/capture_camera.h"

#include <gtest/gtest.h>

namespace ira::capture {
namespace {

render::Camera testCamera() {
  render::Camera cam;
  cam.position = Vec3f(12.0f, 5.0f, 60.0f);
  cam.target = Vec3f(0.5f, 1.0f, 2.0f);
  cam.verticalFovDegrees = 24.0f;
  return cam;
}

TEST(CaptureCamera, MatchesTheRendererProjection) {
  const render::Camera cam = testCamera();
  const int w = 320, h = 180;
  const CaptureCamera cv = cameraFromRender(cam, w, h);
  EXPECT_NEAR(cv.fx, 0.5 * h / std::tan(12.0 * kPi / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(cv.cx, 159.5);
  EXPECT_DOUBLE_EQ(cv.cy, 89.5);
  EXPECT_NEAR((cv.R * cv.R.transpose() - Mat3d::Identity()).norm(), 0.0, 1e-6);
  EXPECT_NEAR(cv.R.determinant(), 1.0, 1e-6);
  EXPECT_NEAR((cv.centre() - cam.position.cast<double>()).norm(), 0.0, 1e-4);
  const Mat4f viewProj = cam.projectionMatrix(float(w) / h) * cam.viewMatrix();
  for (const Vec3f& p : {Vec3f(0, 0, 0), Vec3f(3, -4, 5), Vec3f(-6, 2, -1)}) {
    const Vec4f clip = viewProj * p.homogeneous();
    // Vulkan: ndc y down, pixel centres at +0.5 in Ira sampling coordinates.
    const float px = (clip.x() / clip.w() + 1.0f) * 0.5f * w;
    const float py = (clip.y() / clip.w() + 1.0f) * 0.5f * h;
    const Vec2d uv = cv.project(p.cast<double>());
    EXPECT_NEAR(uv.x() + 0.5, px, 2e-3);
    EXPECT_NEAR(uv.y() + 0.5, py, 2e-3);
  }
  // The target projects to the principal point; a point above it (world +y) to a smaller v.
  const Vec2d centre = cv.project(cam.target.cast<double>());
  EXPECT_NEAR(centre.x(), cv.cx, 1e-4);
  EXPECT_NEAR(centre.y(), cv.cy, 1e-4);
  EXPECT_LT(cv.project((cam.target + Vec3f(0, 2, 0)).cast<double>()).y(), cv.cy);
}

TEST(CaptureCamera, DistortionAndBehindTheCamera) {
  CaptureCamera cv = cameraFromRender(testCamera(), 64, 64);
  const Vec3d p = cv.R.transpose() * (Vec3d(2.0, 1.0, 10.0) - cv.t);  // camera point (0.2, 0.1)
  const Vec2d ideal = cv.project(p);
  cv.distortion = {0.1, 0.0, 0.0, 0.0, 0.0};
  const Vec2d distorted = cv.project(p);
  const double r2 = 0.2 * 0.2 + 0.1 * 0.1;
  EXPECT_NEAR(distorted.x() - cv.cx, (ideal.x() - cv.cx) * (1 + 0.1 * r2), 1e-5);
  EXPECT_TRUE(std::isnan(cv.project(cv.R.transpose() * (Vec3d(0, 0, -1) - cv.t)).x()));
}

TEST(CaptureCamera, PixelRayInvertsTheDistortedProjection) {
  CaptureCamera cv = cameraFromRender(testCamera(), 320, 180);
  cv.distortion = {-0.12, 0.03, 0.001, -0.0015, 0.0};
  for (const Vec3d& p : {Vec3d(0, 0, 0), Vec3d(3, -4, 5), Vec3d(-6, 2, -1)}) {
    const Vec2d uv = cv.project(p);
    const Vec3d ray = cv.pixelRay(uv.x(), uv.y());
    EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
    const Vec3d expected = (p - cv.centre()).normalized();
    EXPECT_LT((ray - expected).norm(), 1e-6) << p.transpose();
  }
}

TEST(CaptureCamera, ScalingKeepsPixelAreaGeometry) {
  const CaptureCamera full = cameraFromRender(testCamera(), 320, 180);
  const CaptureCamera quarter = scaleCamera(full, 80, 45);
  const Vec3d p(3, -2, 4);
  const Vec2d a = full.project(p), b = quarter.project(p);
  // Ira sampling positions scale exactly by 1/4.
  EXPECT_NEAR((b.x() + 0.5) * 4.0, a.x() + 0.5, 1e-9);
  EXPECT_NEAR((b.y() + 0.5) * 4.0, a.y() + 0.5, 1e-9);
}

}  // namespace
}  // namespace ira::capture
