#pragma once
// Closest-point and ray queries against a mesh, accelerated by an Embree 3 BVH. Build once
// (precompute), query many times from any number of threads.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "ira/core/math.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

// The triangle a query landed on, in terms of the mesh the MeshQuery was built from. Faces are
// split into triangles as triangulate() does; `face` is the index of the original face and
// `corners` the three original corner indices of the triangle, so that any per-corner attribute
// interpolates as sum_i barycentric[i] * attribute(corners[i]), e.g. the uv
//   sum_i barycentric[i] * mesh.uvs[mesh.cornerUv[corners[i]]].
struct ClosestPointHit {
  bool found = false;           // false when no surface lies within maxDistance
  std::uint32_t face = kNoIndex;
  std::uint32_t triangle = kNoIndex;  // index into the query's triangle list (internal order)
  std::array<std::uint32_t, 3> corners{kNoIndex, kNoIndex, kNoIndex};
  Vec3f barycentric = Vec3f::Zero();  // weights of corners[0..2], >= 0, sum 1
  Vec3f point = Vec3f::Zero();        // closest surface point, centimetres
  float distance = std::numeric_limits<float>::infinity();  // |point - query|, centimetres
};

struct RayHit {
  bool hit = false;
  float t = std::numeric_limits<float>::infinity();  // hit = origin + t * direction
  std::uint32_t face = kNoIndex;
  std::uint32_t triangle = kNoIndex;
  std::array<std::uint32_t, 3> corners{kNoIndex, kNoIndex, kNoIndex};
  Vec3f barycentric = Vec3f::Zero();
  Vec3f geometricNormal = Vec3f::Zero();  // unit, right-handed from the face winding (CCW front)
};

struct Ray {
  Vec3f origin = Vec3f::Zero();
  Vec3f direction = Vec3f::UnitZ();  // need not be unit; t is in multiples of it
  float tnear = 0.0f;
  float tfar = std::numeric_limits<float>::infinity();
};

class MeshQuery {
 public:
  // Copies the mesh's positions and triangles into an Embree scene. Contract: mesh.validate()
  // passes. Throws ira::ContractViolation if Embree cannot create a device (out of memory).
  explicit MeshQuery(const Mesh& mesh);
  ~MeshQuery();
  MeshQuery(MeshQuery&&) noexcept;
  MeshQuery& operator=(MeshQuery&&) noexcept;
  MeshQuery(const MeshQuery&) = delete;
  MeshQuery& operator=(const MeshQuery&) = delete;

  // The exact closest point on the surface to p within maxDistance (centimetres; inf = any).
  // Ties between triangles resolve to the one Embree visits first. Degenerate triangles are
  // handled as segments or points. Thread-safe.
  ClosestPointHit closestPoint(const Vec3f& p,
                               float maxDistance = std::numeric_limits<float>::infinity()) const;

  // closestPoint() for every point, in parallel over TBB. Returns #P hits.
  std::vector<ClosestPointHit> closestPoints(
      const std::vector<Vec3f>& points,
      float maxDistance = std::numeric_limits<float>::infinity()) const;

  // First hit along the ray with t in [tnear, tfar], both sides of the triangles. Thread-safe.
  RayHit intersect(const Vec3f& origin, const Vec3f& direction, float tnear = 0.0f,
                   float tfar = std::numeric_limits<float>::infinity()) const;
  RayHit intersect(const Ray& ray) const { return intersect(ray.origin, ray.direction, ray.tnear, ray.tfar); }

  // intersect() for every ray, in parallel over TBB. Returns #R hits.
  std::vector<RayHit> intersect(const std::vector<Ray>& rays) const;

  std::size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closest point on triangle (a, b, c) to p; barycentric receives the weights of a, b, c.
// Exact for degenerate triangles too (then the closest point on its edges). Exposed for tests
// and for callers that already know the triangle.
Vec3f closestPointOnTriangle(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c,
                             Vec3f* barycentric = nullptr);

}  // namespace ira::mesh
