#include "ira/mesh/tangents.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "face_triangles.h"
#include "ira/mesh/normals.h"

namespace ira::mesh {
namespace {

// A unit vector orthogonal to unit n.
Vec3f anyOrthogonal(const Vec3f& n) {
  const Vec3f helper = std::abs(n.x()) < 0.9f ? Vec3f::UnitX() : Vec3f::UnitY();
  return helper.cross(n).normalized();
}

}  // namespace

std::vector<Vec4f> cornerTangents(const Mesh& mesh) {
  const std::size_t corners = mesh.cornerCount();
  // Per-corner normals.
  bool everyCornerHasNormal = mesh.hasNormals();
  for (std::size_t c = 0; everyCornerHasNormal && c < corners; ++c) {
    everyCornerHasNormal = mesh.cornerNormal[c] != kNoIndex;
  }
  std::vector<Vec3f> smooth;
  if (!everyCornerHasNormal) smooth = vertexNormals(mesh);
  auto normalAt = [&](std::size_t c) -> Vec3f {
    return everyCornerHasNormal ? mesh.normals[mesh.cornerNormal[c]].normalized()
                                : smooth[mesh.cornerPosition[c]];
  };

  // Group corners by (position, uv).
  std::vector<std::uint32_t> group(corners);
  std::unordered_map<std::uint64_t, std::uint32_t> lookup;
  lookup.reserve(mesh.vertexCount() * 2);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint64_t uv = mesh.hasUvs() ? mesh.cornerUv[c] : kNoIndex;
    const std::uint64_t key = (static_cast<std::uint64_t>(mesh.cornerPosition[c]) << 32) | uv;
    group[c] = lookup.try_emplace(key, static_cast<std::uint32_t>(lookup.size())).first->second;
  }
  std::vector<Vec3d> du(lookup.size(), Vec3d::Zero());
  std::vector<Vec3d> dv(lookup.size(), Vec3d::Zero());

  if (mesh.hasUvs()) {
    std::vector<detail::CornerTriangle> triangles;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
      triangles.clear();
      detail::appendFaceTriangles(mesh, f, triangles);
      for (const detail::CornerTriangle& t : triangles) {
        if (mesh.cornerUv[t[0]] == kNoIndex || mesh.cornerUv[t[1]] == kNoIndex ||
            mesh.cornerUv[t[2]] == kNoIndex) {
          continue;
        }
        const Vec3d p0 = mesh.positions[mesh.cornerPosition[t[0]]].cast<double>();
        const Vec3d e1 = mesh.positions[mesh.cornerPosition[t[1]]].cast<double>() - p0;
        const Vec3d e2 = mesh.positions[mesh.cornerPosition[t[2]]].cast<double>() - p0;
        const Vec2d w0 = mesh.uvs[mesh.cornerUv[t[0]]].cast<double>();
        const Vec2d s1 = mesh.uvs[mesh.cornerUv[t[1]]].cast<double>() - w0;
        const Vec2d s2 = mesh.uvs[mesh.cornerUv[t[2]]].cast<double>() - w0;
        const double det = s1.x() * s2.y() - s2.x() * s1.y();
        if (!(std::abs(det) > 1e-20) || !std::isfinite(det)) continue;  // degenerate UVs
        // [e1 e2] = [dP/du dP/dv] * [s1 s2]  =>  solve for the derivatives.
        const Vec3d dPdu = (e1 * s2.y() - e2 * s1.y()) / det;
        const Vec3d dPdv = (e2 * s1.x() - e1 * s2.x()) / det;
        // Weight by the triangle's area so small slivers do not dominate; the derivatives are
        // already scale-consistent within a chart.
        const double area = 0.5 * e1.cross(e2).norm();
        for (std::uint32_t c : t) {
          du[group[c]] += area * dPdu;
          dv[group[c]] += area * dPdv;
        }
      }
    }
  }

  std::vector<Vec4f> tangents(corners);
  for (std::size_t c = 0; c < corners; ++c) {
    const Vec3f n = normalAt(c);
    const Vec3d nd = n.cast<double>();
    Vec3d t = du[group[c]] - nd * nd.dot(du[group[c]]);
    const Vec3d b = dv[group[c]];
    const double scale = std::max(du[group[c]].norm(), 1e-30);
    float w = 1.0f;
    Vec3f tangent;
    if (t.norm() > 1e-6 * scale) {
      tangent = t.normalized().cast<float>();
      w = nd.cross(t).dot(b) < 0.0 ? -1.0f : 1.0f;
    } else {
      const Vec3d bOrtho = b - nd * nd.dot(b);
      if (bOrtho.norm() > 1e-6 * std::max(b.norm(), 1e-30) && b.norm() > 0.0) {
        tangent = bOrtho.cross(nd).normalized().cast<float>();  // cross(N, T) = B
      } else {
        tangent = anyOrthogonal(n);
      }
    }
    tangents[c] = Vec4f(tangent.x(), tangent.y(), tangent.z(), w);
  }
  return tangents;
}

}  // namespace ira::mesh
