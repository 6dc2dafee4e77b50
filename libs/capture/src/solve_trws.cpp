#include "ira/capture/solve_trws.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "ira/capture/solve_trws_gaussian.h"
#include "ira/capture/solve_trws_model.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"

namespace ira::capture {

namespace {

// The state of one Lazy DDMS-TRWS run: the pose-major node layout, the engine and the lazily
// built terms of the current outer iteration.
class LazySolver {
 public:
  LazySolver(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
             const SolveParams& params)
      : in_(input), g_(graph), states_(states), params_(params), nv_(input.mesh.size()) {
    blockOf_.assign(g_.poses.size(), -1);
    for (std::size_t s = 0; s < g_.poses.size(); ++s) {
      if (!g_.fixed[s]) free_.push_back(int(s));
    }
    // Pose-major order: static poses first, then frames in temporal order (notes 590).
    std::stable_sort(free_.begin(), free_.end(), [&](int a, int b) {
      const SolvePoseId& A = g_.poses[std::size_t(a)];
      const SolvePoseId& B = g_.poses[std::size_t(b)];
      if (A.isStatic != B.isStatic) return A.isStatic;
      return A.index < B.index;
    });
    for (std::size_t k = 0; k < free_.size(); ++k) blockOf_[std::size_t(free_[k])] = int(k);
    std::vector<std::array<int, 2>> edges;
    const auto& me = in_.mesh.edges;
    shape0_.resize(free_.size());
    for (std::size_t k = 0; k < free_.size(); ++k) {
      shape0_[k] = int(edges.size());
      for (const auto& [i, j] : me) edges.push_back({node(int(k), i), node(int(k), j)});
    }
    corr0_.assign(g_.edges.size(), -1);
    for (std::size_t e = 0; e < g_.edges.size(); ++e) {
      const int a = blockOf_[std::size_t(g_.edges[e].p)], b = blockOf_[std::size_t(g_.edges[e].q)];
      if (a < 0 || b < 0) continue;
      corr0_[e] = int(edges.size());
      for (std::size_t i = 0; i < nv_; ++i) edges.push_back({node(a, i), node(b, i)});
    }
    std::vector<int> rank(free_.size() * nv_);
    for (std::size_t n = 0; n < rank.size(); ++n) rank[n] = int(n);
    engine_ = std::make_unique<GaussianTrws>(std::move(edges), std::move(rank));
    for (std::size_t k = 0; k < free_.size(); ++k) {
      for (std::size_t i = 0; i < nv_; ++i) engine_->setBelief(node(int(k), i), states_[std::size_t(free_[k])].x[i], Mat3d::Zero(), true);
    }
    incident_.resize(g_.poses.size());
    for (std::size_t e = 0; e < g_.edges.size(); ++e) {
      incident_[std::size_t(g_.edges[e].p)].push_back(int(e));
      incident_[std::size_t(g_.edges[e].q)].push_back(int(e));
    }
    degree_ = g_.degree();
    vis_.resize(g_.poses.size());
  }

  std::size_t blocks() const { return free_.size(); }
  int nodes() const { return int(free_.size() * nv_); }
  GaussianTrws& engine() { return *engine_; }

  // Outer iteration start: every term undefined (Algorithm 1, "reset the model"); the messages are
  // dropped only when `dropMessages` (otherwise they are the warm start of the inner loop).
  void resetModel(bool dropMessages) {
    dir_.assign(g_.edges.size(), {});
    defined_.assign(g_.edges.size(), {false, false});
    sumM_.assign(g_.edges.size(), {});
    wrap_.assign(g_.poses.size(), {});
    wrapDefined_.assign(g_.poses.size(), false);
    shapeDefined_.assign(g_.poses.size(), false);
    // Kept messages: every term of a pose is rebuilt at its first visit (all poses are known after
    // the first outer iteration), so the engine keeps the old terms until then.
    if (dropMessages) {
      engine_->resetMessages();
      for (std::size_t e = 0; e < engine_edgeCount(); ++e) engine_->setEdge(int(e), Mat3d::Zero(), Vec3d::Zero());
    }
    for (std::size_t k = 0; k < free_.size(); ++k) setUnary(free_[k]);
  }

