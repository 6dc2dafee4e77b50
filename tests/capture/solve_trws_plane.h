#pragma once
// A small synthetic capture for the TRW-S tests (the plane patch of solve_test.cpp, extended to
// several poses): an n x n grid patch in the plane z = 0 seen by cameras 30 cm away, each pose the
// patch translated by a known vector, exact flows between the poses of every graph edge.
#include <cmath>
#include <memory>
#include <vector>

#include "ira/capture/solve_energy.h"
#include "ira/flow/flow_field.h"

namespace ira::capture::test_plane {

inline SolveMesh gridMesh(int n, double spacing) {
  SolveMesh m;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      m.modelVertex.push_back(std::uint32_t(y * n + x));
      m.artist.emplace_back((x - (n - 1) / 2.0) * spacing, (y - (n - 1) / 2.0) * spacing, 0.0);
      m.topology.positions.push_back(m.artist.back().cast<float>());
      m.rigidity.push_back(1.0);
      m.evaluation.push_back(std::uint32_t(y * n + x));
    }
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const std::uint32_t a = std::uint32_t(y * n + x);
      if (x + 1 < n) m.edges.push_back({a, a + 1});
      if (y + 1 < n) m.edges.push_back({a, a + std::uint32_t(n)});
      if (x + 1 < n && y + 1 < n) {
        const std::uint32_t b = a + 1, c = a + std::uint32_t(n), d = c + 1;
        m.edges.push_back({a, d});
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({a, d, c});
        m.topology.addFace({a, b, d});
        m.topology.addFace({a, d, c});
      }
    }
  }
  return m;
}

inline CaptureCamera camera(double yawDegrees, int size) {
  CaptureCamera c;
  c.width = c.height = size;
  c.fx = c.fy = 4.0 * size;
  c.cx = c.cy = size / 2.0 - 0.5;
  const double a = yawDegrees * kPi / 180.0;
  const Vec3d centre(30.0 * std::sin(a), 0.0, 30.0 * std::cos(a));
  const Vec3d forward = -centre.normalized();
  const Vec3d down(0, -1, 0);
  const Vec3d right = down.cross(forward).normalized();
  c.R.row(0) = right.transpose();
  c.R.row(1) = forward.cross(right).transpose();
  c.R.row(2) = forward.transpose();
  c.t = -c.R * centre;
  return c;
}

// Exact flow from the patch at `from` to the patch at `to` (translations) in camera c.
inline image::Image planeFlow(const CaptureCamera& c, const Vec3d& from, const Vec3d& to) {
  image::Image f = flow::makeFlowField(c.width, c.height);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const Vec3d d = c.R.transpose() * Vec3d((x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0);
      const Vec3d o = c.centre();
      const double s = (from.z() - o.z()) / d.z();
      const Vec3d p = o + s * d;
      const Vec2d q = c.project(p + (to - from));
      f.at(x, y, 0) = float(q.x() - x);
      f.at(x, y, 1) = float(q.y() - y);
    }
  }
  return f;
}

struct PlaneCapture {
  SolveInput input;
  SolveGraph graph;
  std::vector<Vec3d> moves;  // per slot
  std::vector<std::vector<SolveEdgeView>> views;  // per graph edge
};

// Slots: static poses (slot 0 = neutral, the ground, at rest) then frames; `edges` are slot pairs.
inline std::unique_ptr<PlaneCapture> planeCapture(int gridSize, const std::vector<double>& yaws, int statics,
                                                  const std::vector<Vec3d>& moves,
                                                  const std::vector<std::array<int, 2>>& edges) {
  auto pc = std::make_unique<PlaneCapture>();
  pc->input.mesh = gridMesh(gridSize, 0.25);
  for (double yaw : yaws) pc->input.cameras.push_back(camera(yaw, 96));
  pc->input.graph.frameCount = int(moves.size()) - statics;
  pc->moves = moves;
  for (int s = 0; s < int(moves.size()); ++s) {
    pc->graph.poses.push_back(s < statics ? SolvePoseId{true, s} : SolvePoseId{false, s - statics});
    pc->graph.fixed.push_back(false);
  }
  pc->graph.ground = 0;
  pc->views.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (const CaptureCamera& c : pc->input.cameras) {
      pc->views[e].push_back({planeFlow(c, moves[std::size_t(edges[e][0])], moves[std::size_t(edges[e][1])]), image::Image()});
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    pc->graph.edges.push_back({edges[e][0], edges[e][1],
                               std::shared_ptr<const std::vector<SolveEdgeView>>(&pc->views[e], [](const std::vector<SolveEdgeView>*) {})});
  }
  return pc;
}

}  // namespace ira::capture::test_plane
