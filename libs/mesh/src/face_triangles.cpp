#include "face_triangles.h"

#include <cmath>

namespace ira::mesh::detail {
namespace {

double cross2(const Vec2d& a, const Vec2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// True when p lies inside or on the counter-clockwise triangle (a, b, c).
bool insideTriangle(const Vec2d& p, const Vec2d& a, const Vec2d& b, const Vec2d& c) {
  return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

void earClip(const Mesh& mesh, std::size_t f, std::vector<CornerTriangle>& out) {
  const std::uint32_t first = mesh.faceStart[f];
  const std::uint32_t n = mesh.faceSize(f);
  const Vec3d normal = faceNewellNormal(mesh, f).cast<double>();
  const double length = normal.norm();
  std::vector<std::uint32_t> ring(n);
  for (std::uint32_t k = 0; k < n; ++k) ring[k] = first + k;
  if (!(length > 0.0)) {  // degenerate polygon: any split is as good as another
    for (std::uint32_t k = 1; k + 1 < n; ++k) out.push_back({first, first + k, first + k + 1});
    return;
  }
  // Orthonormal basis (ex, ey) of the best-fit plane, oriented so the polygon is CCW.
  const Vec3d z = normal / length;
  const Vec3d helper = std::abs(z.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  const Vec3d ex = helper.cross(z).normalized();
  const Vec3d ey = z.cross(ex);
  std::vector<Vec2d> p(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const Vec3d q = mesh.positions[mesh.cornerPosition[first + k]].cast<double>();
    p[k] = Vec2d(q.dot(ex), q.dot(ey));
  }
  std::vector<std::uint32_t> local(n);
  for (std::uint32_t k = 0; k < n; ++k) local[k] = k;
  while (local.size() > 3) {
    const std::size_t m = local.size();
    std::size_t ear = m;
    for (std::size_t i = 0; i < m && ear == m; ++i) {
      const std::uint32_t a = local[(i + m - 1) % m], b = local[i], c = local[(i + 1) % m];
      if (cross2(p[b] - p[a], p[c] - p[b]) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const std::uint32_t q = local[j];
        if (q == a || q == b || q == c) continue;
        if (insideTriangle(p[q], p[a], p[b], p[c])) empty = false;
      }
      if (empty) ear = i;
    }
    if (ear == m) ear = 0;  // self-intersecting or numerically flat: clip anyway
    const std::uint32_t a = local[(ear + m - 1) % m], b = local[ear], c = local[(ear + 1) % m];
    out.push_back({first + a, first + b, first + c});
    local.erase(local.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  out.push_back({first + local[0], first + local[1], first + local[2]});
}

}  // namespace

Vec3f faceNewellNormal(const Mesh& mesh, std::size_t f) {
  const std::uint32_t first = mesh.faceStart[f];
  const std::uint32_t n = mesh.faceSize(f);
  Vec3d sum = Vec3d::Zero();
  for (std::uint32_t k = 0; k < n; ++k) {
    const Vec3d a = mesh.positions[mesh.cornerPosition[first + k]].cast<double>();
    const Vec3d b = mesh.positions[mesh.cornerPosition[first + (k + 1) % n]].cast<double>();
    sum += Vec3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                 (a.x() - b.x()) * (a.y() + b.y()));
  }
  return sum.cast<float>();
}

void appendFaceTriangles(const Mesh& mesh, std::size_t f, std::vector<CornerTriangle>& out) {
  const std::uint32_t c = mesh.faceStart[f];
  const std::uint32_t n = mesh.faceSize(f);
  if (n == 3) {
    out.push_back({c, c + 1, c + 2});
  } else if (n == 4) {
    auto pos = [&](std::uint32_t k) { return mesh.positions[mesh.cornerPosition[c + k]]; };
    const float d02 = (pos(0) - pos(2)).squaredNorm();
    const float d13 = (pos(1) - pos(3)).squaredNorm();
    if (d02 <= d13) {
      out.push_back({c, c + 1, c + 2});
      out.push_back({c, c + 2, c + 3});
    } else {
      out.push_back({c + 1, c + 2, c + 3});
      out.push_back({c + 1, c + 3, c});
    }
  } else {
    earClip(mesh, f, out);
  }
}

}  // namespace ira::mesh::detail