  // The eager model: buildModel around the current states, every term at once.
  void setFullModel(const QuadraticModel& model, bool dropMessages) {
    if (dropMessages) engine_->resetMessages();
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const int s = free_[k];
      const auto& pt = model.poses[std::size_t(s)];
      std::vector<Mat3d> P = pt.D;
      std::vector<Vec3d> h = pt.b;
      for (int e : incident_[std::size_t(s)]) {
        const auto& E = g_.edges[std::size_t(e)];
        const int other = E.p == s ? E.q : E.p;
        if (!g_.fixed[std::size_t(other)]) continue;
        addFixed(s, E, model.edges[std::size_t(e)].M, model.edges[std::size_t(e)].m, P, h);
      }
      for (std::size_t i = 0; i < nv_; ++i) engine_->setUnary(node(int(k), i), P[i], h[i]);
      const double w = pt.shapeWeight;
      for (std::size_t kk = 0; kk < in_.mesh.edges.size(); ++kk) {
        engine_->setEdge(shape0_[k] + int(kk), w * Mat3d::Identity(), w > 0 ? Vec3d(w * pt.l[kk]) : Vec3d::Zero());
      }
    }
    for (std::size_t e = 0; e < g_.edges.size(); ++e) {
      if (corr0_[e] < 0) continue;
      for (std::size_t i = 0; i < nv_; ++i) engine_->setEdge(corr0_[e] + int(i), model.edges[e].M[i], model.edges[e].m[i]);
    }
  }

  // Algorithm 1, "update model where possible", at the visit of slot p.
  double updateModel(int p) {
    const Timer timer;
    for (int e : incident_[std::size_t(p)]) {
      const auto& E = g_.edges[std::size_t(e)];
      bool changed = false;
      for (int d = 0; d < 2; ++d) {
        const int source = d == 0 ? E.p : E.q;
        if (defined_[std::size_t(e)][std::size_t(d)] || !known(source)) continue;
        // A relit, posed source: p's images on this edge show p moved by (sourceR, sourceT), in both
        // directions (as buildModel, solve_energy.cpp); background segmentation from p's images.
        PoseState posed;
        std::vector<std::vector<float>> posedVis;
        if (E.posedSource) {
          posed = states_[std::size_t(E.p)];
          posed.R = E.sourceR * posed.R;
          posed.t = E.sourceR * posed.t + E.sourceT;
          if (d == 0) posedVis = softVisibility(in_, posed, params_.visibilityToleranceCm);
        }
        const PoseState& P = E.posedSource ? posed : states_[std::size_t(E.p)];
        const PoseState& Q = states_[std::size_t(E.q)];
        std::vector<image::Image> segmentation;
        if (segmentsBackground(in_, params_)) {
          for (std::size_t c = 0; c < in_.cameras.size() && c < E.views->size(); ++c) {
            const image::Image& flow = (*E.views)[c].flow;
            segmentation.push_back(flow.empty() ? image::Image() : backgroundWeight(in_, P, in_.cameras[c], flow));
          }
        }
        dir_[std::size_t(e)][std::size_t(d)] =
            buildCorrDirection(in_, *E.views, d == 0, d == 0 ? P : Q, d == 0 ? Q : P,
                               d == 0 && E.posedSource ? posedVis : visibility(source), weights(source), params_,
                               segmentation);
        defined_[std::size_t(e)][std::size_t(d)] = true;
        changed = true;
      }
      if (!changed) continue;
      const std::vector<Mat3d> M = edgeM(e);
      sumM_[std::size_t(e)] = M;
      if (corr0_[std::size_t(e)] >= 0) {
        const std::vector<Vec3d> m = edgem(e);
        for (std::size_t i = 0; i < nv_; ++i) engine_->setEdge(corr0_[std::size_t(e)] + int(i), M[i], m[i]);
      }
    }
    const SolvePoseId id = g_.poses[std::size_t(p)];
    if (id.isStatic && !wrapDefined_[std::size_t(p)] && known(p)) {
      wrap_[std::size_t(p)] = buildWrapTerm(in_, id.index, states_[std::size_t(p)], visibility(p), weights(p),
                                            double(degree_[std::size_t(p)]), params_);
      wrapDefined_[std::size_t(p)] = true;
    }
    if (!shapeDefined_[std::size_t(p)] && params_.lambda > 0) {
      std::vector<ShapeNeighbour> nb;
      for (int e : incident_[std::size_t(p)]) {
        const auto& E = g_.edges[std::size_t(e)];
        const int q = E.p == p ? E.q : E.p;
        if (!known(q) || sumM_.size() <= std::size_t(e) || sumM_[std::size_t(e)].empty()) continue;
        nb.push_back({&states_[std::size_t(q)].x, &sumM_[std::size_t(e)]});
      }
      if (!nb.empty()) {
        const std::vector<Vec3d> l = shapeTargets(in_, nb, params_);
        const double w = params_.lambda * double(degree_[std::size_t(p)]);
        const int k = blockOf_[std::size_t(p)];
        for (std::size_t kk = 0; kk < l.size(); ++kk) engine_->setEdge(shape0_[std::size_t(k)] + int(kk), w * Mat3d::Identity(), w * l[kk]);
        shapeDefined_[std::size_t(p)] = true;
      }
    }
    setUnary(p);
    return timer.seconds();
  }

