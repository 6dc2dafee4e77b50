#include "ira/mesh/normals.h"

#include <algorithm>
#include <cmath>

#include "face_triangles.h"

namespace ira::mesh {

std::vector<Vec3f> vertexNormals(const Mesh& mesh) {
  const std::size_t vertexCount = mesh.vertexCount();
  std::vector<Vec3d> sum(vertexCount, Vec3d::Zero());
  std::vector<Vec3d> largest(vertexCount, Vec3d::Zero());  // fallback: largest incident face
  std::vector<double> largestArea(vertexCount, 0.0);
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    const Vec3d newell = detail::faceNewellNormal(mesh, f).cast<double>();
    const double length = newell.norm();
    if (!(length > 0.0) || !std::isfinite(length)) continue;
    const Vec3d unit = newell / length;
    const std::uint32_t first = mesh.faceStart[f];
    const std::uint32_t n = mesh.faceSize(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t v = mesh.cornerPosition[first + k];
      const Vec3d p = mesh.positions[v].cast<double>();
      const Vec3d a = mesh.positions[mesh.cornerPosition[first + (k + 1) % n]].cast<double>() - p;
      const Vec3d b = mesh.positions[mesh.cornerPosition[first + (k + n - 1) % n]].cast<double>() - p;
      if (length > largestArea[v]) {
        largestArea[v] = length;
        largest[v] = unit;
      }
      // Interior angle in the face's plane: atan2 is accurate for tiny and near-flat angles; the
      // angle is measured in the face's rotational sense so that reflex corners of concave
      // polygons get their interior angle (> pi).
      const double sine = a.cross(b).dot(unit);
      const double cosine = a.dot(b);
      if (sine == 0.0 && cosine == 0.0) continue;  // zero-length edge
      double angle = std::atan2(sine, cosine);
      if (angle < 0.0) angle += 2.0 * kPi;
      sum[v] += angle * unit;
    }
  }
  std::vector<Vec3f> normals(vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const double length = sum[v].norm();
    if (length > 1e-12) {
      normals[v] = (sum[v] / length).cast<float>();
    } else if (largestArea[v] > 0.0) {
      normals[v] = largest[v].cast<float>();
    } else {
      normals[v] = Vec3f::UnitZ();
    }
  }
  return normals;
}

void assignVertexNormals(Mesh& mesh) {
  mesh.normals = vertexNormals(mesh);
  mesh.cornerNormal = mesh.cornerPosition;
}

}  // namespace ira::mesh
