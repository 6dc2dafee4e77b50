#include "ira/flow/flow_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ira/core/check.h"
#include "ira/flow/flow_field.h"

namespace ira::flow {

FlowError flowError(const image::Image& estimate, const image::Image& truth,
                    const image::Image* mask) {
  IRA_CHECK(isFlowField(estimate) && isFlowField(truth), "flowError: flows must be 2-channel");
  IRA_CHECK(estimate.width() == truth.width() && estimate.height() == truth.height(),
            "flowError: estimate and truth must have the same size");
  if (mask != nullptr) {
    IRA_CHECK(mask->width() == truth.width() && mask->height() == truth.height() &&
                  mask->channels() >= 1,
              "flowError: mask must have the flows' size");
  }
  std::vector<double> epe;
  epe.reserve(truth.pixelCount());
  double sumEpe = 0.0, sumSq = 0.0, sumAngle = 0.0;
  for (std::size_t p = 0; p < truth.pixelCount(); ++p) {
    const double ut = truth.data()[2 * p], vt = truth.data()[2 * p + 1];
    if (isUnknownFlow(static_cast<float>(ut), static_cast<float>(vt))) continue;
    if (mask != nullptr && !(mask->data()[p * mask->channels()] > 0.5f)) continue;
    double ue = estimate.data()[2 * p], ve = estimate.data()[2 * p + 1];
    if (isUnknownFlow(static_cast<float>(ue), static_cast<float>(ve))) ue = ve = 0.0;
    const double du = ue - ut, dv = ve - vt;
    const double sq = du * du + dv * dv;
    const double e = std::sqrt(sq);
    const double cosine = (1.0 + ue * ut + ve * vt) /
                          std::sqrt((1.0 + ue * ue + ve * ve) * (1.0 + ut * ut + vt * vt));
    sumAngle += std::acos(std::clamp(cosine, -1.0, 1.0));
    sumEpe += e;
    sumSq += sq;
    epe.push_back(e);
  }
  FlowError result;
  result.pixels = epe.size();
  if (epe.empty()) return result;
  const double n = static_cast<double>(epe.size());
  result.meanEpe = sumEpe / n;
  result.rms = std::sqrt(sumSq / n);
  result.meanAngularDeg = sumAngle / n * 180.0 / std::numbers::pi;
  // Nearest rank: the smallest value with at least 99% of the samples at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * n));
  const std::size_t k = std::min(epe.size() - 1, rank == 0 ? 0 : rank - 1);
  std::nth_element(epe.begin(), epe.begin() + static_cast<std::ptrdiff_t>(k), epe.end());
  result.p99Epe = epe[k];
  return result;
}

}  // namespace ira::flow
