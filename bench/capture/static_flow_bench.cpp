// Accuracy of the static-to-frame flows the coupled solve uses (docs/capture-solve.md, "Static
// flow accuracy"): for the static edges of a flow-graph folder whose capture has relit, posed
// statics (relit_statics.h), the flow from the relit static of the frame's key frame to the frame,
// computed by each method, against the true flow of the drawn meshes (surface_raster.h trueFlow:
// the posed static's surface to the frame's surface). Endpoint error in pixels over the pixels
// whose true flow is known, plain and weighted by each method's own NCC confidence (the weight
// the correspondence term (4) gives the flow), and the share of pixels off by more than 1 px; and
// the same at the projections of the solve's visible face vertices (the "Narrow face area"
// evaluation vertices, where the correspondence term samples the flow): the flow sampled
// bilinearly there against the vertex's projection in the frame minus its projection in the
// posed static ("face vertices" columns).
//   ira_bench_capture_static_flows --graph GRAPH [--methods graph,ira,ira-dis,deepflow]
//       [--edges N] [--views 0,3] [--out FILE.json] [--images DIR]
// Methods: graph (the flows loadSolveInput loads: the graph's method, cached), any name of
// flow_method.h (ira, deepflow, dis-variational, ...), ira-dis (Ira's refinement started from the
// DIS variational flow); each may carry settings after ';': alpha=, delta=, gamma=, iter= (DIS
// variational refinement), patch=, stride=, gd= (DIS patches), up=K (flow computed on both images
// resized K times, then resized back and scaled by 1/K), fb=1 (the NCC confidence times the soft
// forward-backward consistency of flow_consistency.h, the backward flow computed the same way),
// head=1 (the flow over the view's head region only, head_region.h, as the solve computes them
// with SolveLoadOptions::staticFlowsInHeadRegion), fbrel= / fbabs= (the forward-backward
// thresholds, flow_consistency.h ConsistencyParams), nccr= / nccs= / ncce= (the NCC window radius,
// smoothing sigma and epsilon, flow_confidence.h), pow=P (the confidence raised to P), e.g.
// "dis-variational;patch=8;stride=3". The face-vertex columns also give the confidence's
// effective sample share (Kish: (sum w)^2 / (n sum w^2)), which a confidence that lowers the
// weighted error only by weighing a few vertices drives down.
// --edges N takes every k-th static edge so that about N are measured.
// --images DIR writes, per measured edge, view and method, the endpoint error as a grey PNG
// (white = 2 px or more, black = 0 or unknown) next to the relit static and the frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/capture_frames.h"
#include "ira/capture/head_region.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/relit_statics.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/solve_problem.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"
#include "ira/flow/flow_consistency.h"
#include "ira/flow/flow_field.h"
#include "ira/image/crop.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"

namespace fs = std::filesystem;
using namespace ira;
using namespace ira::capture;

namespace {

int fail(const Error& e) {
  std::fprintf(stderr, "ira_bench_capture_static_flows: %s\n", e.message().c_str());
  return 1;
}

struct Accuracy {
  double sum = 0, weightedSum = 0, weight = 0, weightSquared = 0, over1 = 0, count = 0, seconds = 0;
  void add(const Accuracy& o) {
    sum += o.sum, weightedSum += o.weightedSum, weight += o.weight, over1 += o.over1, count += o.count;
    weightSquared += o.weightSquared, seconds += o.seconds;
  }
  // Kish's effective sample share (sum w)^2 / (n sum w^2): 1 when every sample weighs alike, small
  // when a few carry the weight (a confidence that "wins" the weighted error by dropping samples).
  double effectiveShare() const { return weightSquared > 0 ? weight * weight / (count * weightSquared) : 0.0; }
  double epe() const { return count > 0 ? sum / count : 0.0; }
  double weightedEpe() const { return weight > 0 ? weightedSum / weight : 0.0; }
  double over1Share() const { return count > 0 ? over1 / count : 0.0; }
};

// Endpoint error / 2 px, clamped to [0, 1]; 0 where the true flow is unknown.
image::Image errorImage(const image::Image& flow, const image::Image& truth) {
  image::Image out(truth.width(), truth.height(), 1, 0.0f);
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const float tu = truth.at(x, y, 0), tv = truth.at(x, y, 1);
      if (flow::isUnknownFlow(tu, tv)) continue;
      out.at(x, y) = std::min(1.0f, std::hypot(flow.at(x, y, 0) - tu, flow.at(x, y, 1) - tv) / 2.0f);
    }
  }
  return out;
}

