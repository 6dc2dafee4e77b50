// Unit tests of the Gaussian TRW-S message passing (solve_trws_gaussian.h) and of the Lazy
// DDMS-TRWS minimiser (solve_trws.h): on pairwise quadratic models whose minimum is known from a
// direct sparse solve, TRW-S reaches it (a chain exactly in one forward + one reverse sweep, a tree
// and loopy grids to a tolerance), lazily defined terms starting from moot beliefs reach the same
// result; on the plane-patch capture of solve_test.cpp TRW-S and Gauss-Newton are compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "ira/capture/solve_trws.h"
#include "ira/capture/solve_trws_gaussian.h"
#include "ira/core/timer.h"
#include "solve_trws_plane.h"

namespace ira::capture {
namespace {

Mat3d randomSpd(std::mt19937& rng, double scale, double floor) {
  std::normal_distribution<double> n(0.0, 1.0);
  Mat3d A;
  for (int i = 0; i < 9; ++i) A(i / 3, i % 3) = n(rng);
  return scale * (A * A.transpose()) + floor * Mat3d::Identity();
}

Vec3d randomVec(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  return Vec3d(n(rng), n(rng), n(rng));
}

// A model over `n` nodes with the given edges, random positive definite couplings and a few
// anchored nodes (the rest have zero unaries, like frames without a ground or wrap term).
GaussianPairwiseModel randomModel(int n, const std::vector<std::array<int, 2>>& edges, unsigned seed, int anchorEvery) {
  std::mt19937 rng(seed);
  GaussianPairwiseModel m;
  m.P.assign(std::size_t(n), Mat3d::Zero());
  m.h.assign(std::size_t(n), Vec3d::Zero());
  for (int s = 0; s < n; s += anchorEvery) {
    m.P[std::size_t(s)] = randomSpd(rng, 0.5, 0.5);
    m.h[std::size_t(s)] = randomVec(rng, 1.0);
  }
  for (const auto& [s, t] : edges) m.edges.push_back({s, t, randomSpd(rng, 0.3, 0.05), randomVec(rng, 0.5)});
  return m;
}

std::vector<int> identityRank(int n) {
  std::vector<int> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r[std::size_t(i)] = i;
  return r;
}

double maxError(const GaussianTrws& trws, const std::vector<Vec3d>& x) {
  double e = 0;
  for (std::size_t s = 0; s < x.size(); ++s) e = std::max(e, (trws.mean(int(s)) - x[s]).norm());
  return e;
}

std::vector<Vec3d> means(const GaussianTrws& trws) {
  std::vector<Vec3d> x(trws.size());
  for (std::size_t s = 0; s < x.size(); ++s) x[s] = trws.mean(int(s));
  return x;
}

// Sweeps (alternating direction) until the means move less than `tol`; returns the sweep count.
int runToConvergence(GaussianTrws& trws, double tol, int maxSweeps) {
  std::vector<Vec3d> prev = means(trws);
  for (int k = 1; k <= maxSweeps; ++k) {
    trws.sweep();
    trws.reverse();
    double move = 0;
    for (std::size_t s = 0; s < prev.size(); ++s) move = std::max(move, (trws.mean(int(s)) - prev[s]).norm());
    prev = means(trws);
    if (k >= 2 && move < tol) return k;
  }
  return maxSweeps + 1;
}

std::vector<std::array<int, 2>> gridEdges(int w, int h) {
  std::vector<std::array<int, 2>> e;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int s = y * w + x;
      if (x + 1 < w) e.push_back({s, s + 1});
      if (y + 1 < h) e.push_back({s, s + w});
      if (x + 1 < w && y + 1 < h) e.push_back({s, s + w + 1});
    }
  }
  return e;
}

