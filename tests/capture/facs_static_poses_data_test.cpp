// Edge counts with a paper-sized scan set (facs_static_poses.h): on the same frames of a synthetic
// capture of speech_8s.csv, the 30-pose FACS set gives the graph more static-dynamic edges than
// the 7-pose default set, spread over more poses, with jaw_open's key edges still at jaw openings
// (notes line 529: "around 30 poses"; line 561: "a typical 10-20 second performance flow graph
// will contain 100-200 edges between dynamic and static poses").
//
// One capture: frames 0-74 of speech_8s (a blink at ~21, jaw openings at ~40 and ~70), two views
// (the graph uses one, the primary: the same camera as the 6-view rig's primary), 320 x 180, CPU
// renderer, the 30 FACS statics. The 7-pose graph is built on the same capture with its statics
// cut to the first 7 (= defaultStaticPoses(), the same images), reading the 30-pose graph's cached
// flows of those poses.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

#include "../face/ict_kit.h"
#include "ira/capture/facs_static_poses.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/graph_evaluation.h"
#include "ira/capture/graph_plot.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/static_poses.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/timer.h"
#include "ira/face/face_regions.h"
#include "ira/face/performance_csv.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

constexpr int kFrames = 75;

struct FacsGraphs {
  Capture capture;     // 30 statics
  Capture defaultSet;  // the same capture, statics cut to the first 7
  FlowGraph facs, seven;
  GroundTruth truth;
};

// Own folder: ctest runs each test of this binary as its own process, in parallel.
fs::path captureDir() { return ira::test::scratchDir() / "facs_capture"; }

const FacsGraphs& graphs() {
  static const FacsGraphs data = [] {
    FacsGraphs d;
    auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
    if (!perf) throw std::runtime_error(perf.error().message());
    SyntheticCaptureParams params;
    params.views = 2;  // primary camera index 1 at +7.5 degrees: the same view as the 6-view rig's primary
    params.width = 320;
    params.height = 180;
    params.frameCount = kFrames;
    params.renderer = CaptureRenderer::kCpu;
    params.noiseSigma = 0.004f;
    params.statics = facsStaticPoses();
    const fs::path dir = captureDir();
    const Timer timer;
    auto made = makeSyntheticCapture(nullptr, face::ictKit(), *perf, dir, params);
    if (!made) throw std::runtime_error(made.error().message());
    std::printf("facs capture: %d images in %.1f s\n", made->imagesRendered, timer.seconds());
    d.capture = made->capture;
    d.defaultSet = d.capture;
    d.defaultSet.statics.resize(defaultStaticPoses().size());
    GraphBuildParams graphParams;
    graphParams.cacheDir = dir / "graph" / "flows";
    fs::remove_all(graphParams.cacheDir);
    GraphBuildStats stats;
    auto facs = buildFlowGraph(d.capture, graphParams, &stats);
    if (!facs) throw std::runtime_error(facs.error().message());
    std::printf("30-pose graph: %zu flows computed in %.1f s\n", stats.flowsComputed, stats.seconds);
    d.facs = std::move(*facs);
    GraphBuildStats sevenStats;
    auto seven = buildFlowGraph(d.defaultSet, graphParams, &sevenStats);
    if (!seven) throw std::runtime_error(seven.error().message());
    std::printf("7-pose graph: %zu flows computed, %zu cached, %.1f s\n", sevenStats.flowsComputed,
                sevenStats.flowsCached, sevenStats.seconds);
    d.seven = std::move(*seven);
    auto truth = loadGroundTruth(d.capture.groundTruth);
    if (!truth) throw std::runtime_error(truth.error().message());
    d.truth = std::move(*truth);
    return d;
  }();
  return data;
}

void printScores(const char* title, const std::vector<PoseEdgeScore>& scores) {
  std::printf("%s\n%-26s %5s %4s %6s %6s %6s %6s %6s\n", title, "static pose", "edges", "key", "prec", "rec", "precA",
              "precCh", "events");
  for (const PoseEdgeScore& s : scores) {
    std::printf("%-26s %5d %4d %6.2f %6.2f %6.2f %6.2f %6d\n", s.pose.c_str(), s.edges, s.keyEdges, s.precision(),
                s.recall(), s.precisionAny(), s.precisionChance, s.events);
  }
}

std::set<int> posesWithEdges(const FlowGraph& g) {
  std::set<int> poses;
  for (const StaticEdge& e : g.staticEdges) poses.insert(e.pose);
  return poses;
}

