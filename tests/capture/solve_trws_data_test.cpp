// Lazy DDMS-TRWS against Gauss-Newton on a short synthetic capture (speech_8s.csv frames 90-95,
// 6 views at 320 x 180, CPU renderer, static poses neutral and jaw_open, graph with full-resolution
// flows; the setup of solve_data_test.cpp, shorter): every frame and static pose in one solve
// (no keyframes), 6 outer iterations, both minimisers selected by SolveParams::method. Prints the
// energy per outer iteration, the vertex error (mean / p95 mm) and the time of both, and of TRW-S
// with the force-preserving warm start across outer iterations (solve_trws.h).
// DISABLED_ by default: it takes ~8 min on 2 cores (TRW-S runs to its 400-sweep cap in every outer
// iteration), past the module's data-test budget. Run it with
//   ira_capture_data_tests --gtest_filter='*SolveTrwsSpeech*' --gtest_also_run_disabled_tests
#include <gtest/gtest.h>

#include <cstdio>

#include "../face/ict_kit.h"
#include "ira/capture/edge_flows.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/solve_tracking.h"
#include "ira/capture/solve_trws.h"
#include "ira/capture/static_poses.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/timer.h"
#include "ira/face/performance_csv.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

struct MethodRun {
  TrackingResult result;
  TrackingError frames, statics;
  double seconds = 0;
};