  // Passes the messages of slot p's vertices in the current order; the means go to the states.
  void processPose(int p) {
    const int k = blockOf_[std::size_t(p)];
    const bool rev = engine_->reversed();
    for (std::size_t n = 0; n < nv_; ++n) engine_->process(node(k, rev ? nv_ - 1 - n : n));
    PoseState& S = states_[std::size_t(p)];
    for (std::size_t i = 0; i < nv_; ++i) S.x[i] = engine_->mean(node(k, i));
    vis_[std::size_t(p)].reset();
  }

  const std::vector<int>& freeSlots() const { return free_; }

  // Section 5.6 after an outer iteration: the weighted SVD fit of the artist mesh to the world
  // estimate; beliefs re-expressed in the new head frame.
  void updateRigid() {
    parallelFor(0, free_.size(), [&](std::size_t k) {
      const int s = free_[k];
      if (s == g_.ground) return;
      PoseState& S = states_[std::size_t(s)];
      std::vector<Vec3d> y(nv_);
      std::vector<double> w(nv_);
      double wsum = 0;
      for (std::size_t i = 0; i < nv_; ++i) {
        y[i] = S.world(i);
        w[i] = engine_->moot(node(int(k), i)) ? 0.0 : in_.mesh.rigidity[i];
        wsum += w[i];
      }
      if (wsum <= 0) return;
      Mat3d R;
      Vec3d t;
      fitRigid(in_.mesh.artist, y, w, R, t);
      // x_old = T x_new + c keeps every world position.
      const Mat3d T = S.R.transpose() * R;
      const Vec3d c = S.R.transpose() * (t - S.t);
      S.R = R;
      S.t = t;
      for (std::size_t i = 0; i < nv_; ++i) {
        S.x[i] = R.transpose() * (y[i] - t);
        engine_->changeVariables(node(int(k), i), T, c);
      }
    });
    std::fill(vis_.begin(), vis_.end(), std::nullopt);
  }