Vec2d bilinear(const image::Image& img, double x, double y) {
  const int x0 = std::clamp(int(std::floor(x)), 0, img.width() - 2), y0 = std::clamp(int(std::floor(y)), 0, img.height() - 2);
  const double ax = std::clamp(x - x0, 0.0, 1.0), ay = std::clamp(y - y0, 0.0, 1.0);
  Vec2d out = Vec2d::Zero();
  for (int c = 0; c < std::min(2, img.channels()); ++c) {
    out[c] = (1 - ay) * ((1 - ax) * img.at(x0, y0, c) + ax * img.at(x0 + 1, y0, c)) +
             ay * ((1 - ax) * img.at(x0, y0 + 1, c) + ax * img.at(x0 + 1, y0 + 1, c));
  }
  return out;
}

// The flow at the projections `from` of the visible vertices against `to - from`. A vertex counts
// when the true flow at its nearest pixel is known and agrees with its own displacement within
// 0.5 px (the pixel sees this vertex's surface, unoccluded in the frame).
Accuracy measureAtVertices(const image::Image& flow, const image::Image& confidence, const image::Image& truth,
                           const std::vector<Vec2d>& from, const std::vector<Vec2d>& to) {
  Accuracy a;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const int px = int(std::lround(from[i].x())), py = int(std::lround(from[i].y()));
    if (px < 1 || py < 1 || px >= truth.width() - 1 || py >= truth.height() - 1) continue;
    const float tu = truth.at(px, py, 0), tv = truth.at(px, py, 1);
    const Vec2d d = to[i] - from[i];
    if (flow::isUnknownFlow(tu, tv) || (Vec2d(tu, tv) - d).norm() > 0.5) continue;
    const double e = (bilinear(flow, from[i].x(), from[i].y()) - d).norm();
    const double w = bilinear(confidence, from[i].x(), from[i].y()).x();
    a.sum += e, a.count += 1, a.over1 += e > 1.0 ? 1.0 : 0.0;
    a.weightedSum += w * e, a.weight += w, a.weightSquared += w * w;
  }
  return a;
}

// A method of the --methods list: flow_method.h name (or ira-dis) and its ';' settings.
struct MethodSpec {
  flow::ComputeFlowParams params;
  bool iraFromDis = false;
  int upsample = 1;
  bool forwardBackward = false;  // fb=1: confidence times the soft forward-backward consistency
  bool headRegion = false;       // head=1: over the view's head region only (head_region.h)
  flow::ConfidenceParams confidence;    // nccr=, nccs=, ncce=: NCC radius, smoothing sigma, epsilon
  flow::ConsistencyParams consistency;  // fbrel=, fbabs=: the forward-backward thresholds
  double power = 1.0;                   // pow=: the confidence raised to this power
};

