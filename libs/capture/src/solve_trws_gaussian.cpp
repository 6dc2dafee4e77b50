#include "ira/capture/solve_trws_gaussian.h"

#include <Eigen/Cholesky>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "ira/core/check.h"

namespace ira::capture {

namespace {

bool isZero(const Mat3d& M, const Vec3d& v) { return M.isZero(0.0) && v.isZero(0.0); }

}  // namespace

double GaussianPairwiseModel::energy(const std::vector<Vec3d>& x) const {
  double e = 0;
  for (std::size_t s = 0; s < P.size(); ++s) e += x[s].dot(P[s] * x[s]) - 2 * h[s].dot(x[s]);
  for (const Edge& E : edges) {
    const Vec3d d = x[std::size_t(E.t)] - x[std::size_t(E.s)];
    e += d.dot(E.M * d) - 2 * d.dot(E.m);
  }
  return e;
}

std::vector<Vec3d> solveGaussianDirect(const GaussianPairwiseModel& model) {
  const int n = int(model.size());
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
  auto add = [&](int r, int c, const Mat3d& M) {
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < 3; ++k) trip.emplace_back(3 * r + a, 3 * c + k, M(a, k));
    }
  };
  for (int s = 0; s < n; ++s) {
    add(s, s, model.P[std::size_t(s)]);
    b.segment<3>(3 * s) += model.h[std::size_t(s)];
  }
  for (const auto& E : model.edges) {
    add(E.s, E.s, E.M);
    add(E.t, E.t, E.M);
    add(E.s, E.t, -E.M);
    add(E.t, E.s, -E.M);
    b.segment<3>(3 * E.t) += E.m;
    b.segment<3>(3 * E.s) -= E.m;
  }
  Eigen::SparseMatrix<double> A(3 * n, 3 * n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  IRA_CHECK(ldlt.info() == Eigen::Success, "solveGaussianDirect: factorisation failed");
  const Eigen::VectorXd x = ldlt.solve(b);
  std::vector<Vec3d> out(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) out[std::size_t(s)] = x.segment<3>(3 * s);
  return out;
}

GaussianTrws::GaussianTrws(std::vector<std::array<int, 2>> edges, std::vector<int> rank)
    : edges_(std::move(edges)), rank_(std::move(rank)) {
  const std::size_t n = rank_.size(), ne = edges_.size();
  order_.assign(n, -1);
  for (std::size_t s = 0; s < n; ++s) {
    IRA_CHECK(rank_[s] >= 0 && std::size_t(rank_[s]) < n && order_[std::size_t(rank_[s])] < 0,
              "GaussianTrws: rank must be a permutation");
    order_[std::size_t(rank_[s])] = int(s);
  }
  adj_.resize(n);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto [s, t] = edges_[e];
    IRA_CHECK(s != t && s >= 0 && t >= 0 && std::size_t(s) < n && std::size_t(t) < n, "GaussianTrws: bad edge");
    adj_[std::size_t(s)].push_back({int(e), t, true});
    adj_[std::size_t(t)].push_back({int(e), s, false});
  }
  gamma_.assign(n, 1.0);
  for (std::size_t s = 0; s < n; ++s) {
    int before = 0, after = 0;
    for (const Incidence& inc : adj_[s]) (rank_[std::size_t(inc.other)] < rank_[s] ? before : after)++;
    gamma_[s] = 1.0 / double(std::max(1, std::max(before, after)));
  }
  P_.assign(n, Mat3d::Zero());
  h_.assign(n, Vec3d::Zero());
  unaryZero_.assign(n, true);
  M_.assign(ne, Mat3d::Zero());
  m_.assign(ne, Vec3d::Zero());
  edgeDefined_.assign(ne, false);
  marked_.assign(ne, false);
  toT_.assign(ne, Message{});
  toS_.assign(ne, Message{});
  lambda_.assign(n, Mat3d::Zero());
  mean_.assign(n, Vec3d::Zero());
  moot_.assign(n, true);
}

void GaussianTrws::setUnary(int s, const Mat3d& P, const Vec3d& h) {
  P_[std::size_t(s)] = P;
  h_[std::size_t(s)] = h;
  unaryZero_[std::size_t(s)] = isZero(P, h);
}

