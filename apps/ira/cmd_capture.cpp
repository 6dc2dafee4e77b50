// `ira synth capture`: a synthetic multi-view capture with ground truth (ira::capture);
// `ira capture graph`: the performance flow graph of a capture folder (docs/capture.md).

#include <cstdio>

#include "commands.h"
#include "data_locator.h"
#include "ira/capture/edge_flows.h"
#include "ira/capture/facs_static_poses.h"  // [FACS]
#include "ira/capture/flow_graph.h"
#include "ira/capture/graph_evaluation.h"
#include "ira/capture/graph_plot.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/performance_csv.h"
#include "ira/face/synthetic_subject.h"
#include "ira/flow/flow_method.h"
#include "ira/image/image_io.h"
#include "ira/render/vk/vulkan_context.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct SynthCaptureOptions {
  fs::path performance;
  std::optional<fs::path> data;
  std::optional<fs::path> ict;
  bool builtIn = false;
  int views = 6;
  std::string size = "640x360";
  std::string frames;  // "A:B", end exclusive; empty = all
  std::string lighting = "even";
  std::string renderer = "vulkan";
  float noise = 0.0f;
  float syncJitter = 0.0f;
  bool png = false;
  int skinMapSize = 512;
  bool noTruthPositions = false;
  std::uint32_t seed = 1;
  std::string statics = "default";  // [FACS] default | facs
  fs::path out;
};

struct GraphOptions {
  fs::path capture;
  fs::path out;
  int view = -1;
  float scale = 0.25f;
  std::string method = "dis-medium";
  bool full = false;
  std::string fullMethod = "dis-variational";
  int maxViews = 0;
  float hatSlope = 0.04f;
  float stopFraction = 0.2f;
  std::string voteFloor = "median";
  float confidencePower = 1.0f;
};

Expected<std::pair<int, int>> parsePair(const std::string& text, char separator, const char* field) {
  const auto at = text.find(separator);
  try {
    if (at == std::string::npos) throw std::invalid_argument(text);
    std::size_t used = 0;
    const int a = std::stoi(text.substr(0, at), &used);
    const int b = std::stoi(text.substr(at + 1));
    return std::pair{a, b};
  } catch (const std::exception&) {
    return Error::invalidInput(std::string("expected A") + separator + "B, got '" + text + "'").atField(field);
  }
}

