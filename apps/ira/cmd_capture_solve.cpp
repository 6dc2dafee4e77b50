// `ira capture solve GRAPH --out DIR`: the coupled performance-tracking solve of issue 12
// (ira::capture solve_*.h, docs/capture-solve.md): keyframes + static poses, then the spans of
// in-between frames; writes the tracked artist mesh per frame (OBJ and a glTF morph animation),
// the rigid transforms, report.json / report.md with the stage timings in the layout of the
// paper's Fig. 17 and, with ground truth, the error table; tracked/ holds the result in the
// ground-truth layout for `ira capture transfer --tracked`. Resumable: per-pose results under
// DIR/state/ are read back instead of solved.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "data_locator.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/solve_tracking.h"
#include "ira/core/atomic_file.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/morph_animation_gltf.h"
#include "ira/flow/flow_method.h"
#include "ira/mesh/obj_io.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct SolveOptions {
  fs::path graph;
  fs::path out;
  std::string views;  // comma-separated capture view indices; empty = all
  bool noShape = false, noWrap = false, neutralOnly = false, noKeyframes = false;
  int outer = 6, tweenOuter = 3;
  bool baseline = false;
  bool noGltf = false;
  std::optional<fs::path> data, ict;
  double graphSeconds = -1, flowSeconds = -1;
  std::string method = "gn";  // --method gn|trws (issue 12, Lazy DDMS-TRWS)
  bool noRelit = false;            // --no-relit: static edges from the statics at rest
  std::string background = "auto";  // --background auto|on|off (SolveParams::background)
  std::string staticFlow = "dis-variational";  // --static-flow: method of the relit static flows
  std::string staticFlows = "both";  // --static-flows forward|checked|both (StaticFlowDirections)
  bool headRegionStaticFlows = false;  // --head-region-static-flows: relit flows over the head only
  std::string staticFlowConsistency;  // --static-flow-consistency REL,ABS (ConsistencyParams); empty = default
};

nlohmann::json errorJson(const capture::TrackingError& e, double fps) {
  return {{"mean_mm", e.meanMm}, {"p95_mm", e.p95Mm}, {"aligned_mean_mm", e.alignedMeanMm},
          {"slope_mm_per_s", e.slopeMmPerSecond(fps)}, {"per_frame_mm", e.perFrameMm}};
}

std::string hours(double s) {
  if (s < 0) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), s < 3600 ? "%.1f s" : "%.2f hr", s < 3600 ? s : s / 3600);
  return b;
}

