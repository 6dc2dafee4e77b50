#include "ira/capture/shrink_wrap_sample.h"
#include "ira/capture/solve_energy.h"

#include <algorithm>
#include <cmath>

#include "ira/capture/background_segmentation.h"
#include "ira/capture/surface_raster.h"
#include "ira/core/parallel.h"
#include "ira/flow/flow_field.h"
#include "ira/image/sampling.h"

namespace ira::capture {

namespace {

bool sampleFlow(const image::Image& flow, double u, double v, Vec2d& out) {
  Vec2f f;
  if (!sampleKnownFlow(flow, float(u + 0.5), float(v + 0.5), f)) return false;
  out = f.cast<double>();
  return true;
}

double sampleConfidence(const image::Image& conf, double u, double v) {
  if (conf.empty()) return 1.0;
  return std::clamp(double(image::sampleChannel(conf, float(u + 0.5), float(v + 0.5), 0)), 0.0, 1.0);
}

std::vector<Vec3d> worldPositions(const PoseState& s) {
  std::vector<Vec3d> y(s.x.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = s.world(i);
  return y;
}

std::vector<Vec3d> vertexNormals(const SolveMesh& mesh, const std::vector<Vec3d>& y) {
  std::vector<Vec3d> n(y.size(), Vec3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3d a = (y[t[1]] - y[t[0]]).cross(y[t[2]] - y[t[0]]);
    for (auto v : t) n[v] += a;
  }
  for (Vec3d& v : n) {
    const double l = v.norm();
    v = l > 0 ? Vec3d(v / l) : Vec3d::Zero();
  }
  return n;
}

struct Corr {
  Mat3d F;
  Vec3d f;
};

// F and f of (3)-(4) for the ray through OpenCV pixel `target` of camera in pose q (R_q, t_q),
// source estimate xp (head coordinates), weight = v tau / |C|.
Corr rayModel(const CaptureCamera& cam, const Vec2d& target, const PoseState& q, const Vec3d& xp, double weight,
              double eps) {
  const Vec3d r = q.R.transpose() * cam.pixelRay(target.x(), target.y());
  const Vec3d o = q.R.transpose() * (cam.centre() - q.t);
  const Mat3d P = Mat3d::Identity() - r * r.transpose();
  return {weight * (P + eps * Mat3d::Identity()), P * (o - xp)};
}

}  // namespace

bool sampleKnownFlow(const image::Image& flow, float x, float y, Vec2f& out) {
  if (!image::insideImage(flow, x, y)) return false;
  const float fx = std::clamp(x - 0.5f, 0.0f, float(flow.width() - 1));
  const float fy = std::clamp(y - 0.5f, 0.0f, float(flow.height() - 1));
  const int x0 = std::min(int(fx), flow.width() - 1), y0 = std::min(int(fy), flow.height() - 1);
  const int x1 = std::min(x0 + 1, flow.width() - 1), y1 = std::min(y0 + 1, flow.height() - 1);
  const float ax = fx - float(x0), ay = fy - float(y0);
  Vec2f sum = Vec2f::Zero();
  const int xs[2] = {x0, x1}, ys[2] = {y0, y1};
  const float wx[2] = {1 - ax, ax}, wy[2] = {1 - ay, ay};
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const float u = flow.at(xs[i], ys[j], 0), v = flow.at(xs[i], ys[j], 1);
      if (flow::isUnknownFlow(u, v)) return false;  // no mixing of unknown taps
      sum += wx[i] * wy[j] * Vec2f(u, v);
    }
  }
  out = sum;
  return true;
}

bool segmentsBackground(const SolveInput& input, const SolveParams& params) {
  return params.background == SolveParams::Background::kOn ||
         (params.background == SolveParams::Background::kAuto && input.uncontrolled);
}

