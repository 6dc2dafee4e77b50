#include <gtest/gtest.h>

#include <set>

#include "data_meshes.h"
#include "ira/mesh/adjacency.h"
#include "ira/mesh/mesh_query.h"
#include "ira/mesh/simplify.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

// One-sided distances (cm) from points to a surface: max and mean.
std::pair<float, double> distances(const MeshQuery& to, const std::vector<Vec3f>& points) {
  float worst = 0.0f;
  double sum = 0.0;
  for (const ClosestPointHit& h : to.closestPoints(points)) {
    worst = std::max(worst, h.distance);
    sum += h.distance;
  }
  return {worst, sum / static_cast<double>(points.size())};
}

// Points on the surface: vertices plus triangle centroids and edge midpoints.
std::vector<Vec3f> surfaceSamples(const Mesh& mesh) {
  const Mesh t = triangulate(mesh);
  std::vector<Vec3f> points = t.positions;
  for (std::size_t f = 0; f < t.faceCount(); ++f) {
    const Vec3f& a = t.positions[t.cornerPosition[3 * f]];
    const Vec3f& b = t.positions[t.cornerPosition[3 * f + 1]];
    const Vec3f& c = t.positions[t.cornerPosition[3 * f + 2]];
    points.push_back((a + b + c) / 3.0f);
    points.push_back(0.5f * (a + b));
  }
  return points;
}

void simplifyAndCheck(const Mesh& m, const std::string& name, float maxDeviationMm) {
  SimplifyParams params;
  params.targetVertexCount = 4000;
  const SimplifyResult r = simplify(m, params);
  ASSERT_TRUE(r.mesh.validate().ok());
  EXPECT_NEAR(static_cast<double>(r.vertexCount), 4000.0, 0.03 * 4000.0);

  // Every vertex of every input boundary loop survives at its position.
  const std::set<std::uint32_t> kept(r.sourceVertex.begin(), r.sourceVertex.end());
  const Adjacency a = computeAdjacency(m);
  std::size_t boundaryVertices = 0;
  for (const auto& loop : a.boundaryLoops) {
    for (std::uint32_t v : loop) {
      ++boundaryVertices;
      EXPECT_TRUE(kept.count(v)) << "boundary vertex " << v;
    }
  }
  const Adjacency after = computeAdjacency(r.mesh);
  EXPECT_EQ(after.boundaryLoops.size(), a.boundaryLoops.size());
  EXPECT_EQ(after.boundaryEdges.size(), a.boundaryEdges.size());

  // UV seams: each output corner's uv is one of the uvs its position had in the input.
  std::vector<std::set<std::pair<float, float>>> inputUvs(m.vertexCount());
  for (std::size_t c = 0; c < m.cornerCount(); ++c) {
    const Vec2f& uv = m.uvs[m.cornerUv[c]];
    inputUvs[m.cornerPosition[c]].insert({uv.x(), uv.y()});
  }
  std::size_t offSeam = 0;
  for (std::size_t c = 0; c < r.mesh.cornerCount(); ++c) {
    const Vec2f& uv = r.mesh.uvs[r.mesh.cornerUv[c]];
    offSeam += inputUvs[r.sourceVertex[r.mesh.cornerPosition[c]]].count({uv.x(), uv.y()}) ? 0 : 1;
  }
  EXPECT_EQ(offSeam, 0u);

  // Two-sided surface deviation (a Hausdorff estimate over vertices, centroids, midpoints).
  const MeshQuery input(m), output(r.mesh);
  const auto [toInputMax, toInputMean] = distances(input, surfaceSamples(r.mesh));
  const auto [toOutputMax, toOutputMean] = distances(output, surfaceSamples(m));
  const float hausdorffMm = 10.0f * std::max(toInputMax, toOutputMax);
  std::printf("%s: %zu -> %zu vertices, %zu triangles, %d meshopt runs, %.3f s; meshopt error %.4f (%.3f mm); "
              "deviation max %.3f mm, mean %.4f / %.4f mm; %zu boundary vertices kept\n",
              name.c_str(), m.vertexCount(), r.vertexCount, r.triangleCount, r.iterations, r.seconds,
              r.relativeError, 10.0f * r.absoluteError, hausdorffMm, 10.0 * toInputMean, 10.0 * toOutputMean,
              boundaryVertices);
  EXPECT_LT(hausdorffMm, maxDeviationMm);
  const auto out = ira::test::outputDir("mesh") / (name + "_4k.obj");
  ASSERT_TRUE(writeObj(out, r.mesh).ok());
}

TEST(SimplifyData, IctHeadTo4kKeepsBoundariesAndSeams) { simplifyAndCheck(ictNeutral(), "ict_neutral", 5.0f); }

TEST(SimplifyData, LeePerrySmithTo4kKeepsSeams) { simplifyAndCheck(leePerrySmith(), "lee_perry_smith", 2.0f); }

}  // namespace
}  // namespace ira::mesh