Expected<MethodSpec> parseMethod(const std::string& text) {
  MethodSpec spec;
  std::stringstream ss(text);
  std::string name;
  std::getline(ss, name, ';');
  if (name == "ira-dis") {
    spec.iraFromDis = true;
    spec.params.backend.method = flow::FlowMethod::kIra;
  } else if (const auto m = flow::parseFlowMethod(name)) {
    spec.params.backend.method = *m;
  } else {
    return Error::invalidInput("unknown method '" + name + "' (" + flow::flowMethodNames() + ", graph, ira-dis)");
  }
  flow::FlowParams& b = spec.params.backend;
  for (std::string kv; std::getline(ss, kv, ';');) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) return Error::invalidInput("expected key=value, got '" + kv + "'").atField(text);
    const std::string key = kv.substr(0, eq);
    const double v = std::atof(kv.substr(eq + 1).c_str());
    if (key == "alpha") b.disVariationalAlpha = float(v);
    else if (key == "delta") b.disVariationalDelta = float(v);
    else if (key == "gamma") b.disVariationalGamma = float(v);
    else if (key == "iter") b.disVariationalIterations = int(v);
    else if (key == "patch") b.disPatchSize = int(v);
    else if (key == "stride") b.disPatchStride = int(v);
    else if (key == "gd") b.disGradientIterations = int(v);
    else if (key == "up") spec.upsample = std::max(1, int(v));
    else if (key == "fb") spec.forwardBackward = v != 0;
    else if (key == "head") spec.headRegion = v != 0;
    else if (key == "nccr") spec.confidence.radius = std::max(1, int(v));
    else if (key == "nccs") spec.confidence.sigma = float(v);
    else if (key == "ncce") spec.confidence.epsilon = float(v);
    else if (key == "fbrel") spec.consistency.relative = float(v);
    else if (key == "fbabs") spec.consistency.absolute = float(v);
    else if (key == "pow") spec.power = v;
    else return Error::invalidInput("unknown setting '" + key + "'").atField(text);
  }
  return spec;
}

// The flow a -> b by spec, over `region` when spec.headRegion (unknown outside).
Expected<image::Image> runMethod(const MethodSpec& spec, const image::Image& a, const image::Image& b,
                                 const image::PixelRect& region) {
  if (spec.headRegion) {
    MethodSpec inner = spec;
    inner.headRegion = false;
    IRA_TRY_ASSIGN(const image::Image pa, runMethod(inner, image::crop(a, region), image::crop(b, region), region));
    return image::uncrop(pa, region, a.width(), a.height(), flow::kUnknownFlowValue);
  }
  if (spec.upsample > 1) {
    MethodSpec inner = spec;
    inner.upsample = 1;
    const int k = spec.upsample;
    IRA_TRY_ASSIGN(image::Image f, runMethod(inner, image::resize(a, a.width() * k, a.height() * k),
                                             image::resize(b, b.width() * k, b.height() * k), region));
    image::Image out = image::resize(f, a.width(), a.height());
    float* v = out.data();
    for (std::size_t i = 0; i < std::size_t(out.width()) * out.height() * out.channels(); ++i) v[i] /= float(k);
    return out;
  }
  flow::ComputeFlowParams params = spec.params;
  image::Image initial;
  if (spec.iraFromDis) {
    flow::ComputeFlowParams dis;
    IRA_TRY_ASSIGN(initial, flow::computeFlow(a, b, dis));
    params.initialFlow = &initial;
  }
  return flow::computeFlow(a, b, params);
}

