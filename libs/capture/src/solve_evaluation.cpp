#include "ira/capture/solve_evaluation.h"

#include <algorithm>

#include "ira/capture/solve_minimize.h"

namespace ira::capture {

namespace {

template <class Read>
Expected<TrackingError> errors(const SolveInput& input, const std::vector<PoseState>& states, Read read) {
  TrackingError out;
  std::vector<double> all;
  for (std::size_t f = 0; f < states.size(); ++f) {
    IRA_TRY_ASSIGN(const std::vector<Vec3f> truth, read(int(f)));
    double sum = 0;
    for (std::uint32_t i : input.mesh.evaluation) {
      const double e = 10.0 * (states[f].world(i) - truth[input.mesh.modelVertex[i]].cast<double>()).norm();
      sum += e;
      all.push_back(e);
    }
    out.perFrameMm.push_back(sum / double(std::max<std::size_t>(1, input.mesh.evaluation.size())));
    std::vector<Vec3d> from, to;
    for (std::uint32_t i : input.mesh.evaluation) {
      from.push_back(states[f].world(i));
      to.push_back(truth[input.mesh.modelVertex[i]].cast<double>());
    }
    Mat3d R;
    Vec3d t;
    fitRigid(from, to, std::vector<double>(from.size(), 1.0), R, t);
    double aligned = 0;
    for (std::size_t k = 0; k < from.size(); ++k) aligned += 10.0 * (R * from[k] + t - to[k]).norm();
    out.alignedMeanMm += aligned / double(std::max<std::size_t>(1, from.size())) / double(states.size());
  }
  if (!all.empty()) {
    double s = 0;
    for (double e : all) s += e;
    out.meanMm = s / double(all.size());
    const std::size_t k = std::min(all.size() - 1, std::size_t(0.95 * double(all.size())));
    std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(k), all.end());
    out.p95Mm = all[k];
  }
  out.slopeMmPerFrame = leastSquaresSlope(out.perFrameMm);
  return out;
}

}  // namespace

double leastSquaresSlope(const std::vector<double>& y) {
  const double n = double(y.size());
  if (y.size() < 2) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double x = double(i);
    sx += x;
    sy += y[i];
    sxx += x * x;
    sxy += x * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

Expected<TrackingError> frameErrors(const SolveInput& input, const GroundTruth& truth,
                                    const std::vector<PoseState>& states) {
  return errors(input, states, [&](int f) { return readTruthPositions(truth, f); });
}

Expected<TrackingError> staticErrors(const SolveInput& input, const GroundTruth& truth,
                                     const std::vector<PoseState>& states) {
  return errors(input, states, [&](int s) { return readStaticPositions(truth, s); });
}

}  // namespace ira::capture
