#pragma once
// The terms of the energy (1) built one at a time from the current beliefs, for the lazy model
// construction of Lazy DDMS-TRWS (solve_trws.h; course notes lines 601-610): one direction of the
// correspondence term of an edge, the shrink-wrap term of a static pose, the shape targets of a
// pose. They follow the modelling of solve_energy.h (notes 621-665) term by term, with the factor
// min(1, det(Sigma_i^p)^(-1/3)) of (4) and (11) as a per-vertex weight of the source belief
// (`precisionWeight`). Built from the public API of solve_energy.h (sampleKnownFlow,
// softVisibility), since buildModel builds all terms at once and merges both directions.
#include <vector>

#include "ira/capture/solve_energy.h"

namespace ira::capture {

// min(1, det(Sigma)^(-1/3)) = min(1, det(Lambda)^(1/3)) (notes 633: "det(Sigma)^-1/3 as a scalar
// form of precision for 3D Gaussians"); 0 for a moot (or indefinite) belief.
double precisionWeight(const Mat3d& precision);

// The correspondence contribution of one direction of edge (p, q) per vertex, as a quadratic in
// d = x^q - x^p: d^T M d - 2 d^T m (+ const). fromP: E_corr^pq, the projection of the estimate of
// p moved by the flow, ray in q (notes 623-631); !fromP: E_corr^qp, the estimate of q moved by the
// inverted flow (fixed point u_p = u_q - f(u_p), rejected unless within 0.5 px), ray in p.
// sourceVis = softVisibility of the source pose; sourceWeight = precisionWeight per vertex (1 for
// a fixed pose). `M` is also what w_i^pq of (7) is computed from. A relit, posed source edge
// (SolveGraph::Edge::posedSource) is handled by the caller passing p's posed state (as buildModel
// does); `segmentation` (per view, empty = none) multiplies the flow confidence at the same image
// position (section 6 background segmentation, solve_energy.h `backgroundWeight`).
struct CorrDirection {
  std::vector<Mat3d> M;
  std::vector<Vec3d> m;
};
CorrDirection buildCorrDirection(const SolveInput& input, const std::vector<SolveEdgeView>& views, bool fromP,
                                 const PoseState& source, const PoseState& target,
                                 const std::vector<std::vector<float>>& sourceVis,
                                 const std::vector<double>& sourceWeight, const SolveParams& params,
                                 const std::vector<image::Image>& segmentation = {});

// Shrink-wrap (8)-(11) of static pose `staticIndex` around `state`, times zeta |F_p| (`balance`):
// per vertex x^T D x - 2 b^T x (+ const); g_i^p includes sourceWeight. Empty when the pose has no
// scan or zeta = 0.
struct WrapTerm {
  std::vector<Mat3d> D;
  std::vector<Vec3d> b;
};
WrapTerm buildWrapTerm(const SolveInput& input, int staticIndex, const PoseState& state,
                       const std::vector<std::vector<float>>& vis, const std::vector<double>& sourceWeight,
                       double balance, const SolveParams& params);

// The shape targets l_ij of (6) per mesh edge: eps (g_j - g_i) blended with the neighbours'
// differentials (x_bar_j^q - x_bar_i^q) by w_ij^pq = w_i w_j / (w_i + w_j) of (7), w_i^pq =
// det(M_i)^(1/3) of the edge's defined correspondence directions.
struct ShapeNeighbour {
  const std::vector<Vec3d>* x = nullptr;    // the neighbour's means (head coordinates)
  const std::vector<Mat3d>* M = nullptr;    // summed precision of the edge's defined directions
};
std::vector<Vec3d> shapeTargets(const SolveInput& input, const std::vector<ShapeNeighbour>& neighbours,
                                const SolveParams& params);

}  // namespace ira::capture