image::Image backgroundWeight(const SolveInput& input, const PoseState& source, const CaptureCamera& camera,
                              const image::Image& flow) {
  std::vector<Vec3f> y(source.x.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = source.world(i).cast<float>();
  const SurfaceRaster raster = rasterizeSurface(input.mesh.topology, y, camera);
  image::Image mask(flow.width(), flow.height(), 1, 0.0f);
  for (int py = 0; py < std::min(flow.height(), raster.height); ++py) {
    for (int px = 0; px < std::min(flow.width(), raster.width); ++px) mask.at(px, py) = raster.covered(px, py) ? 1.0f : 0.0f;
  }
  auto seg = segmentHeadFromBackground(flow, mask);
  if (!seg) return image::Image(flow.width(), flow.height(), 1, 1.0f);
  return std::move(seg->weight);
}

std::vector<int> SolveGraph::degree() const {
  std::vector<int> d(poses.size(), 0);
  for (const Edge& e : edges) {
    ++d[std::size_t(e.p)];
    ++d[std::size_t(e.q)];
  }
  return d;
}

std::vector<std::vector<float>> softVisibility(const SolveInput& input, const PoseState& state, float toleranceCm) {
  const SolveMesh& mesh = input.mesh;
  const std::vector<Vec3d> y = worldPositions(state);
  const std::vector<Vec3d> normals = vertexNormals(mesh, y);
  std::vector<Vec3f> yf(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) yf[i] = y[i].cast<float>();
  std::vector<std::vector<float>> out(input.cameras.size());
  for (std::size_t c = 0; c < input.cameras.size(); ++c) {
    const CaptureCamera& cam = input.cameras[c];
    const SurfaceRaster raster = rasterizeSurface(mesh.topology, yf, cam);
    std::vector<float> vis(y.size(), 0.0f);
    for (std::size_t i = 0; i < y.size(); ++i) {
      const Vec2d uv = cam.project(y[i]);
      const int px = int(std::lround(uv.x())), py = int(std::lround(uv.y()));
      if (!(px >= 0 && py >= 0 && px < raster.width && py < raster.height)) continue;
      const double z = cam.toCamera(y[i]).z();
      float zmin = raster.depth[std::size_t(py) * raster.width + px];
      vis[i] = z <= double(zmin) + toleranceCm ? 1.0f : 0.0f;
    }
    // Blur over the mesh (two passes of neighbour averaging).
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<float> sum(vis), count(vis.size(), 1.0f);
      for (const auto& e : mesh.edges) {
        sum[e[0]] += vis[e[1]];
        sum[e[1]] += vis[e[0]];
        count[e[0]] += 1;
        count[e[1]] += 1;
      }
      for (std::size_t i = 0; i < vis.size(); ++i) vis[i] = sum[i] / count[i];
    }
    const Vec3d centre = cam.centre();
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double cosine = normals[i].dot((centre - y[i]).normalized());
      vis[i] *= float(std::max(0.0, cosine));
    }
    out[c] = std::move(vis);
  }
  return out;
}

