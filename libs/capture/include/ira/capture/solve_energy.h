#pragma once
// The energy (1) of the coupled tracking (course notes lines 570-574; Fyffe et al. 2014 eq. 1-12)
// as a quadratic model built around the current estimate, the way each DDMS iteration models it
// (notes 586: "models the objective function in each iteration as an increasingly-tight
// Gaussian (or quadratic) approximation"):
//
//   E = sum_{(p,q) in F} (E_corr^pq + E_corr^qp) + lambda sum_p |F_p| E_shape^p
//       + zeta sum_{p in S} |F_p| E_wrap^p + gamma |F_g| E_ground                         (1)
//
// Correspondence (2)-(4), notes 621-635: for each edge, view c and vertex i, project the current
// world estimate y_i^p = R_p x_i^p + t_p into view c, move it by the flow, and penalise the
// distance of x_i^q to the head-space ray through the flowed point:
//   (x^q - x^p - f)^T F (x^q - x^p - f),  f = (I - r r^T)(R_q^T (c - t_q) - x^p),
//   F = v_p^c tau_pq^c (I - r r^T + eps I) / |C|.
// The factor min(1, det(Sigma)^(-1/3)) of (4) is taken as 1: it weights the partial beliefs of
// the paper's TRW-S, and this Gauss-Newton solve has a complete estimate of every pose
// (docs/capture-solve.md, "Minimisation"). The graph stores flows in
// one direction only (static -> frame, f -> f+1); E_corr^qp uses the same flow inverted by a
// fixed-point search (u_p = u_q - f(u_p)), rejected where it does not converge to 0.5 px.
// Soft visibility v: the vertex's z-buffer visibility in the current estimate (face mesh
// rasterised in view c), averaged twice over mesh neighbours ("blurring a binary vertex visibility
// map"), times the cosine between the vertex normal and the direction to the camera.
// Shape (5)-(7), notes 637-647: per mesh edge (i, j), x_j - x_i - l_ij with l_ij the blend of
// the neighbours' differentials by w_ij^pq = w_i w_j / (w_i + w_j), w_i^pq = det(M_i)^(1/3), M_i
// the summed precision of the edge's two correspondence directions at vertex i.
// Shrink-wrap (8)-(11), notes 651-665: point-to-plane to the scan sampled through its rasterised
// views (nearest pixel of the projection of y_i^p), omega = v exp(-|d - y|^2) (cm).
// Ground (12), notes 667-673: |x^g - R_g^T g|^2.
// Every pose block also gets mu |x - x_bar|^2 (mu = 1e-6) so that vertices seen by no view stay
// put instead of making the system singular.
#include <memory>
#include <vector>

#include "ira/capture/solve_method.h"
#include "ira/capture/solve_problem.h"

