#include "ira/mesh/tangents.h"

#include <gtest/gtest.h>

#include "geometry_fixtures.h"
#include "ira/mesh/normals.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

Vec3f bitangent(const Vec3f& n, const Vec4f& t) { return n.cross(t.head<3>()) * t.w(); }

TEST(CornerTangents, GridFollowsPlusUAndBitangentPlusV) {
  const Mesh g = grid(3, 2);  // uv = (x / 3, y / 2), normal +z
  const std::vector<Vec4f> t = cornerTangents(g);
  ASSERT_EQ(t.size(), g.cornerCount());
  for (const Vec4f& tc : t) {
    EXPECT_NEAR((tc.head<3>() - Vec3f::UnitX()).norm(), 0.0f, 1e-6f);
    EXPECT_EQ(tc.w(), 1.0f);
    EXPECT_NEAR((bitangent(Vec3f::UnitZ(), tc) - Vec3f::UnitY()).norm(), 0.0f, 1e-6f)
        << "glTF bitangent = cross(N, T) * w follows +v of the OBJ uvs";
  }
}

TEST(CornerTangents, MirroredUvsFlipHandedness) {
  Mesh g = grid(3, 2);
  for (Vec2f& uv : g.uvs) uv.x() = 1.0f - uv.x();  // u runs along -x now
  for (const Vec4f& tc : cornerTangents(g)) {
    EXPECT_NEAR((tc.head<3>() + Vec3f::UnitX()).norm(), 0.0f, 1e-6f);
    EXPECT_EQ(tc.w(), -1.0f);
    EXPECT_NEAR((bitangent(Vec3f::UnitZ(), tc) - Vec3f::UnitY()).norm(), 0.0f, 1e-6f);
  }
}

TEST(CornerTangents, SphereFramesAreUnitOrthogonalAndFollowTheParametrisation) {
  Mesh s = sphere(48, 24);
  assignVertexNormals(s);
  const std::vector<Vec4f> t = cornerTangents(s);
  int checked = 0;
  for (std::size_t c = 0; c < s.cornerCount(); ++c) {
    const Vec3f n = s.normals[s.cornerNormal[c]];
    const Vec3f tc = t[c].head<3>();
    EXPECT_NEAR(tc.norm(), 1.0f, 1e-5f);
    EXPECT_NEAR(tc.dot(n), 0.0f, 1e-5f);
    EXPECT_TRUE(t[c].w() == 1.0f || t[c].w() == -1.0f);
    const Vec3f p = s.positions[s.cornerPosition[c]];
    if (std::abs(p.z()) > 0.9f) continue;  // near the poles the parametrisation degenerates
    const Vec3f east = Vec3f(-p.y(), p.x(), 0.0f).normalized();
    EXPECT_GT(tc.dot(east), 0.99f) << "tangent follows +u (longitude)";
    EXPECT_EQ(t[c].w(), 1.0f);
    EXPECT_GT(bitangent(n, t[c]).z(), 0.0f) << "bitangent follows +v (north)";
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(CornerTangents, SplitAcrossSeamsAndFallBackWithoutUvs) {
  // Mirror one half of a strip's uvs: the two halves share positions but not uvs, so the shared
  // column keeps one tangent per side.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  // uvs 4..7: the right half, mirrored (u = 2 - x), with its own indices on the shared column.
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0, 0}, {0, 1}, {1, 0}, {1, 1}};
  m.addFace({0, 1, 4, 3}, {0, 1, 3, 2});
  m.addFace({1, 2, 5, 4}, {6, 4, 5, 7});
  const std::vector<Vec4f> t = cornerTangents(m);
  EXPECT_NEAR((t[1].head<3>() - Vec3f::UnitX()).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((t[4].head<3>() + Vec3f::UnitX()).norm(), 0.0f, 1e-6f);
  EXPECT_EQ(t[1].w(), 1.0f);
  EXPECT_EQ(t[4].w(), -1.0f);

  Mesh noUv = cube(false);
  assignVertexNormals(noUv);
  const std::vector<Vec4f> fallback = cornerTangents(noUv);
  for (std::size_t c = 0; c < noUv.cornerCount(); ++c) {
    const Vec4f tc = fallback[c];
    EXPECT_NEAR(tc.head<3>().norm(), 1.0f, 1e-6f);
    EXPECT_NEAR(tc.head<3>().dot(noUv.normals[noUv.cornerNormal[c]]), 0.0f, 1e-6f);
    EXPECT_EQ(tc.w(), 1.0f);
  }
}

}  // namespace
}  // namespace ira::mesh