Status runSynthCapture(const SynthCaptureOptions& o) {
  IRA_TRY_ASSIGN(const face::Performance performance, face::readPerformanceCsv(o.performance));
  capture::SyntheticCaptureParams params;
  params.views = o.views;
  IRA_TRY_ASSIGN(const auto size, parsePair(o.size, 'x', "--size"));
  params.width = size.first;
  params.height = size.second;
  if (!o.frames.empty()) {
    IRA_TRY_ASSIGN(const auto range, parsePair(o.frames, ':', "--frames"));
    params.firstFrame = range.first;
    params.frameCount = range.second - range.first;
    if (params.frameCount <= 0) return Error::invalidInput("empty frame range '" + o.frames + "'").atField("--frames");
  }
  if (o.lighting == "even") {
    params.lighting = capture::CaptureLighting::kEven;
  } else if (o.lighting == "uncontrolled") {
    params.lighting = capture::CaptureLighting::kUncontrolled;
  } else {
    return Error::invalidInput("expected 'even' or 'uncontrolled', got '" + o.lighting + "'").atField("--lighting");
  }
  if (o.renderer == "vulkan") {
    params.renderer = capture::CaptureRenderer::kVulkan;
  } else if (o.renderer == "cpu") {
    params.renderer = capture::CaptureRenderer::kCpu;
  } else {
    return Error::invalidInput("expected 'vulkan' or 'cpu', got '" + o.renderer + "'").atField("--renderer");
  }
  params.noiseSigma = o.noise;
  params.syncJitterFrames = o.syncJitter;
  params.video = !o.png;
  params.skinMapSize = o.skinMapSize;
  params.writeTruthPositions = !o.noTruthPositions;
  params.seed = o.seed;
  if (o.statics == "facs") params.statics = capture::facsStaticPoses();  // [FACS]

  face::FaceModel model;
  fs::path ictFolder;
  if (o.ict) {
    ictFolder = *o.ict;
  } else if (!o.builtIn) {
    const DataLocation location = locateData(o.data);
    std::error_code ec;
    if (!location.root.empty() && fs::exists(location.root / "ict-facekit" / "FaceXModel", ec)) {
      ictFolder = location.root / "ict-facekit";
    }
  }
  if (!ictFolder.empty()) {
    face::IctLoadOptions load;
    load.identities = false;
    load.showProgress = true;
    IRA_TRY_ASSIGN(model, face::loadIctFaceKit(ictFolder, load));
  } else {
    logWarn("ira synth capture: no ICT-FaceKit found, using the built-in procedural head");
    if (o.statics == "facs") {
      return Error::invalidInput("--statics facs needs ICT-FaceKit expression shapes; the built-in head has only "
                                 "neutral, eyes_closed, jaw_open and smile (pass --ict DIR or --data DIR)")
          .atField("--statics");
    }
    model = face::makeSyntheticSubject();
    params.statics = {};  // the defaults need ICT shapes; keep those the built-in head has
    for (capture::StaticPose pose : {capture::StaticPose{"neutral", {}, 5, {}, {}},
                                     capture::StaticPose{"eyes_closed", {{"eyeBlink_L", 1}, {"eyeBlink_R", 1}}, 1,
                                                         {"eye_L", "eye_R"}, {}},
                                     capture::StaticPose{"jaw_open", {{"jawOpen", 0.7f}}, 5, {"mouth", "chin"}, {}},
                                     capture::StaticPose{"smile", {{"mouthSmile_L", 0.8f}, {"mouthSmile_R", 0.8f}}, 5,
                                                         {"mouth", "cheek_L", "cheek_R"}, {}}}) {
      params.statics.push_back(pose);
    }
  }
  std::unique_ptr<render::VulkanContext> ctx;
  if (params.renderer == capture::CaptureRenderer::kVulkan) {
    IRA_TRY_ASSIGN(ctx, render::VulkanContext::create());
  }
  const int frames = params.frameCount > 0 ? params.frameCount : performance.frameCount() - params.firstFrame;
  Progress progress("render", std::size_t(std::max(frames, 0)), "frames");
  IRA_TRY_ASSIGN(const capture::SyntheticCaptureResult result,
                 capture::makeSyntheticCapture(ctx.get(), model, performance, o.out, params,
                                               [&](int, int) { progress.advance(); }));
  progress.finish();
  std::printf("wrote %s: %d views x %d frames, %zu static poses, %d images in %.1f s (%.1f ms per image)\n",
              (result.capture.folder / "capture.json").string().c_str(), result.capture.viewCount(),
              result.capture.frameCount, result.capture.statics.size(), result.imagesRendered, result.renderSeconds,
              1e3 * result.renderSeconds / std::max(1, result.capture.viewCount() * result.capture.frameCount));
  return {};
}