void GaussianTrws::setEdge(int e, const Mat3d& M, const Vec3d& m) {
  const std::size_t k = std::size_t(e);
  M_[k] = M;
  m_[k] = m;
  edgeDefined_[k] = !isZero(M, m);
  marked_[k] = true;
  if (toT_[k].hasCavity) fromCavity(k, true, toT_[k]);
  if (toS_[k].hasCavity) fromCavity(k, false, toS_[k]);
}

// A = M - M K M, a = mm + M K (hh - mm), K = (J + M)^-1 (see send).
void GaussianTrws::fromCavity(std::size_t e, bool senderIsS, Message& out) {
  out.A = Mat3d::Zero();
  out.a = Vec3d::Zero();
  out.moot = true;
  if (!edgeDefined_[e]) return;
  const Mat3d& M = M_[e];
  const Vec3d mm = senderIsS ? m_[e] : Vec3d(-m_[e]);
  const Mat3d JM = out.J + M;
  const Eigen::LLT<Mat3d> llt(0.5 * (JM + JM.transpose()));
  if (llt.info() != Eigen::Success) {
    ++failed_;
    out.hasCavity = false;
    return;
  }
  const Mat3d MK = M * llt.solve(Mat3d::Identity());
  const Mat3d A = M - MK * M;
  out.A = 0.5 * (A + A.transpose());
  out.a = mm + MK * (out.hh - mm);
  out.moot = false;
}

void GaussianTrws::setModel(const GaussianPairwiseModel& model) {
  IRA_CHECK(model.size() == size() && model.edges.size() == edges_.size(), "GaussianTrws::setModel: sizes differ");
  for (std::size_t s = 0; s < size(); ++s) setUnary(int(s), model.P[s], model.h[s]);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    IRA_CHECK(model.edges[e].s == edges_[e][0] && model.edges[e].t == edges_[e][1], "GaussianTrws::setModel: edges differ");
    setEdge(int(e), model.edges[e].M, model.edges[e].m);
  }
}

void GaussianTrws::resetMessages() {
  for (auto* v : {&toT_, &toS_}) {
    for (Message& msg : *v) {
      Message fresh;
      fresh.force = msg.force;
      fresh.hasForce = msg.hasForce;
      msg = fresh;
    }
  }
  std::fill(marked_.begin(), marked_.end(), true);
}

void GaussianTrws::rememberMessageForces() {
  anchor_ = mean_;
  for (std::size_t s = 0; s < size(); ++s) {
    for (const Incidence& inc : adj_[s]) {
      Message& msg = incoming(inc);
      msg.hasForce = !msg.moot;
      if (msg.hasForce) msg.force = msg.A * anchor_[s] - msg.a;
    }
  }
}

int GaussianTrws::restoreMessageForces() {
  int restored = 0;
  for (std::size_t s = 0; s < size() && anchor_.size() == size(); ++s) {
    for (const Incidence& inc : adj_[s]) {
      Message& msg = incoming(inc);
      if (msg.hasForce && !msg.moot) {
        msg.a = msg.A * anchor_[s] - msg.force;
        ++restored;
      }
      msg.hasForce = false;
    }
  }
  return restored;
}

void GaussianTrws::changeVariables(int s, const Mat3d& T, const Vec3d& c) {
  for (const Incidence& inc : adj_[std::size_t(s)]) {
    Message& msg = incoming(inc);
    if (!msg.moot) {
      msg.a = T.transpose() * (msg.a - msg.A * c);
      msg.A = T.transpose() * msg.A * T;
    }
    if (msg.hasForce) msg.force = T.transpose() * msg.force;
    Message& out = inc.isS ? toT_[std::size_t(inc.edge)] : toS_[std::size_t(inc.edge)];
    if (out.hasCavity) {
      out.hh = T.transpose() * (out.hh - out.J * c);
      out.J = T.transpose() * out.J * T;
    }
  }
  if (anchor_.size() == size()) anchor_[std::size_t(s)] = T.transpose() * (anchor_[std::size_t(s)] - c);
  Mat3d& L = lambda_[std::size_t(s)];
  L = T.transpose() * L * T;
  mean_[std::size_t(s)] = T.transpose() * (mean_[std::size_t(s)] - c);
}

void GaussianTrws::setBelief(int s, const Vec3d& mean, const Mat3d& precision, bool moot) {
  mean_[std::size_t(s)] = mean;
  lambda_[std::size_t(s)] = precision;
  moot_[std::size_t(s)] = moot;
}

