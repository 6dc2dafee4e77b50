#include "ira/capture/solve_minimize.h"

#include <Eigen/SVD>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <memory>

#include "ira/capture/solve_trws.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"

namespace ira::capture {

namespace {

using Vec = Eigen::VectorXd;
using Sparse = Eigen::SparseMatrix<double>;

struct Block {
  int slot = 0;
  Sparse A;
  std::unique_ptr<Eigen::SimplicialLDLT<Sparse>> ldlt;
  Vec b;
};

double dot(const std::vector<Vec>& a, const std::vector<Vec>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k].dot(b[k]);
  return s;
}

}  // namespace

void fitRigid(const std::vector<Vec3d>& from, const std::vector<Vec3d>& to, const std::vector<double>& weights,
              Mat3d& R, Vec3d& t) {
  IRA_CHECK(from.size() == to.size() && from.size() == weights.size(), "fitRigid: sizes differ");
  double W = 0;
  Vec3d cf = Vec3d::Zero(), ct = Vec3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    W += weights[i];
    cf += weights[i] * from[i];
    ct += weights[i] * to[i];
  }
  IRA_CHECK(W > 0, "fitRigid: no weight");
  cf /= W;
  ct /= W;
  Mat3d H = Mat3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) H += weights[i] * (from[i] - cf) * (to[i] - ct).transpose();
  Eigen::JacobiSVD<Mat3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3d D = Mat3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  R = svd.matrixV() * D * svd.matrixU().transpose();
  t = ct - R * cf;
}

const char* solveMethodName(SolveMethod method) { return method == SolveMethod::kTrws ? "trws" : "gauss-newton"; }

std::optional<SolveMethod> parseSolveMethod(std::string_view name) {
  if (name == "gn" || name == "gauss-newton") return SolveMethod::kGaussNewton;
  if (name == "trws") return SolveMethod::kTrws;
  return std::nullopt;
}

SolveStats minimizeEnergy(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                          const SolveParams& params, bool computeFinalEnergy) {
  if (params.method == SolveMethod::kTrws) return minimizeEnergyTrws(input, graph, states, params, {}, computeFinalEnergy);
  return minimizeEnergyGaussNewton(input, graph, states, params, computeFinalEnergy);
}

