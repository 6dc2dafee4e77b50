#pragma once
// Gaussian tree-reweighted sequential message passing (TRW-S; Kolmogorov 2006, "Convergent
// tree-reweighted message passing for energy minimization", here in its quadratic / Gaussian form)
// over a pairwise model of 3D variables, the inner loop of the paper's Lazy DDMS-TRWS (course notes
// lines 588-617, Algorithm 1: "Gaussian Tree-Reweighted Sequential message passing (TRW-S)
// [Kolmogorov 2006], adapted to allow the terms in the model to be constructed lazily").
//
// Model (all terms quadratic, x_s in R^3):
//   E(x) = sum_s (x_s^T P_s x_s - 2 h_s^T x_s) + sum_e ((x_t - x_s)^T M_e (x_t - x_s) - 2 (x_t - x_s)^T m_e)
// with e = (s, t). Both the correspondence term (2) (d = x_i^q - x_i^p) and the shape term (5)
// (d = x_j^p - x_i^p, M = lambda |F_p| I, m = M l_ij) have this form; wrap (8), ground (12) and
// edges to fixed poses are unaries.
//
// Messages are 3D quadratics m_{s->t}(x_t) = x_t^T A x_t - 2 a^T x_t. The belief of node s is
// Lambda_s = P_s + sum_u A_{u->s}, eta_s = h_s + sum_u a_{u->s}, mean Lambda_s^-1 eta_s ("stored
// as inverse covariance", notes 588). TRW-S update (Kolmogorov 2006, eq. for the sequential
// schedule): m_{s->t}(x_t) = min_{x_s} [gamma_s (belief_s) - m_{t->s} + theta_st(x_s, x_t)], with
// gamma_s = rho_st / rho_s = 1 / max(#earlier neighbours, #later neighbours) of s in the node
// order (the monotonic-chain edge appearance weights of Kolmogorov's section 5). Nodes are
// processed in the order; each sends to its later neighbours; `reverse()` flips the order (notes
// 615: "Reverse TRW-S ordering").
//
// Moot beliefs (notes 675): a node whose unary is zero and whose incoming messages are all moot has
// Lambda = 0 exactly; a message from such a node is moot (zero), so information spreads only from
// terms that are defined. Lazily defined terms: `setEdge` marks the edge, and when the later end
// of a marked edge is processed, the message from its earlier end is recomputed first.
#include <array>
#include <vector>

#include "ira/core/math.h"

namespace ira::capture {

// The pairwise quadratic model above (also the input of solveGaussianDirect).
struct GaussianPairwiseModel {
  struct Edge {
    int s = 0, t = 0;
    Mat3d M = Mat3d::Zero();
    Vec3d m = Vec3d::Zero();
  };
  std::vector<Mat3d> P;  // per node
  std::vector<Vec3d> h;
  std::vector<Edge> edges;
  std::size_t size() const { return P.size(); }
  double energy(const std::vector<Vec3d>& x) const;  // E(x), without constants
};

// The exact minimiser by a sparse direct solve (Eigen SimplicialLDLT of the 3N x 3N normal
// matrix): the reference the tests compare TRW-S to. Contract: the model is positive definite.
std::vector<Vec3d> solveGaussianDirect(const GaussianPairwiseModel& model);

class GaussianTrws {
 public:
  // `rank[s]` = position of node s in the forward order (a permutation of 0..N-1); the edges are
  // the structure (terms start undefined: M = 0, m = 0; unaries 0).
  GaussianTrws(std::vector<std::array<int, 2>> edges, std::vector<int> rank);

  std::size_t size() const { return rank_.size(); }
  void setUnary(int s, const Mat3d& P, const Vec3d& h);
  // Sets edge e's term and marks e (see above). Messages over e that were computed before (a warm
  // start) are re-expressed for the new term from their sender's cavity, i.e. the sender's
  // information without e (gamma_s belief_s - m_{t->s}); one whose cavity no longer gives a
  // positive definite J + M is dropped (moot).
  void setEdge(int e, const Mat3d& M, const Vec3d& m);
  // All terms of a GaussianPairwiseModel with the same edge list.
  void setModel(const GaussianPairwiseModel& model);

