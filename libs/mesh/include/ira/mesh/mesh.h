#pragma once
// A polygon mesh as artists and scanners produce it: triangles and quads (any n-gon allowed),
// positions, per-corner UVs and normals with their own indices so UV seams and hard edges are kept
// exactly as in the OBJ they came from, and per-face material groups.
//
// Layout (F faces, C corners = sum of face sizes):
//   face f uses corners [faceStart[f], faceStart[f+1]); faceStart has F+1 entries, faceStart[0]=0.
//   cornerPosition[c] indexes positions; cornerUv[c] indexes uvs and cornerNormal[c] normals, or
//   holds kNoIndex where that corner has none. cornerUv / cornerNormal are empty when no face has
//   UVs / normals.
// Units: centimetres for positions (ICT-FaceKit), UVs in [0,1] with v up (OBJ convention).

#include <cstdint>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"

namespace ira::mesh {

inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

struct Mesh {
  std::vector<Vec3f> positions;              // #V
  std::vector<Vec2f> uvs;                    // #T
  std::vector<Vec3f> normals;                // #N, unit length when present
  std::vector<std::uint32_t> faceStart{0};   // #F + 1
  std::vector<std::uint32_t> cornerPosition; // #C
  std::vector<std::uint32_t> cornerUv;       // #C or empty
  std::vector<std::uint32_t> cornerNormal;   // #C or empty
  std::vector<std::uint32_t> faceMaterial;   // #F or empty; index into materials
  std::vector<std::string> materials;        // material names in first-use order (OBJ usemtl)
  std::string materialLibrary;               // OBJ mtllib file name, may be empty

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t faceCount() const { return faceStart.size() - 1; }
  std::size_t cornerCount() const { return cornerPosition.size(); }
  std::uint32_t faceSize(std::size_t f) const { return faceStart[f + 1] - faceStart[f]; }
  std::uint32_t corner(std::size_t f, std::uint32_t k) const { return faceStart[f] + k; }
  bool hasUvs() const { return !cornerUv.empty(); }
  bool hasNormals() const { return !cornerNormal.empty(); }

  // Appends a face; uv / normal index lists may be empty (then kNoIndex is stored when the mesh
  // already has that attribute). Contract: sizes of non-empty lists equal positionIndices.size().
  void addFace(const std::vector<std::uint32_t>& positionIndices,
               const std::vector<std::uint32_t>& uvIndices = {},
               const std::vector<std::uint32_t>& normalIndices = {},
               std::uint32_t material = kNoIndex);

  // Number of faces with exactly n corners.
  std::size_t countFacesOfSize(std::uint32_t n) const;

  // Axis-aligned bounds of the positions (empty box when there are none).
  AlignedBox3f bounds() const;

  // Checks every invariant above (index ranges, array sizes, finite coordinates). The error names
  // the first offending face or array.
  Status validate() const;
};

}  // namespace ira::mesh
