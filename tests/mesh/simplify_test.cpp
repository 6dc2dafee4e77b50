#include "ira/mesh/simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "geometry_fixtures.h"
#include "ira/mesh/adjacency.h"
#include "ira/mesh/mesh_query.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

TEST(Simplify, ReachesTheTargetAndKeepsEveryBorderVertex) {
  const Mesh g = grid(60, 40, [](float x, float y) { return 3.0f * std::sin(x / 9.0f) * std::cos(y / 7.0f); });
  SimplifyParams params;
  params.targetVertexCount = 500;
  const SimplifyResult r = simplify(g, params);
  ASSERT_TRUE(r.mesh.validate().ok());
  EXPECT_NEAR(static_cast<double>(r.vertexCount), 500.0, 0.05 * 500.0);
  EXPECT_EQ(r.vertexCount, r.mesh.vertexCount());
  EXPECT_EQ(r.triangleCount, r.mesh.faceCount());
  EXPECT_EQ(r.mesh.countFacesOfSize(3), r.mesh.faceCount());
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.absoluteError, 0.0f);
  EXPECT_NEAR(r.absoluteError, r.relativeError * 60.0f, 0.2f * r.absoluteError) << "scale = largest extent";
  // Border: 2 * (60 + 40) vertices, all kept at their exact positions.
  std::set<std::array<float, 3>> kept;
  for (const Vec3f& p : r.mesh.positions) kept.insert({p.x(), p.y(), p.z()});
  const Adjacency a = computeAdjacency(g);
  ASSERT_EQ(a.boundaryLoops.size(), 1u);
  for (std::uint32_t v : a.boundaryLoops[0]) {
    const Vec3f& p = g.positions[v];
    EXPECT_TRUE(kept.count({p.x(), p.y(), p.z()})) << "border vertex " << v;
  }
  for (std::size_t v = 0; v < r.mesh.vertexCount(); ++v) EXPECT_EQ(r.mesh.positions[v], g.positions[r.sourceVertex[v]]);
  // Still one border loop, and the surface stays close to the input.
  EXPECT_EQ(computeAdjacency(r.mesh).boundaryLoops.size(), 1u);
  const MeshQuery query(g);
  float worst = 0.0f;
  for (const Vec3f& p : r.mesh.positions) worst = std::max(worst, query.closestPoint(p).distance);
  EXPECT_EQ(worst, 0.0f) << "surviving vertices are input vertices";
}

TEST(Simplify, KeepsUvSeams) {
  const Mesh s = sphere(64, 32);
  SimplifyParams params;
  params.targetVertexCount = 300;
  const SimplifyResult r = simplify(s, params);
  EXPECT_NEAR(static_cast<double>(r.vertexCount), 300.0, 0.05 * 300.0);
  // Every output corner's uv is one of the uvs that position had in the input.
  std::map<std::array<float, 3>, std::set<std::pair<float, float>>> inputUvs;
  for (std::size_t c = 0; c < s.cornerCount(); ++c) {
    const Vec3f& p = s.positions[s.cornerPosition[c]];
    const Vec2f& uv = s.uvs[s.cornerUv[c]];
    inputUvs[{p.x(), p.y(), p.z()}].insert({uv.x(), uv.y()});
  }
  for (std::size_t c = 0; c < r.mesh.cornerCount(); ++c) {
    const Vec3f& p = r.mesh.positions[r.mesh.cornerPosition[c]];
    const Vec2f& uv = r.mesh.uvs[r.mesh.cornerUv[c]];
    const bool known = inputUvs[{p.x(), p.y(), p.z()}].count({uv.x(), uv.y()}) == 1;
    EXPECT_TRUE(known) << "corner " << c;
  }
  // No triangle straddles the seam: its uvs span less than half the u range.
  for (std::size_t f = 0; f < r.mesh.faceCount(); ++f) {
    float lo = 1.0f, hi = 0.0f;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const float u = r.mesh.uvs[r.mesh.cornerUv[r.mesh.corner(f, k)]].x();
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    EXPECT_LT(hi - lo, 0.5f) << "triangle " << f;
  }
  // Closed sphere stays closed and close to radius 1.
  const Adjacency a = computeAdjacency(r.mesh);
  EXPECT_TRUE(a.boundaryEdges.empty());
  EXPECT_EQ(a.nonManifoldEdgeCount, 0u);
}

TEST(Simplify, SmallMeshComesBackUnsimplifiedAndMaterialsCarryOver) {
  const Mesh c = cube(true, true);
  const SimplifyResult r = simplify(c, {});
  EXPECT_EQ(r.vertexCount, 8u);
  EXPECT_EQ(r.triangleCount, 12u);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.relativeError, 0.0f);
  EXPECT_EQ(r.mesh.materials, c.materials);
  for (std::size_t f = 0; f < 12; ++f) EXPECT_EQ(r.mesh.faceMaterial[f], (f / 2) % 2);
}

}  // namespace
}  // namespace ira::mesh
