#pragma once
// Triangles from polygon meshes, in two forms:
//  - triangulate(): a Mesh whose faces are all triangles, keeping the source's position, uv and
//    normal indices per corner and its materials (UV seams and hard edges stay exactly as they
//    were);
//  - toIndexedTriangles(): the flat "render" form that glTF, GPUs and meshoptimizer consume, with
//    one vertex per unique (position, uv, normal) index tuple, i.e. vertices split along UV seams
//    and hard edges.
//
// Face splitting: a triangle is kept; a quad is split along its shorter diagonal (ties: 0-2); an
// n-gon is ear-clipped in the plane of its Newell normal (a fan where the polygon is degenerate).
// A face with n corners always yields n - 2 triangles in the face's winding order.

#include <cstdint>
#include <vector>

#include "ira/core/math.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

// Returns a triangle-only copy of mesh: positions, uvs, normals, materials and materialLibrary
// unchanged; each face replaced by its triangles with the same per-corner indices.
// sourceFace, when given, receives #T entries: the index of the input face of each triangle.
// Contract: mesh.validate() passes (not re-checked; out-of-range indices are undefined).
Mesh triangulate(const Mesh& mesh, std::vector<std::uint32_t>* sourceFace = nullptr);

// Triangles over vertices that carry all their attributes (#W vertices, #T triangles).
struct IndexedTriangles {
  std::vector<Vec3f> positions;             // #W, centimetres
  std::vector<Vec2f> uvs;                   // #W when the source has UVs, else empty (v up, OBJ)
  std::vector<Vec3f> normals;               // #W when the source has normals, else empty
  std::vector<std::uint32_t> indices;       // 3 * #T, into the #W vertices, source winding
  std::vector<std::uint32_t> sourceVertex;  // #W: index into the source mesh's positions
  std::vector<std::uint32_t> sourceUv;      // #W: source uv index, kNoIndex where none
  std::vector<std::uint32_t> sourceNormal;  // #W: source normal index, kNoIndex where none
  std::vector<std::uint32_t> triangleFace;  // #T: source face of each triangle
  std::vector<std::uint32_t> cornerVertex;  // #C of the source: the output vertex of each corner

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Builds the render form of mesh. Vertices are numbered in order of first use by the corners
// (so an OBJ-ordered mesh gives a cache-friendly order). A corner whose uv (normal) index is
// kNoIndex gets uv (0, 0) (normal (0, 0, 0)) and its own tuple with kNoIndex; uvs / normals are
// empty when the mesh has none at all.
// Contract: mesh.validate() passes.
IndexedTriangles toIndexedTriangles(const Mesh& mesh);

}  // namespace ira::mesh