QuadraticModel buildModel(const SolveInput& input, const SolveGraph& graph, const std::vector<PoseState>& states,
                          const SolveParams& params) {
  const std::size_t nv = input.mesh.size();
  const std::size_t slots = graph.poses.size();
  const double invC = 1.0 / double(std::max<std::size_t>(1, input.cameras.size()));
  std::vector<std::vector<std::vector<float>>> vis(slots);
  parallelFor(0, slots, [&](std::size_t s) { vis[s] = softVisibility(input, states[s], params.visibilityToleranceCm); });

  const bool segment = segmentsBackground(input, params);
  QuadraticModel model;
  model.edges.resize(graph.edges.size());
  parallelFor(0, graph.edges.size(), [&](std::size_t e) {
    const SolveGraph::Edge& edge = graph.edges[e];
    // A relit, posed source: p's images on this edge show p moved by (sourceR, sourceT).
    PoseState posed;
    std::vector<std::vector<float>> posedVis;
    if (edge.posedSource) {
      posed = states[std::size_t(edge.p)];
      posed.R = edge.sourceR * posed.R;
      posed.t = edge.sourceR * posed.t + edge.sourceT;
      posedVis = softVisibility(input, posed, params.visibilityToleranceCm);
    }
    const PoseState& P = edge.posedSource ? posed : states[std::size_t(edge.p)];
    const PoseState& Q = states[std::size_t(edge.q)];
    const auto& visPAll = edge.posedSource ? posedVis : vis[std::size_t(edge.p)];
    QuadraticModel::EdgeTerm& term = model.edges[e];
    term.M.assign(nv, Mat3d::Zero());
    term.m.assign(nv, Vec3d::Zero());
    term.k.assign(nv, 0.0);
    term.w.assign(nv, 0.0);
    for (std::size_t c = 0; c < input.cameras.size(); ++c) {
      const SolveEdgeView& ev = (*edge.views)[c];
      if (ev.flow.empty()) continue;
      const CaptureCamera& cam = input.cameras[c];
      const auto& visP = visPAll[c];
      const auto& visQ = vis[std::size_t(edge.q)][c];
      // Background segmentation: the flow's confidence times the head weight in p's image.
      const image::Image segmentation = segment ? backgroundWeight(input, P, cam, ev.flow) : image::Image();
      auto confidence = [&](double u, double v) {
        double w = sampleConfidence(ev.confidence, u, v);
        if (!segmentation.empty()) w *= sampleConfidence(segmentation, u, v);
        return w;
      };
      for (std::size_t i = 0; i < nv; ++i) {
        // p -> q: flow the projection of y^p, ray in view c of pose q.
        if (visP[i] > 1e-4f) {
          const Vec2d u = cam.project(P.world(i));
          Vec2d f;
          if (std::isfinite(u.x()) && sampleFlow(ev.flow, u.x(), u.y(), f)) {
            const double w = visP[i] * confidence(u.x(), u.y()) * invC;
            if (w > 1e-6) {
              const Corr c1 = rayModel(cam, u + f, Q, P.x[i], w, params.corrEpsilon);
              term.M[i] += c1.F;
              term.m[i] += c1.F * c1.f;
              term.k[i] += c1.f.dot(c1.F * c1.f);
            }
          }
        }
        // q -> p: the computed q -> p flow (f_qp) when the edge has one, else the p -> q flow
        // inverted at the projection of y^q; ray in view c of pose p.
        if (visQ[i] > 1e-4f && !ev.reverseFlow.empty()) {
          const Vec2d uq = cam.project(Q.world(i));
          Vec2d f;
          if (std::isfinite(uq.x()) && sampleFlow(ev.reverseFlow, uq.x(), uq.y(), f)) {
            const Vec2d up = uq + f;
            double w = visQ[i] * sampleConfidence(ev.reverseConfidence, uq.x(), uq.y()) * invC;
            if (!segmentation.empty()) w *= sampleConfidence(segmentation, up.x(), up.y());
            if (w > 1e-6) {
              const Corr c2 = rayModel(cam, up, P, Q.x[i], w, params.corrEpsilon);
              term.M[i] += c2.F;
              term.m[i] -= c2.F * c2.f;
              term.k[i] += c2.f.dot(c2.F * c2.f);
            }
          }
        } else if (visQ[i] > 1e-4f) {
          const Vec2d uq = cam.project(Q.world(i));
          Vec2d f;
          if (std::isfinite(uq.x()) && sampleFlow(ev.flow, uq.x(), uq.y(), f)) {
            Vec2d up = uq - f;
            bool ok = true;
            for (int it = 0; it < 6 && ok; ++it) {
              ok = sampleFlow(ev.flow, up.x(), up.y(), f);
              if (ok) up = uq - f;
            }
            ok = ok && sampleFlow(ev.flow, up.x(), up.y(), f) && (up + f - uq).norm() < 0.5;
            if (ok) {
              const double w = visQ[i] * confidence(up.x(), up.y()) * invC;
              if (w > 1e-6) {
                const Corr c2 = rayModel(cam, up, P, Q.x[i], w, params.corrEpsilon);
                // (x^p - x^q - f)^T F (...) = (d + f)^T F (d + f), d = x^q - x^p.
                term.M[i] += c2.F;
                term.m[i] -= c2.F * c2.f;
                term.k[i] += c2.f.dot(c2.F * c2.f);
              }
            }
          }
        }
      }
    }
    for (std::size_t i = 0; i < nv; ++i) term.w[i] = std::cbrt(std::max(0.0, term.M[i].determinant()));
  });

  const std::vector<int> degree = graph.degree();
  std::vector<std::vector<std::pair<int, int>>> incident(slots);  // (edge, other slot)
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    incident[std::size_t(graph.edges[e].p)].push_back({int(e), graph.edges[e].q});
    incident[std::size_t(graph.edges[e].q)].push_back({int(e), graph.edges[e].p});
  }
  model.poses.resize(slots);
  parallelFor(0, slots, [&](std::size_t s) {
    QuadraticModel::PoseTerm& pt = model.poses[s];
    const PoseState& S = states[s];
    pt.D.assign(nv, params.mu * Mat3d::Identity());
    pt.b.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) pt.b[i] = params.mu * S.x[i];
    if (graph.fixed[s]) return;
    const double balance = double(degree[s]);
    // Shape (5)-(7).
    pt.shapeWeight = params.lambda * balance;
    const auto& edges = input.mesh.edges;
    pt.l.resize(edges.size());
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const auto [i, j] = edges[k];
      Vec3d num = params.shapeEpsilon * (input.mesh.artist[j] - input.mesh.artist[i]);
      double den = params.shapeEpsilon;
      for (const auto& [e, other] : incident[s]) {
        const auto& w = model.edges[std::size_t(e)].w;
        const double wij = w[i] + w[j] > 0 ? w[i] * w[j] / (w[i] + w[j]) : 0.0;
        if (wij <= 0) continue;
        const PoseState& O = states[std::size_t(other)];
        num += wij * (O.x[j] - O.x[i]);
        den += wij;
      }
      pt.l[k] = num / den;
    }
    // Shrink-wrap (8)-(11) for static poses with a scan.
    const SolvePoseId id = graph.poses[s];
    if (id.isStatic && params.zeta > 0 && std::size_t(id.index) < input.scans.size() &&
        !input.scans[std::size_t(id.index)].empty()) {
      const auto& scans = input.scans[std::size_t(id.index)];
      pt.Dwrap.assign(nv, Mat3d::Zero());
      pt.bwrap.assign(nv, Vec3d::Zero());
      for (std::size_t i = 0; i < nv; ++i) {
        ShrinkWrapSample sample;
        if (!shrinkWrapSample(input.cameras, scans, vis[s], S, i, sample)) continue;
        const Vec3d& n = sample.normal;
        const Vec3d& d = sample.point;
        const double wsum = sample.weight;
        const Mat3d W = params.zeta * balance * wsum * (n * n.transpose() + params.wrapEpsilon * Mat3d::Identity());
        pt.Dwrap[i] = W;
        pt.bwrap[i] = W * d;
        pt.D[i] += W;
        pt.b[i] += W * d;
        pt.wrapC += d.dot(W * d);
      }
    }
    // Ground (12): the neutral's transform is the identity, so R_g^T g = g.
    if (int(s) == graph.ground && params.gamma > 0) {
      const double w = params.gamma * balance;
      for (std::size_t i = 0; i < nv; ++i) {
        pt.D[i] += w * Mat3d::Identity();
        pt.b[i] += w * input.mesh.artist[i];
        pt.groundC += w * input.mesh.artist[i].squaredNorm();
      }
    }
  });
  return model;
}

