#include "ira/mesh/triangulate.h"

#include <unordered_map>

#include "face_triangles.h"

namespace ira::mesh {
namespace {

struct TupleHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
    std::uint64_t h = t[0];
    h = h * 0x9E3779B97F4A7C15ull ^ t[1];
    h = h * 0x9E3779B97F4A7C15ull ^ t[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

Mesh triangulate(const Mesh& mesh, std::vector<std::uint32_t>* sourceFace) {
  Mesh out;
  out.positions = mesh.positions;
  out.uvs = mesh.uvs;
  out.normals = mesh.normals;
  out.materials = mesh.materials;
  out.materialLibrary = mesh.materialLibrary;
  if (sourceFace) sourceFace->clear();
  const std::size_t corners = mesh.cornerCount() + 2 * mesh.faceCount();  // upper bound
  out.cornerPosition.reserve(corners);
  if (mesh.hasUvs()) out.cornerUv.reserve(corners);
  if (mesh.hasNormals()) out.cornerNormal.reserve(corners);
  std::vector<detail::CornerTriangle> triangles;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    triangles.clear();
    detail::appendFaceTriangles(mesh, f, triangles);
    for (const detail::CornerTriangle& t : triangles) {
      for (std::uint32_t c : t) {
        out.cornerPosition.push_back(mesh.cornerPosition[c]);
        if (mesh.hasUvs()) out.cornerUv.push_back(mesh.cornerUv[c]);
        if (mesh.hasNormals()) out.cornerNormal.push_back(mesh.cornerNormal[c]);
      }
      out.faceStart.push_back(static_cast<std::uint32_t>(out.cornerPosition.size()));
      if (!mesh.faceMaterial.empty()) out.faceMaterial.push_back(mesh.faceMaterial[f]);
      if (sourceFace) sourceFace->push_back(static_cast<std::uint32_t>(f));
    }
  }
  return out;
}

IndexedTriangles toIndexedTriangles(const Mesh& mesh) {
  IndexedTriangles out;
  const bool hasUvs = mesh.hasUvs();
  const bool hasNormals = mesh.hasNormals();
  const std::size_t corners = mesh.cornerCount();
  out.cornerVertex.resize(corners);
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, TupleHash> lookup;
  lookup.reserve(mesh.vertexCount() * 2);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::array<std::uint32_t, 3> key{mesh.cornerPosition[c], hasUvs ? mesh.cornerUv[c] : kNoIndex,
                                           hasNormals ? mesh.cornerNormal[c] : kNoIndex};
    auto [it, inserted] = lookup.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) {
      out.positions.push_back(mesh.positions[key[0]]);
      out.sourceVertex.push_back(key[0]);
      out.sourceUv.push_back(key[1]);
      out.sourceNormal.push_back(key[2]);
      if (hasUvs) out.uvs.push_back(key[1] == kNoIndex ? Vec2f::Zero() : mesh.uvs[key[1]]);
      if (hasNormals) out.normals.push_back(key[2] == kNoIndex ? Vec3f::Zero() : mesh.normals[key[2]]);
    }
    out.cornerVertex[c] = it->second;
  }
  std::vector<detail::CornerTriangle> triangles;
  out.indices.reserve(3 * (corners - 2 * mesh.faceCount()));  // n - 2 triangles per n-gon
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    triangles.clear();
    detail::appendFaceTriangles(mesh, f, triangles);
    for (const detail::CornerTriangle& t : triangles) {
      for (std::uint32_t c : t) out.indices.push_back(out.cornerVertex[c]);
      out.triangleFace.push_back(static_cast<std::uint32_t>(f));
    }
  }
  return out;
}

}  // namespace ira::mesh
