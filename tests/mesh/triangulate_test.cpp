#include "ira/mesh/triangulate.h"

#include <gtest/gtest.h>

#include <set>

#include "geometry_fixtures.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

double signedArea(const Mesh& m, std::size_t f, const Vec3f& axis) {
  const Vec3f a = m.positions[m.cornerPosition[m.corner(f, 0)]];
  const Vec3f b = m.positions[m.cornerPosition[m.corner(f, 1)]];
  const Vec3f c = m.positions[m.cornerPosition[m.corner(f, 2)]];
  return 0.5 * static_cast<double>((b - a).cross(c - a).dot(axis));
}

TEST(Triangulate, TriangleIsKeptAndQuadSplitsAlongShorterDiagonal) {
  Mesh m;
  // A kite whose 1-3 diagonal (length 1) is much shorter than 0-2 (length 4).
  m.positions = {{0, 0, 0}, {2, -0.5f, 0}, {4, 0, 0}, {2, 0.5f, 0}, {5, 0, 0}};
  m.addFace({0, 1, 2, 3});
  m.addFace({2, 4, 3});
  std::vector<std::uint32_t> source;
  const Mesh t = triangulate(m, &source);
  ASSERT_EQ(t.faceCount(), 3u);
  EXPECT_EQ(t.countFacesOfSize(3), 3u);
  EXPECT_EQ(source, (std::vector<std::uint32_t>{0, 0, 1}));
  for (std::size_t f = 0; f < 2; ++f) {
    std::set<std::uint32_t> used(t.cornerPosition.begin() + 3 * f, t.cornerPosition.begin() + 3 * f + 3);
    EXPECT_TRUE(used.count(1) && used.count(3)) << "triangle " << f << " must contain the short diagonal 1-3";
    EXPECT_GT(signedArea(t, f, Vec3f::UnitZ()), 0.0) << "winding kept";
  }
  EXPECT_EQ(std::vector<std::uint32_t>(t.cornerPosition.begin() + 6, t.cornerPosition.end()),
            (std::vector<std::uint32_t>{2, 4, 3}));
}

TEST(Triangulate, ConcavePolygonIsEarClippedInItsTiltedPlane) {
  // An L-shaped hexagon of area 3, rotated out of the xy plane.
  const std::vector<Vec2f> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Mat3f rotation = Eigen::AngleAxisf(0.7f, Vec3f(1, 2, 3).normalized()).toRotationMatrix();
  Mesh m;
  for (const Vec2f& p : l) m.positions.push_back(rotation * Vec3f(p.x(), p.y(), 0.0f) + Vec3f(5, -3, 2));
  for (std::uint32_t i = 0; i < 6; ++i) m.uvs.push_back(l[i] / 2.0f);
  m.materials = {"skin"};
  m.addFace({0, 1, 2, 3, 4, 5}, {0, 1, 2, 3, 4, 5}, {}, 0);
  std::vector<std::uint32_t> source;
  const Mesh t = triangulate(m, &source);
  ASSERT_EQ(t.faceCount(), 4u);
  const Vec3f axis = rotation * Vec3f::UnitZ();
  double area = 0.0;
  for (std::size_t f = 0; f < t.faceCount(); ++f) {
    const double a = signedArea(t, f, axis);
    EXPECT_GT(a, 1e-6) << "every ear is a proper CCW triangle inside the polygon";
    area += a;
    EXPECT_EQ(t.faceMaterial[f], 0u);
    for (std::uint32_t k = 0; k < 3; ++k) EXPECT_EQ(t.cornerUv[t.corner(f, k)], t.cornerPosition[t.corner(f, k)]);
  }
  EXPECT_NEAR(area, 3.0, 1e-5);
  EXPECT_EQ(t.materials, m.materials);
  EXPECT_TRUE(t.validate().ok());
}

TEST(Triangulate, KeepsPerCornerIndicesOfQuads) {
  const Mesh m = cube(true, true);
  const Mesh t = triangulate(m);
  ASSERT_EQ(t.faceCount(), 12u);
  ASSERT_TRUE(t.validate().ok());
  for (std::size_t f = 0; f < t.faceCount(); ++f) {
    const std::uint32_t source = static_cast<std::uint32_t>(f / 2);
    EXPECT_EQ(t.faceMaterial[f], source % 2);
    for (std::uint32_t k = 0; k < 3; ++k) {
      // uv index u belongs to face u / 4 and corner position of that face corner.
      const std::uint32_t uv = t.cornerUv[t.corner(f, k)];
      EXPECT_EQ(uv / 4, source);
      EXPECT_EQ(m.cornerPosition[uv], t.cornerPosition[t.corner(f, k)]);
    }
  }
}

TEST(IndexedTriangles, SplitsVerticesAlongUvSeamsOnly) {
  const IndexedTriangles cubeRender = toIndexedTriangles(cube(true));
  EXPECT_EQ(cubeRender.vertexCount(), 24u) << "every cube corner is on a seam";
  EXPECT_EQ(cubeRender.triangleCount(), 12u);
  const Mesh g = grid(4, 3);
  const IndexedTriangles gridRender = toIndexedTriangles(g);
  EXPECT_EQ(gridRender.vertexCount(), g.vertexCount()) << "no seams, no splits";
  EXPECT_EQ(gridRender.triangleCount(), 24u);

  const Mesh s = sphere(12, 6);
  const IndexedTriangles r = toIndexedTriangles(s);
  // The u = 0/1 seam duplicates the 5 inner ring vertices; each pole has one copy per slice.
  EXPECT_EQ(r.vertexCount(), s.vertexCount() + 5 + 2 * 11);
  ASSERT_EQ(r.sourceVertex.size(), r.vertexCount());
  ASSERT_EQ(r.uvs.size(), r.vertexCount());
  EXPECT_TRUE(r.normals.empty());
  for (std::size_t w = 0; w < r.vertexCount(); ++w) {
    EXPECT_EQ(r.positions[w], s.positions[r.sourceVertex[w]]);
    EXPECT_EQ(r.uvs[w], s.uvs[r.sourceUv[w]]);
  }
  for (std::size_t c = 0; c < s.cornerCount(); ++c) {
    EXPECT_EQ(r.sourceVertex[r.cornerVertex[c]], s.cornerPosition[c]);
    EXPECT_EQ(r.sourceUv[r.cornerVertex[c]], s.cornerUv[c]);
  }
  for (std::size_t t = 0; t < r.triangleCount(); ++t) {
    const std::uint32_t f = r.triangleFace[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = r.sourceVertex[r.indices[3 * t + k]];
      bool inFace = false;
      for (std::uint32_t c = s.faceStart[f]; c < s.faceStart[f + 1]; ++c) inFace |= s.cornerPosition[c] == v;
      EXPECT_TRUE(inFace);
    }
  }
}

}  // namespace
}  // namespace ira::mesh