namespace ira::capture {

struct SolveParams {
  double lambda = 1.0, zeta = 1.0, gamma = 1.0;  // term weights of (1), notes 574: all 1
  double corrEpsilon = 0.01;    // eps of (4)
  double shapeEpsilon = 0.01;   // eps of (6)
  double wrapEpsilon = 0.01;    // eps of (8)
  double mu = 1e-6;             // stay-put regulariser (see above)
  int outerIterations = 6;      // DDMS outer iterations (notes 588)
  int maxCgIterations = 400;
  double cgTolerance = 1e-5;    // relative residual of the inner linear solve
  bool updateRigid = true;      // section 5.6
  float visibilityToleranceCm = 0.3f;
  // Section 6 (notes 690-697): multiply each flow's confidence by the soft head / background
  // segmentation of that flow (background_segmentation.h: affine fit of the flow inside the
  // projection of the current estimate of the flow's source pose, interior boosted), rebuilt with
  // the model every outer iteration. kAuto = on when SolveInput::uncontrolled.
  enum class Background { kAuto, kOn, kOff };
  Background background = Background::kAuto;
  SolveMethod method = SolveMethod::kGaussNewton;  // the minimiser of minimizeEnergy (solve_method.h)
};

// The estimate of one pose: x_i (head coordinates, cm, SolveMesh order) and head -> world.
struct PoseState {
  std::vector<Vec3d> x;
  Mat3d R = Mat3d::Identity();
  Vec3d t = Vec3d::Zero();
  Vec3d world(std::size_t i) const { return R * x[i] + t; }
};

// A problem instance: pose slots (free or fixed), edges between slots, the ground slot.
struct SolveGraph {
  struct Edge {
    int p = 0, q = 0;  // slots
    std::shared_ptr<const std::vector<SolveEdgeView>> views;  // one per used view
    // Relit, posed source (SolveEdge::posedSource): p's images on this edge show
    // sourceR (R_p x + t_p) + sourceT.
    bool posedSource = false;
    Mat3d sourceR = Mat3d::Identity();
    Vec3d sourceT = Vec3d::Zero();
  };
  std::vector<SolvePoseId> poses;
  std::vector<bool> fixed;
  int ground = -1;               // slot of the neutral static pose, or -1 (no ground term)
  std::vector<Edge> edges;
  std::vector<int> degree() const;  // |F_p| per slot
};

// The quadratic model of (1) around an estimate: for every edge and vertex the correspondence
// quadratic in d = x^q - x^p (d^T M d - 2 d^T m + k), for every pose the block-diagonal 3 x 3
// parts (wrap, ground, mu) and the shape targets l_ij.
struct QuadraticModel {
  struct EdgeTerm {
    std::vector<Mat3d> M;
    std::vector<Vec3d> m;
    std::vector<double> k;
    std::vector<double> w;  // w_i^pq
  };
  struct PoseTerm {
    std::vector<Mat3d> D;        // wrap + ground + mu, per vertex
    std::vector<Vec3d> b;
    double c = 0.0;
    double wrapC = 0.0, groundC = 0.0;
    std::vector<Mat3d> Dwrap;    // for the energy breakdown
    std::vector<Vec3d> bwrap;
    std::vector<Vec3d> l;        // per mesh edge
    double shapeWeight = 0.0;    // lambda |F_p|
  };
  std::vector<EdgeTerm> edges;
  std::vector<PoseTerm> poses;
};

struct EnergyTerms {
  double corr = 0, shape = 0, wrap = 0, ground = 0;
  double total() const { return corr + shape + wrap + ground; }
};

// Bilinear flow sample at an Ira image position (x, y) (sampling.h), false outside the image or
// when any of the four taps is unknown (flow_field.h): a plain bilinear sample mixes the 1e10
// marker into plausible-looking values next to unknown pixels.
bool sampleKnownFlow(const image::Image& flow, float x, float y, Vec2f& out);

// Whether `params` segment the background for `input` (Background::kAuto: input.uncontrolled).
bool segmentsBackground(const SolveInput& input, const SolveParams& params);

// The soft head / background weight (background_segmentation.h) of a flow whose source image shows
// `source` (the solve mesh at its world positions) in `camera`; all ones where the fit fails
// (fewer than 3 known flow vectors in the projection).
image::Image backgroundWeight(const SolveInput& input, const PoseState& source, const CaptureCamera& camera,
                              const image::Image& flow);

// Soft visibility v_p^c of every vertex of one pose in every used camera (see above).
std::vector<std::vector<float>> softVisibility(const SolveInput& input, const PoseState& state, float toleranceCm);

// Builds the model around `states` (one per slot). Parallel over edges and poses.
QuadraticModel buildModel(const SolveInput& input, const SolveGraph& graph, const std::vector<PoseState>& states,
                          const SolveParams& params);

// The model's value at `states` (its terms as in (1), weights and balancing factors included).
EnergyTerms modelEnergy(const SolveInput& input, const SolveGraph& graph, const QuadraticModel& model,
                        const std::vector<PoseState>& states, const SolveParams& params);

// E of (1) at `states`: the model built there, evaluated there.
EnergyTerms energyAt(const SolveInput& input, const SolveGraph& graph, const std::vector<PoseState>& states,
                     const SolveParams& params);

}  // namespace ira::capture
