#include "ira/capture/shrink_wrap_sample.h"
#include "ira/capture/solve_trws_model.h"

#include <algorithm>
#include <cmath>

#include "ira/image/sampling.h"

namespace ira::capture {

namespace {

// OpenCV pixel (u, v) -> Ira sample position (u + 0.5, v + 0.5).
bool flowAt(const image::Image& flow, const Vec2d& u, Vec2d& out) {
  Vec2f f;
  if (!sampleKnownFlow(flow, float(u.x() + 0.5), float(u.y() + 0.5), f)) return false;
  out = f.cast<double>();
  return true;
}

double confidenceAt(const image::Image& conf, const Vec2d& u) {
  if (conf.empty()) return 1.0;
  return std::clamp(double(image::sampleChannel(conf, float(u.x() + 0.5), float(u.y() + 0.5), 0)), 0.0, 1.0);
}

}  // namespace

double precisionWeight(const Mat3d& precision) {
  const double det = precision.determinant();
  return det > 0 ? std::min(1.0, std::cbrt(det)) : 0.0;
}

CorrDirection buildCorrDirection(const SolveInput& input, const std::vector<SolveEdgeView>& views, bool fromP,
                                 const PoseState& source, const PoseState& target,
                                 const std::vector<std::vector<float>>& sourceVis,
                                 const std::vector<double>& sourceWeight, const SolveParams& params,
                                 const std::vector<image::Image>& segmentation) {
  const std::size_t nv = input.mesh.size();
  const double invC = 1.0 / double(std::max<std::size_t>(1, input.cameras.size()));
  CorrDirection out;
  out.M.assign(nv, Mat3d::Zero());
  out.m.assign(nv, Vec3d::Zero());
  for (std::size_t c = 0; c < input.cameras.size() && c < views.size(); ++c) {
    const SolveEdgeView& ev = views[c];
    if (ev.flow.empty()) continue;
    const CaptureCamera& cam = input.cameras[c];
    const Vec3d origin = target.R.transpose() * (cam.centre() - target.t);
    const image::Image* seg = c < segmentation.size() && !segmentation[c].empty() ? &segmentation[c] : nullptr;
    for (std::size_t i = 0; i < nv; ++i) {
      const double vis = sourceVis[c][i];
      if (vis <= 1e-4 || sourceWeight[i] <= 0) continue;
      const Vec2d us = cam.project(source.world(i));
      if (!std::isfinite(us.x()) || !std::isfinite(us.y())) continue;
      Vec2d f, ut;
      double conf = 0;
      if (fromP) {
        if (!flowAt(ev.flow, us, f)) continue;
        ut = us + f;
        conf = confidenceAt(ev.confidence, us);
      } else if (!ev.reverseFlow.empty()) {
        // A computed q -> p flow (f_qp).
        if (!flowAt(ev.reverseFlow, us, f)) continue;
        ut = us + f;
        conf = confidenceAt(ev.reverseConfidence, us);
      } else {
        // The flow runs p -> q: find u_p with u_p + f(u_p) = u_q (the source here is q).
        if (!flowAt(ev.flow, us, f)) continue;
        Vec2d up = us - f;
        bool ok = true;
        for (int it = 0; it < 6 && ok; ++it) {
          ok = flowAt(ev.flow, up, f);
          if (ok) up = us - f;
        }
        ok = ok && flowAt(ev.flow, up, f) && (up + f - us).norm() < 0.5;
        if (!ok) continue;
        ut = up;
        conf = confidenceAt(ev.confidence, up);
      }
      if (seg) conf *= confidenceAt(*seg, fromP ? us : ut);
      const double w = vis * conf * invC * sourceWeight[i];
      if (w <= 1e-6) continue;
      const Vec3d r = target.R.transpose() * cam.pixelRay(ut.x(), ut.y());
      const Mat3d P = Mat3d::Identity() - r * r.transpose();
      const Mat3d F = w * (P + params.corrEpsilon * Mat3d::Identity());
      const Vec3d fv = P * (origin - source.x[i]);  // (3)
      out.M[i] += F;
      // fromP: (d - f)^T F (d - f); otherwise (x^p - x^q - f)^T F (..) = (d + f)^T F (d + f).
      out.m[i] += fromP ? Vec3d(F * fv) : Vec3d(-(F * fv));
    }
  }
  return out;
}

WrapTerm buildWrapTerm(const SolveInput& input, int staticIndex, const PoseState& state,
                       const std::vector<std::vector<float>>& vis, const std::vector<double>& sourceWeight,
                       double balance, const SolveParams& params) {
  WrapTerm out;
  if (params.zeta <= 0 || staticIndex < 0 || std::size_t(staticIndex) >= input.scans.size() ||
      input.scans[std::size_t(staticIndex)].empty()) {
    return out;
  }
  const auto& scans = input.scans[std::size_t(staticIndex)];
  const std::size_t nv = input.mesh.size();
  out.D.assign(nv, Mat3d::Zero());
  out.b.assign(nv, Vec3d::Zero());
  for (std::size_t i = 0; i < nv; ++i) {
    if (sourceWeight[i] <= 0) continue;
    ShrinkWrapSample sample;
    if (!shrinkWrapSample(input.cameras, scans, vis, state, i, sample)) continue;
    const Vec3d& n = sample.normal;
    const Vec3d& d = sample.point;
    const double wsum = sample.weight;
    const double g = sourceWeight[i] * wsum;  // (11)
    const Mat3d W = params.zeta * balance * g * (n * n.transpose() + params.wrapEpsilon * Mat3d::Identity());
    out.D[i] = W;
    out.b[i] = W * d;
  }
  return out;
}

std::vector<Vec3d> shapeTargets(const SolveInput& input, const std::vector<ShapeNeighbour>& neighbours,
                                const SolveParams& params) {
  const auto& edges = input.mesh.edges;
  const std::size_t nv = input.mesh.size();
  std::vector<std::vector<double>> w(neighbours.size());
  for (std::size_t q = 0; q < neighbours.size(); ++q) {
    w[q].assign(nv, 0.0);
    for (std::size_t i = 0; i < nv; ++i) w[q][i] = std::cbrt(std::max(0.0, (*neighbours[q].M)[i].determinant()));
  }
  std::vector<Vec3d> l(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto [i, j] = edges[k];
    Vec3d num = params.shapeEpsilon * (input.mesh.artist[j] - input.mesh.artist[i]);
    double den = params.shapeEpsilon;
    for (std::size_t q = 0; q < neighbours.size(); ++q) {
      const double wi = w[q][i], wj = w[q][j];
      const double wij = wi + wj > 0 ? wi * wj / (wi + wj) : 0.0;
      if (wij <= 0) continue;
      const auto& x = *neighbours[q].x;
      num += wij * (x[j] - x[i]);
      den += wij;
    }
    l[k] = num / den;
  }
  return l;
}

}  // namespace ira::capture