TEST(FacsStaticPosesData, EveryExpressionIsInTheIctModel) {
  const face::FaceModel& model = face::ictKit();
  for (const StaticPose& p : facsStaticPoses()) {
    for (const auto& [shape, weight] : p.weights) EXPECT_GE(model.expressionIndex(shape), 0) << p.name << ": " << shape;
  }
}

TEST(FacsStaticPosesData, ThirtyScansGiveMoreEdgesOnMorePoses) {
  const FacsGraphs& d = graphs();
  ASSERT_EQ(d.facs.poseNames.size(), 30u);
  ASSERT_EQ(d.seven.poseNames.size(), 7u);
  ASSERT_EQ(d.facs.frameCount, kFrames);
  std::vector<std::vector<float>> activation;
  for (const StaticPose& pose : d.capture.statics) activation.push_back(poseActivation(pose, d.truth));
  ASSERT_TRUE(
      image::saveImage(ira::test::outputDir("capture") / "facs_slice_graph.png", plotFlowGraph(d.facs, activation)));
  const auto facsScores = scoreGraphEdges(d.facs, d.capture, d.truth);
  const auto sevenScores = scoreGraphEdges(d.seven, d.defaultSet, d.truth);
  printScores("30 FACS poses (median floor):", facsScores);
  printScores("7 default poses (median floor), same frames:", sevenScores);
  const std::set<int> facsPoses = posesWithEdges(d.facs), sevenPoses = posesWithEdges(d.seven);
  std::printf(
      "frames 0-%d: static-dynamic edges %zu (30 poses, %zu poses with edges) vs %zu (7 poses, %zu with edges)\n",
      kFrames - 1, d.facs.staticEdges.size(), facsPoses.size(), d.seven.staticEdges.size(), sevenPoses.size());
  // The count grows with the scan set (the vote suppresses a scan's curves by its own edges only).
  EXPECT_GT(d.facs.staticEdges.size(), d.seven.staticEdges.size() * 3 / 2);
  // ... and the new edges go to the new scans: more poses have edges than the 7-pose set has poses.
  EXPECT_GT(facsPoses.size(), 7u);
  int onNewPoses = 0;
  for (const StaticEdge& e : d.facs.staticEdges) onNewPoses += e.pose >= 7 ? 1 : 0;
  EXPECT_GE(onNewPoses, int(d.seven.staticEdges.size()) / 2);
  // jaw_open's key edges stay at jaw openings with 30 scans.
  const auto idx = [&](const char* name) { return std::size_t(d.capture.staticIndex(name)); };
  EXPECT_GE(facsScores[idx("jaw_open")].keyEdges, 1);
  EXPECT_GE(facsScores[idx("jaw_open")].precision(), 0.99);
  EXPECT_GE(sevenScores[idx("jaw_open")].precision(), 0.99);
  // The blink at ~21 is visible on these frames: the 7-pose graph has its eye-region edge. With 30
  // scans the median-floor vote loses it (measured: key recall 0; docs/capture.md "Edge counts with
  // 30 scans" says why), so only the 7-pose graph is asserted here.
  const auto& closed7 = sevenScores[idx("eyes_closed")];
  const auto& closed30 = facsScores[idx("eyes_closed")];
  ASSERT_GE(closed7.events, 1);
  EXPECT_GE(closed7.recall(), 0.99);
  EXPECT_GE(closed7.precision(), 0.99);
  int mouthEdgesOfNeutralMouthScans = 0;  // scans that leave the mouth as neutral
  for (const StaticEdge& e : d.facs.staticEdges) {
    const std::string& name = d.capture.statics[std::size_t(e.pose)].name;
    const bool neutralMouth = name == "neutral" || name == "eyes_closed" || name == "brow_raise" || name == "squint";
    mouthEdgesOfNeutralMouthScans += neutralMouth && e.region == face::kRegionMouth ? 1 : 0;
  }
  std::printf(
      "eyes_closed key edges / key recall of the blink: 7 poses %d / %.2f, 30 poses %d / %.2f; mouth edges of "
      "the neutral-mouth scans (neutral, eyes_closed, brow_raise, squint): %d of %zu\n",
      closed7.keyEdges, closed7.recall(), closed30.keyEdges, closed30.recall(), mouthEdgesOfNeutralMouthScans,
      d.facs.staticEdges.size());
}

}  // namespace
}  // namespace ira::capture
