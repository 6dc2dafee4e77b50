#include "ira/image/pin_bilinear_samples.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "ira/core/check.h"
#include "ira/image/sampling.h"

namespace ira::image {
namespace {

// The (up to four distinct) texels and weights of a bilinear lookup at (x, y), border clamped,
// exactly as sample() computes them.
struct Footprint {
  std::array<std::size_t, 4> texel{};
  std::array<double, 4> weight{};
  int count = 0;
};

Footprint footprintAt(const Image& image, float x, float y) {
  const float u = x - 0.5f, v = y - 0.5f;
  const float fu = std::floor(u), fv = std::floor(v);
  const float tu = u - fu, tv = v - fv;
  const int iu = static_cast<int>(fu), iv = static_cast<int>(fv);
  const float wx[2] = {1.0f - tu, tu}, wy[2] = {1.0f - tv, tv};
  Footprint fp;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const double w = double(wx[dx]) * double(wy[dy]);
      if (w == 0.0) continue;
      const int px = std::clamp(iu + dx, 0, image.width() - 1), py = std::clamp(iv + dy, 0, image.height() - 1);
      const std::size_t t = std::size_t(py) * std::size_t(image.width()) + std::size_t(px);
      int k = 0;
      while (k < fp.count && fp.texel[k] != t) ++k;  // clamping may merge taps
      if (k == fp.count) {
        fp.texel[k] = t;
        fp.weight[k] = 0.0;
        ++fp.count;
      }
      fp.weight[k] += w;
    }
  }
  return fp;
}

double maxResidual(const Image& image, std::span<const Footprint> footprints, std::span<const std::size_t> pointOf,
                   std::span<const float> values) {
  const int channels = image.channels();
  const std::size_t width = std::size_t(image.width());
  double worst = 0.0;
  for (std::size_t j = 0; j < footprints.size(); ++j) {
    for (int c = 0; c < channels; ++c) {
      double s = 0.0;
      for (int k = 0; k < footprints[j].count; ++k) {
        const std::size_t t = footprints[j].texel[k];
        s += footprints[j].weight[k] * image.at(int(t % width), int(t / width), c);
      }
      worst = std::max(worst, std::abs(s - double(values[pointOf[j] * std::size_t(channels) + std::size_t(c)])));
    }
  }
  return worst;
}

}  // namespace

PinReport pinBilinearSamples(Image& image, std::span<const Vec2f> points, std::span<const float> values,
                             const PinParams& params) {
  IRA_CHECK(!image.empty(), "pinBilinearSamples needs a non-empty image");
  const int channels = image.channels();
  IRA_CHECK(values.size() == points.size() * std::size_t(channels), "pinBilinearSamples: one value per point and channel");
  IRA_CHECK(params.weight > 0.0 && std::isfinite(params.weight), "pinBilinearSamples: weight must be > 0");

  std::vector<Footprint> footprints;
  std::vector<std::size_t> pointOf;  // footprint -> index into points
  footprints.reserve(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    const Vec2f& p = points[j];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !insideImage(image, p.x(), p.y())) continue;
    footprints.push_back(footprintAt(image, p.x(), p.y()));
    pointOf.push_back(j);
  }
  PinReport report;
  report.points = footprints.size();
  if (footprints.empty()) return report;
  report.maxResidualBefore = maxResidual(image, footprints, pointOf, values);

  // Unknowns: the touched texels, numbered in first-touch order.
  std::unordered_map<std::size_t, int> unknownOf;
  std::vector<std::size_t> texelOf;
  for (const Footprint& fp : footprints) {
    for (int k = 0; k < fp.count; ++k) {
      if (unknownOf.emplace(fp.texel[k], int(texelOf.size())).second) texelOf.push_back(fp.texel[k]);
    }
  }
  const int n = int(texelOf.size());
  report.texels = texelOf.size();

  // Normal matrix I + w B^T B.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(std::size_t(n) + footprints.size() * 16);
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 1.0);
  for (const Footprint& fp : footprints) {
    for (int a = 0; a < fp.count; ++a) {
      for (int b = 0; b < fp.count; ++b) {
        triplets.emplace_back(unknownOf[fp.texel[a]], unknownOf[fp.texel[b]], params.weight * fp.weight[a] * fp.weight[b]);
      }
    }
  }
  Eigen::SparseMatrix<double> normal(n, n);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  IRA_CHECK(solver.info() == Eigen::Success, "pinBilinearSamples: factorisation failed");

  const std::size_t width = std::size_t(image.width());
  for (int c = 0; c < channels; ++c) {
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = image.at(int(texelOf[i] % width), int(texelOf[i] / width), c);
    for (std::size_t j = 0; j < footprints.size(); ++j) {
      const double v = values[pointOf[j] * std::size_t(channels) + std::size_t(c)];
      for (int k = 0; k < footprints[j].count; ++k) rhs[unknownOf[footprints[j].texel[k]]] += params.weight * footprints[j].weight[k] * v;
    }
    const Eigen::VectorXd solution = solver.solve(rhs);
    for (int i = 0; i < n; ++i) {
      float& texel = image.at(int(texelOf[i] % width), int(texelOf[i] / width), c);
      report.maxTexelChange = std::max(report.maxTexelChange, std::abs(solution[i] - double(texel)));
      texel = static_cast<float>(solution[i]);
    }
  }
  report.maxResidualAfter = maxResidual(image, footprints, pointOf, values);
  return report;
}

}  // namespace ira::image
