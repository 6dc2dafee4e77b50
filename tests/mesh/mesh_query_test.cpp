#include "ira/mesh/mesh_query.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry_fixtures.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

// Brute force over every triangle of the same triangulation.
float bruteForceDistance(const Mesh& m, const Vec3f& p) {
  const Mesh t = triangulate(m);
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f < t.faceCount(); ++f) {
    const Vec3f q = closestPointOnTriangle(p, t.positions[t.cornerPosition[3 * f]], t.positions[t.cornerPosition[3 * f + 1]],
                                           t.positions[t.cornerPosition[3 * f + 2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

// Dense sampling of the triangle as an independent check of the closed-form routine.
float sampledDistance(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  float best = std::numeric_limits<float>::infinity();
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
      best = std::min(best, (a + u * (b - a) + v * (c - a) - p).norm());
    }
  }
  return best;
}

TEST(ClosestPointOnTriangle, MatchesSamplingInEveryRegion) {
  const Vec3f a(0, 0, 0), b(2, 0, 0), c(0.5f, 1.5f, 0.3f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-2.0f, 3.0f);
  for (int i = 0; i < 60; ++i) {
    const Vec3f p(u(rng), u(rng), u(rng));
    Vec3f w;
    const Vec3f q = closestPointOnTriangle(p, a, b, c, &w);
    EXPECT_NEAR((q - p).norm(), sampledDistance(p, a, b, c), 5e-3f);
    EXPECT_GE(w.minCoeff(), 0.0f);
    EXPECT_NEAR(w.sum(), 1.0f, 1e-6f);
    EXPECT_NEAR((w.x() * a + w.y() * b + w.z() * c - q).norm(), 0.0f, 1e-6f);
  }
  // Known answers: the vertex, edge and face regions.
  EXPECT_NEAR((closestPointOnTriangle(Vec3f(-1, -1, 0), a, b, c) - a).norm(), 0.0f, 1e-7f);
  EXPECT_NEAR((closestPointOnTriangle(Vec3f(1, -3, 0), a, b, c) - Vec3f(1, 0, 0)).norm(), 0.0f, 1e-6f);
  // Degenerate triangles: a segment and a point.
  EXPECT_NEAR((closestPointOnTriangle(Vec3f(1, 1, 0), a, b, b) - Vec3f(1, 0, 0)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((closestPointOnTriangle(Vec3f(1, 1, 0), c, c, c) - c).norm(), 0.0f, 1e-7f);
}

TEST(MeshQuery, ClosestPointMatchesBruteForce) {
  const Mesh s = sphere(24, 12, 3.0f);
  const MeshQuery query(s);
  EXPECT_EQ(query.triangleCount(), 24u * 10u * 2u + 2u * 24u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::vector<Vec3f> points(400);
  for (Vec3f& p : points) p = Vec3f(u(rng), u(rng), u(rng));
  const std::vector<ClosestPointHit> hits = query.closestPoints(points);
  ASSERT_EQ(hits.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ClosestPointHit& h = hits[i];
    ASSERT_TRUE(h.found);
    EXPECT_NEAR(h.distance, bruteForceDistance(s, points[i]), 1e-5f);
    EXPECT_NEAR((h.point - points[i]).norm(), h.distance, 1e-5f);
    // The corners and barycentrics reproduce the point, and the corners belong to the face.
    Vec3f p = Vec3f::Zero();
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(h.corners[k], s.faceStart[h.face]);
      EXPECT_LT(h.corners[k], s.faceStart[h.face + 1]);
      p += h.barycentric[k] * s.positions[s.cornerPosition[h.corners[k]]];
    }
    EXPECT_NEAR((p - h.point).norm(), 0.0f, 1e-5f);
    EXPECT_EQ(query.closestPoint(points[i]).distance, h.distance) << "batch equals single";
  }
}

TEST(MeshQuery, MaxDistanceLimitsTheSearch) {
  const MeshQuery query(sphere(16, 8, 1.0f));
  EXPECT_FALSE(query.closestPoint(Vec3f(0, 0, 5), 1.0f).found);
  const ClosestPointHit h = query.closestPoint(Vec3f(0, 0, 5), 4.5f);
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.distance, 4.0f, 1e-5f);
}

TEST(MeshQuery, RaysHitTheFirstSurfaceWithOutwardNormals) {
  const Mesh s = sphere(32, 16, 2.0f);
  const MeshQuery query(s);
  std::mt19937 rng(3);
  std::normal_distribution<float> g;
  std::vector<Ray> rays;
  for (int i = 0; i < 300; ++i) {
    const Vec3f dir = Vec3f(g(rng), g(rng), g(rng)).normalized();
    rays.push_back({-10.0f * dir + 0.2f * Vec3f(g(rng), g(rng), g(rng)), dir});
  }
  const std::vector<RayHit> hits = query.intersect(rays);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit& h = hits[i];
    ASSERT_TRUE(h.hit);
    const Vec3f x = rays[i].origin + h.t * rays[i].direction;
    EXPECT_NEAR(x.norm(), 2.0f, 0.02f) << "on the (faceted) sphere";
    EXPECT_LT(h.geometricNormal.dot(rays[i].direction), 0.0f) << "front face first";
    EXPECT_GT(h.geometricNormal.dot(x.normalized()), 0.98f);
    Vec3f p = Vec3f::Zero();
    for (int k = 0; k < 3; ++k) p += h.barycentric[k] * s.positions[s.cornerPosition[h.corners[k]]];
    EXPECT_NEAR((p - x).norm(), 0.0f, 1e-4f);
    EXPECT_EQ(query.intersect(rays[i]).t, h.t);
    // Starting past the first hit finds the far side.
    const RayHit far = query.intersect(rays[i].origin, rays[i].direction, h.t + 1e-3f);
    ASSERT_TRUE(far.hit);
    EXPECT_GT(far.geometricNormal.dot(rays[i].direction), 0.0f);
  }
  EXPECT_FALSE(query.intersect(Vec3f(5, 5, 5), Vec3f(1, 0, 0)).hit);
  EXPECT_FALSE(query.intersect(Vec3f(0, 0, -10), Vec3f(0, 0, 1), 0.0f, 5.0f).hit) << "tfar respected";
}

TEST(MeshQuery, EmptyMeshFindsNothing) {
  const MeshQuery query(Mesh{});
  EXPECT_FALSE(query.closestPoint(Vec3f::Zero()).found);
  EXPECT_FALSE(query.intersect(Vec3f::Zero(), Vec3f::UnitX()).hit);
}

}  // namespace
}  // namespace ira::mesh
