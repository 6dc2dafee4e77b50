#pragma once
// Rasterisation of a mesh's UV layout: for every texel of a texture, the triangle of the layout
// that covers it and the barycentric coordinates of the texel centre. This is how per-vertex data
// (positions, normals, region weights, stress) becomes texture maps in the mesh's UV space, and how
// synthetic scans are written.
//
// Texel convention: texel (x, y), row 0 at the top, has its centre at
// uv = ((x + 0.5) / width, 1 - (y + 0.5) / height), because OBJ UVs have v up and images row 0 at
// the top (the same convention as ira::image sampling with y = (1 - v) * height).

#include <array>
#include <cstdint>
#include <vector>

#include "ira/mesh/mesh.h"

namespace ira::mesh {

struct UvRasterParams {
  // Faces [faceBegin, faceEnd) are rasterised (default: all). Faces without UVs are skipped.
  std::size_t faceBegin = 0;
  std::size_t faceEnd = static_cast<std::size_t>(-1);
  // Texels within this many texels of a covered texel (and not covered themselves) get the
  // nearest covered texel's triangle with barycentrics extrapolated to their own centre: a
  // gutter so that filtering and mip-mapping do not bleed background into the islands.
  int padding = 2;
};

struct UvRaster {
  int width = 0;
  int height = 0;
  // Per texel (row-major, #width*#height): source face or -1 when neither covered nor in the
  // gutter; the three corners (indices into the mesh's corner arrays) of the covering triangle;
  // barycentric coordinates of the texel centre in it (sum 1; may be outside [0,1] in the gutter).
  std::vector<std::int32_t> face;
  std::vector<std::array<std::uint32_t, 3>> corners;
  std::vector<Vec3f> barycentric;
  // 1 for texels inside a triangle, 2 for gutter texels, 0 otherwise.
  std::vector<std::uint8_t> coverage;

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  bool covered(int x, int y) const { return coverage[index(x, y)] == 1; }

  // Interpolates a per-position attribute (#V values) at texel (x, y). Precondition: face >= 0.
  template <class T>
  T interpolateVertexAttribute(const Mesh& mesh, const std::vector<T>& perVertex, int x, int y) const {
    const std::size_t i = index(x, y);
    const auto& c = corners[i];
    const Vec3f& b = barycentric[i];
    return perVertex[mesh.cornerPosition[c[0]]] * b[0] + perVertex[mesh.cornerPosition[c[1]]] * b[1] +
           perVertex[mesh.cornerPosition[c[2]]] * b[2];
  }
};

// Rasterises the UV layout at width x height texels (n-gons as fans from their first corner).
// Where UV triangles overlap, the later face wins. Contract: width, height >= 1.
UvRaster rasterizeUvLayout(const Mesh& mesh, int width, int height, const UvRasterParams& params = {});

}  // namespace ira::mesh