Accuracy measure(const image::Image& flow, const image::Image& confidence, const image::Image& truth) {
  Accuracy a;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const float tu = truth.at(x, y, 0), tv = truth.at(x, y, 1);
      if (flow::isUnknownFlow(tu, tv)) continue;
      const double e = std::hypot(double(flow.at(x, y, 0) - tu), double(flow.at(x, y, 1) - tv));
      const double w = confidence.at(x, y, 0);
      a.sum += e, a.count += 1, a.over1 += e > 1.0 ? 1.0 : 0.0;
      a.weightedSum += w * e, a.weight += w;
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("IRA_DATA") ? fs::path(std::getenv("IRA_DATA")) : fs::path(IRA_BENCH_DATA_DIR);
  fs::path graphDir, out = "capture_static_flows.json", imagesDir;
  std::string methods = "graph,ira,ira-dis";
  std::vector<int> views;
  int maxEdges = 24;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--graph") graphDir = next();
    else if (a == "--methods") methods = next();
    else if (a == "--edges") maxEdges = std::max(1, std::atoi(next().c_str()));
    else if (a == "--out") out = next();
    else if (a == "--images") imagesDir = next();
    else if (a == "--views") {
      std::stringstream vs(next());
      for (std::string v; std::getline(vs, v, ',');) views.push_back(std::atoi(v.c_str()));
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (graphDir.empty()) return std::fprintf(stderr, "--graph DIR is required\n"), 2;
  face::IctLoadOptions load;
  load.identities = false;
  auto model = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!model) return fail(model.error());
  SolveLoadOptions lo;
  lo.views = views;
  lo.computeRelitFlows = methods.find("graph") != std::string::npos;  // the other methods run here
  auto input = loadSolveInput(graphDir, *model, lo);
  if (!input) return fail(input.error());
  if (input->statics.empty() || !input->statics.front().posedSource) {
    std::fprintf(stderr, "ira_bench_capture_static_flows: %s has no relit statics (render them with `ira capture relight`)\n",
                 graphDir.string().c_str());
    return 1;
  }
  auto truth = loadGroundTruth(input->capture.groundTruth);
  if (!truth) return fail(truth.error());
  auto relit = loadRelitStatics(input->capture.folder / "static_relit" / "relit.json");
  if (!relit) return fail(relit.error());
  const PartMesh drawn = extractParts(*model, syntheticCaptureParts());

  std::vector<std::string> methodNames;
  {
    std::stringstream ms(methods);
    for (std::string m; std::getline(ms, m, ',');) methodNames.push_back(m);
  }
  const std::size_t stride = std::max<std::size_t>(1, input->statics.size() / std::size_t(maxEdges));
  std::vector<Accuracy> totals(methodNames.size()), vertexTotals(methodNames.size());
  nlohmann::json report;
  report["graph"] = fs::absolute(graphDir).string();
  for (std::size_t e = 0; e < input->statics.size(); e += stride) {
    const SolveEdge& edge = input->statics[e];
    auto rest = readStaticPositions(*truth, edge.p);
    if (!rest) return fail(rest.error());
    auto frame = readTruthPositions(*truth, edge.q);
    if (!frame) return fail(frame.error());
    std::vector<Vec3f> posed = drawn.gather(*rest);
    for (Vec3f& v : posed) v = (edge.sourceR * v.cast<double>() + edge.sourceT).cast<float>();
    const std::vector<Vec3f> target = drawn.gather(*frame);
    std::printf("%s -> frame %d:", input->graph.poseNames[std::size_t(edge.p)].c_str(), edge.q);
    nlohmann::json je{{"pose", input->graph.poseNames[std::size_t(edge.p)]}, {"frame", edge.q}};
    for (std::size_t k = 0; k < input->cameras.size(); ++k) {
      const int view = input->viewIndices[k];
      const image::Image truthFlow = trueFlow(drawn.mesh, posed, target, input->cameras[k]);
      std::vector<Vec2d> from, to;
      for (std::uint32_t i : input->mesh.evaluation) {
        const std::uint32_t v = input->mesh.modelVertex[i];
        from.push_back(input->cameras[k].project(edge.sourceR * (*rest)[v].cast<double>() + edge.sourceT));
        to.push_back(input->cameras[k].project((*frame)[v].cast<double>()));
      }
      auto video = CaptureFrames::open(input->capture, view);
      if (!video) return fail(video.error());
      auto dynamic = video->frame(edge.q);
      if (!dynamic) return fail(dynamic.error());
      auto source = image::loadImage(relit->image(edge.p, view, edge.q));
      if (!source) return fail(source.error());
      for (std::size_t m = 0; m < methodNames.size(); ++m) {
        const std::string& name = methodNames[m];
        Accuracy acc, atVertices;
        const std::string stem = input->graph.poseNames[std::size_t(edge.p)] + "_" + std::to_string(edge.q) + "_" +
                                 input->cameras[k].name;
        auto saveError = [&](const image::Image& f) -> Status {
          if (imagesDir.empty()) return {};
          fs::create_directories(imagesDir);
          if (m == 0) {
            IRA_TRY(image::saveImage(imagesDir / (stem + "_static.png"), *source));
            IRA_TRY(image::saveImage(imagesDir / (stem + "_frame.png"), *dynamic));
          }
          return image::saveImage(imagesDir / (stem + "_epe_" + name + ".png"), errorImage(f, truthFlow));
        };
        if (name == "graph") {
          acc = measure(edge.views[k].flow, edge.views[k].confidence, truthFlow);
          atVertices = measureAtVertices(edge.views[k].flow, edge.views[k].confidence, truthFlow, from, to);
          if (Status st = saveError(edge.views[k].flow); !st) return fail(st.error());
        } else {
          auto spec = parseMethod(name);
          if (!spec) return fail(spec.error());
          const Timer timer;
          const image::PixelRect region =
              headRegion(input->mesh.artist, edge.sourceR, edge.sourceT, input->cameras[k]);
          auto f = runMethod(*spec, *source, *dynamic, region);
          if (!f) return fail(f.error());
          const double seconds = timer.seconds();
          image::Image confidence = flow::nccConfidence(*source, *dynamic, *f, spec->confidence);
          if (spec->forwardBackward) {
            auto back = runMethod(*spec, *dynamic, *source, region);
            if (!back) return fail(back.error());
            const flow::ConsistencyResult fb = flow::forwardBackwardConsistency(*f, *back, spec->consistency);
            for (int y = 0; y < confidence.height(); ++y) {
              for (int x = 0; x < confidence.width(); ++x) confidence.at(x, y) *= fb.soft.at(x, y);
            }
          }
          if (spec->power != 1.0) {
            for (int y = 0; y < confidence.height(); ++y) {
              for (int x = 0; x < confidence.width(); ++x) {
                confidence.at(x, y) = float(std::pow(double(confidence.at(x, y)), spec->power));
              }
            }
          }
          acc = measure(*f, confidence, truthFlow);
          atVertices = measureAtVertices(*f, confidence, truthFlow, from, to);
          acc.seconds = seconds;
          if (Status st = saveError(*f); !st) return fail(st.error());
        }
        totals[m].add(acc);
        vertexTotals[m].add(atVertices);
        je["methods"][name]["epe_px"].push_back(acc.epe());
        je["methods"][name]["face_vertex_epe_px"].push_back(atVertices.epe());
        je["methods"][name]["weighted_epe_px"].push_back(acc.weightedEpe());
      }
    }
    for (std::size_t m = 0; m < methodNames.size(); ++m) {
      std::printf("  %s %.3f/%.3f", methodNames[m].c_str(), je["methods"][methodNames[m]]["epe_px"][0].get<double>(),
                  je["methods"][methodNames[m]]["face_vertex_epe_px"][0].get<double>());
    }
    std::printf("\n");
    std::fflush(stdout);
    report["edges"].push_back(je);
  }
  std::printf("\n                  all pixels with a true flow        face vertices (solve's samples)\n");
  std::printf("method            EPE (px)  weighted  > 1 px     EPE (px)  weighted  > 1 px  eff. share  s per flow\n");
  for (std::size_t m = 0; m < methodNames.size(); ++m) {
    const Accuracy& t = totals[m];
    const Accuracy& v = vertexTotals[m];
    const double flows = double(report["edges"].size() * input->cameras.size());
    std::printf("%-16s  %8.3f  %8.3f  %5.1f%%     %8.3f  %8.3f  %5.1f%%  %10.3f  %10.2f\n", methodNames[m].c_str(), t.epe(),
                t.weightedEpe(), 100.0 * t.over1Share(), v.epe(), v.weightedEpe(), 100.0 * v.over1Share(),
                v.effectiveShare(), t.seconds / flows);
    report["totals"][methodNames[m]] = {{"epe_px", t.epe()}, {"weighted_epe_px", t.weightedEpe()},
                                        {"over_1px", t.over1Share()}, {"face_vertex_epe_px", v.epe()},
                                        {"face_vertex_weighted_epe_px", v.weightedEpe()},
                                        {"face_vertex_over_1px", v.over1Share()},
                                        {"face_vertex_effective_share", v.effectiveShare()},
                                        {"seconds_per_flow", t.seconds / flows}};
  }
  std::ofstream(out) << report.dump(2) << "\n";
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}
