#include "ira/capture/capture_camera.h"

#include <cmath>
#include <limits>

#include "ira/core/check.h"

namespace ira::capture {

Vec3d CaptureCamera::centre() const { return -R.transpose() * t; }

Vec3d CaptureCamera::toCamera(const Vec3d& world) const { return R * world + t; }

Vec3d CaptureCamera::pixelRay(double u, double v) const {
  const double xd = (u - cx) / fx, yd = (v - cy) / fy;
  double x = xd, y = yd;
  const auto& k = distortion;
  if (k[0] != 0 || k[1] != 0 || k[2] != 0 || k[3] != 0 || k[4] != 0) {
    for (int it = 0; it < 10; ++it) {
      const double r2 = x * x + y * y;
      const double radial = 1 + k[0] * r2 + k[1] * r2 * r2 + k[4] * r2 * r2 * r2;
      const double dx = 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
      const double dy = k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
      x = (xd - dx) / radial;
      y = (yd - dy) / radial;
    }
  }
  return (R.transpose() * Vec3d(x, y, 1.0)).normalized();
}

Vec2d CaptureCamera::project(const Vec3d& world) const {
  const Vec3d c = toCamera(world);
  if (!(c.z() > 0.0)) return Vec2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double x = c.x() / c.z();
  const double y = c.y() / c.z();
  const double r2 = x * x + y * y;
  const auto& d = distortion;
  const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
  return {fx * xd + cx, fy * yd + cy};
}

CaptureCamera cameraFromRender(const render::Camera& camera, int width, int height, std::string name) {
  IRA_CHECK(width > 0 && height > 0, "cameraFromRender: image size must be positive");
  CaptureCamera out;
  out.name = std::move(name);
  out.width = width;
  out.height = height;
  const double halfFov = 0.5 * double(camera.verticalFovDegrees) * kPi / 180.0;
  out.fx = out.fy = 0.5 * height / std::tan(halfFov);
  out.cx = 0.5 * width - 0.5;
  out.cy = 0.5 * height - 0.5;
  const Mat4d view = camera.viewMatrix().cast<double>();
  const Mat3d flip = Vec3d(1.0, -1.0, -1.0).asDiagonal();
  out.R = flip * view.topLeftCorner<3, 3>();
  out.t = flip * view.topRightCorner<3, 1>();
  return out;
}

CaptureCamera scaleCamera(const CaptureCamera& camera, int newWidth, int newHeight) {
  IRA_CHECK(newWidth > 0 && newHeight > 0 && camera.width > 0 && camera.height > 0,
            "scaleCamera: sizes must be positive");
  CaptureCamera out = camera;
  const double sx = double(newWidth) / camera.width;
  const double sy = double(newHeight) / camera.height;
  out.width = newWidth;
  out.height = newHeight;
  out.fx *= sx;
  out.fy *= sy;
  out.cx = (camera.cx + 0.5) * sx - 0.5;
  out.cy = (camera.cy + 0.5) * sy - 0.5;
  return out;
}

}  // namespace ira::capture
