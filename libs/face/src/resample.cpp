#include "ira/face/resample.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"

namespace ira::face {

Performance resample(const Performance& perf, double targetFps) {
  IRA_CHECK(perf.fps > 0, "perf.fps must be > 0");
  IRA_CHECK(targetFps > 0 && std::isfinite(targetFps), "targetFps must be a positive number");
  const Eigen::Index n = perf.weights.rows();
  IRA_CHECK(perf.head.rows() == n && perf.leftEye.rows() == n && perf.rightEye.rows() == n,
            "head, leftEye and rightEye must have frameCount() rows");

  Performance out;
  out.fps = targetFps;
  out.shapeNames = perf.shapeNames;
  constexpr double kEps = 1e-9;
  const Eigen::Index m =
      n == 0 ? 0 : static_cast<Eigen::Index>(std::floor(static_cast<double>(n - 1) * targetFps / perf.fps + kEps)) + 1;
  out.weights.resize(m, perf.weights.cols());
  out.head.resize(m, perf.head.cols());
  out.leftEye.resize(m, perf.leftEye.cols());
  out.rightEye.resize(m, perf.rightEye.cols());

  double start = 0;
  if (!perf.timecodes.empty()) start = parseTimecode(perf.timecodes.front(), perf.fps).value_or(0.0);
  out.timecodes.reserve(static_cast<size_t>(m));

  for (Eigen::Index i = 0; i < m; ++i) {
    // Source position in frames; i * fps / target is exact for integer ratios such as 2 or 1/2.
    const double s = static_cast<double>(i) * perf.fps / targetFps;
    Eigen::Index i0 = std::clamp(static_cast<Eigen::Index>(std::floor(s + kEps)), Eigen::Index{0}, n - 1);
    const Eigen::Index i1 = std::min(i0 + 1, n - 1);
    float t = static_cast<float>(std::clamp(s - static_cast<double>(i0), 0.0, 1.0));
    if (i1 == i0 || t < 1e-6f) t = 0.0f;
    auto lerp = [&](const Eigen::MatrixXf& src, Eigen::MatrixXf& dst) {
      if (t == 0.0f) {
        dst.row(i) = src.row(i0);
      } else {
        dst.row(i) = (1.0f - t) * src.row(i0) + t * src.row(i1);
      }
    };
    lerp(perf.weights, out.weights);
    lerp(perf.head, out.head);
    lerp(perf.leftEye, out.leftEye);
    lerp(perf.rightEye, out.rightEye);
    out.timecodes.push_back(formatTimecode(start + static_cast<double>(i) / targetFps, targetFps));
  }
  out.weights = out.weights.cwiseMax(0.0f).cwiseMin(1.0f);
  return out;
}

}  // namespace ira::face
