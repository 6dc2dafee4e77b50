// Stage benchmark of the performance flow graph (docs/capture.md):
//  1. per-edge flow cost at 1280 x 720: quarter-resolution construction flow + NCC (DIS medium)
//     and full-resolution edge flow + NCC (DIS variational), mean over static-dynamic pairs;
//  2. the whole graph stage for speech_8s.csv with 6 views: synthetic capture (CPU renderer),
//     buildFlowGraph (quarter resolution, one view) and optionally (--full) the full-resolution
//     flows of every retained edge in every view.
// Options: --data DIR (default IRA_DATA or the configured data folder), --size WxH for stage 2
// (default 640x360), --views N (6), --full, --full-views K (full-resolution flows of the first K
// views only, 0 = all; the JSON then also extrapolates the measured per-view time to all views),
// --skip-edge (no stage 1), --out FILE.json, --work DIR (scratch, default /tmp/ira_capture_bench).
// Prints what it measured and writes JSON.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/capture_frames.h"
#include "ira/capture/edge_flows.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/performance_csv.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"
#include "ira/image/resize.h"

namespace fs = std::filesystem;
using namespace ira;

namespace {

int fail(const Error& e) {
  std::fprintf(stderr, "ira_bench_capture_graph: %s\n", e.message().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("IRA_DATA") ? fs::path(std::getenv("IRA_DATA")) : fs::path(IRA_BENCH_DATA_DIR);
  fs::path out = "capture_bench.json", work = "/tmp/ira_capture_bench";
  int width = 640, height = 360, views = 6;
  bool full = false, skipEdge = false;
  int fullViews = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--data") data = next();
    else if (a == "--out") out = next();
    else if (a == "--work") work = next();
    else if (a == "--views") views = std::atoi(next().c_str());
    else if (a == "--full") full = true;
    else if (a == "--full-views") fullViews = std::atoi(next().c_str());
    else if (a == "--skip-edge") skipEdge = true;
    else if (a == "--size") {
      const std::string s = next();
      if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2) return std::fprintf(stderr, "bad --size\n"), 2;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  face::IctLoadOptions load;
  load.identities = false;
  auto kit = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!kit) return fail(kit.error());
  auto perf = face::readPerformanceCsv(data / "performances/speech_8s.csv");
  if (!perf) return fail(perf.error());
  nlohmann::json report;
  report["workers"] = workerCount();

  // 1. Per-edge flow cost at 1280 x 720 (one view, 16 frames, the default static poses).
  if (!skipEdge) {
    capture::SyntheticCaptureParams p;
    p.views = 1;
    p.width = 1280;
    p.height = 720;
    p.frameCount = 16;
    p.renderer = capture::CaptureRenderer::kCpu;
    p.writeTruthPositions = false;
    auto made = capture::makeSyntheticCapture(nullptr, *kit, *perf, work / "hd", p);
    if (!made) return fail(made.error());
    const capture::Capture& c = made->capture;
    auto frames = capture::CaptureFrames::open(c, 0);
    if (!frames) return fail(frames.error());
    flow::ComputeFlowParams quarter;
    quarter.backend.method = flow::FlowMethod::kDisMedium;
    flow::ComputeFlowParams fullParams;  // DIS variational (default)
    double quarterSeconds = 0, fullSeconds = 0;
    int pairs = 0;
    for (int s = 1; s < int(c.statics.size()); ++s) {
      auto st = capture::loadStaticImage(c, s, 0);
      auto dyn = frames->frame(3 * s % c.frameCount);
      if (!st || !dyn) return fail(st ? dyn.error() : st.error());
      const image::Image qs = image::resize(*st, 320, 180), qd = image::resize(*dyn, 320, 180);
      Timer t;
      auto fq = flow::computeFlow(qs, qd, quarter);
      if (!fq) return fail(fq.error());
      (void)flow::nccConfidence(qs, qd, *fq);
      quarterSeconds += t.seconds();
      t.restart();
      auto ff = flow::computeFlow(*st, *dyn, fullParams);
      if (!ff) return fail(ff.error());
      (void)flow::nccConfidence(*st, *dyn, *ff);
      fullSeconds += t.seconds();
      ++pairs;
    }
    report["edge_flow_1280x720"] = {{"pairs", pairs},
                                    {"quarter_dis_medium_plus_ncc_s", quarterSeconds / pairs},
                                    {"full_dis_variational_plus_ncc_s", fullSeconds / pairs}};
    std::printf("per edge at 1280x720 (%d static-dynamic pairs, %d workers): quarter (320x180, DIS medium + NCC) "
                "%.3f s, full (DIS variational + NCC) %.3f s\n",
                pairs, workerCount(), quarterSeconds / pairs, fullSeconds / pairs);
  }

  // 2. The whole stage for speech_8s.csv.
  {
    capture::SyntheticCaptureParams p;
    p.views = views;
    p.width = width;
    p.height = height;
    p.renderer = capture::CaptureRenderer::kCpu;
    p.writeTruthPositions = false;
    Timer t;
    auto made = capture::makeSyntheticCapture(nullptr, *kit, *perf, work / "speech", p);
    if (!made) return fail(made.error());
    const double renderSeconds = t.seconds();
    capture::GraphBuildParams g;
    g.cacheDir = work / "speech_graph" / "flows";
    fs::remove_all(g.cacheDir);
    capture::GraphBuildStats stats;
    auto graph = capture::buildFlowGraph(made->capture, g, &stats);
    if (!graph) return fail(graph.error());
    capture::VotingParams literalVote = g.voting;
    literalVote.floor = capture::VoteFloor::kNone;
    const std::size_t literalEdges = capture::voteStaticEdges(graph->curves, literalVote).edges.size();
    nlohmann::json stage = {{"performance", "speech_8s.csv"},
                            {"frames", made->capture.frameCount},
                            {"views", views},
                            {"size", {width, height}},
                            {"render_s", renderSeconds},
                            {"graph_flows", stats.flowsComputed},
                            {"graph_s", stats.seconds},
                            {"static_edges", graph->staticEdges.size()},
                            {"vote_floor", capture::voteFloorName(graph->voting.floor)},
                            {"static_edges_literal_vote", literalEdges},
                            {"temporal_edges", graph->temporalEdgeCount()}};
    std::printf("speech_8s: %d views %dx%d, render %.1f s; graph: %zu quarter flows in %.1f s -> %zu static edges "
                "(%s floor; the literal vote on the same curves: %zu)\n",
                views, width, height, renderSeconds, stats.flowsComputed, stats.seconds, graph->staticEdges.size(),
                capture::voteFloorName(graph->voting.floor), literalEdges);
    if (full) {
      capture::EdgeFlowParams e;
      e.maxViews = fullViews;
      fs::remove_all(work / "speech_graph" / "flows" / "full");
      auto s = capture::computeEdgeFlows(made->capture, *graph, work / "speech_graph" / "flows" / "full", e);
      if (!s) return fail(s.error());
      const int measuredViews = fullViews > 0 ? std::min(fullViews, views) : views;
      const double perView = s->seconds / measuredViews;
      stage["full_views_measured"] = measuredViews;
      stage["full_flows"] = s->flowsComputed;
      stage["full_s"] = s->seconds;
      stage["full_s_per_flow"] = s->seconds / double(std::max<std::size_t>(1, s->flowsComputed));
      stage["full_all_views_s_extrapolated"] = perView * views;
      stage["stage_total_s"] = renderSeconds + stats.seconds + perView * views;
      std::printf("full resolution: %zu flows (%d of %d views) in %.1f s (%.3f s per flow); all %d views: %.0f s "
                  "(extrapolated %s); whole stage (render + graph + full) %.0f s\n",
                  s->flowsComputed, measuredViews, views, s->seconds,
                  s->seconds / double(std::max<std::size_t>(1, s->flowsComputed)), views, perView * views,
                  measuredViews == views ? "no, measured" : "linearly per view", renderSeconds + stats.seconds + perView * views);
    }
    report["graph_stage"] = stage;
  }
  std::ofstream(out) << report.dump(2) << "\n";
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}
