#include "ira/mesh/mesh_query.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "face_triangles.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"

namespace ira::mesh {
namespace {

// Closest point on segment [a, b]; t receives the parameter of the point.
Vec3d closestOnSegment(const Vec3d& p, const Vec3d& a, const Vec3d& b, double& t) {
  const Vec3d ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace

Vec3f closestPointOnTriangle(const Vec3f& pf, const Vec3f& af, const Vec3f& bf, const Vec3f& cf,
                             Vec3f* barycentric) {
  const Vec3d p = pf.cast<double>(), a = af.cast<double>(), b = bf.cast<double>(), c = cf.cast<double>();
  const Vec3d ab = b - a, ac = c - a;
  const Vec3d n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  Vec3d w(1.0, 0.0, 0.0);
  bool inside = false;
  if (n2 > 1e-30 * std::max(ab.squaredNorm() * ac.squaredNorm(), 1e-300)) {
    // Project onto the plane and take barycentrics from sub-triangle areas.
    const Vec3d q = p - n * (n.dot(p - a) / n2);
    const double wa = (b - q).cross(c - q).dot(n) / n2;
    const double wb = (c - q).cross(a - q).dot(n) / n2;
    const double wc = 1.0 - wa - wb;
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) {
      w = Vec3d(wa, wb, wc);
      inside = true;
    }
  }
  if (!inside) {  // the closest point lies on an edge (or the triangle is degenerate)
    double tab, tbc, tca;
    const Vec3d pab = closestOnSegment(p, a, b, tab);
    const Vec3d pbc = closestOnSegment(p, b, c, tbc);
    const Vec3d pca = closestOnSegment(p, c, a, tca);
    const double dab = (p - pab).squaredNorm(), dbc = (p - pbc).squaredNorm(), dca = (p - pca).squaredNorm();
    if (dab <= dbc && dab <= dca) w = Vec3d(1.0 - tab, tab, 0.0);
    else if (dbc <= dca) w = Vec3d(0.0, 1.0 - tbc, tbc);
    else w = Vec3d(tca, 0.0, 1.0 - tca);
  }
  if (barycentric) *barycentric = w.cast<float>();
  return (w.x() * a + w.y() * b + w.z() * c).cast<float>();
}

struct MeshQuery::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vec3f> positions;
  std::vector<detail::CornerTriangle> corners;    // #T original corner indices
  std::vector<std::array<std::uint32_t, 3>> tris;  // #T position indices
  std::vector<std::uint32_t> face;                 // #T original face
  float seedRadius = std::numeric_limits<float>::infinity();  // first closest-point radius

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

struct PointQueryState {
  const std::vector<Vec3f>* positions;
  const std::vector<std::array<std::uint32_t, 3>>* tris;
  Vec3f query;
  ClosestPointHit* hit;
};

bool pointQueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<PointQueryState*>(args->userPtr);
  const auto& t = (*state->tris)[args->primID];
  const auto& pos = *state->positions;
  Vec3f bary;
  const Vec3f q = closestPointOnTriangle(state->query, pos[t[0]], pos[t[1]], pos[t[2]], &bary);
  const float d = (q - state->query).norm();
  if (d < args->query->radius || (!state->hit->found && d <= args->query->radius)) {
    args->query->radius = d;
    state->hit->found = true;
    state->hit->triangle = args->primID;
    state->hit->barycentric = bary;
    state->hit->point = q;
    state->hit->distance = d;
    return true;
  }
  return false;
}

}  // namespace