TEST(SolveTrwsSpeech, DISABLED_LazyTrwsAgainstGaussNewton) {
  auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
  ASSERT_TRUE(perf) << perf.error().message();
  SyntheticCaptureParams params;
  params.views = 6;
  params.width = 320;
  params.height = 180;
  params.firstFrame = 90;
  params.frameCount = 6;
  params.renderer = CaptureRenderer::kCpu;
  params.noiseSigma = 0.004f;
  for (const StaticPose& pose : defaultStaticPoses()) {
    if (pose.name == "neutral" || pose.name == "jaw_open") params.statics.push_back(pose);
  }
  const fs::path dir = ira::test::outputDir("capture") / "solve_trws_capture";
  fs::remove_all(dir);
  auto made = makeSyntheticCapture(nullptr, face::ictKit(), *perf, dir, params);
  ASSERT_TRUE(made) << made.error().message();
  GraphBuildParams graphParams;
  const fs::path graphDir = dir / "graph";
  graphParams.cacheDir = graphDir / "flows";
  auto graph = buildFlowGraph(made->capture, graphParams);
  ASSERT_TRUE(graph) << graph.error().message();
  ASSERT_TRUE(saveFlowGraph(graphDir / "graph.json", *graph));
  ASSERT_TRUE(computeEdgeFlows(made->capture, *graph, graphDir / "flows" / "full"));
  auto truth = loadGroundTruth(made->capture.groundTruth);
  ASSERT_TRUE(truth);
  auto input = loadSolveInput(graphDir, face::ictKit());
  ASSERT_TRUE(input) << input.error().message();

  auto solve = [&](SolveMethod method) {
    TrackingParams tp;
    tp.keyframes = false;
    tp.solve.method = method;
    const Timer timer;
    auto r = trackPerformance(*input, tp);
    EXPECT_TRUE(r) << r.error().message();
    MethodRun run;
    run.seconds = timer.seconds();
    run.result = std::move(*r);
    run.frames = *frameErrors(*input, *truth, run.result.frames);
    run.statics = *staticErrors(*input, *truth, run.result.statics);
    return run;
  };
  const MethodRun gn = solve(SolveMethod::kGaussNewton);
  const MethodRun tr = solve(SolveMethod::kTrws);
  // The same all-frames problem solved by minimizeEnergyTrws directly with the force-preserving
  // warm start (TrwsParams::forceWarmStartSweeps), which trackPerformance does not expose.
  MethodRun fwRun;
  const MethodRun& fw = fwRun;
  std::vector<TrwsIterationStats> fwDetail;
  {
    const int frames = input->graph.frameCount, S = int(input->capture.statics.size());
    SolveGraph g;
    for (int s = 0; s < S; ++s) g.poses.push_back({true, s});
    for (int f = 0; f < frames; ++f) g.poses.push_back({false, f});
    g.fixed.assign(g.poses.size(), false);
    g.ground = 0;
    for (const SolveEdge& e : input->statics) g.edges.push_back({e.p, S + e.q, std::make_shared<std::vector<SolveEdgeView>>(e.views)});
    for (int f = 0; f + 1 < frames; ++f) {
      g.edges.push_back({S + f, S + f + 1, std::make_shared<std::vector<SolveEdgeView>>(input->temporal[std::size_t(f)].views)});
    }
    TrwsParams warm;
    warm.forceWarmStartSweeps = 10;
    std::vector<PoseState> states(g.poses.size(), artistPose(*input));
    const Timer timer;
    fwRun.result.keyStats = minimizeEnergyTrws(*input, g, states, SolveParams{}, warm, true, &fwDetail);
    fwRun.seconds = timer.seconds();
    fwRun.result.statics.assign(states.begin(), states.begin() + S);
    fwRun.result.frames.assign(states.begin() + S, states.end());
    fwRun.frames = *frameErrors(*input, *truth, fw.result.frames);
    fwRun.statics = *staticErrors(*input, *truth, fw.result.statics);
  }
  std::vector<PoseState> rest(gn.result.frames.size(), artistPose(*input));
  const TrackingError restError = *frameErrors(*input, *truth, rest);

  std::printf("\n6 frames + 2 static poses, 6 views, %zu static edges, %zu vertices\n", input->statics.size(),
              input->mesh.size());
  std::printf("| method | E per outer iteration (at its start) | final E | frames mean / p95 mm | statics mean mm | "
              "CG its / TRW-S sweeps | time s |\n|---|---|---:|---:|---:|---|---:|\n");
  for (const MethodRun* r : {&gn, &tr, &fw}) {
    std::printf("| %s |", r == &gn ? "gauss-newton" : r == &tr ? "trws" : "trws, force warm start");
    for (const auto& it : r->result.keyStats.iterations) std::printf(" %.1f", it.energy.total());
    std::printf(" | %.1f | %.3f / %.3f | %.3f |", r->result.keyStats.finalEnergy.total(), r->frames.meanMm,
                r->frames.p95Mm, r->statics.meanMm);
    for (const auto& it : r->result.keyStats.iterations) std::printf(" %d", it.cgIterations);
    std::printf(" | %.1f |\n", r->seconds);
  }
  std::printf("| rest pose | | | %.3f / %.3f | | | |\n", restError.meanMm, restError.p95Mm);
  for (std::size_t k = 0; k < fwDetail.size(); ++k) {
    std::printf("force warm start, outer %zu: %d sweeps, %.1f %% converged%s, %d dropped messages\n", k + 1,
                fwDetail[k].sweeps, 100 * fwDetail[k].convergedFraction, fwDetail[k].capped ? " (cap)" : "",
                fwDetail[k].failedMessages);
  }

  // Both start from the same estimate and both track the face far better than the rest pose.
  EXPECT_DOUBLE_EQ(tr.result.keyStats.iterations.front().energy.total(),
                   gn.result.keyStats.iterations.front().energy.total());
  EXPECT_LT(tr.result.keyStats.finalEnergy.total(), 0.5 * tr.result.keyStats.iterations.front().energy.total());
  EXPECT_LT(tr.frames.meanMm, 0.6 * restError.meanMm);
  EXPECT_LT(gn.frames.meanMm, 0.6 * restError.meanMm);
  EXPECT_LT(fw.result.keyStats.finalEnergy.total(), 0.5 * fw.result.keyStats.iterations.front().energy.total());
  EXPECT_LT(fw.frames.meanMm, 0.6 * restError.meanMm);
  for (const TrwsIterationStats& d : fwDetail) EXPECT_EQ(d.failedMessages, 0);
}

}  // namespace
}  // namespace ira::capture