TEST(GaussianTrws, ChainIsExactAfterOneForwardAndOneReverseSweep) {
  const int n = 40;
  std::vector<std::array<int, 2>> edges;
  for (int s = 0; s + 1 < n; ++s) edges.push_back({s, s + 1});
  const GaussianPairwiseModel model = randomModel(n, edges, 7, 13);
  const std::vector<Vec3d> exact = solveGaussianDirect(model);
  GaussianTrws trws(edges, identityRank(n));
  trws.setModel(model);
  for (int s = 0; s < n; ++s) EXPECT_DOUBLE_EQ(trws.gamma(s), 1.0);  // a chain: plain BP
  trws.sweep();
  EXPECT_GT(maxError(trws, exact), 1e-3);  // the forward sweep alone has not seen the later anchors
  trws.reverse();
  trws.sweep();
  EXPECT_LT(maxError(trws, exact), 1e-9);
  EXPECT_EQ(trws.failedMessages(), 0);
}

TEST(GaussianTrws, TreeConvergesToTheExactMinimum) {
  // A binary tree in breadth-first order: branching nodes have two later neighbours, gamma = 1/2.
  const int n = 63;
  std::vector<std::array<int, 2>> edges;
  for (int s = 1; s < n; ++s) edges.push_back({(s - 1) / 2, s});
  const GaussianPairwiseModel model = randomModel(n, edges, 11, 9);
  const std::vector<Vec3d> exact = solveGaussianDirect(model);
  GaussianTrws trws(edges, identityRank(n));
  trws.setModel(model);
  EXPECT_DOUBLE_EQ(trws.gamma(0), 0.5);
  const int sweeps = runToConvergence(trws, 1e-12, 500);
  EXPECT_LE(sweeps, 500);
  EXPECT_LT(maxError(trws, exact), 1e-9);
  std::printf("tree (63 nodes): %d sweeps\n", sweeps);
}

TEST(GaussianTrws, LoopyGridConvergesWithinTolerance) {
  const int w = 12, h = 10, n = w * h;
  const auto edges = gridEdges(w, h);
  const GaussianPairwiseModel model = randomModel(n, edges, 5, 17);
  const std::vector<Vec3d> exact = solveGaussianDirect(model);
  GaussianTrws trws(edges, identityRank(n));
  trws.setModel(model);
  const int sweeps = runToConvergence(trws, 1e-10, 2000);
  EXPECT_LE(sweeps, 2000);
  const double err = maxError(trws, exact);
  EXPECT_LT(err, 1e-6);
  EXPECT_NEAR(model.energy(means(trws)), model.energy(exact), 1e-8 * std::abs(model.energy(exact)) + 1e-10);
  EXPECT_EQ(trws.failedMessages(), 0);
  std::printf("loopy grid (%d nodes, %zu edges): %d sweeps, max error %.3g\n", n, edges.size(), sweeps, err);
}

