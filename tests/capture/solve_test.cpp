// Unit tests of the coupled tracking solve (solve_*.h) on small hand-made problems: a planar grid
// patch seen by three or one cameras, moved by a known translation, with exact flows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ira/capture/solve_evaluation.h"
#include "ira/capture/solve_minimize.h"
#include "ira/capture/solve_tracking.h"
#include "ira/flow/flow_field.h"
#include "test_data.h"

namespace ira::capture {
namespace {

// An n x n grid patch (spacing in cm) in the plane z = 0, facing +z.
SolveMesh gridMesh(int n = 12, double spacing = 0.25) {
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
  for (int y = 0; y + 1 < n; ++y) {
    for (int x = 0; x + 1 < n; ++x) {
      const std::uint32_t a = std::uint32_t(y * n + x), b = a + 1, c = a + std::uint32_t(n), d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
      m.topology.addFace({a, b, d});
      m.topology.addFace({a, d, c});
      m.edges.push_back({a, b});
      m.edges.push_back({a, c});
      m.edges.push_back({a, d});
    }
    const std::uint32_t last = std::uint32_t(y * n + n - 1);
    m.edges.push_back({last, last + std::uint32_t(n)});
  }
  for (int x = 0; x + 1 < n; ++x) m.edges.push_back({std::uint32_t((n - 1) * n + x), std::uint32_t((n - 1) * n + x + 1)});
  return m;
}

CaptureCamera camera(double yawDegrees, int size = 96) {
  CaptureCamera c;
  c.width = c.height = size;
  c.fx = c.fy = 4.0 * size;
  c.cx = c.cy = size / 2.0 - 0.5;
  const double a = yawDegrees * kPi / 180.0;
  // Camera 30 cm in front of the patch, looking at the origin (OpenCV: +z forward, y down).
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

// Exact flow of the plane z = 0 translated by `move` in camera c: at each pixel, the plane point
// seen there, projected after the move.
image::Image planeFlow(const CaptureCamera& c, const Vec3d& move) {
  image::Image f = flow::makeFlowField(c.width, c.height);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const Vec3d d = c.R.transpose() * Vec3d((x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0);
      const Vec3d o = c.centre();
      const double s = -o.z() / d.z();
      const Vec3d p = o + s * d;
      const Vec2d q = c.project(p + move);
      f.at(x, y, 0) = float(q.x() - x);
      f.at(x, y, 1) = float(q.y() - y);
    }
  }
  return f;
}

SolveInput planeInput(const std::vector<double>& yaws, const Vec3d& move) {
  SolveInput in;
  in.mesh = gridMesh();
  for (double yaw : yaws) in.cameras.push_back(camera(yaw));
  in.graph.frameCount = 2;
  SolveEdge e;
  e.p = 0;
  e.q = 1;
  for (const CaptureCamera& c : in.cameras) e.views.push_back({planeFlow(c, move), image::Image()});
  in.temporal.push_back(e);
  return in;
}

SolveGraph twoPoseGraph(const SolveInput& in) {
  SolveGraph g;
  g.poses = {{true, 0}, {false, 1}};
  g.fixed = {false, false};
  g.ground = 0;
  g.edges.push_back({0, 1, std::shared_ptr<const std::vector<SolveEdgeView>>(&in.temporal[0].views,
                                                                               [](const std::vector<SolveEdgeView>*) {})});
  return g;
}

double meanDistance(const PoseState& s, const std::vector<Vec3d>& truth) {
  double sum = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) sum += (s.world(i) - truth[i]).norm();
  return sum / double(truth.size());
}

TEST(SolveRigid, FitRigidRecoversAKnownTransform) {
  const SolveMesh m = gridMesh();
  std::vector<Vec3d> from = m.artist, to;
  for (Vec3d& p : from) p.z() = 0.1 * p.x() * p.y();  // not planar
  const Mat3d R = Eigen::AngleAxisd(0.3, Vec3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  const Vec3d t(1, -2, 0.5);
  for (const Vec3d& p : from) to.push_back(R * p + t);
  Mat3d Rf;
  Vec3d tf;
  fitRigid(from, to, std::vector<double>(from.size(), 1.0), Rf, tf);
  EXPECT_LT((Rf - R).norm(), 1e-9);
  EXPECT_LT((tf - t).norm(), 1e-9);
}

TEST(SolveEvaluation, LeastSquaresSlope) {
  EXPECT_NEAR(leastSquaresSlope({1, 3, 5, 7}), 2.0, 1e-12);
  EXPECT_NEAR(leastSquaresSlope({4, 4, 4}), 0.0, 1e-12);
  EXPECT_NEAR(leastSquaresSlope({0, 1, 0, 1}), 0.2, 1e-12);
}

TEST(SolveTracking, ConcatenatedFlowsComposeTranslations) {
  SolveInput in;
  in.cameras.push_back(camera(0.0, 32));
  in.graph.frameCount = 3;
  for (int f = 0; f < 2; ++f) {
    SolveEdge e;
    e.p = f;
    e.q = f + 1;
    image::Image flow = flow::makeFlowField(32, 32);
    image::Image conf(32, 32, 1, f == 0 ? 0.5f : 0.8f);
    for (int y = 0; y < 32; ++y) {
      for (int x = 0; x < 32; ++x) {
        flow.at(x, y, 0) = f == 0 ? 1.5f : 0.25f * float(x);  // second flow varies with position
        flow.at(x, y, 1) = f == 0 ? -1.0f : 0.0f;
      }
    }
    e.views.push_back({flow, conf});
    in.temporal.push_back(e);
  }
  const auto c = concatenateTemporalFlows(in, 0, 2);
  ASSERT_EQ(c.size(), 1u);
  // At pixel (10, 10): first to (11.5, 9) (Ira position 12.0, 9.5), there the second flow is
  // 0.25 * (12.0 - 0.5) = 2.875 (bilinear in x), so the total is 1.5 + 2.875.
  EXPECT_NEAR(c[0].flow.at(10, 10, 0), 1.5f + 2.875f, 1e-4f);
  EXPECT_NEAR(c[0].flow.at(10, 10, 1), -1.0f, 1e-5f);
  EXPECT_NEAR(c[0].confidence.at(10, 10), 0.4f, 1e-5f);
  // Paths that leave the image are unknown.
  EXPECT_TRUE(flow::isUnknownFlow(c[0].flow.at(31, 10, 0), c[0].flow.at(31, 10, 1)));
}

TEST(SolveTracking, PoseFilesRoundTrip) {
  PoseState s;
  s.x = {Vec3d(1, 2, 3), Vec3d(-4, 5.5, 6e-3)};
  s.R = Eigen::AngleAxisd(0.7, Vec3d::UnitY()).toRotationMatrix();
  s.t = Vec3d(0.1, 0.2, 0.3);
  const auto path = test::scratchDir() / "solve_pose_roundtrip.pose";
  ASSERT_TRUE(writePoseState(path, s));
  auto r = readPoseState(path, 2);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->x, s.x);
  EXPECT_EQ(r->R, s.R);
  EXPECT_EQ(r->t, s.t);
  EXPECT_FALSE(readPoseState(path, 3));
}

// Three views of a plane moved by a known translation, exact flows: pose 0 grounded to the artist
// mesh, pose 1 is recovered by the correspondence and shape terms; the energy decreases. The eps
// of (4) pulls the motion along each ray towards zero, a bias that shrinks with eps.
TEST(SolveMinimize, RecoversAKnownMotionFromThreeViews) {
  const Vec3d move(0.3, -0.2, 0.4);
  const SolveInput in = planeInput({-30.0, 0.0, 30.0}, move);
  const SolveGraph g = twoPoseGraph(in);
  std::vector<Vec3d> truth;
  for (const Vec3d& p : in.mesh.artist) truth.push_back(p + move);
  double previous = 1e9;
  for (const double eps : {1e-2, 1e-4}) {
    std::vector<PoseState> states(2, artistPose(in));
    const double before = meanDistance(states[1], truth);
    SolveParams params;
    params.updateRigid = false;
    params.corrEpsilon = eps;
    const SolveStats stats = minimizeEnergy(in, g, states, params);
    const double after = meanDistance(states[1], truth);
    EXPECT_NEAR(before, move.norm(), 1e-9);
    EXPECT_LT(after, (eps > 1e-3 ? 0.06 : 0.005) * before) << "eps " << eps << ": mean distance " << after << " cm";
    EXPECT_LT(after, previous);
    previous = after;
    EXPECT_LT(meanDistance(states[0], in.mesh.artist), 1e-3);  // the ground pose stays on the artist mesh
    ASSERT_EQ(stats.iterations.size(), 6u);
    EXPECT_LT(stats.finalEnergy.total(), stats.iterations.front().energy.total());
    EXPECT_GT(stats.iterations.front().energy.corr, 0.0);
  }
}

// One view: the depth along the rays is held only by eps and the shape term, the image-plane
// motion is still recovered (the error is mostly along the view direction).
TEST(SolveMinimize, MonocularRecoversTheImagePlaneMotion) {
  const Vec3d move(0.3, -0.2, 0.0);
  const SolveInput in = planeInput({0.0}, move);
  const SolveGraph g = twoPoseGraph(in);
  std::vector<PoseState> states(2, artistPose(in));
  SolveParams params;
  params.updateRigid = false;
  minimizeEnergy(in, g, states, params);
  double lateral = 0;
  for (std::size_t i = 0; i < in.mesh.size(); ++i) {
    const Vec3d e = states[1].world(i) - (in.mesh.artist[i] + move);
    lateral += std::hypot(e.x(), e.y());
  }
  lateral /= double(in.mesh.size());
  EXPECT_LT(lateral, 0.02 * move.norm());
}

// With the rigid update, a rotated and translated copy gets its transform: R_p x_p + t_p matches.
TEST(SolveMinimize, RigidUpdateTakesTheHeadMotion) {
  const Vec3d move(0.2, 0.1, 0.0);
  const SolveInput in = planeInput({-15.0, 15.0}, move);
  const SolveGraph g = twoPoseGraph(in);
  std::vector<PoseState> states(2, artistPose(in));
  minimizeEnergy(in, g, states);
  EXPECT_LT((states[1].t - move).norm(), 0.02);
  EXPECT_LT((states[1].R - Mat3d::Identity()).norm(), 0.02);
  EXPECT_EQ(states[0].R, Mat3d::Identity());  // the neutral's transform is not updated
}

// Relit, posed statics (section 6): the source images of the edge show pose 0 moved by h, so the
// flow is that of a motion move - h; with the edge's posedSource = h the solve still recovers move.
TEST(SolveEnergy, PosedSourceEdgesUseTheTransformTheSourceWasDrawnWith) {
  const Vec3d move(0.3, -0.2, 0.4), h(0.5, 0.3, 0.0);  // h in the plane: the source stays z = 0
  SolveInput in = planeInput({-30.0, 0.0, 30.0}, move - h);
  std::vector<Vec3d> truth;
  for (const Vec3d& p : in.mesh.artist) truth.push_back(p + move);
  auto solve = [&](bool posed) {
    SolveGraph g = twoPoseGraph(in);
    g.edges[0].posedSource = posed;
    g.edges[0].sourceT = h;
    std::vector<PoseState> states(2, artistPose(in));
    SolveParams params;
    params.updateRigid = false;
    minimizeEnergy(in, g, states, params, false);
    return meanDistance(states[1], truth);
  };
  EXPECT_LT(solve(true), 0.06 * move.norm());
  EXPECT_GT(solve(false), 0.5 * h.norm());
}

// A computed q -> p flow (SolveEdgeView::reverseFlow, the notes' f_qp of (2)) drives E_corr^qp
// instead of the inverted p -> q flow: the exact reverse of an in-plane motion recovers it as the
// inversion does, and a reverse flow that says the patch moved further pulls the solution towards
// that motion (it is used, with its own confidence: at confidence 0 it counts for nothing).
TEST(SolveEnergy, ReverseFlowsDriveTheQpCorrespondence) {
  const Vec3d move(0.3, -0.2, 0.0), extra(0.4, 0.0, 0.0);  // in the plane: q's surface is still z = 0
  std::vector<Vec3d> truth;
  const SolveInput base = planeInput({-30.0, 0.0, 30.0}, move);
  for (const Vec3d& p : base.mesh.artist) truth.push_back(p + move);
  auto solve = [&](const Vec3d* reverseMove, float reverseConfidence) {
    SolveInput in = base;
    if (reverseMove != nullptr) {
      for (std::size_t c = 0; c < in.cameras.size(); ++c) {
        in.temporal[0].views[c].reverseFlow = planeFlow(in.cameras[c], -*reverseMove);
        in.temporal[0].views[c].reverseConfidence =
            image::Image(in.cameras[c].width, in.cameras[c].height, 1, reverseConfidence);
      }
    }
    const SolveGraph g = twoPoseGraph(in);
    std::vector<PoseState> states(2, artistPose(in));
    SolveParams params;
    params.updateRigid = false;
    minimizeEnergy(in, g, states, params, false);
    return meanDistance(states[1], truth);
  };
  const double inverted = solve(nullptr, 1.0f);
  const double exact = solve(&move, 1.0f);
  const Vec3d further = move + extra;
  const double pulled = solve(&further, 1.0f);
  const double ignored = solve(&further, 0.0f);
  std::printf("mean error (cm), move %.3f: inverted %.4f, exact reverse %.4f, reverse +%.2f %.4f, at confidence 0 %.4f\n",
              move.norm(), inverted, exact, extra.norm(), pulled, ignored);
  EXPECT_LT(inverted, 0.06 * move.norm());
  EXPECT_LT(exact, 0.06 * move.norm());
  EXPECT_GT(pulled, 0.3 * extra.norm()) << "the reverse flow must move the solution";
  EXPECT_LT(pulled, 0.7 * extra.norm()) << "forward and reverse flows weigh alike";
  EXPECT_LT(ignored, 0.1 * move.norm()) << "at confidence 0 only the (exact) forward flow remains";
}

// Section 6 (notes 690-697): the current estimate of pose 0 is 15 % larger than the patch the
// camera sees, so its rim projects onto the background, whose flow is zero while the patch moves.
// Without the background segmentation the rim "sticks" to the background; with it (Background::kOn,
// and kAuto on an uncontrolled input) the rim's correspondences lose their weight and the shape
// term carries it along with the patch.
TEST(SolveEnergy, BackgroundSegmentationKeepsTheRimFromStickingToTheBackground) {
  const Vec3d move(0.25, 0.15, 0.0);
  SolveInput in = planeInput({0.0}, move);
  const int size = in.cameras[0].width;
  image::Image& flow = in.temporal[0].views[0].flow;
  const double half = 0.25 * 11 / 2;  // the patch's half extent (cm)
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const CaptureCamera& c = in.cameras[0];
      const Vec3d d = c.R.transpose() * Vec3d((x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0);
      const Vec3d p = c.centre() + (-c.centre().z() / d.z()) * d;
      if (std::abs(p.x()) > half || std::abs(p.y()) > half) flow.at(x, y, 0) = flow.at(x, y, 1) = 0.0f;  // background
    }
  }
  SolveGraph g;
  g.poses = {{false, 0}, {false, 1}};
  g.fixed = {true, false};
  g.edges.push_back({0, 1, std::shared_ptr<const std::vector<SolveEdgeView>>(&in.temporal[0].views,
                                                                               [](const std::vector<SolveEdgeView>*) {})});
  PoseState start = artistPose(in);
  for (Vec3d& x : start.x) x *= 1.15;
  std::vector<std::uint32_t> rim;
  for (std::uint32_t i = 0; i < in.mesh.size(); ++i) {
    if (std::abs(start.x[i].x()) > half + 0.05 || std::abs(start.x[i].y()) > half + 0.05) rim.push_back(i);
  }
  ASSERT_GT(rim.size(), 20u);
  auto rimError = [&](SolveParams::Background mode, bool uncontrolled) {
    in.uncontrolled = uncontrolled;
    std::vector<PoseState> states = {start, start};
    SolveParams params;
    params.updateRigid = false;
    params.background = mode;
    minimizeEnergy(in, g, states, params, false);
    double e = 0;
    for (std::uint32_t i : rim) e += (states[1].world(i) - (start.x[i] + move)).norm();
    return e / double(rim.size());
  };
  const double off = rimError(SolveParams::Background::kOff, true);
  const double on = rimError(SolveParams::Background::kOn, false);
  const double autoOn = rimError(SolveParams::Background::kAuto, true);
  const double autoOff = rimError(SolveParams::Background::kAuto, false);
  std::printf("rim error (cm), move %.3f: segmentation off %.4f, on %.4f\n", move.norm(), off, on);
  EXPECT_GT(off, 0.4 * move.norm()) << "the rim should stick without the segmentation";
  EXPECT_LT(on, 0.5 * off);
  EXPECT_DOUBLE_EQ(autoOn, on);
  EXPECT_DOUBLE_EQ(autoOff, off);
  EXPECT_TRUE(segmentsBackground(in, SolveParams{}) == in.uncontrolled);
}

}  // namespace
}  // namespace ira::capture