Status runGraph(const GraphOptions& o) {
  IRA_TRY_ASSIGN(const capture::Capture cap, capture::loadCapture(o.capture));
  capture::GraphBuildParams params;
  params.view = o.view;
  params.scale = o.scale;
  const auto method = flow::parseFlowMethod(o.method);
  if (!method) return Error::invalidInput("unknown flow method '" + o.method + "' (" + flow::flowMethodNames() + ")").atField("--method");
  params.flow.backend.method = *method;
  params.voting.hatSlope = o.hatSlope;
  params.voting.stopFraction = o.stopFraction;
  if (!capture::parseVoteFloor(o.voteFloor, params.voting.floor)) {
    return Error::invalidInput("expected 'median' or 'none', got '" + o.voteFloor + "'").atField("--vote-floor");
  }
  params.confidencePower = o.confidencePower;
  params.cacheDir = o.out / "flows";
  std::unique_ptr<Progress> progress;
  params.onFlow = [&](std::size_t, std::size_t total) {
    if (!progress) return;
    (void)total;
    progress->advance();
  };
  std::size_t jobs = 0;
  for (const auto& pose : cap.statics) jobs += std::size_t((cap.frameCount + pose.frameStride - 1) / std::max(1, pose.frameStride));
  progress = std::make_unique<Progress>("graph flows", jobs, "flows");
  capture::GraphBuildStats stats;
  IRA_TRY_ASSIGN(const capture::FlowGraph graph, capture::buildFlowGraph(cap, params, &stats));
  progress->finish();
  IRA_TRY(capture::saveFlowGraph(o.out / "graph.json", graph));
  std::vector<std::vector<float>> activation;
  std::optional<capture::GroundTruth> truth;
  if (!cap.groundTruth.empty()) {
    auto loaded = capture::loadGroundTruth(cap.groundTruth);
    if (loaded) {
      truth = std::move(*loaded);
      for (const auto& pose : cap.statics) activation.push_back(capture::poseActivation(pose, *truth));
    } else {
      logWarn("ground truth not read: {}", loaded.error().message());
    }
  }
  IRA_TRY(image::saveImage(o.out / "graph.png", capture::plotFlowGraph(graph, activation)));
  std::printf("graph: %d frames, view %s at %dx%d, %zu flows computed, %zu cached, %.1f s\n", graph.frameCount,
              cap.views[std::size_t(graph.graphView)].camera.name.c_str(), graph.graphWidth, graph.graphHeight,
              stats.flowsComputed, stats.flowsCached, stats.seconds);
  std::printf("edges: %d temporal, %zu static-dynamic (threshold %.3f of initial max %.3f)\n", graph.temporalEdgeCount(),
              graph.staticEdges.size(), graph.threshold, graph.initialMaximum);
  std::vector<capture::PoseEdgeScore> scores;
  if (truth) scores = capture::scoreGraphEdges(graph, cap, *truth);
  std::printf("%-18s %6s %6s", "static pose", "edges", "key");
  if (truth) {
    std::printf(" %6s %6s %6s %6s %6s %6s %6s %6s", "prec", "rec", "recCh", "precA", "precCh", "recA", "recACh", "events");
  }
  std::printf("\n");
  for (std::size_t s = 0; s < cap.statics.size(); ++s) {
    int edges = 0, key = 0;
    for (const auto& e : graph.staticEdges) edges += e.pose == int(s);
    if (truth) key = scores[s].keyEdges;
    std::printf("%-18s %6d %6d", cap.statics[s].name.c_str(), edges, key);
    if (truth) {
      const auto& c = scores[s];
      std::printf(" %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6d", c.precision(), c.recall(), c.recallChance,
                  c.precisionAny(), c.precisionChance, c.recallAny(), c.chance, c.events);
    }
    std::printf("\n");
  }
  if (o.full) {
    capture::EdgeFlowParams edge;
    const auto full = flow::parseFlowMethod(o.fullMethod);
    if (!full) return Error::invalidInput("unknown flow method '" + o.fullMethod + "'").atField("--full-method");
    edge.flow.backend.method = *full;
    edge.maxViews = o.maxViews;
    const int views = o.maxViews > 0 ? std::min(o.maxViews, cap.viewCount()) : cap.viewCount();
    Progress fullProgress("full-resolution flows",
                          std::size_t(views) * (std::size_t(graph.temporalEdgeCount()) + graph.staticEdges.size()), "flows");
    edge.onFlow = [&](std::size_t, std::size_t) { fullProgress.advance(); };
    IRA_TRY_ASSIGN(const capture::EdgeFlowStats s, capture::computeEdgeFlows(cap, graph, o.out / "flows" / "full", edge));
    fullProgress.finish();
    std::printf("full resolution: %zu flows computed, %zu cached, %.1f s\n", s.flowsComputed, s.flowsCached, s.seconds);
  }
  std::printf("wrote %s and %s\n", (o.out / "graph.json").string().c_str(), (o.out / "graph.png").string().c_str());
  return {};
}

}  // namespace

void addCaptureSolveCommand(CLI::App& capture);  // [SOLVE] cmd_capture_solve.cpp
void addCaptureTransferCommand(CLI::App& capture);  // [CAPGRAPH] cmd_capture_transfer.cpp
void addCaptureRelightCommand(CLI::App& capture);  // [RELIT] cmd_capture_relight.cpp

