#pragma once
// Smooth vertex normals.
//
// Based on: G. Thürmer and C. A. Wüthrich, "Computing Vertex Normals from Polygonal Facets",
// Journal of Graphics Tools 3(1), 1998: each face contributes its unit normal weighted by the
// interior angle at the vertex, which makes the result independent of how faces are split.

#include <vector>

#include "ira/core/math.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

// Angle-weighted unit normals, #V (one per position), oriented like the faces' winding
// (counter-clockwise = front, right-handed). Polygon faces use their Newell normal and the
// interior angle of the polygon at each corner, so a quad and its two triangles give the same
// result. Degenerate input is tolerated: faces of zero area and corners with a zero-length edge
// contribute nothing; a vertex whose contributions are zero or cancel gets the normal of its
// largest incident face, and an isolated vertex (or one with only degenerate faces) gets +Z.
// UVs play no part, so positions shared across a UV seam get one normal.
// Contract: mesh.validate() passes.
std::vector<Vec3f> vertexNormals(const Mesh& mesh);

// Replaces mesh.normals with vertexNormals(mesh) and sets cornerNormal = cornerPosition, i.e.
// per-corner normals that are smooth everywhere, across UV seams included (same position, same
// normal). Existing normals and hard edges are discarded.
void assignVertexNormals(Mesh& mesh);

}  // namespace ira::mesh
