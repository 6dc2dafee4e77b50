#include "ira/mesh/normals.h"

#include <gtest/gtest.h>

#include "geometry_fixtures.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

TEST(VertexNormals, FlatGridPointsUp) {
  for (const Vec3f& n : vertexNormals(grid(5, 4))) EXPECT_NEAR((n - Vec3f::UnitZ()).norm(), 0.0f, 1e-6f);
}

TEST(VertexNormals, CubeCornersAreDiagonalAndIndependentOfTriangulation) {
  const Mesh quads = cube(false);
  const std::vector<Vec3f> n = vertexNormals(quads);
  const std::vector<Vec3f> nt = vertexNormals(triangulate(quads));
  ASSERT_EQ(n.size(), 8u);
  for (std::size_t v = 0; v < 8; ++v) {
    const Vec3f expected = quads.positions[v].normalized();  // outward diagonal
    EXPECT_NEAR((n[v] - expected).norm(), 0.0f, 1e-6f) << v;
    // Angle weighting (not area or uniform weighting) gives the same answer after splitting.
    EXPECT_NEAR((nt[v] - expected).norm(), 0.0f, 1e-6f) << v;
  }
}

TEST(VertexNormals, SphereNormalsAreRadialAndSmoothAcrossTheSeam) {
  Mesh s = sphere(32, 16, 2.0f);
  assignVertexNormals(s);
  ASSERT_TRUE(s.validate().ok());
  ASSERT_EQ(s.normals.size(), s.vertexCount());
  for (std::size_t c = 0; c < s.cornerCount(); ++c) {
    const Vec3f radial = s.positions[s.cornerPosition[c]].normalized();
    const Vec3f& normal = s.normals[s.cornerNormal[c]];
    EXPECT_NEAR(normal.norm(), 1.0f, 1e-5f);
    EXPECT_GT(normal.dot(radial), 0.995f);
    EXPECT_EQ(s.cornerNormal[c], s.cornerPosition[c]) << "same position, same normal across seams";
  }
}

TEST(VertexNormals, ReversedWindingFlips) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.addFace({0, 2, 1});
  for (const Vec3f& n : vertexNormals(m)) EXPECT_NEAR((n + Vec3f::UnitZ()).norm(), 0.0f, 1e-6f);
}

TEST(VertexNormals, DegenerateFacesAndIsolatedVerticesGiveFiniteUnitNormals) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {7, 7, 7}, {3, 3, 3}};
  m.addFace({0, 1, 2});        // proper
  m.addFace({0, 1, 3});        // collinear: zero area
  m.addFace({1, 1, 2});        // repeated vertex: a zero-length edge but a proper triangle area-wise
  m.addFace({5, 5, 5});        // a point
  const std::vector<Vec3f> n = vertexNormals(m);
  for (std::size_t v = 0; v < n.size(); ++v) {
    EXPECT_TRUE(n[v].allFinite()) << v;
    EXPECT_NEAR(n[v].norm(), 1.0f, 1e-6f) << v;
  }
  EXPECT_NEAR((n[0] - Vec3f::UnitZ()).norm(), 0.0f, 1e-6f);
  EXPECT_EQ(n[4], Vec3f::UnitZ()) << "isolated vertex falls back to +Z";
  EXPECT_EQ(n[5], Vec3f::UnitZ()) << "vertex with only a degenerate face falls back to +Z";
  EXPECT_EQ(n[3], Vec3f::UnitZ());
}

}  // namespace
}  // namespace ira::mesh