MeshQuery::MeshQuery(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.positions = mesh.positions;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    const std::size_t before = m.corners.size();
    detail::appendFaceTriangles(mesh, f, m.corners);
    m.face.insert(m.face.end(), m.corners.size() - before, static_cast<std::uint32_t>(f));
  }
  m.tris.reserve(m.corners.size());
  for (const auto& c : m.corners) {
    m.tris.push_back({mesh.cornerPosition[c[0]], mesh.cornerPosition[c[1]], mesh.cornerPosition[c[2]]});
  }
  if (m.tris.empty()) return;  // queries find nothing
  m.device = rtcNewDevice(nullptr);
  IRA_CHECK(m.device != nullptr, "Embree could not create a device (error " +
                                     std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  m.scene = rtcNewScene(m.device);
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree's own buffers: it pads them for its 16-byte loads.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::max<std::size_t>(m.positions.size(), 1)));
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    vertices[3 * v] = m.positions[v].x();
    vertices[3 * v + 1] = m.positions[v].y();
    vertices[3 * v + 2] = m.positions[v].z();
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.tris.size()));
  for (std::size_t t = 0; t < m.tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) indices[3 * t + k] = m.tris[t][k];
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(m.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(m.scene);
  AlignedBox3f box;
  for (const auto& t : m.tris) {
    for (std::uint32_t v : t) box.extend(m.positions[v]);
  }
  const float diagonal = box.diagonal().norm();
  if (diagonal > 0.0f && std::isfinite(diagonal)) m.seedRadius = 0.01f * diagonal;
}

MeshQuery::~MeshQuery() = default;
MeshQuery::MeshQuery(MeshQuery&&) noexcept = default;
MeshQuery& MeshQuery::operator=(MeshQuery&&) noexcept = default;

std::size_t MeshQuery::triangleCount() const { return impl_->tris.size(); }

ClosestPointHit MeshQuery::closestPoint(const Vec3f& p, float maxDistance) const {
  const Impl& m = *impl_;
  ClosestPointHit hit;
  if (m.tris.empty()) return hit;
  // Embree visits every primitive whose bounds meet the query sphere until the callback shrinks
  // it, so an unbounded query starts with a small sphere and grows it only when nothing is found
  // (the result is the same: the closest point within any radius is the global one if found).
  float radius = std::min(maxDistance, m.seedRadius);
  while (true) {
    RTCPointQuery query;
    query.x = p.x();
    query.y = p.y();
    query.z = p.z();
    query.time = 0.0f;
    query.radius = radius;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    PointQueryState state{&m.positions, &m.tris, p, &hit};
    rtcPointQuery(m.scene, &query, &context, pointQueryCallback, &state);
    if (hit.found || radius >= maxDistance) break;
    radius = radius * 8.0f > maxDistance || !std::isfinite(radius * 8.0f) ? maxDistance : radius * 8.0f;
  }
  if (hit.found) {
    hit.face = m.face[hit.triangle];
    hit.corners = m.corners[hit.triangle];
  }
  return hit;
}

std::vector<ClosestPointHit> MeshQuery::closestPoints(const std::vector<Vec3f>& points,
                                                      float maxDistance) const {
  std::vector<ClosestPointHit> hits(points.size());
  parallelForRange(0, points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) hits[i] = closestPoint(points[i], maxDistance);
  }, 256);
  return hits;
}

RayHit MeshQuery::intersect(const Vec3f& origin, const Vec3f& direction, float tnear, float tfar) const {
  const Impl& m = *impl_;
  RayHit out;
  if (m.tris.empty()) return out;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m.scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;
  out.triangle = rh.hit.primID;
  out.face = m.face[rh.hit.primID];
  out.corners = m.corners[rh.hit.primID];
  // Embree: hit = (1 - u - v) * v0 + u * v1 + v * v2.
  out.barycentric = Vec3f(1.0f - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v);
  const auto& t = m.tris[rh.hit.primID];
  const Vec3f n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
  const float len = n.norm();
  out.geometricNormal = len > 0.0f ? Vec3f(n / len) : Vec3f::Zero();
  return out;
}

std::vector<RayHit> MeshQuery::intersect(const std::vector<Ray>& rays) const {
  std::vector<RayHit> hits(rays.size());
  parallelForRange(0, rays.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) hits[i] = intersect(rays[i]);
  }, 256);
  return hits;
}

}  // namespace ira::mesh