void GaussianTrws::belief(int s, Mat3d& L, Vec3d& eta, bool& moot) const {
  L = P_[std::size_t(s)];
  eta = h_[std::size_t(s)];
  moot = unaryZero_[std::size_t(s)];
  for (const Incidence& inc : adj_[std::size_t(s)]) {
    const Message& msg = inc.isS ? toS_[std::size_t(inc.edge)] : toT_[std::size_t(inc.edge)];
    if (msg.moot) continue;
    L += msg.A;
    eta += msg.a;
    moot = false;
  }
}

// m_{from->to}(x_to) = min_x [gamma (x^T L x - 2 eta^T x) - m_{to->from}(x) + theta(x, x_to)],
// theta = (x_to - x)^T M (x_to - x) - 2 (x_to - x)^T mm (mm = m or -m by orientation):
// A = M - M K M, a = mm + M K (hh - mm), K = (J + M)^-1, J = gamma L - A_back, hh = gamma eta - a_back.
void GaussianTrws::send(int from, const Incidence& toward, const Mat3d& L, const Vec3d& eta) {
  const std::size_t e = std::size_t(toward.edge);
  Message& out = toward.isS ? toT_[e] : toS_[e];
  const Message& back = toward.isS ? toS_[e] : toT_[e];
  marked_[e] = false;
  {
    Message fresh;
    fresh.force = out.force;
    fresh.hasForce = out.hasForce;
    out = fresh;
  }
  if (!edgeDefined_[e]) return;
  // Moot sender: nothing but the receiver's own message reaches it.
  bool senderMoot = unaryZero_[std::size_t(from)];
  if (senderMoot) {
    for (const Incidence& inc : adj_[std::size_t(from)]) {
      if (inc.edge == toward.edge) continue;
      const Message& msg = inc.isS ? toS_[std::size_t(inc.edge)] : toT_[std::size_t(inc.edge)];
      if (!msg.moot) {
        senderMoot = false;
        break;
      }
    }
  }
  if (senderMoot) return;
  const double g = gamma_[std::size_t(from)];
  Mat3d J = g * L;
  Vec3d hh = g * eta;
  if (!back.moot) {
    J -= back.A;
    hh -= back.a;
  }
  out.J = J;
  out.hh = hh;
  out.hasCavity = true;
  fromCavity(e, toward.isS, out);
}

void GaussianTrws::process(int s) {
  for (const Incidence& inc : adj_[std::size_t(s)]) {
    if (!marked_[std::size_t(inc.edge)] || !earlier(inc.other, s)) continue;
    // The message from the earlier end, with the edge's current term.
    Mat3d L;
    Vec3d eta;
    bool moot = false;
    belief(inc.other, L, eta, moot);
    const Incidence back{inc.edge, s, !inc.isS};
    send(inc.other, back, L, eta);
  }
  Mat3d L;
  Vec3d eta;
  bool moot = false;
  belief(s, L, eta, moot);
  lambda_[std::size_t(s)] = L;
  moot_[std::size_t(s)] = moot;
  if (!moot) {
    const Mat3d Ls = 0.5 * (L + L.transpose());
    const Eigen::LLT<Mat3d> llt(Ls);
    if (llt.info() == Eigen::Success && Ls.determinant() > 1e-30 * std::pow(1.0 + Ls.trace(), 3)) {
      mean_[std::size_t(s)] = llt.solve(eta);
    } else {
      // A singular belief (a direction that no defined term constrains yet): a tiny pull towards
      // the previous mean keeps that direction in place.
      const double delta = 1e-10 * (1.0 + L.trace());
      const Eigen::LLT<Mat3d> reg(Ls + delta * Mat3d::Identity());
      if (reg.info() == Eigen::Success) mean_[std::size_t(s)] = reg.solve(eta + delta * mean_[std::size_t(s)]);
    }
  }
  for (const Incidence& inc : adj_[std::size_t(s)]) {
    if (!earlier(inc.other, s)) send(s, inc, L, eta);
  }
}

void GaussianTrws::sweep() {
  const std::size_t n = size();
  for (std::size_t k = 0; k < n; ++k) process(order_[reversed_ ? n - 1 - k : k]);
}

}  // namespace ira::capture