 private:
  int node(int block, std::size_t i) const { return block * int(nv_) + int(i); }
  std::size_t engine_edgeCount() const {
    std::size_t n = free_.size() * in_.mesh.edges.size();
    for (int c : corr0_) {
      if (c >= 0) n += nv_;
    }
    return n;
  }
  // (Sigma^p)^-1 != 0 (notes 603): a fixed pose, or a free pose with a belief that is not moot.
  bool known(int s) const {
    const int k = blockOf_[std::size_t(s)];
    if (k < 0) return true;
    for (std::size_t i = 0; i < nv_; ++i) {
      if (!engine_->moot(node(k, i))) return true;
    }
    return false;
  }
  std::vector<double> weights(int s) const {
    const int k = blockOf_[std::size_t(s)];
    std::vector<double> w(nv_, 1.0);
    if (k < 0) return w;
    for (std::size_t i = 0; i < nv_; ++i) {
      const int n = node(k, i);
      w[i] = engine_->moot(n) ? 0.0 : precisionWeight(engine_->precision(n));
    }
    return w;
  }
  const std::vector<std::vector<float>>& visibility(int s) {
    auto& v = vis_[std::size_t(s)];
    if (!v) v = softVisibility(in_, states_[std::size_t(s)], params_.visibilityToleranceCm);
    return *v;
  }
  std::vector<Mat3d> edgeM(int e) const {
    std::vector<Mat3d> M(nv_, Mat3d::Zero());
    for (int d = 0; d < 2; ++d) {
      if (!defined_[std::size_t(e)][std::size_t(d)]) continue;
      for (std::size_t i = 0; i < nv_; ++i) M[i] += dir_[std::size_t(e)][std::size_t(d)].M[i];
    }
    return M;
  }
  std::vector<Vec3d> edgem(int e) const {
    std::vector<Vec3d> m(nv_, Vec3d::Zero());
    for (int d = 0; d < 2; ++d) {
      if (!defined_[std::size_t(e)][std::size_t(d)]) continue;
      for (std::size_t i = 0; i < nv_; ++i) m[i] += dir_[std::size_t(e)][std::size_t(d)].m[i];
    }
    return m;
  }
  // An edge to a fixed pose is a unary of the free end (d = x^q - x^p).
  void addFixed(int s, const SolveGraph::Edge& E, const std::vector<Mat3d>& M, const std::vector<Vec3d>& m,
                std::vector<Mat3d>& P, std::vector<Vec3d>& h) const {
    const bool isQ = E.q == s;
    const PoseState& O = states_[std::size_t(isQ ? E.p : E.q)];
    for (std::size_t i = 0; i < nv_; ++i) {
      P[i] += M[i];
      h[i] += M[i] * O.x[i] + (isQ ? Vec3d(m[i]) : Vec3d(-m[i]));
    }
  }
  // Ground (12) + wrap (8) + the defined correspondences to fixed poses.
  void setUnary(int s) {
    std::vector<Mat3d> P(nv_, Mat3d::Zero());
    std::vector<Vec3d> h(nv_, Vec3d::Zero());
    if (s == g_.ground && params_.gamma > 0) {
      const double w = params_.gamma * double(degree_[std::size_t(s)]);
      for (std::size_t i = 0; i < nv_; ++i) {
        P[i] += w * Mat3d::Identity();
        h[i] += w * in_.mesh.artist[i];
      }
    }
    if (!wrap_[std::size_t(s)].D.empty()) {
      for (std::size_t i = 0; i < nv_; ++i) {
        P[i] += wrap_[std::size_t(s)].D[i];
        h[i] += wrap_[std::size_t(s)].b[i];
      }
    }
    for (int e : incident_[std::size_t(s)]) {
      const auto& E = g_.edges[std::size_t(e)];
      const int other = E.p == s ? E.q : E.p;
      if (!g_.fixed[std::size_t(other)] || (!defined_[std::size_t(e)][0] && !defined_[std::size_t(e)][1])) continue;
      addFixed(s, E, edgeM(e), edgem(e), P, h);
    }
    const int k = blockOf_[std::size_t(s)];
    for (std::size_t i = 0; i < nv_; ++i) engine_->setUnary(node(k, i), P[i], h[i]);
  }

  const SolveInput& in_;
  const SolveGraph& g_;
  std::vector<PoseState>& states_;
  const SolveParams& params_;
  std::size_t nv_;
  std::vector<int> free_, blockOf_, shape0_, corr0_, degree_;
  std::vector<std::vector<int>> incident_;
  std::unique_ptr<GaussianTrws> engine_;
  std::vector<std::array<CorrDirection, 2>> dir_;
  std::vector<std::array<bool, 2>> defined_;
  std::vector<std::vector<Mat3d>> sumM_;
  std::vector<WrapTerm> wrap_;
  std::vector<bool> wrapDefined_, shapeDefined_;
  std::vector<std::optional<std::vector<std::vector<float>>>> vis_;
};

}  // namespace

