#pragma once
// Minimisation of the energy (1) (solve_energy.h): the faster equivalent that issue 12 allows for
// Lazy DDMS-TRWS (course notes lines 586-617, Algorithm 1). Each outer (DDMS-like) iteration
// rebuilds the quadratic model around the current estimate (notes 586) and minimises it exactly
// as ONE sparse linear system over all free poses: conjugate gradients on the normal equations,
// preconditioned by the exact sparse Cholesky (Eigen SimplicialLDLT) of every pose's own block
// (shape Laplacian + correspondence/wrap/ground 3 x 3 blocks), i.e. block-Jacobi over poses in
// the paper's pose-major variable order. After each outer iteration the rigid transforms of the
// free poses other than the neutral are updated by the weighted SVD of section 5.6 (notes
// 675-677): the closest rigid transform taking the artist mesh g to the current world estimate,
// weights r_i (SolveMesh::rigidity), with the world estimate kept and x re-expressed in the new
// head frame. The paper's Lazy DDMS-TRWS is solve_trws.h; SolveParams::method selects between
// the two (docs/capture-solve.md, "Lazy DDMS-TRWS").
#include <vector>

#include "ira/capture/solve_energy.h"

namespace ira::capture {

struct SolveIterationStats {
  EnergyTerms energy;     // E (1) at the estimate this iteration's model was built around
  int cgIterations = 0;
  double cgResidual = 0;  // final relative residual
  double seconds = 0;
  double modelSeconds = 0, factorSeconds = 0, cgSeconds = 0;  // parts of seconds
};

struct SolveStats {
  std::vector<SolveIterationStats> iterations;
  EnergyTerms finalEnergy;  // E at the result (model rebuilt there)
  double seconds = 0;
};

// Minimises (1) over the free slots of `graph`, starting from and writing to `states` (one per
// slot; fixed slots are left untouched), by params.method (Lazy DDMS-TRWS with default
// TrwsParams for SolveMethod::kTrws). Contract: states.size() == graph.poses.size(), every
// state has input.mesh.size() positions.
SolveStats minimizeEnergy(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                          const SolveParams& params = {}, bool computeFinalEnergy = true);

// The Gauss-Newton + PCG solve itself (whatever params.method says).
SolveStats minimizeEnergyGaussNewton(const SolveInput& input, const SolveGraph& graph, std::vector<PoseState>& states,
                                     const SolveParams& params = {}, bool computeFinalEnergy = true);

// The weighted closest rigid transform (Kabsch / SVD) with R * from_i + t ~ to_i. Contract: equal
// sizes, positive total weight.
void fitRigid(const std::vector<Vec3d>& from, const std::vector<Vec3d>& to, const std::vector<double>& weights,
              Mat3d& R, Vec3d& t);

}  // namespace ira::capture
