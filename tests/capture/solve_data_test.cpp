// The coupled tracking solve on a short synthetic capture it builds (speech_8s.csv frames 90-99,
// 6 views at 320 x 180, CPU renderer, 3 static poses; graph with full-resolution flows): the
// tracked face is much closer to the truth than the rest pose in every frame, its error grows far
// slower than the rest pose's while the head turns, the energy falls, the in-between spans run,
// a second run resumes from the per-pose files; monocular input runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../face/ict_kit.h"
#include "ira/capture/edge_flows.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/solve_evaluation.h"
#include "ira/capture/solve_tracking.h"
#include "ira/capture/static_poses.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/timer.h"
#include "ira/face/performance_csv.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

// outputDir("capture") / "<what>_<test>": ctest runs this binary's tests as parallel processes,
// so each keeps its own capture and state folders.
fs::path perTestDir(const std::string& what) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ira::test::outputDir("capture") / (what + "_" + (info ? std::string(info->name()) : "none"));
}

struct ShortCapture {
  fs::path graphDir;
  GroundTruth truth;
};

const ShortCapture& shortCapture() {
  static const ShortCapture data = [] {
    ShortCapture d;
    auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
    if (!perf) throw std::runtime_error(perf.error().message());
    SyntheticCaptureParams params;
    params.views = 6;
    params.width = 320;
    params.height = 180;
    params.firstFrame = 90;  // mid-sentence, head turned: the rest pose is several mm off
    params.frameCount = 10;
    params.renderer = CaptureRenderer::kCpu;
    params.noiseSigma = 0.004f;
    for (const StaticPose& pose : defaultStaticPoses()) {
      if (pose.name == "neutral" || pose.name == "eyes_closed" || pose.name == "jaw_open") params.statics.push_back(pose);
    }
    const fs::path dir = perTestDir("solve_capture");
    fs::remove_all(dir);
    const Timer timer;
    auto made = makeSyntheticCapture(nullptr, face::ictKit(), *perf, dir, params);
    if (!made) throw std::runtime_error(made.error().message());
    GraphBuildParams graphParams;
    d.graphDir = dir / "graph";
    graphParams.cacheDir = d.graphDir / "flows";
    auto graph = buildFlowGraph(made->capture, graphParams);
    if (!graph) throw std::runtime_error(graph.error().message());
    if (auto st = saveFlowGraph(d.graphDir / "graph.json", *graph); !st) throw std::runtime_error(st.error().message());
    auto flows = computeEdgeFlows(made->capture, *graph, d.graphDir / "flows" / "full");
    if (!flows) throw std::runtime_error(flows.error().message());
    auto truth = loadGroundTruth(made->capture.groundTruth);
    if (!truth) throw std::runtime_error(truth.error().message());
    d.truth = std::move(*truth);
    std::printf("solve capture: 10 frames, %zu static edges, %zu full flows, %.1f s\n", graph->staticEdges.size(),
                flows->flowsComputed, timer.seconds());
    return d;
  }();
  return data;
}

TEST(SolveSpeech, TracksTheFaceWithoutDrift) {
  const ShortCapture& d = shortCapture();
  auto input = loadSolveInput(d.graphDir, face::ictKit());
  ASSERT_TRUE(input) << input.error().message();
  TrackingParams params;
  params.solve.outerIterations = 3;
  params.tweenOuterIterations = 2;
  params.stateDir = perTestDir("solve_state");
  fs::remove_all(params.stateDir);
  const Timer timer;
  auto result = trackPerformance(*input, params);
  ASSERT_TRUE(result) << result.error().message();
  const double solveSeconds = timer.seconds();
  auto tracked = frameErrors(*input, d.truth, result->frames);
  ASSERT_TRUE(tracked) << tracked.error().message();
  std::vector<PoseState> rest(result->frames.size(), artistPose(*input));
  auto restError = frameErrors(*input, d.truth, rest);
  ASSERT_TRUE(restError);
  auto statics = staticErrors(*input, d.truth, result->statics);
  ASSERT_TRUE(statics);
  std::printf("tracked mean %.3f mm p95 %.3f mm (rest pose %.3f / %.3f), slope %+.4f mm/frame (rest pose %+.4f), "
              "statics %.3f mm, %zu keyframes, key %.1f s, tween %.1f s\n",
              tracked->meanMm, tracked->p95Mm, restError->meanMm, restError->p95Mm, tracked->slopeMmPerFrame,
              restError->slopeMmPerFrame,
              statics->meanMm, result->keyframes.size(), result->keySeconds, result->tweenSeconds);
  EXPECT_LT(tracked->meanMm, 0.5 * restError->meanMm);
  EXPECT_LT(tracked->p95Mm, restError->p95Mm);
  EXPECT_LT(statics->perFrameMm[0], 0.5);  // the grounded neutral stays on the artist mesh
  // The error follows the motion far less than not tracking does: its slope over the clip is under
  // a third of the rest pose's (the head turns during these frames), and every frame is tracked.
  EXPECT_LT(tracked->slopeMmPerFrame, std::abs(restError->slopeMmPerFrame) / 3.0);
  for (std::size_t f = 0; f < tracked->perFrameMm.size(); ++f) {
    EXPECT_LT(tracked->perFrameMm[f], 0.5 * restError->perFrameMm[f] + 0.2) << "frame " << f;
  }
  // The energy (1) decreases from the artist-mesh start to the result.
  ASSERT_FALSE(result->keyStats.iterations.empty());
  EXPECT_LT(result->keyStats.finalEnergy.total(), result->keyStats.iterations.front().energy.total());
  EXPECT_GT(result->tweenSpansSolved, 0);

  // Resumable: a second run reads every pose back (no solve) and gives the same result.
  auto again = trackPerformance(*input, params);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->keyFromCache);
  EXPECT_EQ(again->tweenSpansSolved, 0);
  EXPECT_EQ(again->frames.back().x, result->frames.back().x);
  (void)solveSeconds;
}

TEST(SolveSpeech, MonocularRunsAndStaysBelowTheRestPose) {
  const ShortCapture& d = shortCapture();
  SolveLoadOptions lo;
  lo.views = {3};
  auto input = loadSolveInput(d.graphDir, face::ictKit(), lo);
  ASSERT_TRUE(input) << input.error().message();
  TrackingParams params;
  params.solve.outerIterations = 2;
  params.tweenOuterIterations = 1;
  auto result = trackPerformance(*input, params);
  ASSERT_TRUE(result);
  auto tracked = frameErrors(*input, d.truth, result->frames);
  std::vector<PoseState> rest(result->frames.size(), artistPose(*input));
  auto restError = frameErrors(*input, d.truth, rest);
  ASSERT_TRUE(tracked && restError);
  std::printf("monocular: tracked mean %.3f mm (rest pose %.3f)\n", tracked->meanMm, restError->meanMm);
  EXPECT_LT(tracked->meanMm, restError->meanMm);
}

}  // namespace
}  // namespace ira::capture
