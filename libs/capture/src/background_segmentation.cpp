#include "ira/capture/background_segmentation.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "ira/flow/flow_field.h"
#include "ira/image/filter.h"

namespace ira::capture {

namespace {

struct Sample {
  double x, y, u, v;
};

// Weighted least squares of u = a0 x + a1 y + a2, v = a3 x + a4 y + a5.
bool fitAffine(const std::vector<Sample>& samples, const std::vector<double>* weights, Eigen::Matrix<double, 2, 3>& out) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atu = Eigen::Vector3d::Zero(), atv = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double w = weights != nullptr ? (*weights)[i] : 1.0;
    if (w <= 0) continue;
    const Eigen::Vector3d p(samples[i].x, samples[i].y, 1.0);
    ata += w * p * p.transpose();
    atu += w * samples[i].u * p;
    atv += w * samples[i].v * p;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (lu.rank() < 3) return false;
  out.row(0) = lu.solve(atu).transpose();
  out.row(1) = lu.solve(atv).transpose();
  return out.allFinite();
}

double residualOf(const Eigen::Matrix<double, 2, 3>& m, double x, double y, double u, double v) {
  const Eigen::Vector2d pred = m * Eigen::Vector3d(x, y, 1.0);
  return std::hypot(u - pred.x(), v - pred.y());
}

bool knownFlow(float u, float v) { return std::isfinite(u) && std::isfinite(v) && !flow::isUnknownFlow(u, v); }

}  // namespace

Expected<BackgroundSegmentation> segmentHeadFromBackground(const image::Image& flow, const image::Image& headMask,
                                                           const BackgroundSegmentationParams& params) {
  if (flow.channels() != 2 || headMask.channels() != 1 || flow.width() != headMask.width() ||
      flow.height() != headMask.height()) {
    return Error::invalidInput("segmentHeadFromBackground: flow must be W x H x 2 and the mask W x H x 1");
  }
  if (!(params.sigmaPixels > 0) || params.erosionRadius < 0 || params.ransacIterations < 1 ||
      !(params.ransacThreshold > 0) || params.irlsIterations < 0) {
    return Error::invalidInput("segmentHeadFromBackground: parameters out of range");
  }
  const int w = flow.width(), h = flow.height();
  std::vector<Sample> samples;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!(headMask.at(x, y) > params.maskThreshold)) continue;
      const float u = flow.at(x, y, 0), v = flow.at(x, y, 1);
      if (knownFlow(u, v)) samples.push_back({x + 0.5, y + 0.5, u, v});
    }
  }
  if (samples.size() < 3) return Error::invalidInput("segmentHeadFromBackground: fewer than 3 flow vectors in the head mask");

  // RANSAC for the dominant (rigid head) motion.
  BackgroundSegmentation out;
  std::mt19937 rng(params.seed);
  std::uniform_int_distribution<std::size_t> pick(0, samples.size() - 1);
  const double t = params.ransacThreshold;
  std::size_t bestInliers = 0;
  Eigen::Matrix<double, 2, 3> best = Eigen::Matrix<double, 2, 3>::Zero();
  fitAffine(samples, nullptr, best);
  // Score a model on a subset for speed when there are many pixels.
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 4000);
  for (int it = 0; it < params.ransacIterations; ++it) {
    std::vector<Sample> three = {samples[pick(rng)], samples[pick(rng)], samples[pick(rng)]};
    Eigen::Matrix<double, 2, 3> m;
    if (!fitAffine(three, nullptr, m)) continue;
    std::size_t inliers = 0;
    for (std::size_t i = 0; i < samples.size(); i += stride) {
      inliers += residualOf(m, samples[i].x, samples[i].y, samples[i].u, samples[i].v) < t;
    }
    if (inliers > bestInliers) {
      bestInliers = inliers;
      best = m;
    }
  }
  // IRLS refinement (Tukey biweight, c = 2 ransacThreshold: vectors off by more get no weight).
  std::vector<double> weights(samples.size());
  for (int it = 0; it < params.irlsIterations; ++it) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double r = residualOf(best, samples[i].x, samples[i].y, samples[i].u, samples[i].v) / (2.0 * t);
      weights[i] = r < 1.0 ? (1.0 - r * r) * (1.0 - r * r) : 0.0;
    }
    Eigen::Matrix<double, 2, 3> m;
    if (!fitAffine(samples, &weights, m)) break;
    best = m;
  }
  out.motion = best;
  std::size_t inliers = 0;
  for (const Sample& s : samples) inliers += residualOf(best, s.x, s.y, s.u, s.v) < t;
  out.inlierFraction = double(inliers) / double(samples.size());

  // Soft weight from the residual, raised to 1 deep inside the mask.
  image::Image interior;
  if (params.erosionRadius > 0) {
    image::Image binary(w, h, 1, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) binary.at(x, y) = headMask.at(x, y) > params.maskThreshold ? 1.0f : 0.0f;
    }
    interior = image::boxBlur(binary, params.erosionRadius);
  }
  out.weight = image::Image(w, h, 1, 0.0f);
  out.residual = image::Image(w, h, 1, std::numeric_limits<float>::quiet_NaN());
  const double inv = 1.0 / (2.0 * double(params.sigmaPixels) * params.sigmaPixels);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = flow.at(x, y, 0), v = flow.at(x, y, 1);
      if (!knownFlow(u, v)) continue;
      const double r = residualOf(best, x + 0.5, y + 0.5, u, v);
      out.residual.at(x, y) = float(r);
      float weight = float(std::exp(-r * r * inv));
      if (params.erosionRadius > 0 && interior.at(x, y) > 0.999f) weight = 1.0f;
      out.weight.at(x, y) = weight;
    }
  }
  return out;
}

}  // namespace ira::capture
