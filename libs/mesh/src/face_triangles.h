#pragma once
// Internal: splitting one polygon face into triangles, shared by triangulate(), tangents,
// toIndexedTriangles() and MeshQuery so that every consumer sees the same triangles.

#include <array>
#include <cstdint>
#include <vector>

#include "ira/mesh/mesh.h"

namespace ira::mesh::detail {

// Three corner indices (into mesh.cornerPosition etc.) of one triangle, in the face's winding.
using CornerTriangle = std::array<std::uint32_t, 3>;

// Appends the triangles of face f to out: a triangle as is, a quad split along its shorter
// diagonal, an n-gon by ear clipping in the plane of its Newell normal (a fan when the polygon
// is degenerate). A face with n corners always yields n - 2 triangles.
void appendFaceTriangles(const Mesh& mesh, std::size_t f, std::vector<CornerTriangle>& out);

// Newell normal of face f (not normalised; length = 2 * area for planar faces).
Vec3f faceNewellNormal(const Mesh& mesh, std::size_t f);

}  // namespace ira::mesh::detail
