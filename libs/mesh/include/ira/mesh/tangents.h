#pragma once
// Per-corner tangent frames for normal mapping, in glTF's TANGENT convention.
//
// Convention (exactly): the function takes the Mesh's UVs as stored, i.e. OBJ convention, origin
// bottom-left, v up. The tangent xyz points along +u (dP/du) and the bitangent
//   B = cross(N, T.xyz) * T.w
// points along +v of those OBJ UVs (dP/dv), which is "up" in the texture image. This is what
// glTF 2.0 expects for TANGENT together with TEXCOORD_0 = (u, 1 - v): glTF flips the texture
// coordinate but its normal textures keep +Y = up in the image, the same MikkTSpace-style frame
// that Blender and most bakers write. writeGltf() passes these tangents unchanged while it flips v.
// Do not flip v before calling.
//
// Method: per triangle (faces split as triangulate() does) the UV derivatives dP/du, dP/dv are
// solved from the edge vectors (E. Lengyel, "Computing Tangent Space Basis Vectors for an
// Arbitrary Mesh", 2001), accumulated over all corners that share the same (position, uv) index
// pair — so tangents are continuous inside a UV chart and split along UV seams — then
// Gram-Schmidt orthogonalised against each corner's normal; w = sign(dot(cross(N, T), dP/dv)).

#include <vector>

#include "ira/core/math.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

// Returns #C tangents (xyz unit, orthogonal to the corner's normal; w = +1 or -1).
// Normals: the mesh's per-corner normals where every corner has one, else vertexNormals(mesh).
// Corners without a uv, or whose accumulated dP/du is zero or parallel to the normal (degenerate
// UVs), get the projection of dP/dv rotated by 90 degrees when available, else an arbitrary unit
// vector orthogonal to the normal, with w = +1.
// Contract: mesh.validate() passes.
std::vector<Vec4f> cornerTangents(const Mesh& mesh);

}  // namespace ira::mesh
