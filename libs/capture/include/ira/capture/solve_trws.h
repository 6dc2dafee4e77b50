#pragma once
// Lazy DDMS-TRWS (course notes lines 586-617, Algorithm 1; Fyffe et al. 2014 section 5.1): the
// paper's minimiser of the energy (1) (solve_energy.h), the alternative to the Gauss-Newton + PCG
// solve of solve_minimize.h (`SolveMethod::kTrws`).
//
// * Beliefs: one 3D Gaussian per vertex and free pose (mean x_bar_i^p, inverse covariance
//   Lambda_i^p = Sigma_i^-1), all initialised moot (Lambda = 0, notes 675).
// * Outer (DDMS) loop, `SolveParams::outerIterations` (6, notes 588): the model is reset
//   (every E_corr^pq, E_shape^p, E_wrap^p undefined) and, by default, all messages dropped;
//   beliefs are kept. Algorithm 1 resets only the model; what happens to the messages is a choice
//   (TrwsParams):
//   - default: dropped (every inner loop starts its messages from zero);
//   - `keepMessages`: kept as they are (re-expressed through term changes from their sender's
//     cavity, solve_trws_gaussian.h setEdge). Measured on the speech_8s data test: the message
//     passing diverges in the second outer iteration (millions of non positive definite J + M,
//     E ~ 1e20), also without the rigid update and with all messages halved (A and a x 0.5);
//   - `forceWarmStartSweeps` = K > 0 (force-preserving warm start): dropped, and after K sweeps of
//     the new inner loop every message gets back the force it exerted at the end of the previous
//     outer iteration, with its new precision (GaussianTrws::restoreMessageForces). The
//     precisions regrow from zero as in the default (stable); the low-frequency information the
//     previous inner loop built up is not lost; the fixed point of a given model is the same.
// * Inner TRW-S loop (solve_trws_gaussian.h), until 95 % of the vertex-poses move less than
//   0.01 mm in a sweep (notes 588) or `maxSweeps`: poses in pose-major order, static poses first
//   then frames in temporal order, reversed after every sweep (notes 615). At each pose p, the
//   terms are built where possible from the current beliefs (lazy model construction, notes
//   601-610): E_corr^pq when p is not moot, E_corr^qp when q is not moot, E_wrap^p when p is not
//   moot, E_shape^p once a graph neighbour is not moot; then the messages of p's vertices are
//   passed. The ground term (12) is defined from the start: it is where the information comes
//   from. Fixed poses (keyframes of an in-between span) are known, never moot.
// * The precision of (4) and of (11) is weighted by min(1, det(Sigma_i^p)^(-1/3)) =
//   min(1, det(Lambda_i^p)^(1/3)) of the source vertex's belief (notes 633: "a large covariance
//   Sigma_i^p inversely influences the precision of the model"), so correspondences first carry
//   the ground term outward and later blend all sources.
// * Rigid transforms (section 5.6): updated by the weighted SVD (fitRigid, weights r_i) after each
//   outer iteration, for every free pose but the neutral; Algorithm 1 updates (R_p, t_p) after each
//   pose visit, but a change of head frame in the middle of an outer iteration would invalidate the
//   terms already built with it and the messages expressed in it, so it is done between outer
//   iterations (as the Gauss-Newton solve does); beliefs, messages, their cavities and remembered
//   forces are re-expressed in the new head frame (GaussianTrws::changeVariables).
// * `lazy = false`: the model of each outer iteration is buildModel's (solve_energy.h, all terms
//   at once around the current estimate, min(1, .) factor = 1, stay-put mu) and TRW-S minimises
//   exactly that quadratic: the per-iteration counterpart of the Gauss-Newton step.
//
// Term construction (correspondence ray models, the inverted flow for E_corr^qp, soft visibility,
// shrink-wrap plane fits, shape targets l_ij) follows solve_energy.h term by term; see
// solve_trws_model.h.
#include <vector>

#include "ira/capture/solve_minimize.h"

namespace ira::capture {

struct TrwsParams {
  bool lazy = true;                 // Algorithm 1's lazy model from moot beliefs (false: see above)
  double convergedFraction = 0.95;  // notes 588: "until 95% of the vertices converge"
  double convergedMoveCm = 0.001;   // 0.01 mm
  int minSweeps = 2;                // at least one forward and one reverse sweep
  int maxSweeps = 400;              // cap per outer iteration (reported when reached)
  bool keepMessages = false;        // messages kept across outer iterations (above: diverges)
  // Force-preserving warm start (above): > 0 = after this many sweeps of every outer iteration
  // but the first, the messages get back the forces of the previous outer iteration; 0 = off.
  // Ignored when keepMessages.
  int forceWarmStartSweeps = 0;
};

struct TrwsIterationStats {
  int sweeps = 0;
  double convergedFraction = 0;   // of the last sweep
  bool capped = false;            // stopped by maxSweeps
  int failedMessages = 0;         // J + M not positive definite (dropped)
  int restoredMessages = 0;       // force-preserving warm start: messages restored
  std::vector<double> sweepConverged;  // per sweep: fraction of vertex-poses that moved < convergedMoveCm
  std::vector<double> sweepMedianMoveCm;  // per sweep: median move of the vertex-poses (cm)
};

// Minimises (1) over the free slots of `graph` by Lazy DDMS-TRWS; same contract as
// minimizeEnergy (solve_minimize.h): `states` is the start (rigid transforms, and the means of
// moot beliefs) and receives the result. The returned stats follow SolveStats: per outer
// iteration `energy` = E (1) at the estimate before the iteration, `cgIterations` = TRW-S sweeps,
// `cgResidual` = 1 - the fraction of converged vertex-poses, `modelSeconds` = lazy term
// construction, `cgSeconds` = message passing. `detail` (optional) receives TRW-S specifics.
SolveStats minimizeEnergyTrws(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                              const SolveParams& params = {}, const TrwsParams& trws = {},
                              bool computeFinalEnergy = true, std::vector<TrwsIterationStats>* detail = nullptr);

}  // namespace ira::capture
