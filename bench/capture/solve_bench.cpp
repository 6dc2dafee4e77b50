// Measurements of the coupled tracking solve (docs/capture-solve.md) on flow-graph folders made by
// `ira synth capture ... && ira capture graph CAPTURE --out GRAPH --full`:
//   views6 / views2 / views1  keyframes + in-betweens with 6, 2 (the two central) and 1 (primary) views
//   chain                      the baseline chaining only temporal flows from the solved frame 0
//   noshape / nowrap / neutral ablations (lambda = 0, zeta = 0, only the neutral's static edges)
//   allframes                  every frame and static pose in one solve (no keyframes)
//   trueflow                   6 views with the true flows of the ground truth (oracle)
// Per run: mean / p95 vertex error (mm) on the face region, per-frame error curve and slope, static
// pose errors, energy (1) after the key solve, stage times (key, tween) and per 1,000 vertex-frames.
// Options: --graph DIR (required), --ict DIR (default <data>/ict-facekit), --runs a,b,c,
// --out FILE.json, --threads N (worker limit, default all), --plot FILE.png (per-frame error of
// views6 blue, chain red, rest pose grey), --texture-size N (UV size of the temporal texture variance
// of views6, chain and the truth, texture_variance.h; 0 = off, default 256), --static-flow METHOD
// (flow method of the relit static-to-frame flows, flow_method.h names; default dis-variational),
// --static-flows forward|checked|both (their directions, SolveLoadOptions::staticFlowDirections;
// default both).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/capture_frames.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/solve_tracking.h"
#include "ira/capture/texture_variance.h"
#include "ira/image/image_io.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"
#include "static_flow_args.h"
#include "true_flows.h"

namespace fs = std::filesystem;
using namespace ira;
using namespace ira::capture;

namespace {

int fail(const Error& e) {
  std::fprintf(stderr, "ira_bench_capture_solve: %s\n", e.message().c_str());
  return 1;
}

nlohmann::json energyJson(const EnergyTerms& e) {
  return {{"corr", e.corr}, {"shape", e.shape}, {"wrap", e.wrap}, {"ground", e.ground}, {"total", e.total()}};
}

nlohmann::json errorJson(const TrackingError& e, double fps) {
  return {{"mean_mm", e.meanMm}, {"p95_mm", e.p95Mm}, {"aligned_mean_mm", e.alignedMeanMm}, {"slope_mm_per_s", e.slopeMmPerSecond(fps)},
          {"per_frame_mm", e.perFrameMm}};
}

// The temporal texture variance (texture_variance.h, Fig. 15) of a tracked sequence: the primary
// camera's frames projected onto the face's UV layout (size x size), contrast-normalised, variance
// over the frames; texels seen in every frame count.
Expected<TextureVarianceResult> textureVariance(const SolveInput& input, const std::vector<std::vector<Vec3f>>& frames, int size) {
  const int primary = input.capture.primaryCamera;
  std::size_t k = 0;
  while (k < input.viewIndices.size() && input.viewIndices[k] != primary) ++k;
  if (k == input.viewIndices.size()) k = 0;
  IRA_TRY_ASSIGN(CaptureFrames video, CaptureFrames::open(input.capture, input.viewIndices[k]));
  TemporalTextureVariance acc(size, size);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    IRA_TRY_ASSIGN(const image::Image frame, video.frame(int(f)));
    const UvProjection uv = projectFrameToUv(input.mesh.topology, frames[f], input.cameras[k], frame, size);
    acc.add(uv.texture, uv.mask);
  }
  return acc.result();
}

std::vector<std::vector<Vec3f>> worldFrames(const std::vector<PoseState>& states) {
  std::vector<std::vector<Vec3f>> out;
  for (const PoseState& s : states) {
    std::vector<Vec3f> w(s.x.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = s.world(i).cast<float>();
    out.push_back(std::move(w));
  }
  return out;
}

void drawLine(image::Image& img, double x0, double y0, double x1, double y1, const Vec3f& colour, int radius) {
  const int steps = int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double t = double(s) / double(steps);
    const int cx = int(std::lround(x0 + t * (x1 - x0))), cy = int(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) continue;
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = colour[c];
      }
    }
  }
}