SolveStats minimizeEnergyGaussNewton(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                                     const SolveParams& params, bool computeFinalEnergy) {
  IRA_CHECK(states.size() == graph.poses.size(), "minimizeEnergy: one state per slot");
  const Timer total;
  SolveStats stats;
  const std::size_t nv = input.mesh.size();
  const int n = int(3 * nv);
  std::vector<int> blockOf(graph.poses.size(), -1);
  std::vector<int> freeSlots;
  for (std::size_t s = 0; s < graph.poses.size(); ++s) {
    if (!graph.fixed[s]) {
      blockOf[s] = int(freeSlots.size());
      freeSlots.push_back(int(s));
    }
  }
  const std::size_t nb = freeSlots.size();
  for (int outer = 0; outer < params.outerIterations && nb > 0; ++outer) {
    const Timer timer;
    SolveIterationStats it;
    const QuadraticModel model = buildModel(input, graph, states, params);
    it.energy = modelEnergy(input, graph, model, states, params);
    it.modelSeconds = timer.seconds();

    // Per-pose blocks and right-hand sides (fixed neighbours moved to the right).
    std::vector<Block> blocks(nb);
    parallelFor(0, nb, [&](std::size_t k) {
      Block& B = blocks[k];
      B.slot = freeSlots[k];
      const auto& pt = model.poses[std::size_t(B.slot)];
      std::vector<Eigen::Triplet<double>> trip;
      trip.reserve(nv * 9 + input.mesh.edges.size() * 12);
      std::vector<Mat3d> D = pt.D;
      B.b = Vec::Zero(n);
      for (std::size_t i = 0; i < nv; ++i) B.b.segment<3>(3 * i) = pt.b[i];
      for (std::size_t e = 0; e < graph.edges.size(); ++e) {
        const auto& E = graph.edges[e];
        const auto& term = model.edges[e];
        if (E.p != B.slot && E.q != B.slot) continue;
        const bool isQ = E.q == B.slot;
        const int other = isQ ? E.p : E.q;
        for (std::size_t i = 0; i < nv; ++i) {
          D[i] += term.M[i];
          B.b.segment<3>(3 * i) += isQ ? Vec3d(term.m[i]) : Vec3d(-term.m[i]);
          if (graph.fixed[std::size_t(other)]) B.b.segment<3>(3 * i) += term.M[i] * states[std::size_t(other)].x[i];
        }
      }
      const double w = pt.shapeWeight;
      for (std::size_t k2 = 0; k2 < input.mesh.edges.size(); ++k2) {
        const auto [i, j] = input.mesh.edges[k2];
        for (int a = 0; a < 3; ++a) {
          if (w > 0) {
            trip.emplace_back(3 * i + a, 3 * i + a, w);
            trip.emplace_back(3 * j + a, 3 * j + a, w);
            trip.emplace_back(3 * i + a, 3 * j + a, -w);
            trip.emplace_back(3 * j + a, 3 * i + a, -w);
          }
          B.b[3 * j + a] += w * pt.l[k2][a];
          B.b[3 * i + a] -= w * pt.l[k2][a];
        }
      }
      for (std::size_t i = 0; i < nv; ++i) {
        for (int a = 0; a < 3; ++a) {
          for (int c = 0; c < 3; ++c) trip.emplace_back(3 * i + a, 3 * i + c, D[i](a, c));
        }
      }
      B.A.resize(n, n);
      B.A.setFromTriplets(trip.begin(), trip.end());
      B.ldlt = std::make_unique<Eigen::SimplicialLDLT<Sparse>>(B.A);
    });
    it.factorSeconds = timer.seconds() - it.modelSeconds;
    // Cross blocks: edges with both ends free.
    struct Cross {
      int a, b;  // blocks of p and q
      const std::vector<Mat3d>* M;
    };
    std::vector<Cross> cross;
    for (std::size_t e = 0; e < graph.edges.size(); ++e) {
      const int a = blockOf[std::size_t(graph.edges[e].p)], b = blockOf[std::size_t(graph.edges[e].q)];
      if (a >= 0 && b >= 0) cross.push_back({a, b, &model.edges[e].M});
    }
    auto apply = [&](const std::vector<Vec>& x, std::vector<Vec>& y) {
      parallelFor(0, nb, [&](std::size_t k) { y[k] = blocks[k].A * x[k]; });
      for (const Cross& c : cross) {
        for (std::size_t i = 0; i < nv; ++i) {
          const Mat3d& M = (*c.M)[i];
          y[std::size_t(c.a)].segment<3>(3 * i) -= M * x[std::size_t(c.b)].segment<3>(3 * i);
          y[std::size_t(c.b)].segment<3>(3 * i) -= M * x[std::size_t(c.a)].segment<3>(3 * i);
        }
      }
    };
    auto precondition = [&](const std::vector<Vec>& r, std::vector<Vec>& z) {
      parallelFor(0, nb, [&](std::size_t k) { z[k] = blocks[k].ldlt->solve(r[k]); });
    };
    std::vector<Vec> x(nb), r(nb), z(nb), p(nb), Ap(nb), b(nb);
    for (std::size_t k = 0; k < nb; ++k) {
      x[k] = Vec(n);
      const PoseState& S = states[std::size_t(freeSlots[k])];
      for (std::size_t i = 0; i < nv; ++i) x[k].segment<3>(3 * i) = S.x[i];
      b[k] = blocks[k].b;
    }
    apply(x, Ap);
    for (std::size_t k = 0; k < nb; ++k) r[k] = b[k] - Ap[k];
    const double bnorm = std::sqrt(std::max(dot(b, b), 1e-300));
    precondition(r, z);
    p = z;
    double rz = dot(r, z);
    int iter = 0;
    double rel = std::sqrt(dot(r, r)) / bnorm;
    while (iter < params.maxCgIterations && rel > params.cgTolerance) {
      apply(p, Ap);
      const double alpha = rz / dot(p, Ap);
      for (std::size_t k = 0; k < nb; ++k) {
        x[k] += alpha * p[k];
        r[k] -= alpha * Ap[k];
      }
      precondition(r, z);
      const double rzNew = dot(r, z);
      const double beta = rzNew / rz;
      rz = rzNew;
      for (std::size_t k = 0; k < nb; ++k) p[k] = z[k] + beta * p[k];
      ++iter;
      rel = std::sqrt(dot(r, r)) / bnorm;
    }
    it.cgIterations = iter;
    it.cgSeconds = timer.seconds() - it.modelSeconds - it.factorSeconds;
    it.cgResidual = rel;
    // Write back and update the rigid transforms (section 5.6).
    parallelFor(0, nb, [&](std::size_t k) {
      PoseState& S = states[std::size_t(freeSlots[k])];
      for (std::size_t i = 0; i < nv; ++i) S.x[i] = x[k].segment<3>(3 * i);
      if (!params.updateRigid || freeSlots[k] == graph.ground) return;
      std::vector<Vec3d> y(nv);
      for (std::size_t i = 0; i < nv; ++i) y[i] = S.world(i);
      fitRigid(input.mesh.artist, y, input.mesh.rigidity, S.R, S.t);
      for (std::size_t i = 0; i < nv; ++i) S.x[i] = S.R.transpose() * (y[i] - S.t);
    });
    it.seconds = timer.seconds();
    stats.iterations.push_back(it);
  }
  if (computeFinalEnergy) stats.finalEnergy = energyAt(input, graph, states, params);
  stats.seconds = total.seconds();
  return stats;
}

}  // namespace ira::capture
