#include "ira/mesh/uv_raster.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "ira/core/check.h"

namespace ira::mesh {
namespace {

// Barycentric coordinates of p in triangle (a, b, c); false when the triangle is degenerate.
bool barycentricOf(const Vec2f& p, const Vec2f& a, const Vec2f& b, const Vec2f& c, Vec3f& out) {
  const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (std::abs(area) < 1e-20f) return false;
  const float w0 = ((b.x() - p.x()) * (c.y() - p.y()) - (b.y() - p.y()) * (c.x() - p.x())) / area;
  const float w1 = ((c.x() - p.x()) * (a.y() - p.y()) - (c.y() - p.y()) * (a.x() - p.x())) / area;
  out = Vec3f(w0, w1, 1.0f - w0 - w1);
  return true;
}

}  // namespace

UvRaster rasterizeUvLayout(const Mesh& mesh, int width, int height, const UvRasterParams& params) {
  IRA_CHECK(width >= 1 && height >= 1, "raster size must be positive");
  UvRaster r;
  r.width = width;
  r.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  r.face.assign(n, -1);
  r.corners.assign(n, {0, 0, 0});
  r.barycentric.assign(n, Vec3f::Zero());
  r.coverage.assign(n, 0);
  if (!mesh.hasUvs()) return r;

  // Texel space: x = u * width, y = (1 - v) * height; texel centres at integer + 0.5.
  auto toTexel = [&](std::uint32_t corner) {
    const Vec2f& uv = mesh.uvs[mesh.cornerUv[corner]];
    return Vec2f(uv.x() * width, (1.0f - uv.y()) * height);
  };
  const std::size_t faceEnd = std::min(params.faceEnd, mesh.faceCount());
  for (std::size_t f = params.faceBegin; f < faceEnd; ++f) {
    const std::uint32_t size = mesh.faceSize(f);
    bool hasUv = true;
    for (std::uint32_t k = 0; k < size; ++k) hasUv = hasUv && mesh.cornerUv[mesh.corner(f, k)] != kNoIndex;
    if (!hasUv) continue;
    for (std::uint32_t k = 1; k + 1 < size; ++k) {
      const std::array<std::uint32_t, 3> c = {mesh.corner(f, 0), mesh.corner(f, k), mesh.corner(f, k + 1)};
      const Vec2f a = toTexel(c[0]), b = toTexel(c[1]), d = toTexel(c[2]);
      const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), d.x()}))));
      const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x(), b.x(), d.x()}))));
      const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), d.y()}))));
      const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y(), b.y(), d.y()}))));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          Vec3f w;
          if (!barycentricOf(Vec2f(x + 0.5f, y + 0.5f), a, b, d, w)) continue;
          constexpr float kEdge = -1e-6f;  // texel centres exactly on a shared edge go to one side or both
          if (w[0] < kEdge || w[1] < kEdge || w[2] < kEdge) continue;
          const std::size_t i = r.index(x, y);
          r.face[i] = static_cast<std::int32_t>(f);
          r.corners[i] = c;
          r.barycentric[i] = w;
          r.coverage[i] = 1;
        }
      }
    }
  }

  // Gutter: breadth-first from covered texels, `padding` rings, extrapolating the source triangle.
  if (params.padding > 0) {
    std::vector<int> distance(n, -1);
    std::deque<std::size_t> queue;
    for (std::size_t i = 0; i < n; ++i) {
      if (r.coverage[i] == 1) {
        distance[i] = 0;
        queue.push_back(i);
      }
    }
    while (!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      if (distance[i] >= params.padding) continue;
      const int x = static_cast<int>(i % width);
      const int y = static_cast<int>(i / width);
      static constexpr int kSteps[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
      for (const auto& step : kSteps) {
        const int nx = x + step[0], ny = y + step[1];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const std::size_t j = r.index(nx, ny);
        if (distance[j] >= 0) continue;
        distance[j] = distance[i] + 1;
        const auto& c = r.corners[i];
        Vec3f w;
        if (!barycentricOf(Vec2f(nx + 0.5f, ny + 0.5f), toTexel(c[0]), toTexel(c[1]), toTexel(c[2]), w)) continue;
        r.face[j] = r.face[i];
        r.corners[j] = c;
        r.barycentric[j] = w;
        r.coverage[j] = 2;
        queue.push_back(j);
      }
    }
  }
  return r;
}

}  // namespace ira::mesh