// Two "poses" of a grid (pose-major order), coupled vertex to vertex, only the first anchored:
// the terms are defined lazily, pose by pose, the second pose's coupling only once the first is
// no longer moot (Algorithm 1's "update model where possible"); the result is the same minimum.
TEST(GaussianTrws, LazyTermsFromMootBeliefsReachTheSameMinimum) {
  const int w = 8, h = 6, nv = w * h, n = 2 * nv;
  std::vector<std::array<int, 2>> edges;
  for (const auto& [a, b] : gridEdges(w, h)) {
    edges.push_back({a, b});
    edges.push_back({nv + a, nv + b});
  }
  for (int i = 0; i < nv; ++i) edges.push_back({i, nv + i});
  GaussianPairwiseModel model = randomModel(n, edges, 3, 1);
  for (int s = nv; s < n; ++s) model.P[std::size_t(s)].setZero(), model.h[std::size_t(s)].setZero();
  const std::vector<Vec3d> exact = solveGaussianDirect(model);
  GaussianTrws trws(edges, identityRank(n));
  for (int s = 0; s < n; ++s) EXPECT_TRUE(trws.moot(s));
  std::vector<bool> defined(edges.size(), false);
  auto poseMoot = [&](int pose) {
    for (int i = 0; i < nv; ++i) {
      if (!trws.moot(pose * nv + i)) return false;
    }
    return true;
  };
  // Unaries of pose 0 are known from the start (like the ground term); pose-internal edges are
  // defined when the pose is visited, cross edges when either pose is no longer moot.
  for (int s = 0; s < nv; ++s) trws.setUnary(s, model.P[std::size_t(s)], model.h[std::size_t(s)]);
  int sweeps = 0;
  bool crossSeenUndefined = false;
  std::vector<Vec3d> prev(std::size_t(n), Vec3d::Zero());
  for (; sweeps < 2000; ++sweeps) {
    for (int k = 0; k < 2; ++k) {
      const int pose = trws.reversed() ? 1 - k : k;
      const bool anyKnown = !poseMoot(0) || !poseMoot(1);
      for (std::size_t e = 0; e < edges.size(); ++e) {
        if (defined[e]) continue;
        const bool cross = edges[e][1] - edges[e][0] == nv;
        const bool internal = !cross && edges[e][0] / nv == pose;
        if (cross && !anyKnown) crossSeenUndefined = true;
        if (internal || (cross && anyKnown)) {
          trws.setEdge(int(e), model.edges[e].M, model.edges[e].m);
          defined[e] = true;
        }
      }
      for (int i = 0; i < nv; ++i) trws.process(trws.reversed() ? pose * nv + nv - 1 - i : pose * nv + i);
    }
    trws.reverse();
    double move = 0;
    for (int s = 0; s < n; ++s) move = std::max(move, (trws.mean(s) - prev[std::size_t(s)]).norm());
    prev = means(trws);
    if (sweeps >= 2 && move < 1e-11) break;
  }
  EXPECT_TRUE(crossSeenUndefined);  // the first visit of pose 0 had no coupling yet
  EXPECT_LT(sweeps, 2000);
  EXPECT_LT(maxError(trws, exact), 1e-7);
  for (int s = 0; s < n; ++s) EXPECT_FALSE(trws.moot(s));
  std::printf("lazy two-pose grid (%d nodes): %d sweeps, max error %.3g\n", n, sweeps, maxError(trws, exact));
}

TEST(GaussianTrws, MootBeliefsStayMootWithoutDefinedTerms) {
  const std::vector<std::array<int, 2>> edges = {{0, 1}, {1, 2}};
  GaussianTrws trws(edges, identityRank(3));
  trws.setEdge(0, Mat3d::Identity(), Vec3d(1, 0, 0));
  trws.setEdge(1, Mat3d::Identity(), Vec3d(0, 1, 0));
  trws.setBelief(0, Vec3d(5, 5, 5), Mat3d::Zero(), true);
  trws.sweep();
  trws.reverse();
  trws.sweep();
  for (int s = 0; s < 3; ++s) {
    EXPECT_TRUE(trws.moot(s));
    EXPECT_EQ(trws.precision(s), Mat3d::Zero());
  }
  EXPECT_EQ(trws.mean(0), Vec3d(5, 5, 5));  // a moot mean is left where it was
  // Anchoring node 2 spreads to 1 and 0 (node 2 is last in the forward order: reverse sweep).
  trws.setUnary(2, Mat3d::Identity(), Vec3d(1, 1, 1));
  trws.sweep();
  for (int s = 0; s < 3; ++s) EXPECT_FALSE(trws.moot(s));
  EXPECT_NEAR((trws.mean(2) - Vec3d(1, 1, 1)).norm(), 0.0, 1e-8);
  EXPECT_NEAR((trws.mean(1) - Vec3d(1, 0, 1)).norm(), 0.0, 1e-8);  // x2 - x1 = (0, 1, 0)
  EXPECT_NEAR((trws.mean(0) - Vec3d(0, 0, 1)).norm(), 0.0, 1e-8);
}

