#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "data_meshes.h"
#include "ira/mesh/mesh_query.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

TEST(MeshQueryData, IctClosestPointsMatchBruteForceAndReportSpeed) {
  const Mesh& m = ictNeutral();
  auto t0 = std::chrono::steady_clock::now();
  const MeshQuery query(m);
  const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Mesh tri = triangulate(m);
  ASSERT_EQ(query.triangleCount(), tri.faceCount());
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_int_distribution<std::size_t> pick(0, m.vertexCount() - 1);
  // Points scattered around the surface (within ~1 cm), as in scan registration.
  std::vector<Vec3f> points(100000);
  for (Vec3f& p : points) p = m.positions[pick(rng)] + 0.5f * Vec3f(g(rng), g(rng), g(rng));
  t0 = std::chrono::steady_clock::now();
  const std::vector<ClosestPointHit> hits = query.closestPoints(points);
  const double querySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < 200; ++i) {
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t f = 0; f < tri.faceCount(); ++f) {
      const Vec3f q = closestPointOnTriangle(points[i], tri.positions[tri.cornerPosition[3 * f]],
                                             tri.positions[tri.cornerPosition[3 * f + 1]],
                                             tri.positions[tri.cornerPosition[3 * f + 2]]);
      best = std::min(best, (q - points[i]).norm());
    }
    ASSERT_TRUE(hits[i].found);
    EXPECT_NEAR(hits[i].distance, best, 1e-5f) << "point " << i;
    // The uv interpolates inside the face's uv chart.
    Vec2f uv = Vec2f::Zero();
    for (int k = 0; k < 3; ++k) uv += hits[i].barycentric[k] * m.uvs[m.cornerUv[hits[i].corners[k]]];
    EXPECT_TRUE(uv.allFinite());
  }
  // Rays from outside towards the head centre.
  std::vector<Ray> rays(100000);
  for (Ray& r : rays) {
    const Vec3f d = Vec3f(g(rng), g(rng), g(rng)).normalized();
    r = {Vec3f(0, 0, 2) - 40.0f * d, d};
  }
  t0 = std::chrono::steady_clock::now();
  const std::vector<RayHit> rayHits = query.intersect(rays);
  const double raySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t hitCount = 0;
  for (const RayHit& h : rayHits) hitCount += h.hit ? 1 : 0;
  EXPECT_GT(hitCount, rays.size() * 9 / 10);
  std::printf("ICT MeshQuery: build %.3f s; %zu closest points in %.3f s (%.2f M/s); %zu rays in %.3f s (%.2f M/s), "
              "%zu hits\n", buildSeconds, points.size(), querySeconds, 1e-6 * static_cast<double>(points.size()) / querySeconds,
              rays.size(), raySeconds, 1e-6 * static_cast<double>(rays.size()) / raySeconds, hitCount);
}

}  // namespace
}  // namespace ira::mesh
