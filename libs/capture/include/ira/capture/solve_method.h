#pragma once
// Which minimiser solves energy (1) (docs/capture-solve.md): the sparse Gauss-Newton + PCG solve of
// solve_minimize.h (default; faster and lower energy on the measured captures) or the paper's Lazy
// DDMS-TRWS of solve_trws.h (notes 582-618, Algorithm 1). Selected by SolveParams::method.
#include <optional>
#include <string_view>

namespace ira::capture {

enum class SolveMethod { kGaussNewton, kTrws };

const char* solveMethodName(SolveMethod method);                     // "gauss-newton", "trws"
std::optional<SolveMethod> parseSolveMethod(std::string_view name);  // "gn" / "gauss-newton", "trws"

}  // namespace ira::capture