SolveStats minimizeEnergyTrws(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                              const SolveParams& params, const TrwsParams& trws, bool computeFinalEnergy,
                              std::vector<TrwsIterationStats>* detail) {
  IRA_CHECK(states.size() == graph.poses.size(), "minimizeEnergyTrws: one state per slot");
  const Timer total;
  SolveStats stats;
  LazySolver solver(input, graph, states, params);
  const std::size_t nb = solver.blocks();
  const int nodes = solver.nodes();
  for (int outer = 0; outer < params.outerIterations && nb > 0; ++outer) {
    const Timer timer;
    SolveIterationStats it;
    TrwsIterationStats ti;
    it.energy = energyAt(input, graph, states, params);
    const int failedBefore = solver.engine().failedMessages();
    if (trws.lazy) {
      solver.resetModel(!trws.keepMessages);
    } else {
      solver.setFullModel(buildModel(input, graph, states, params), !trws.keepMessages);
    }
    double modelSeconds = timer.seconds();
    std::vector<Vec3d> prev(static_cast<std::size_t>(nodes));
    for (int n = 0; n < nodes; ++n) prev[std::size_t(n)] = solver.engine().mean(n);
    std::vector<double> move(static_cast<std::size_t>(nodes));
    const bool restoreForces = outer > 0 && trws.forceWarmStartSweeps > 0 && !trws.keepMessages;
    for (int sweep = 1; sweep <= trws.maxSweeps; ++sweep) {
      const auto& slots = solver.freeSlots();
      const bool rev = solver.engine().reversed();
      for (std::size_t k = 0; k < nb; ++k) {
        const int p = slots[rev ? nb - 1 - k : k];
        if (trws.lazy) modelSeconds += solver.updateModel(p);
        solver.processPose(p);
      }
      solver.engine().reverse();
      if (restoreForces && sweep == trws.forceWarmStartSweeps) ti.restoredMessages = solver.engine().restoreMessageForces();
      int converged = 0;
      for (int n = 0; n < nodes; ++n) {
        const Vec3d& x = solver.engine().mean(n);
        move[std::size_t(n)] = (x - prev[std::size_t(n)]).norm();
        if (move[std::size_t(n)] < trws.convergedMoveCm) ++converged;
        prev[std::size_t(n)] = x;
      }
      ti.sweeps = sweep;
      ti.convergedFraction = double(converged) / double(std::max(1, nodes));
      ti.sweepConverged.push_back(ti.convergedFraction);
      std::nth_element(move.begin(), move.begin() + std::ptrdiff_t(move.size() / 2), move.end());
      ti.sweepMedianMoveCm.push_back(move.empty() ? 0.0 : move[move.size() / 2]);
      if (sweep >= trws.minSweeps && (!restoreForces || sweep > trws.forceWarmStartSweeps) &&
          ti.convergedFraction >= trws.convergedFraction) {
        break;
      }
    }
    ti.capped = ti.convergedFraction < trws.convergedFraction;
    ti.failedMessages = solver.engine().failedMessages() - failedBefore;
    it.cgIterations = ti.sweeps;
    it.cgResidual = 1.0 - ti.convergedFraction;
    it.modelSeconds = modelSeconds;
    it.cgSeconds = timer.seconds() - modelSeconds;
    if (trws.forceWarmStartSweeps > 0 && !trws.keepMessages) solver.engine().rememberMessageForces();
    if (params.updateRigid) solver.updateRigid();
    it.seconds = timer.seconds();
    stats.iterations.push_back(it);
    if (detail) detail->push_back(ti);
  }
  if (computeFinalEnergy) stats.finalEnergy = energyAt(input, graph, states, params);
  stats.seconds = total.seconds();
  return stats;
}

}  // namespace ira::capture