Status runSolve(const SolveOptions& o) {
  face::IctLoadOptions load;
  load.identities = false;
  IRA_TRY_ASSIGN(const face::FaceModel model, face::loadIctFaceKit(ictFolder(o.ict, o.data), load));
  capture::SolveLoadOptions lo;
  lo.neutralOnly = o.neutralOnly;
  lo.relitStatics = !o.noRelit;
  const auto staticFlow = flow::parseFlowMethod(o.staticFlow);
  if (!staticFlow) {
    return Error::invalidInput("unknown flow method '" + o.staticFlow + "' (expected one of " + flow::flowMethodNames() + ")")
        .atField("--static-flow");
  }
  lo.staticFlow = *staticFlow;
  lo.staticFlowsInHeadRegion = o.headRegionStaticFlows;
  using Directions = capture::SolveLoadOptions::StaticFlowDirections;
  if (o.staticFlows == "forward") {
    lo.staticFlowDirections = Directions::kForward;
  } else if (o.staticFlows == "checked") {
    lo.staticFlowDirections = Directions::kChecked;
  } else if (o.staticFlows == "both") {
    lo.staticFlowDirections = Directions::kBoth;
  } else {
    return Error::invalidInput("expected forward, checked or both, got '" + o.staticFlows + "'").atField("--static-flows");
  }
  if (!o.staticFlowConsistency.empty()) {
    const std::string& text = o.staticFlowConsistency;
    const auto comma = text.find(',');
    const Error bad = Error::invalidInput("expected RELATIVE,ABSOLUTE (two numbers >= 0, e.g. 0.002,0.1), got '" + text + "'")
                          .atField("--static-flow-consistency");
    if (comma == std::string::npos) return bad;
    try {
      std::size_t used = 0;
      lo.staticFlowConsistency.relative = std::stof(text.substr(0, comma), &used);
      if (used != comma) return bad;
      const std::string second = text.substr(comma + 1);
      lo.staticFlowConsistency.absolute = std::stof(second, &used);
      if (used != second.size()) return bad;
    } catch (const std::exception&) {
      return bad;
    }
    if (!(lo.staticFlowConsistency.relative >= 0) || !(lo.staticFlowConsistency.absolute > 0)) return bad;
  }
  capture::SolveParams::Background background = capture::SolveParams::Background::kAuto;
  if (o.background == "on") {
    background = capture::SolveParams::Background::kOn;
  } else if (o.background == "off") {
    background = capture::SolveParams::Background::kOff;
  } else if (o.background != "auto") {
    return Error::invalidInput("expected auto, on or off, got '" + o.background + "'").atField("--background");
  }
  if (!o.views.empty()) {
    std::stringstream ss(o.views);
    for (std::string v; std::getline(ss, v, ',');) {
      try {
        lo.views.push_back(std::stoi(v));
      } catch (const std::exception&) {
        return Error::invalidInput("expected view indices like 2,3, got '" + o.views + "'").atField("--views");
      }
    }
  }
  const Timer loadTimer;
  IRA_TRY_ASSIGN(const capture::SolveInput input, capture::loadSolveInput(o.graph, model, lo));
  const double loadSeconds = loadTimer.seconds();
  std::printf("solve: %d frames, %zu static poses, %zu static-dynamic edges, %zu views, %zu vertices (read in %.1f s)\n",
              input.graph.frameCount, input.capture.statics.size(), input.statics.size(), input.cameras.size(),
              input.mesh.size(), loadSeconds);
  const bool relitUsed = std::any_of(input.statics.begin(), input.statics.end(),
                                     [](const capture::SolveEdge& e) { return e.posedSource; });
  std::printf("static edges: %s\n", relitUsed ? ("relit, posed statics (static_relit/), " + o.staticFlow + " flows").c_str()
                                               : "statics at rest");

  // --- method switch (issue 12, Lazy DDMS-TRWS) ---
  const auto method = capture::parseSolveMethod(o.method);
  if (!method) return Error::invalidInput("expected gn or trws, got '" + o.method + "'").atField("--method");
  std::printf("minimiser: %s\n", capture::solveMethodName(*method));
  // --- end method switch ---
  capture::TrackingParams tp;
  tp.solve.lambda = o.noShape ? 0.0 : 1.0;
  tp.solve.zeta = o.noWrap ? 0.0 : 1.0;
  tp.solve.outerIterations = o.outer;
  tp.solve.method = *method;
  tp.solve.background = background;
  tp.tweenOuterIterations = o.tweenOuter;
  tp.keyframes = !o.noKeyframes;
  tp.stateDir = o.out / "state";
  std::unique_ptr<Progress> tweenProgress;
  tp.onProgress = [&](const char* stage, std::size_t done, std::size_t total) {
    if (std::string(stage) == "key") {
      if (done == 0) std::printf("key frames and static poses: solving ...\n");
      std::fflush(stdout);
      return;
    }
    if (!tweenProgress) tweenProgress = std::make_unique<Progress>("in-between spans", total, "spans");
    tweenProgress->advance();
  };
  IRA_TRY_ASSIGN(const capture::TrackingResult result, capture::trackPerformance(input, tp));
  if (tweenProgress) tweenProgress->finish();
  std::printf("key: %zu keyframes + %zu static poses in %.1f s%s; tween: %d spans solved, %d cached, %.1f s\n",
              result.keyframes.size(), result.statics.size(), result.keySeconds,
              result.keyFromCache ? " (cached)" : "", result.tweenSpansSolved, result.tweenSpansCached,
              result.tweenSeconds);

  // Meshes: the tracked face in world coordinates per frame, the static poses in head coordinates.
  const Timer writeTimer;
  mesh::Mesh m = input.mesh.topology;
  nlohmann::json transforms = nlohmann::json::array();
  for (std::size_t f = 0; f < result.frames.size(); ++f) {
    const capture::PoseState& s = result.frames[f];
    for (std::size_t i = 0; i < s.x.size(); ++i) m.positions[i] = s.world(i).cast<float>();
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05zu.obj", f);
    IRA_TRY(mesh::writeObj(o.out / "frames" / name, m));
    transforms.push_back({{"frame", f},
                          {"R", {{s.R(0, 0), s.R(0, 1), s.R(0, 2)}, {s.R(1, 0), s.R(1, 1), s.R(1, 2)},
                                 {s.R(2, 0), s.R(2, 1), s.R(2, 2)}}},
                          {"t", {s.t.x(), s.t.y(), s.t.z()}}});
  }
  for (std::size_t s = 0; s < result.statics.size(); ++s) {
    for (std::size_t i = 0; i < result.statics[s].x.size(); ++i) m.positions[i] = result.statics[s].x[i].cast<float>();
    IRA_TRY(mesh::writeObj(o.out / "statics" / (input.capture.statics[s].name + ".obj"), m));
  }
  IRA_TRY(writeTextAtomic(o.out / "transforms.json", transforms.dump(1) + "\n"));
  {
    // tracked/: the result in the ground-truth layout (ground_truth.h) over the whole ICT topology,
    // for `ira capture transfer GRAPH --tracked DIR/tracked`: tracked vertices as solved, the
    // others (back of the head, eyes, mouth interior) moved rigidly with (R_p, t_p).
    capture::GroundTruth t;
    t.folder = o.out / "tracked";
    t.fps = input.capture.fps;
    t.frameCount = int(result.frames.size());
    t.vertexCount = int(model.vertexCount());
    t.weights = Eigen::MatrixXf(t.frameCount, 0);
    for (const auto& pose : input.capture.statics) t.staticNames.push_back(pose.name);
    t.staticWeights = Eigen::MatrixXf(Eigen::Index(t.staticNames.size()), 0);
    std::vector<float> positions, staticPositions;
    auto append = [&](const capture::PoseState& st, bool world, std::vector<float>& out) {
      std::vector<Vec3d> all(model.vertexCount());
      for (std::size_t v = 0; v < all.size(); ++v) all[v] = model.neutral.positions[v].cast<double>();
      for (std::size_t i = 0; i < st.x.size(); ++i) all[input.mesh.modelVertex[i]] = st.x[i];
      for (const Vec3d& x : all) {
        const Vec3d y = world ? Vec3d(st.R * x + st.t) : x;
        out.insert(out.end(), {float(y.x()), float(y.y()), float(y.z())});
      }
    };
    for (const capture::PoseState& st : result.frames) {
      append(st, true, positions);
      Affine3f T = Affine3f::Identity();
      T.linear() = st.R.cast<float>();
      T.translation() = st.t.cast<float>();
      t.head.push_back(T);
    }
    for (const capture::PoseState& st : result.statics) append(st, false, staticPositions);
    fs::create_directories(t.folder);
    IRA_TRY(capture::saveGroundTruth(t, positions, staticPositions));
    IRA_TRY(mesh::writeObj(t.folder / "neutral.obj", model.neutral));
  }
  if (!o.noGltf) {
    // One morph target per frame (head-space offsets from the artist mesh), keyed one-hot, and the
    // rigid transforms as the node's animation.
    face::MorphAnimation anim;
    anim.base = &input.mesh.topology;
    anim.fps = input.capture.fps;
    const std::size_t F = result.frames.size();
    anim.weights = Eigen::MatrixXf::Identity(Eigen::Index(F), Eigen::Index(F));
    for (std::size_t f = 0; f < F; ++f) {
      std::vector<Vec3f> d(input.mesh.size());
      for (std::size_t i = 0; i < d.size(); ++i) d[i] = (result.frames[f].x[i] - input.mesh.artist[i]).cast<float>();
      anim.targetNames.push_back("frame_" + std::to_string(f));
      anim.targetDeltas.push_back(std::move(d));
      Affine3f T = Affine3f::Identity();
      T.linear() = result.frames[f].R.cast<float>();
      T.translation() = result.frames[f].t.cast<float>();
      anim.nodeTransforms.push_back(T);
    }
    face::MorphGltfOptions go;
    go.dropUnusedTargets = false;
    go.prettyPrint = false;
    IRA_TRY(face::writeMorphAnimationGltf(o.out / "performance.glb", anim, go));
  }
  const double writeSeconds = writeTimer.seconds();

  nlohmann::json report;
  report["graph"] = fs::absolute(o.graph).string();
  report["method"] = capture::solveMethodName(*method);  // "gauss-newton" (PCG) or "trws" (Lazy DDMS-TRWS)
  report["views"] = input.viewIndices;
  report["frames"] = input.graph.frameCount;
  report["vertices"] = input.mesh.size();
  report["keyframes"] = result.keyframes;
  report["static_edges"] = input.statics.size();
  report["params"] = {{"lambda", tp.solve.lambda}, {"zeta", tp.solve.zeta}, {"gamma", tp.solve.gamma},
                      {"outer_iterations", tp.solve.outerIterations}, {"tween_outer_iterations", tp.tweenOuterIterations},
                      {"neutral_only", o.neutralOnly}, {"keyframes", tp.keyframes},
                      {"relit_statics", relitUsed}, {"static_flow", relitUsed ? o.staticFlow : "graph"},
                      {"static_flows", relitUsed ? o.staticFlows : "graph"},
                      {"background", o.background}};
  report["timings_s"] = {{"graph", o.graphSeconds}, {"flow", o.flowSeconds}, {"read", loadSeconds},
                         {"key", result.keySeconds}, {"tween", result.tweenSeconds}, {"write", writeSeconds}};
  nlohmann::json its = nlohmann::json::array();
  for (const auto& it : result.keyStats.iterations) {
    its.push_back({{"energy", it.energy.total()}, {"corr", it.energy.corr}, {"shape", it.energy.shape},
                   {"wrap", it.energy.wrap}, {"ground", it.energy.ground}, {"cg_iterations", it.cgIterations},
                   {"inner_iterations", it.cgIterations},  // CG iterations (gauss-newton) or TRW-S sweeps (trws)
                   {"seconds", it.seconds}});
  }
  report["key_iterations"] = its;
  report["key_final_energy"] = result.keyStats.finalEnergy.total();
  std::ostringstream md;
  md << "# Performance solve\n\n`" << o.graph.string() << "`: " << input.graph.frameCount << " frames, "
     << input.cameras.size() << " views, " << input.mesh.size() << " vertices, " << result.keyframes.size()
     << " keyframes, " << input.statics.size() << " static-dynamic edges; minimiser: "
     << (*method == capture::SolveMethod::kTrws ? "Lazy DDMS-TRWS (trws)" : "Gauss-Newton + PCG (gauss-newton)") << ".\n\n"
     << "| Sequence | Frames | Graph* | Flow* | Key | Tween* |\n|---|---:|---:|---:|---:|---:|\n"
     << "| " << o.graph.filename().string() << " | " << input.graph.frameCount << " | " << hours(o.graphSeconds) << " | "
     << hours(o.flowSeconds) << " | " << hours(result.keySeconds) << " | " << hours(result.tweenSeconds) << " |\n\n"
     << "(* parallelisable over machines, as in the paper's Fig. 17; graph and flow are the `ira capture graph` "
        "stages, given by --graph-seconds / --flow-seconds.)\n";
  if (!input.capture.groundTruth.empty()) {
    auto truth = capture::loadGroundTruth(input.capture.groundTruth);
    if (truth) {
      const double fps = input.capture.fps;
      IRA_TRY_ASSIGN(const capture::TrackingError e, capture::frameErrors(input, *truth, result.frames));
      IRA_TRY_ASSIGN(const capture::TrackingError es, capture::staticErrors(input, *truth, result.statics));
      std::vector<capture::PoseState> rest(result.frames.size(), capture::artistPose(input));
      IRA_TRY_ASSIGN(const capture::TrackingError er, capture::frameErrors(input, *truth, rest));
      report["error"] = errorJson(e, fps);
      report["static_error"] = errorJson(es, fps);
      report["rest_pose_error"] = errorJson(er, fps);
      md << "\n| vertex error (mm, face region) | mean | p95 | rigidly aligned mean | slope (mm/s) |\n|---|---:|---:|---:|---:|\n";
      auto row = [&](const char* name, const capture::TrackingError& x) {
        char b[200];
        std::snprintf(b, sizeof(b), "| %s | %.3f | %.3f | %.3f | %+.4f |\n", name, x.meanMm, x.p95Mm, x.alignedMeanMm,
                      x.slopeMmPerSecond(fps));
        md << b;
        std::printf("%-22s mean %.3f mm  p95 %.3f mm  aligned %.3f mm  slope %+.4f mm/s\n", name, x.meanMm, x.p95Mm,
                    x.alignedMeanMm, x.slopeMmPerSecond(fps));
      };
      row("tracked frames", e);
      row("static poses", es);
      row("rest pose (artist mesh)", er);
      if (o.baseline) {
        Progress chainProgress("chained baseline", std::size_t(std::max(0, input.graph.frameCount - 1)), "frames");
        const auto chained = capture::chainTemporalFlows(input, result.frames[0], tp.solve,
                                                         [&](std::size_t, std::size_t) { chainProgress.advance(); });
        chainProgress.finish();
        IRA_TRY_ASSIGN(const capture::TrackingError ec, capture::frameErrors(input, *truth, chained));
        report["chained_baseline_error"] = errorJson(ec, fps);
        row("chained temporal flows", ec);
      }
    } else {
      logWarn("ground truth not read: {}", truth.error().message());
    }
  }
  IRA_TRY(writeTextAtomic(o.out / "report.json", report.dump(1) + "\n"));
  IRA_TRY(writeTextAtomic(o.out / "report.md", md.str()));
  std::printf("wrote %s (frames/, statics/, tracked/, transforms.json, %sreport.json, report.md)\n", o.out.string().c_str(),
              o.noGltf ? "" : "performance.glb, ");
  return {};
}

}  // namespace