  // Processes node s (forward or reversed order as set): recomputes the marked messages from
  // its earlier neighbours, its belief and mean, then sends to its later neighbours.
  void process(int s);
  // Processes every node in the current order.
  void sweep();
  void reverse() { reversed_ = !reversed_; }
  bool reversed() const { return reversed_; }
  void resetMessages();  // all messages moot (the model changed); beliefs are kept
  // Force-preserving warm start: rememberMessageForces stores every node's mean x_bar and the
  // force of every message into it there, g = A x_bar - a (half the message's gradient); both
  // survive resetMessages and changeVariables. restoreMessageForces gives every defined message
  // the remembered force at x_bar with its current precision A: a = A x_bar - g, and forgets the
  // forces. Returns the number of messages restored.
  void rememberMessageForces();
  int restoreMessageForces();
  // Re-expresses node s in new coordinates x_new with x_old = T x_new + c (T a rotation): every
  // message into s, the cavities of the messages out of s and the stored belief
  // (A' = T^T A T, a' = T^T (a - A c); mean' = T^T (mean - c)),
  // so a warm start survives a change of head frame (solve_trws.h, rigid update). Touches only
  // what belongs to s: safe to call for different nodes in parallel.
  void changeVariables(int s, const Mat3d& T, const Vec3d& c);

  const Vec3d& mean(int s) const { return mean_[std::size_t(s)]; }
  const Mat3d& precision(int s) const { return lambda_[std::size_t(s)]; }
  bool moot(int s) const { return moot_[std::size_t(s)]; }
  // Sets a node's stored belief (the start, or a change of frame after a rigid update).
  void setBelief(int s, const Vec3d& mean, const Mat3d& precision, bool moot);
  double gamma(int s) const { return gamma_[std::size_t(s)]; }
  int failedMessages() const { return failed_; }  // J + M not positive definite (message dropped)

 private:
  struct Message {
    Mat3d A = Mat3d::Zero();
    Vec3d a = Vec3d::Zero();
    bool moot = true;
    // The sender's cavity the message was computed from (J, hh below; in the sender's variable).
    Mat3d J = Mat3d::Zero();
    Vec3d hh = Vec3d::Zero();
    bool hasCavity = false;
    Vec3d force = Vec3d::Zero();  // remembered force (rememberMessageForces)
    bool hasForce = false;
  };
  struct Incidence {
    int edge, other;
    bool isS;  // this node is the edge's s
  };
  bool earlier(int u, int s) const { return reversed_ ? rank_[std::size_t(u)] > rank_[std::size_t(s)] : rank_[std::size_t(u)] < rank_[std::size_t(s)]; }
  Message& incoming(const Incidence& inc) { return inc.isS ? toS_[std::size_t(inc.edge)] : toT_[std::size_t(inc.edge)]; }
  void belief(int s, Mat3d& L, Vec3d& eta, bool& moot) const;
  void send(int from, const Incidence& toward, const Mat3d& L, const Vec3d& eta);
  // out = the message over edge e from the stored cavity with the edge's current term.
  void fromCavity(std::size_t e, bool senderIsS, Message& out);

  std::vector<std::array<int, 2>> edges_;
  std::vector<int> rank_;
  std::vector<int> order_;
  std::vector<std::vector<Incidence>> adj_;
  std::vector<double> gamma_;
  std::vector<Mat3d> P_, M_;
  std::vector<Vec3d> h_, m_;
  std::vector<bool> unaryZero_, edgeDefined_, marked_;
  std::vector<Message> toT_, toS_;  // per edge: s -> t and t -> s
  std::vector<Mat3d> lambda_;
  std::vector<Vec3d> mean_;
  std::vector<bool> moot_;
  std::vector<Vec3d> anchor_;  // rememberMessageForces: the means the forces were taken at
  bool reversed_ = false;
  int failed_ = 0;
};

}  // namespace ira::capture
