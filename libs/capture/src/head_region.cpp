#include "ira/capture/head_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ira::capture {

image::PixelRect headRegion(const std::vector<Vec3d>& points, const Mat3d& R, const Vec3d& T,
                            const CaptureCamera& camera, const HeadRegionParams& params) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  for (const Vec3d& p : points) {
    const Vec2d uv = camera.project(R * p + T);
    if (!std::isfinite(uv.x()) || !std::isfinite(uv.y())) continue;
    x0 = std::min(x0, uv.x()), x1 = std::max(x1, uv.x());
    y0 = std::min(y0, uv.y()), y1 = std::max(y1, uv.y());
  }
  if (!(x0 <= x1 && y0 <= y1)) return {};
  const double margin = params.marginFraction * std::max(x1 - x0, y1 - y0) + params.marginPixels;
  // OpenCV pixel centres are integers: pixel i covers [i - 0.5, i + 0.5).
  const int left = std::max(0, int(std::floor(x0 - margin + 0.5)));
  const int top = std::max(0, int(std::floor(y0 - margin + 0.5)));
  const int right = std::min(camera.width, int(std::floor(x1 + margin + 0.5)) + 1);
  const int bottom = std::min(camera.height, int(std::floor(y1 + margin + 0.5)) + 1);
  if (left >= right || top >= bottom) return {};
  return {left, top, right - left, bottom - top};
}

}  // namespace ira::capture
