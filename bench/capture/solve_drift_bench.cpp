// Diagnosis of the keyframe error of the coupled tracking solve (docs/capture-solve.md, "Drift"):
// solves only the keyframe stage (statics + keyframes, no in-betweens) of a flow-graph folder in
// several configurations and splits each keyframe's error into its rigid part (the head transform:
// |R x + t - M x|, M the true head transform) and its non-rigid part (the head-space shape:
// |M x - y|), with the rotation error of (R, t) in degrees and the energy terms of (1).
//   ira_bench_capture_solve_drift --graph GRAPH [--runs base,outer12,trueinit,...] [--out FILE.json]
// Runs: base (as `ira capture solve`), outer12 (12 outer iterations), trueinit (keyframes start at
// the true head transforms: the oracle of the initialisation), soft1e4 (rigidity 1e-4 off the rigid
// vertices), truestatic / truetemporal /
// trueall (oracle flows on the static edges / temporal edges / both), nowrap (zeta = 0), wrapeps0
// (the shrink-wrap's eps I part off: point-to-plane only).
// --render-relit first renders the capture's relit statics (relit_statics.h) posed by the truth's
// head transforms, or with --relit-poses FILE by a solve's transforms.json (head_transforms.h),
// or with --relit-perturb DEG,MM[,SEED] by the truth perturbed per key frame by a rotation of DEG
// degrees about a random axis through the face centre and a translation of MM mm in a random
// direction (std::mt19937 seeded by SEED, default 1): how rough may the relit head pose be.
// --relit-stride N renders every N-th frame (default 5, the notes'), only for the --views given
// (--relit-edges-only: only the statics the graph's static edges use);
// --no-relit solves with the statics at rest even when the capture has static_relit/; --static-flow
// METHOD (flow_method.h name) computes the relit static-to-frame flows with METHOD,
// --static-flows forward|checked|both sets their directions (SolveLoadOptions::staticFlowDirections).
#include <cmath>
#include <cstdio>
#include <random>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/head_transforms.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/relit_statics.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/solve_tracking.h"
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
  std::fprintf(stderr, "ira_bench_capture_solve_drift: %s\n", e.message().c_str());
  return 1;
}

struct Split {
  double total = 0, rigid = 0, nonrigid = 0, rotationDeg = 0, translationMm = 0;
};