EnergyTerms modelEnergy(const SolveInput& input, const SolveGraph& graph, const QuadraticModel& model,
                        const std::vector<PoseState>& states, const SolveParams& params) {
  EnergyTerms e;
  const std::size_t nv = input.mesh.size();
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const auto& term = model.edges[k];
    const PoseState& P = states[std::size_t(graph.edges[k].p)];
    const PoseState& Q = states[std::size_t(graph.edges[k].q)];
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3d d = Q.x[i] - P.x[i];
      e.corr += d.dot(term.M[i] * d) - 2 * d.dot(term.m[i]) + term.k[i];
    }
  }
  for (std::size_t s = 0; s < graph.poses.size(); ++s) {
    if (graph.fixed[s]) continue;
    const auto& pt = model.poses[s];
    const PoseState& S = states[s];
    for (std::size_t k = 0; k < input.mesh.edges.size(); ++k) {
      const auto [i, j] = input.mesh.edges[k];
      e.shape += pt.shapeWeight * (S.x[j] - S.x[i] - pt.l[k]).squaredNorm();
    }
    if (!pt.Dwrap.empty()) {
      double w = pt.wrapC;
      for (std::size_t i = 0; i < nv; ++i) w += S.x[i].dot(pt.Dwrap[i] * S.x[i]) - 2 * S.x[i].dot(pt.bwrap[i]);
      e.wrap += w;
    }
    if (int(s) == graph.ground && params.gamma > 0) {
      const double wg = params.gamma * double(graph.degree()[s]);
      for (std::size_t i = 0; i < nv; ++i) e.ground += wg * (S.x[i] - input.mesh.artist[i]).squaredNorm();
    }
  }
  return e;
}

EnergyTerms energyAt(const SolveInput& input, const SolveGraph& graph, const std::vector<PoseState>& states,
                     const SolveParams& params) {
  return modelEnergy(input, graph, buildModel(input, graph, states, params), states, params);
}

}  // namespace ira::capture