void addCaptureCommand(CLI::App& app) {
  static SynthCaptureOptions s;
  static GraphOptions g;
  CLI::App* capture = app.add_subcommand("capture", "Performance capture: multi-view captures and the performance flow graph");
  capture->require_subcommand(1);
  // `ira synth capture` when the synth command exists (registered before this one), else `ira capture synth`.
  CLI::App* synthParent = capture;
  std::string synthName = "synth";
  for (CLI::App* sub : app.get_subcommands([](CLI::App* a) { return a->get_name() == "synth"; })) {
    synthParent = sub;
    synthName = "capture";
  }
  CLI::App* synth = synthParent->add_subcommand(
      synthName, "A synthetic multi-view capture of the ICT-FaceKit head driven by a performance, with ground truth");
  synth->add_option("--performance", s.performance, "ARKit-style performance CSV")->required()->check(CLI::ExistingFile);
  synth->add_option("--data", s.data, "Shared data folder (uses ict-facekit/)");
  synth->add_option("--ict", s.ict, "The ict-facekit folder");
  synth->add_flag("--built-in", s.builtIn, "Use the built-in procedural head");
  synth->add_option("--views", s.views, "Number of cameras, 15 degrees apart")->check(CLI::Range(1, 7))->capture_default_str();
  synth->add_option("--size", s.size, "Image size WxH (even)")->capture_default_str();
  synth->add_option("--frames", s.frames, "Performance frames A:B (B exclusive); default all");
  synth->add_option("--lighting", s.lighting, "even | uncontrolled (hard side light, amplified head motion)")->capture_default_str();
  synth->add_option("--renderer", s.renderer, "vulkan (ira::render) | cpu (simple CPU rasteriser, fast on lavapipe hosts)")
      ->capture_default_str();
  synth->add_option("--noise", s.noise, "Camera noise sigma in display units [0,1]")->check(CLI::NonNegativeNumber)->capture_default_str();
  synth->add_option("--sync-jitter", s.syncJitter, "Max sub-frame offset of non-primary cameras, frames (< 1)")
      ->check(CLI::Range(0.0, 0.99))->capture_default_str();
  synth->add_flag("--png", s.png, "Write PNG image sequences instead of MP4");
  synth->add_option("--skin-map-size", s.skinMapSize, "Procedural skin map size")->check(CLI::Range(64, 4096))->capture_default_str();
  synth->add_flag("--no-truth-positions", s.noTruthPositions, "Skip truth/ (per-frame vertex positions)");
  synth->add_option("--seed", s.seed, "Random seed (noise, offsets, skin)")->capture_default_str();
  synth->add_option("--statics", s.statics, "Static poses: default (7) | facs (30, facs_static_poses.h)")  // [FACS]
      ->check(CLI::IsMember({"default", "facs"}))
      ->capture_default_str();
  synth->add_option("--out", s.out, "Output capture folder")->required();
  synth->callback([] {
    Status st = runSynthCapture(s);
    exitCode() = st ? 0 : reportError("synth capture", st.error());
  });

  CLI::App* graph = capture->add_subcommand("graph", "Build the performance flow graph of a capture (resumable)");
  graph->add_option("capture", g.capture, "Capture folder (capture.json)")->required();
  graph->add_option("--out", g.out, "Output folder: graph.json, graph.png, flows/")->required();
  graph->add_option("--view", g.view, "Camera for construction (-1 = primary)")->capture_default_str();
  graph->add_option("--scale", g.scale, "Construction resolution (quarter = 0.25)")->check(CLI::Range(0.05, 1.0))->capture_default_str();
  graph->add_option("--method", g.method, "Construction flow: " + flow::flowMethodNames())->capture_default_str();
  graph->add_option("--hat-slope", g.hatSlope, "Confidence lost per temporal flow")->capture_default_str();
  graph->add_option("--stop-fraction", g.stopFraction, "Stop below this fraction of the initial maximum")->capture_default_str();
  graph->add_option("--vote-floor", g.voteFloor,
                    "median: vote on the confidence above the median over the static poses; none: on the confidence")
      ->capture_default_str();
  graph->add_option("--confidence-power", g.confidencePower, "Region curves from NCC^p (1 = the paper's NCC)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  graph->add_flag("--full", g.full, "Also compute full-resolution flows of every retained edge in every view");
  graph->add_option("--full-method", g.fullMethod, "Flow method of the full-resolution flows")->capture_default_str();
  graph->add_option("--max-views", g.maxViews, "Full-resolution flows only for the first N views (0 = all)")->capture_default_str();
  graph->callback([] {
    Status st = runGraph(g);
    exitCode() = st ? 0 : reportError("capture graph", st.error());
  });
  addCaptureSolveCommand(*capture);  // [SOLVE] `ira capture solve`
  addCaptureTransferCommand(*capture);  // [CAPGRAPH] `ira capture transfer`
  addCaptureRelightCommand(*capture);  // [RELIT] `ira capture relight`
}

}  // namespace ira::cli