// A change of variables x_old = T x_new + c of every node (the rigid update's re-expression), with
// the model re-expressed the same way, leaves the converged messages at the fixed point: the
// next sweep moves no mean beyond round-off, and the means are the new direct solution.
TEST(GaussianTrws, ChangeOfVariablesKeepsTheFixedPoint) {
  const int w = 8, h = 6, n = w * h;
  const GaussianPairwiseModel model = randomModel(n, gridEdges(w, h), 21, 5);
  GaussianTrws trws([&] {
    std::vector<std::array<int, 2>> e;
    for (const auto& E : model.edges) e.push_back({E.s, E.t});
    return e;
  }(), identityRank(n));
  trws.setModel(model);
  ASSERT_LE(runToConvergence(trws, 1e-12, 5000), 5000);
  const Mat3d T = Eigen::AngleAxisd(0.3, Vec3d(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3d c(0.5, -1.0, 2.0);
  GaussianPairwiseModel moved = model;
  for (int s = 0; s < n; ++s) {
    moved.P[std::size_t(s)] = T.transpose() * model.P[std::size_t(s)] * T;
    moved.h[std::size_t(s)] = T.transpose() * (model.h[std::size_t(s)] - model.P[std::size_t(s)] * c);
    trws.changeVariables(s, T, c);
  }
  for (auto& E : moved.edges) {
    E.M = T.transpose() * E.M * T;
    E.m = T.transpose() * E.m;
  }
  const std::vector<Vec3d> before = means(trws);
  trws.setModel(moved);
  trws.sweep();
  trws.reverse();
  EXPECT_LT(maxError(trws, before), 1e-9);
  EXPECT_LT(maxError(trws, solveGaussianDirect(moved)), 1e-9);
  EXPECT_EQ(trws.failedMessages(), 0);
}
// The force-preserving warm start (rememberMessageForces / restoreMessageForces): after the model
// of a converged run changes a little, restarting the messages from zero and restoring the old
// forces after a few sweeps is closer to the new minimum than the plain restart after the same
// number of sweeps, and it converges to the same (exact) minimum.
TEST(GaussianTrws, ForceWarmStartConvergesFasterToTheSameMinimum) {
  const int w = 12, h = 10, n = w * h;
  const auto edges = gridEdges(w, h);
  const GaussianPairwiseModel model = randomModel(n, edges, 5, 7);
  GaussianPairwiseModel changed = model;
  std::mt19937 rng(9);
  for (Vec3d& v : changed.h) v += randomVec(rng, 0.05);
  for (auto& E : changed.edges) {
    E.M *= 1.1;
    E.m += randomVec(rng, 0.02);
  }
  const std::vector<Vec3d> exact = solveGaussianDirect(changed);
  auto converged = [&] {
    auto t = std::make_unique<GaussianTrws>(edges, identityRank(n));
    t->setModel(model);
    EXPECT_LE(runToConvergence(*t, 1e-12, 5000), 5000);
    return t;
  };
  constexpr int kRestore = 6, kSweeps = 40;
  auto cold = converged();
  cold->resetMessages();
  cold->setModel(changed);
  auto warm = converged();
  warm->rememberMessageForces();
  warm->resetMessages();
  warm->setModel(changed);
  for (int k = 1; k <= kSweeps; ++k) {
    for (GaussianTrws* t : {cold.get(), warm.get()}) {
      t->sweep();
      t->reverse();
    }
    if (k == kRestore) {
      EXPECT_EQ(warm->restoreMessageForces(), 2 * int(edges.size()));
    }
  }
  const double coldError = maxError(*cold, exact), warmError = maxError(*warm, exact);
  std::printf("after %d sweeps: plain restart %.3g, force warm start %.3g (max error)\n", kSweeps, coldError, warmError);
  EXPECT_LT(warmError, 0.5 * coldError);
  EXPECT_LE(runToConvergence(*warm, 1e-12, 5000), 5000);
  EXPECT_LT(maxError(*warm, exact), 1e-8);
}

// ---- The capture energy (1) on the plane-patch capture ----

struct RunResult {
  SolveStats stats;
  std::vector<TrwsIterationStats> detail;
  double meanMm = 0, p95Mm = 0, seconds = 0;
};

RunResult runMethod(const test_plane::PlaneCapture& pc, int method, const SolveParams& params, const TrwsParams& tp = {}) {
  std::vector<PoseState> states(pc.graph.poses.size());
  for (PoseState& s : states) s.x = pc.input.mesh.artist;
  RunResult r;
  const Timer timer;
  r.stats = method == 0 ? minimizeEnergyGaussNewton(pc.input, pc.graph, states, params)
                        : minimizeEnergyTrws(pc.input, pc.graph, states, params, tp, true, &r.detail);
  r.seconds = timer.seconds();
  std::vector<double> err;
  for (std::size_t s = 0; s < states.size(); ++s) {
    for (std::size_t i = 0; i < pc.input.mesh.size(); ++i) {
      err.push_back(10.0 * (states[s].world(i) - (pc.input.mesh.artist[i] + pc.moves[s])).norm());
    }
  }
  double sum = 0;
  for (double e : err) sum += e;
  r.meanMm = sum / double(err.size());
  std::sort(err.begin(), err.end());
  r.p95Mm = err[std::size_t(0.95 * double(err.size() - 1))];
  return r;
}

// Six poses (two static, four frames) of the plane patch, three views, a loopy graph (temporal
// chain plus three static-to-frame edges): Gauss-Newton and Lazy DDMS-TRWS on the same data.
std::unique_ptr<test_plane::PlaneCapture> loopyPlane() {
  const std::vector<Vec3d> moves = {Vec3d::Zero(),         Vec3d(0.2, 0.1, 0.3),  Vec3d(0.05, 0.0, 0.1),
                                    Vec3d(0.12, 0.05, 0.2), Vec3d(0.2, 0.1, 0.3), Vec3d(0.1, -0.1, 0.15)};
  return test_plane::planeCapture(10, {-30.0, 0.0, 30.0}, 2, moves, {{2, 3}, {3, 4}, {4, 5}, {0, 2}, {1, 4}, {0, 5}});
}

void printTable(const char* title, const std::vector<std::pair<const char*, const RunResult*>>& runs) {
  std::printf("\n%s\n| method | E per outer iteration (at its start) | final E | mean mm | p95 mm | sweeps / CG its | time s |\n", title);
  for (const auto& [name, r] : runs) {
    std::printf("| %s |", name);
    for (const auto& it : r->stats.iterations) std::printf(" %.5g", it.energy.total());
    std::printf(" | %.6g | %.4f | %.4f |", r->stats.finalEnergy.total(), r->meanMm, r->p95Mm);
    for (const auto& it : r->stats.iterations) std::printf(" %d", it.cgIterations);
    std::printf(" | %.3f |\n", r->seconds);
  }
}

TEST(SolveTrws, EagerTrwsMinimisesTheSameModelAsGaussNewton) {
  const auto pc = loopyPlane();
  SolveParams params;
  params.updateRigid = false;
  params.cgTolerance = 1e-10;
  params.outerIterations = 3;
  TrwsParams tp;
  tp.lazy = false;
  tp.convergedFraction = 1.0;
  tp.convergedMoveCm = 1e-8;
  tp.maxSweeps = 3000;
  const RunResult gn = runMethod(*pc, 0, params);
  const RunResult tr = runMethod(*pc, 1, params, tp);
  printTable("eager TRW-S vs Gauss-Newton (same model each outer iteration)", {{"gauss-newton", &gn}, {"trws (eager)", &tr}});
  ASSERT_EQ(tr.stats.iterations.size(), gn.stats.iterations.size());
  for (std::size_t k = 0; k < gn.stats.iterations.size(); ++k) {
    EXPECT_NEAR(tr.stats.iterations[k].energy.total(), gn.stats.iterations[k].energy.total(),
                1e-5 * gn.stats.iterations[k].energy.total() + 1e-9)
        << "outer iteration " << k;
    EXPECT_FALSE(tr.detail[k].capped);
    EXPECT_EQ(tr.detail[k].failedMessages, 0);
  }
  EXPECT_NEAR(tr.meanMm, gn.meanMm, 1e-3);
}

// The must-show of issue 12 on this capture: Lazy DDMS-TRWS (from moot beliefs, the paper's
// stopping rule) against Gauss-Newton, both with the rigid update: same or lower energy and error.
TEST(SolveTrws, LazyTrwsReachesTheEnergyAndErrorOfGaussNewton) {
  const auto pc = loopyPlane();
  const SolveParams params;  // 6 outer iterations, rigid update
  const RunResult gn = runMethod(*pc, 0, params);
  const RunResult tr = runMethod(*pc, 1, params);
  printTable("Lazy DDMS-TRWS vs Gauss-Newton (plane capture, 6 poses, 3 views, 100 vertices)",
             {{"gauss-newton", &gn}, {"lazy ddms-trws", &tr}});
  for (std::size_t k = 0; k < tr.detail.size(); ++k) {
    std::printf("trws outer %zu: %d sweeps, %.1f %% converged, %d dropped messages\n", k + 1, tr.detail[k].sweeps,
                100 * tr.detail[k].convergedFraction, tr.detail[k].failedMessages);
  }
  const double start = gn.stats.iterations.front().energy.total();
  EXPECT_DOUBLE_EQ(tr.stats.iterations.front().energy.total(), start);  // same start
  // The paper's stopping rule (95 % of the vertices move < 0.01 mm in a sweep) stops TRW-S before
  // the last digits: E within 1e-5 of the start energy of Gauss-Newton's, error within 0.01 mm.
  EXPECT_LT(tr.stats.finalEnergy.total(), gn.stats.finalEnergy.total() + 1e-5 * start);
  EXPECT_LE(tr.meanMm, gn.meanMm + 0.01);
  EXPECT_LE(tr.p95Mm, gn.p95Mm + 0.01);
  // Run to a tight fixed point instead, TRW-S reaches Gauss-Newton's energy and error.
  TrwsParams tight;
  tight.convergedFraction = 1.0;
  tight.convergedMoveCm = 1e-8;
  tight.maxSweeps = 3000;
  const RunResult tt = runMethod(*pc, 1, params, tight);
  printTable("tight TRW-S stop (every vertex < 1e-7 mm per sweep)", {{"gauss-newton", &gn}, {"lazy ddms-trws", &tt}});
  EXPECT_LE(tt.stats.finalEnergy.total(), gn.stats.finalEnergy.total() * 1.05 + 1e-12 * start);
  EXPECT_LE(tt.meanMm, gn.meanMm + 1e-3);
  EXPECT_LE(tt.p95Mm, gn.p95Mm + 1e-3);
}

// The force-preserving warm start across outer iterations (TrwsParams::forceWarmStartSweeps)
// changes only the start of each inner loop: on the plane capture it reaches Gauss-Newton's energy
// and error as the default does, with the paper's stopping rule and run to a tight fixed point.
TEST(SolveTrws, ForceWarmStartReachesTheEnergyAndErrorOfGaussNewton) {
  const auto pc = loopyPlane();
  const SolveParams params;
  const RunResult gn = runMethod(*pc, 0, params);
  const double start = gn.stats.iterations.front().energy.total();
  {
    TrwsParams tp;
    tp.forceWarmStartSweeps = 4;
    const RunResult tr = runMethod(*pc, 1, params, tp);
    TrwsParams tight = tp;
    tight.convergedFraction = 1.0;
    tight.convergedMoveCm = 1e-8;
    tight.maxSweeps = 3000;
    const RunResult tt = runMethod(*pc, 1, params, tight);
    printTable("force warm start",
               {{"gauss-newton", &gn}, {"paper's stop rule", &tr}, {"tight stop", &tt}});
    EXPECT_LT(tr.stats.finalEnergy.total(), gn.stats.finalEnergy.total() + 1e-5 * start);
    EXPECT_LE(tr.meanMm, gn.meanMm + 0.01);
    EXPECT_LE(tt.stats.finalEnergy.total(), gn.stats.finalEnergy.total() * 1.05 + 1e-12 * start);
    EXPECT_LE(tt.meanMm, gn.meanMm + 1e-3);
    for (std::size_t k = 1; k < tr.detail.size(); ++k) EXPECT_GT(tr.detail[k].restoredMessages, 0);
    for (const auto& d : tt.detail) EXPECT_EQ(d.failedMessages, 0);
  }
}

}  // namespace
}  // namespace ira::capture