void addCaptureSolveCommand(CLI::App& capture) {
  static SolveOptions s;
  CLI::App* cmd = capture.add_subcommand("solve", "Track the artist mesh through a capture's flow graph (resumable)");
  cmd->add_option("graph", s.graph, "Flow-graph folder of `ira capture graph --full`")->required();
  cmd->add_option("--out", s.out, "Output folder")->required();
  cmd->add_option("--views", s.views, "Capture views to use, e.g. 2,3 (default all)");
  cmd->add_flag("--no-shape", s.noShape, "Ablation: lambda = 0 (no differential shape term)");
  cmd->add_flag("--no-wrap", s.noWrap, "Ablation: zeta = 0 (no shrink-wrap to the scans)");
  cmd->add_flag("--neutral-only", s.neutralOnly, "Ablation: only the neutral's static edges");
  cmd->add_flag("--no-keyframes", s.noKeyframes, "Solve every frame and static pose at once");
  cmd->add_option("--outer", s.outer, "Outer (DDMS) iterations of the key solve")->capture_default_str();
  cmd->add_option("--tween-outer", s.tweenOuter, "Outer iterations of the in-between solves")->capture_default_str();
  cmd->add_flag("--baseline", s.baseline, "Also run the chained-temporal-flow baseline (needs ground truth)");
  cmd->add_flag("--no-gltf", s.noGltf, "Skip performance.glb");
  cmd->add_option("--data", s.data, "Shared data folder (uses ict-facekit/)");
  cmd->add_option("--ict", s.ict, "The ict-facekit folder");
  cmd->add_option("--graph-seconds", s.graphSeconds, "Graph stage time for the report (from ira capture graph)");
  cmd->add_option("--flow-seconds", s.flowSeconds, "Full-resolution flow time for the report");
  cmd->add_option("--method", s.method, "Minimiser: gn (Gauss-Newton + PCG) or trws (Lazy DDMS-TRWS)")->capture_default_str();
  cmd->add_flag("--no-relit", s.noRelit, "Ignore the capture's static_relit/ (static edges from the statics at rest)");
  cmd->add_option("--static-flow", s.staticFlow,
                  "Flow method of the relit static-to-frame flows: " + flow::flowMethodNames())->capture_default_str();
  cmd->add_option("--static-flows", s.staticFlows,
                  "Relit static flows: forward (inverted for E_corr^qp), checked (+ forward-backward consistency "
                  "on the confidence), both (checked, and the backward flow as f_qp)")
      ->capture_default_str();
  cmd->add_flag("--head-region-static-flows", s.headRegionStaticFlows,
                "Compute the relit static flows over each view's head region only (faster, same accuracy with DIS)");
  cmd->add_option("--static-flow-consistency", s.staticFlowConsistency,
                  "Forward-backward thresholds of checked/both static flows, RELATIVE,ABSOLUTE: consistent when "
                  "|w + w'|^2 < RELATIVE (|w|^2 + |w'|^2) + ABSOLUTE px^2 (default 0.01,0.5, Sundaram et al.)");
  cmd->add_option("--background", s.background,
                  "Background segmentation of the flows: auto (uncontrolled captures), on, off")->capture_default_str();
  cmd->callback([] {
    Status st = runSolve(s);
    exitCode() = st ? 0 : reportError("capture solve", st.error());
  });
}

}  // namespace ira::cli
