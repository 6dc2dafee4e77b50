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
// --out FILE.json, --threads N (worker limit, default all).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/part_mesh.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/solve_tracking.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"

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

// Oracle: every flow replaced by the true flow of the drawn meshes (surface_raster.h), confidence
// 1 where known: what the solve reaches when the flows are perfect.
Status useTrueFlows(SolveInput& input, const face::FaceModel& model, const GroundTruth& truth) {
  const PartMesh drawn = extractParts(model, syntheticCaptureParts());
  auto positions = [&](bool isStatic, int index) -> Expected<std::vector<Vec3f>> {
    IRA_TRY_ASSIGN(const std::vector<Vec3f> all, isStatic ? readStaticPositions(truth, index) : readTruthPositions(truth, index));
    return drawn.gather(all);
  };
  auto replace = [&](SolveEdge& e, bool staticSource) -> Status {
    IRA_TRY_ASSIGN(const std::vector<Vec3f> a, positions(staticSource, e.p));
    IRA_TRY_ASSIGN(const std::vector<Vec3f> b, positions(false, e.q));
    for (std::size_t c = 0; c < input.cameras.size(); ++c) {
      e.views[c].flow = trueFlow(drawn.mesh, a, b, input.cameras[c]);
      e.views[c].confidence = image::Image(e.views[c].flow.width(), e.views[c].flow.height(), 1, 1.0f);
    }
    return {};
  };
  for (SolveEdge& e : input.temporal) IRA_TRY(replace(e, false));
  for (SolveEdge& e : input.statics) IRA_TRY(replace(e, true));
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("IRA_DATA") ? fs::path(std::getenv("IRA_DATA")) : fs::path(IRA_BENCH_DATA_DIR);
  fs::path graphDir, ict, out = "capture_solve_bench.json";
  std::string runs = "views6,views2,views1,chain,noshape,nowrap,neutral";
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--graph") graphDir = next();
    else if (a == "--ict") ict = next();
    else if (a == "--runs") runs = next();
    else if (a == "--out") out = next();
    else if (a == "--threads") threads = std::atoi(next().c_str());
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
  for (const std::string& run : list) {
    SolveLoadOptions lo;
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
    const Timer loadTimer;
    auto input = loadSolveInput(graphDir, *model, lo);
    if (!input) return fail(input.error());
    const double loadSeconds = loadTimer.seconds();
    auto truth = loadGroundTruth(input->capture.groundTruth);
    if (!truth) return fail(truth.error());
    if (run == "trueflow") {
      if (Status st = useTrueFlows(*input, *model, *truth); !st) return fail(st.error());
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
      std::printf("%-10s mean %.3f mm  p95 %.3f mm  slope %+.4f mm/s  (%.1f s)\n", run.c_str(), e->meanMm, e->p95Mm,
                  e->slopeMmPerSecond(fps), t.seconds());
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
      }
    }
    std::fflush(stdout);
    report["runs"][run] = j;
    std::ofstream(out) << report.dump(1) << "\n";
  }
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}