Split splitError(const SolveInput& input, const PoseState& s, const Affine3f& head, const std::vector<Vec3f>& truth) {
  Split out;
  const Mat3d M = head.linear().cast<double>();
  const Vec3d T = head.translation().cast<double>();
  double n = 0;
  for (std::uint32_t i : input.mesh.evaluation) {
    const Vec3d y = truth[input.mesh.modelVertex[i]].cast<double>();
    const Vec3d est = s.world(i);
    const Vec3d trueFrame = M * s.x[i] + T;
    out.total += 10.0 * (est - y).norm();
    out.rigid += 10.0 * (est - trueFrame).norm();
    out.nonrigid += 10.0 * (trueFrame - y).norm();
    n += 1;
  }
  out.total /= n;
  out.rigid /= n;
  out.nonrigid /= n;
  const Mat3d dR = s.R * M.transpose();
  out.rotationDeg = std::acos(std::clamp((dR.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
  // Translation error at the centroid of the evaluation vertices (head coordinates).
  Vec3d c = Vec3d::Zero();
  for (std::uint32_t i : input.mesh.evaluation) c += input.mesh.artist[i];
  c /= n;
  out.translationMm = 10.0 * ((s.R * c + s.t) - (M * c + T)).norm();
  return out;
}

// The truth's heads, each turned by `degrees` about a random axis through `centre` (head
// coordinates, cm) and shifted by `mm` in a random direction (world).
std::vector<Affine3f> perturbHeads(const std::vector<Affine3f>& heads, const Vec3f& centre, double degrees, double mm,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  auto direction = [&]() {
    Vec3f d(normal(rng), normal(rng), normal(rng));
    return Vec3f(d.normalized());
  };
  std::vector<Affine3f> out;
  for (const Affine3f& h : heads) {
    const Affine3f turn = Eigen::Translation3f(centre) *
                          Affine3f(Eigen::AngleAxisf(float(degrees * M_PI / 180.0), direction())) *
                          Eigen::Translation3f(-centre);
    const Vec3f shift = float(mm / 10.0) * direction();
    out.push_back(Eigen::Translation3f(shift) * h * turn);
  }
  return out;
}

// Rotation (deg) and mean world offset (mm) over `points` between two head transforms.
std::pair<double, double> poseError(const Affine3f& a, const Affine3f& b, const std::vector<Vec3f>& points) {
  const Mat3d dR = a.linear().cast<double>() * b.linear().cast<double>().transpose();
  const double angle = std::acos(std::clamp((dR.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
  double sum = 0;
  for (const Vec3f& p : points) sum += 10.0 * double((a * p - b * p).norm());
  return {angle, sum / double(std::max<std::size_t>(1, points.size()))};
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("IRA_DATA") ? fs::path(std::getenv("IRA_DATA")) : fs::path(IRA_BENCH_DATA_DIR);
  fs::path graphDir, out = "capture_solve_drift.json";
  bench::StaticFlowArgs staticArgs;  // --static-flow METHOD, --static-flows forward|checked|both
  std::string runs = "base,outer12,trueinit";
  std::vector<int> views;
  bool renderRelit = false;
  fs::path relitPoses;
  double perturbDeg = 0, perturbMm = 0;
  unsigned perturbSeed = 1;
  bool perturb = false;
  int relitStride = 5;
  bool relitEdgesOnly = false;  // --relit-edges-only: only the statics the graph's static edges use
  bool noRelit = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--graph") graphDir = next();
    else if (std::string error; staticArgs.parse(a, next, error)) {
      if (!error.empty()) return std::fprintf(stderr, "%s\n", error.c_str()), 2;
    }
    else if (a == "--runs") runs = next();
    else if (a == "--out") out = next();
    else if (a == "--render-relit") renderRelit = true;
    else if (a == "--relit-poses") relitPoses = next();
    else if (a == "--relit-stride") relitStride = std::atoi(next().c_str());
    else if (a == "--no-relit") noRelit = true;
    else if (a == "--relit-edges-only") relitEdgesOnly = true;
    else if (a == "--relit-perturb") {
      const std::string v = next();
      if (std::sscanf(v.c_str(), "%lf,%lf,%u", &perturbDeg, &perturbMm, &perturbSeed) < 2) {
        std::fprintf(stderr, "--relit-perturb expects DEG,MM[,SEED], got '%s'\n", v.c_str());
        return 2;
      }
      perturb = true;
    }
    else if (a == "--views") {
      std::stringstream ss(next());
      for (std::string v; std::getline(ss, v, ',');) views.push_back(std::atoi(v.c_str()));
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (graphDir.empty()) return std::fprintf(stderr, "--graph DIR is required\n"), 2;
  face::IctLoadOptions load;
  load.identities = false;
  auto model = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!model) return fail(model.error());
  if (renderRelit) {
    // The capture's relit, posed statics (relit_statics.h) with the parameters of
    // `ira synth capture ... --renderer cpu` (even lighting, skin maps 512, seed 1).
    auto graph = loadFlowGraph(graphDir / "graph.json");
    if (!graph) return fail(graph.error());
    auto capture = loadCapture(graph->capture);
    if (!capture) return fail(capture.error());
    auto t = loadGroundTruth(capture->groundTruth);
    if (!t) return fail(t.error());
    SyntheticCaptureParams cp;
    cp.renderer = CaptureRenderer::kCpu;
    cp.width = capture->views[0].camera.width;
    cp.height = capture->views[0].camera.height;
    cp.views = capture->viewCount();
    RelitStaticsParams rp;
    rp.frameStride = relitStride;
    rp.views = views;
    if (relitEdgesOnly) rp.pairs = relitPairsOfGraph(*graph);
    // Face centre (head coordinates): the centroid of the tracked mesh's evaluation vertices.
    const SolveMesh mesh = makeSolveMesh(*model);
    Vec3f centre = Vec3f::Zero();
    std::vector<Vec3f> facePoints;
    for (std::uint32_t i : mesh.evaluation) facePoints.push_back(mesh.artist[i].cast<float>());
    for (const Vec3f& p : facePoints) centre += p;
    centre /= float(std::max<std::size_t>(1, facePoints.size()));
    if (!relitPoses.empty()) {
      auto heads = readHeadTransforms(relitPoses);
      if (!heads) return fail(heads.error());
      rp.heads = std::move(*heads);
      rp.headSource = fs::absolute(relitPoses).string();
    } else if (perturb) {
      rp.heads = perturbHeads(t->head, centre, perturbDeg, perturbMm, perturbSeed);
      char label[96];
      std::snprintf(label, sizeof(label), "truth perturbed by %g deg, %g mm, seed %u", perturbDeg, perturbMm, perturbSeed);
      rp.headSource = label;
    }
    const Timer timer;
    auto relit = renderRelitStatics(nullptr, *model, *capture, *t, cp, rp);
    if (!relit) return fail(relit.error());
    std::printf("relit statics: %s, heads from %s (%.1f s)\n", relit->folder.string().c_str(), relit->headSource.c_str(),
                timer.seconds());
    double sumDeg = 0, sumMm = 0, maxDeg = 0, maxMm = 0;
    for (std::size_t i = 0; i < relit->frames.size(); ++i) {
      const auto [deg, mm] = poseError(relit->heads[i], t->head[std::size_t(relit->frames[i])], facePoints);
      sumDeg += deg;
      sumMm += mm;
      maxDeg = std::max(maxDeg, deg);
      maxMm = std::max(maxMm, mm);
    }
    const double n = double(std::max<std::size_t>(1, relit->frames.size()));
    std::printf("relit head poses against the truth (face region): rotation mean %.3f deg (max %.3f), "
                "offset mean %.3f mm (max %.3f)\n", sumDeg / n, maxDeg, sumMm / n, maxMm);
  }
  SolveLoadOptions lo;
  staticArgs.apply(lo);
  lo.views = views;
  lo.relitStatics = !noRelit;
  auto input0 = loadSolveInput(graphDir, *model, lo);
  if (!input0) return fail(input0.error());
  auto truth = loadGroundTruth(input0->capture.groundTruth);
  if (!truth) return fail(truth.error());
  std::vector<std::vector<Vec3f>> truthFrames;
  for (int f = 0; f < input0->graph.frameCount; ++f) {
    auto t = readTruthPositions(*truth, f);
    if (!t) return fail(t.error());
    truthFrames.push_back(std::move(*t));
  }
  nlohmann::json report;
  std::vector<std::string> runNames;
  {
    std::stringstream ss(runs);
    for (std::string run; std::getline(ss, run, ',');) runNames.push_back(run);
  }
  for (std::size_t r = 0; r < runNames.size(); ++r) {
    const std::string& run = runNames[r];
    // The last run takes the loaded input instead of a copy: at 640 x 360 with 6 views and a
    // dense graph the flows alone are ~13 GB, and two copies do not fit in 24 GB.
    SolveInput input = r + 1 == runNames.size() ? std::move(*input0) : *input0;
    if (run == "truestatic" || run == "truetemporal" || run == "trueall") {
      if (Status st = bench::useTrueFlows(input, *model, *truth, run != "truestatic", run != "truetemporal"); !st) return fail(st.error());
    }
    input.mesh.rigidity = makeSolveMesh(*model, run == "soft1e4" ? 1e-4 : 0.01).rigidity;
    TrackingParams tp;
    tp.tweens = false;
    if (run == "outer12") tp.solve.outerIterations = 12;
    if (run == "nowrap") tp.solve.zeta = 0.0;
    if (run == "wrapeps0") tp.solve.wrapEpsilon = 0.0;  // point-to-plane only: no tangential pull
    if (run == "trueinit") {
      for (const Affine3f& h : truth->head) tp.initialTransforms.push_back({h.linear().cast<double>(), h.translation().cast<double>()});
    }
    const Timer timer;
    auto result = trackPerformance(input, tp);
    if (!result) return fail(result.error());
    nlohmann::json j;
    j["seconds"] = timer.seconds();
    std::printf("%s (%.1f s)\n  frame  total  rigid  nonrigid  rot(deg)  trans(mm)\n", run.c_str(), timer.seconds());
    std::vector<double> totals;
    for (int f : result->keyframes) {
      const Split e = splitError(input, result->frames[std::size_t(f)], truth->head[std::size_t(f)], truthFrames[std::size_t(f)]);
      totals.push_back(e.total);
      std::printf("  %5d  %5.3f  %5.3f  %8.3f  %8.3f  %8.3f\n", f, e.total, e.rigid, e.nonrigid, e.rotationDeg, e.translationMm);
      j["keyframes"].push_back({{"frame", f}, {"total_mm", e.total}, {"rigid_mm", e.rigid}, {"nonrigid_mm", e.nonrigid},
                                {"rotation_deg", e.rotationDeg}, {"translation_mm", e.translationMm}});
    }
    double mean = 0;
    for (double t : totals) mean += t;
    mean /= double(std::max<std::size_t>(1, totals.size()));
    auto es = staticErrors(input, *truth, result->statics);
    if (!es) return fail(es.error());
    std::printf("  keyframe mean %.3f mm, statics %.3f mm\n", mean, es->meanMm);
    for (const auto& it : result->keyStats.iterations) {
      std::printf("    E %.5g (corr %.4g shape %.4g wrap %.4g ground %.4g) cg %d\n", it.energy.total(), it.energy.corr,
                  it.energy.shape, it.energy.wrap, it.energy.ground, it.cgIterations);
    }
    const EnergyTerms& fe = result->keyStats.finalEnergy;
    std::printf("    final E %.5g (corr %.4g shape %.4g wrap %.4g ground %.4g)\n", fe.total(), fe.corr, fe.shape, fe.wrap, fe.ground);
    j["keyframe_mean_mm"] = mean;
    j["static_mean_mm"] = es->meanMm;
    j["final_energy"] = {{"corr", fe.corr}, {"shape", fe.shape}, {"wrap", fe.wrap}, {"ground", fe.ground}};
    report[run] = j;
    std::fflush(stdout);
    std::ofstream(out) << report.dump(1) << "\n";
  }
  return 0;
}