// Per-frame error curves (mm) over the frame index: a white plot, grid every 1 mm and every 10
// frames, one curve per entry in its colour.
image::Image plotCurves(const std::vector<std::pair<std::vector<double>, Vec3f>>& curves) {
  const int w = 720, h = 360, left = 40, right = 10, top = 10, bottom = 30;
  image::Image img(w, h, 3, 1.0f);
  std::size_t n = 2;
  double ymax = 1.0;
  for (const auto& [c, colour] : curves) {
    n = std::max(n, c.size());
    for (double v : c) ymax = std::max(ymax, v);
  }
  ymax = std::ceil(ymax);
  auto X = [&](double f) { return left + f / double(n - 1) * (w - left - right); };
  auto Y = [&](double v) { return h - bottom - v / ymax * (h - top - bottom); };
  const Vec3f grid(0.85f, 0.85f, 0.85f), axis(0.0f, 0.0f, 0.0f);
  for (int mm = 0; mm <= int(ymax); ++mm) drawLine(img, X(0), Y(mm), X(double(n - 1)), Y(mm), mm == 0 ? axis : grid, 0);
  for (std::size_t f = 0; f < n; f += 10) drawLine(img, X(double(f)), Y(0), X(double(f)), Y(ymax), grid, 0);
  drawLine(img, X(0), Y(0), X(0), Y(ymax), axis, 0);
  for (const auto& [c, colour] : curves) {
    for (std::size_t f = 1; f < c.size(); ++f) drawLine(img, X(double(f - 1)), Y(c[f - 1]), X(double(f)), Y(c[f]), colour, 1);
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("IRA_DATA") ? fs::path(std::getenv("IRA_DATA")) : fs::path(IRA_BENCH_DATA_DIR);
  fs::path graphDir, ict, out = "capture_solve_bench.json";
  bench::StaticFlowArgs staticArgs;  // --static-flow METHOD, --static-flows forward|checked|both
  std::string runs = "views6,views2,views1,chain,noshape,nowrap,neutral";
  int threads = 0;
  fs::path stateDir;     // --state DIR: per-pose results of views6 (resumable, solve_tracking.h)
  fs::path plot;         // --plot FILE.png: drift curves of views6 / chain / rest
  int textureSize = 256; // --texture-size N (0 = no texture variance)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--graph") graphDir = next();
    else if (std::string error; staticArgs.parse(a, next, error)) {
      if (!error.empty()) return std::fprintf(stderr, "%s\n", error.c_str()), 2;
    }
    else if (a == "--ict") ict = next();
    else if (a == "--runs") runs = next();
    else if (a == "--out") out = next();
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (a == "--plot") plot = next();
    else if (a == "--state") stateDir = next();
    else if (a == "--texture-size") textureSize = std::atoi(next().c_str());
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (graphDir.empty()) return std::fprintf(stderr, "--graph DIR is required\n"), 2;
  if (threads > 0) setWorkerLimit(threads);
  if (ict.empty()) ict = data / "ict-facekit";
  face::IctLoadOptions load;
  load.identities = false;
  auto model = face::loadIctFaceKit(ict, load);
  if (!model) return fail(model.error());

  nlohmann::json report;
  report["graph"] = graphDir.string();
  {
    const SolveMesh m = makeSolveMesh(*model);
    std::size_t rigid = 0;
    for (double r : m.rigidity) rigid += r >= 1.0;
    std::printf("solve mesh: %zu vertices, %zu edges, %zu rigid, %zu evaluated\n", m.size(), m.edges.size(), rigid, m.evaluation.size());
  }
  report["workers"] = workerCount();
  std::vector<std::string> list;
  {
    std::stringstream ss(runs);
    for (std::string r; std::getline(ss, r, ',');) list.push_back(r);
  }
  std::vector<PoseState> solvedFrames;  // views6 result (chain starts from its frame 0)
  std::vector<double> solvedCurve, chainCurve, restCurve;
  std::vector<std::pair<std::string, TextureVarianceResult>> variances;  // views6, truth, chain
  for (const std::string& run : list) {
    SolveLoadOptions lo;
    staticArgs.apply(lo);
    TrackingParams tp;
    if (run == "views2" || run == "views1") {
      auto cap = loadFlowGraph(graphDir / "graph.json");
      if (!cap) return fail(cap.error());
      auto capture = loadCapture(cap->capture);
      if (!capture) return fail(capture.error());
      const int primary = capture->primaryCamera;
      lo.views = run == "views1" ? std::vector<int>{primary} : std::vector<int>{primary - 1, primary};
    }
    if (run == "neutral") lo.neutralOnly = true;
    if (run == "noshape") tp.solve.lambda = 0.0;
    if (run == "nowrap") tp.solve.zeta = 0.0;
    if (run == "allframes") tp.keyframes = false;
    if (!stateDir.empty() && run == "views6") tp.stateDir = stateDir / run;
    const Timer loadTimer;
    auto input = loadSolveInput(graphDir, *model, lo);
    if (!input) return fail(input.error());
    const double loadSeconds = loadTimer.seconds();
    auto truth = loadGroundTruth(input->capture.groundTruth);
    if (!truth) return fail(truth.error());
    if (run == "trueflow") {
      if (Status st = bench::useTrueFlows(*input, *model, *truth); !st) return fail(st.error());
    }
    const double fps = input->capture.fps;
    const std::size_t vf = input->mesh.size() * std::size_t(input->graph.frameCount);
    nlohmann::json j;
    j["views"] = input->viewIndices;
    j["frames"] = input->graph.frameCount;
    j["vertices"] = input->mesh.size();
    j["static_edges"] = input->statics.size();
    j["load_s"] = loadSeconds;
    if (run == "chain") {
      if (solvedFrames.empty()) {
        std::fprintf(stderr, "chain needs views6 first\n");
        continue;
      }
      const Timer t;
      const std::vector<PoseState> chained = chainTemporalFlows(*input, solvedFrames[0], tp.solve);
      j["seconds"] = t.seconds();
      auto e = frameErrors(*input, *truth, chained);
      if (!e) return fail(e.error());
      j["error"] = errorJson(*e, fps);
      chainCurve = e->perFrameMm;
      std::printf("%-10s mean %.3f mm  p95 %.3f mm  slope %+.4f mm/s  (%.1f s)\n", run.c_str(), e->meanMm, e->p95Mm,
                  e->slopeMmPerSecond(fps), t.seconds());
      if (textureSize > 0) {
        auto tv = textureVariance(*input, worldFrames(chained), textureSize);
        if (!tv) return fail(tv.error());
        j["texture_variance"] = {{"mean", tv->meanVariance}, {"texels", tv->texels}};
        std::printf("%-10s texture variance %.4f (%zu texels)\n", run.c_str(), tv->meanVariance, tv->texels);
        variances.push_back({run, std::move(*tv)});
      }
    } else {
      auto result = trackPerformance(*input, tp);
      if (!result) return fail(result.error());
      if (run == "views6") solvedFrames = result->frames;
      auto e = frameErrors(*input, *truth, result->frames);
      auto es = staticErrors(*input, *truth, result->statics);
      if (!e) return fail(e.error());
      if (!es) return fail(es.error());
      j["error"] = errorJson(*e, fps);
      j["static_error"] = errorJson(*es, fps);
      j["keyframes"] = result->keyframes;
      j["key_s"] = result->keySeconds;
      j["tween_s"] = result->tweenSeconds;
      j["key_s_per_1000_vertex_frames"] = 1000.0 * result->keySeconds / double(vf);
      j["tween_s_per_1000_vertex_frames"] = 1000.0 * result->tweenSeconds / double(vf);
      j["key_final_energy"] = energyJson(result->keyStats.finalEnergy);
      nlohmann::json its = nlohmann::json::array();
      for (const auto& it : result->keyStats.iterations) {
        its.push_back({{"energy", energyJson(it.energy)}, {"cg_iterations", it.cgIterations},
                       {"cg_residual", it.cgResidual}, {"seconds", it.seconds}});
      }
      j["key_iterations"] = its;
      std::printf("%-10s mean %.3f mm  p95 %.3f mm  aligned %.3f  slope %+.4f mm/s  statics %.3f mm  E %.4g  key %.1f s  tween %.1f s  (%zu keyframes)\n",
                  run.c_str(), e->meanMm, e->p95Mm, e->alignedMeanMm, e->slopeMmPerSecond(fps), es->meanMm,
                  result->keyStats.finalEnergy.total(), result->keySeconds, result->tweenSeconds,
                  result->keyframes.size());
      for (const auto& it : result->keyStats.iterations) {
        std::printf("    E %.5g (corr %.4g shape %.4g wrap %.4g ground %.4g) cg %d res %.2g %.1f s (model %.1f factor %.1f cg %.1f)\n", it.energy.total(),
                    it.energy.corr, it.energy.shape, it.energy.wrap, it.energy.ground, it.cgIterations, it.cgResidual,
                    it.seconds, it.modelSeconds, it.factorSeconds, it.cgSeconds);
      }
      if (run == "views6") {
        // The rest pose: the artist mesh at the neutral's transform in every frame.
        std::vector<PoseState> rest(std::size_t(input->graph.frameCount), artistPose(*input));
        auto er = frameErrors(*input, *truth, rest);
        if (!er) return fail(er.error());
        report["rest_pose_error"] = errorJson(*er, fps);
        std::printf("%-10s mean %.3f mm  p95 %.3f mm\n", "rest", er->meanMm, er->p95Mm);
        solvedCurve = e->perFrameMm;
        restCurve = er->perFrameMm;
        if (textureSize > 0) {
          auto tv = textureVariance(*input, worldFrames(result->frames), textureSize);
          if (!tv) return fail(tv.error());
          j["texture_variance"] = {{"mean", tv->meanVariance}, {"texels", tv->texels}};
          std::printf("%-10s texture variance %.4f (%zu texels)\n", run.c_str(), tv->meanVariance, tv->texels);
          variances.push_back({run, std::move(*tv)});
          // The floor: the true geometry (what noise and resampling leave).
          std::vector<std::vector<Vec3f>> truthFrames;
          for (int f = 0; f < input->graph.frameCount; ++f) {
            auto all = readTruthPositions(*truth, f);
            if (!all) return fail(all.error());
            std::vector<Vec3f> local(input->mesh.size());
            for (std::size_t i = 0; i < local.size(); ++i) local[i] = (*all)[input->mesh.modelVertex[i]];
            truthFrames.push_back(std::move(local));
          }
          auto tt = textureVariance(*input, truthFrames, textureSize);
          if (!tt) return fail(tt.error());
          report["truth_texture_variance"] = {{"mean", tt->meanVariance}, {"texels", tt->texels}};
          std::printf("%-10s texture variance %.4f (%zu texels)\n", "truth", tt->meanVariance, tt->texels);
          variances.push_back({"truth", std::move(*tt)});
        }
      }
    }
    std::fflush(stdout);
    report["runs"][run] = j;
    std::ofstream(out) << report.dump(1) << "\n";
  }
  if (variances.size() > 1) {
    // The same texels for every method: those counted by all of them.
    const image::Image& first = variances.front().second.counted;
    for (const auto& [name, v] : variances) {
      double sum = 0;
      std::size_t n = 0;
      for (int y = 0; y < first.height(); ++y) {
        for (int x = 0; x < first.width(); ++x) {
          bool all = true;
          for (const auto& other : variances) all = all && other.second.counted.at(x, y) > 0.5f;
          if (!all) continue;
          sum += v.variance.at(x, y);
          ++n;
        }
      }
      const double mean = n > 0 ? sum / double(n) : 0.0;
      report["texture_variance_common"][name] = {{"mean", mean}, {"texels", n}};
      std::printf("%-10s texture variance on the common texels %.5f (%zu texels)\n", name.c_str(), mean, n);
      if (!plot.empty()) {
        image::Image grey(first.width(), first.height(), 3, 0.0f);
        for (int y = 0; y < first.height(); ++y) {
          for (int x = 0; x < first.width(); ++x) {
            const float g = v.counted.at(x, y) > 0.5f ? std::min(1.0f, v.variance.at(x, y) / 0.1f) : 0.0f;
            for (int c = 0; c < 3; ++c) grey.at(x, y, c) = g;
          }
        }
        fs::path file = plot;
        file.replace_filename(plot.stem().string() + "_texvar_" + name + ".png");
        if (Status st = image::saveImage(file, grey); !st) return fail(st.error());
      }
    }
  }
  if (!plot.empty() && !solvedCurve.empty()) {
    // Blue: the coupled solve (views6); red: the chained temporal flows; grey: the rest pose.
    std::vector<std::pair<std::vector<double>, Vec3f>> curves;
    if (!restCurve.empty()) curves.push_back({restCurve, Vec3f(0.6f, 0.6f, 0.6f)});
    if (!chainCurve.empty()) curves.push_back({chainCurve, Vec3f(0.85f, 0.1f, 0.1f)});
    curves.push_back({solvedCurve, Vec3f(0.1f, 0.25f, 0.9f)});
    if (Status st = image::saveImage(plot, plotCurves(curves)); !st) return fail(st.error());
    std::printf("wrote %s\n", plot.string().c_str());
  }
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}
