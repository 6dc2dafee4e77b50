#include "ira/mesh/uv_raster.h"

#include <gtest/gtest.h>

namespace ira::mesh {
namespace {

// A unit square in UV space split into two triangles, positions equal to (u, v, 0).
Mesh uvSquare(float inset = 0.0f) {
  Mesh m;
  const float lo = inset, hi = 1.0f - inset;
  m.positions = {{lo, lo, 0}, {hi, lo, 0}, {hi, hi, 0}, {lo, hi, 0}};
  m.uvs = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  m.addFace({0, 1, 2}, {0, 1, 2});
  m.addFace({0, 2, 3}, {0, 2, 3});
  return m;
}

TEST(UvRaster, FullSquareCoversEveryTexelOnce) {
  const Mesh m = uvSquare();
  const UvRaster r = rasterizeUvLayout(m, 16, 8, {.padding = 0});
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) {
      ASSERT_TRUE(r.covered(x, y)) << x << "," << y;
      const Vec3f& b = r.barycentric[r.index(x, y)];
      EXPECT_NEAR(b.sum(), 1.0f, 1e-5f);
      EXPECT_GE(b.minCoeff(), -1e-5f);
    }
  }
}

TEST(UvRaster, InterpolatedPositionsMatchTexelCentres) {
  // Positions equal UVs, so interpolating positions at a texel must give its centre's uv.
  const Mesh m = uvSquare(0.1f);
  const UvRaster r = rasterizeUvLayout(m, 32, 32, {.padding = 2});
  int covered = 0, gutter = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const std::size_t i = r.index(x, y);
      if (r.face[i] < 0) continue;
      const Vec3f p = r.interpolateVertexAttribute(m, m.positions, x, y);
      EXPECT_NEAR(p.x(), (x + 0.5f) / 32.0f, 1e-5f);
      EXPECT_NEAR(p.y(), 1.0f - (y + 0.5f) / 32.0f, 1e-5f);
      (r.coverage[i] == 1 ? covered : gutter) += 1;
    }
  }
  // The inset square spans 0.8 of each side (texels 3..28): 26^2 texels, plus a 2-texel gutter ring.
  EXPECT_NEAR(covered, 0.8 * 0.8 * 32 * 32, 40);
  EXPECT_EQ(gutter, 30 * 30 - 26 * 26);
  EXPECT_EQ(r.face[r.index(0, 0)], -1) << "corner texel is beyond the gutter";
}

TEST(UvRaster, FacesWithoutUvsAndOutsideTheRangeAreSkipped) {
  Mesh m = uvSquare();
  const UvRaster none = rasterizeUvLayout(m, 8, 8, {.faceBegin = 2, .faceEnd = 2, .padding = 0});
  for (std::int32_t f : none.face) EXPECT_EQ(f, -1);
  const UvRaster first = rasterizeUvLayout(m, 8, 8, {.faceBegin = 0, .faceEnd = 1, .padding = 0});
  // Face 0 is the lower-right triangle (u > v): texel (7, 7) is at the bottom right (v small).
  EXPECT_EQ(first.face[first.index(7, 7)], 0);
  EXPECT_EQ(first.face[first.index(0, 0)], -1);
}

}  // namespace
}  // namespace ira::mesh
