// The performance flow graph on a synthetic capture of speech_8s.csv (ICT-FaceKit, 6 views,
// 320 x 180, 240 frames, CPU renderer): edges from the eyes-closed scan at the true blinks and
// from the jaw-open scan where jawOpen peaks (precision/recall tables with the chance level of each
// measure, graph_evaluation.h, for the default vote on the confidence above the median over the
// poses and for the notes' literal vote on the same curves), and whether the poses' curves carry
// the true activation; NCC
// confidence against the true endpoint error (Spearman) on Middlebury and on synthetic
// static-dynamic pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../face/ict_kit.h"
#include "ira/capture/capture_frames.h"
#include "ira/capture/edge_voting.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/graph_evaluation.h"
#include "ira/capture/graph_plot.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/timer.h"
#include "ira/face/performance_csv.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_field.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "rank_correlation.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

struct SpeechCapture {
  fs::path dir;  // the capture folder; its graph/flows/ holds the cached flows
  Capture capture;
  FlowGraph graph;
  GroundTruth truth;
};

// ctest runs each test of this binary as its own process, in parallel: every test renders and
// caches into its own scratch folder (removed when the test passes: 0.3 GB each). With
// IRA_CAPTURE_REUSE set, outputDir("capture") / "speech_capture_<test>" instead, kept for reuse.
fs::path speechCaptureDir() {
  if (std::getenv("IRA_CAPTURE_REUSE") == nullptr) return ira::test::scratchDir() / "speech_capture";
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ira::test::outputDir("capture") / ("speech_capture_" + (info ? std::string(info->name()) : std::string("none")));
}

const SpeechCapture& speech() {
  static const SpeechCapture data = [] {
    SpeechCapture d;
    auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
    if (!perf) throw std::runtime_error(perf.error().message());
    SyntheticCaptureParams params;
    params.views = 6;
    params.width = 320;
    params.height = 180;
    params.renderer = CaptureRenderer::kCpu;
    params.noiseSigma = 0.004f;
    params.syncJitterFrames = 0.4f;
    const fs::path dir = speechCaptureDir();
    d.dir = dir;
    const Timer timer;
    if (std::getenv("IRA_CAPTURE_REUSE") != nullptr && loadCapture(dir)) {  // developer shortcut
      d.capture = *loadCapture(dir);
    } else {
      auto made = makeSyntheticCapture(nullptr, face::ictKit(), *perf, dir, params);
      if (!made) throw std::runtime_error(made.error().message());
      std::printf("speech capture: %d images in %.1f s\n", made->imagesRendered, timer.seconds());
      d.capture = made->capture;
    }
    GraphBuildParams graphParams;
    graphParams.cacheDir = dir / "graph" / "flows";
    std::filesystem::remove_all(graphParams.cacheDir);
    GraphBuildStats stats;
    auto graph = buildFlowGraph(d.capture, graphParams, &stats);
    if (!graph) throw std::runtime_error(graph.error().message());
    std::printf("graph: %zu quarter-resolution (%dx%d) flows in %.1f s\n", stats.flowsComputed, graph->graphWidth,
                graph->graphHeight, stats.seconds);
    d.graph = std::move(*graph);
    auto truth = loadGroundTruth(d.capture.groundTruth);
    if (!truth) throw std::runtime_error(truth.error().message());
    d.truth = std::move(*truth);
    return d;
  }();
  return data;
}

// Top row: frame 90 from the six cameras; bottom row: the static poses from the primary camera.
TEST(FlowGraphSpeech, SavesAPictureOfTheCapture) {
  const SpeechCapture& d = speech();
  const int w = d.capture.views[0].camera.width / 2, h = d.capture.views[0].camera.height / 2;
  const int columns = std::max(d.capture.viewCount(), int(d.capture.statics.size()));
  image::Image montage(columns * w, 2 * h, 3, 0.0f);
  auto paste = [&](const image::Image& full, int col, int row) {
    const image::Image small = image::resize(full, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 3; ++c) montage.at(col * w + x, row * h + y, c) = small.at(x, y, c);
      }
    }
  };
  for (int v = 0; v < d.capture.viewCount(); ++v) {
    auto frames = CaptureFrames::open(d.capture, v);
    ASSERT_TRUE(frames);
    auto f = frames->frame(90);
    ASSERT_TRUE(f);
    paste(*f, v, 0);
  }
  for (std::size_t s = 0; s < d.capture.statics.size(); ++s) {
    auto img = loadStaticImage(d.capture, int(s), d.capture.primaryCamera);
    ASSERT_TRUE(img);
    paste(*img, int(s), 1);
  }
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("capture") / "speech_views.png", montage));
  // The cameras see the face from different sides: the views differ.
  double diff = 0;
  for (int y = 0; y < h; ++y) diff += std::abs(montage.at(w / 2, y, 0) - montage.at(w + w / 2, y, 0));
  EXPECT_GT(diff / h, 1e-3);
}

void printScores(const char* title, const std::vector<PoseEdgeScore>& scores) {
  std::printf("%s\n%-18s %5s %4s %6s %6s %6s %6s %6s %6s %6s %6s %6s\n", title, "static pose", "edges", "key", "prec",
              "rec", "recCh", "precA", "precCh", "recA", "recACh", "events", "peak a");
  for (const PoseEdgeScore& s : scores) {
    std::printf("%-18s %5d %4d %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6d %6.2f\n", s.pose.c_str(), s.edges, s.keyEdges,
                s.precision(), s.recall(), s.recallChance, s.precisionAny(), s.precisionChance, s.recallAny(), s.chance,
                s.events, s.peakActivation);
  }
}

// The same graph with the edges the notes' literal vote (VoteFloor::kNone) selects on the same curves.
FlowGraph literalVote(const FlowGraph& graph) {
  FlowGraph literal = graph;
  literal.voting.floor = VoteFloor::kNone;
  const VotingResult vote = voteStaticEdges(graph.curves, literal.voting);
  literal.initialMaximum = vote.initialMaximum;
  literal.threshold = vote.threshold;
  literal.staticEdges.clear();
  for (const VotedEdge& e : vote.edges) {
    StaticEdge edge{e.pose, e.frame, e.region, e.score, e.iteration, {}};
    for (int r = 0; r < face::kFaceRegionCount; ++r) edge.confidence.push_back(graph.curves.at(e.pose, r, e.frame));
    literal.staticEdges.push_back(std::move(edge));
  }
  return literal;
}

TEST(FlowGraphSpeech, EdgesAtTheTrueBlinksAndJawOpenings) {
  const SpeechCapture& d = speech();
  ASSERT_EQ(d.graph.voting.floor, VoteFloor::kMedian);  // the default
  ASSERT_TRUE(saveFlowGraph(ira::test::outputDir("capture") / "speech_graph.json", d.graph));
  std::vector<std::vector<float>> activation;
  for (const StaticPose& pose : d.capture.statics) activation.push_back(poseActivation(pose, d.truth));
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("capture") / "speech_graph.png", plotFlowGraph(d.graph, activation)));
  const FlowGraph literal = literalVote(d.graph);
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("capture") / "speech_graph_literal.png", plotFlowGraph(literal, activation)));
  std::printf("speech_8s.csv (240 frames, 6 views 320x180, graph view %d at %dx%d, NCC^%g): %d temporal edges; "
              "static-dynamic edges: %zu (median floor), %zu (literal vote)\n",
              d.graph.graphView, d.graph.graphWidth, d.graph.graphHeight, double(GraphBuildParams{}.confidencePower),
              d.graph.temporalEdgeCount(), d.graph.staticEdges.size(), literal.staticEdges.size());
  EdgeScoreParams peaks;  // only the frames near each pose's peaks
  peaks.highFraction = 0.75f;
  const auto scores = scoreGraphEdges(d.graph, d.capture, d.truth);
  const auto scoresPeaks = scoreGraphEdges(d.graph, d.capture, d.truth, peaks);
  const auto before = scoreGraphEdges(literal, d.capture, d.truth);
  const auto beforePeaks = scoreGraphEdges(literal, d.capture, d.truth, peaks);
  printScores("literal vote (VoteFloor::kNone), high = activation >= 0.5 peak:", before);
  printScores("literal vote, high = activation >= 0.75 peak:", beforePeaks);
  printScores("median floor (default), high = activation >= 0.5 peak:", scores);
  printScores("median floor, high = activation >= 0.75 peak:", scoresPeaks);
  // Do the curves carry the pose? Pearson correlation, over the frames with a flow, between the
  // true activation and (best key-region value - best other-region value) of the pose's curves.
  auto keySignal = [&](const char* name) {
    const int s = d.capture.staticIndex(name);
    const std::vector<float> a = poseActivation(d.capture.statics[std::size_t(s)], d.truth);
    std::vector<bool> key(face::kFaceRegionCount, false);
    for (const std::string& r : d.capture.statics[std::size_t(s)].keyRegions) {
      for (int k = 0; k < face::kFaceRegionCount; ++k) key[std::size_t(k)] = key[std::size_t(k)] || r == face::faceRegionNames()[std::size_t(k)];
    }
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (int f = 0; f < d.graph.frameCount; ++f) {
      if (!d.graph.curves.computed(s, f)) continue;
      float best[2] = {0.0f, 0.0f};
      for (int r = 0; r < face::kFaceRegionCount; ++r) {
        const float c = d.graph.curves.at(s, r, f);
        if (!std::isnan(c)) best[key[std::size_t(r)] ? 0 : 1] = std::max(best[key[std::size_t(r)] ? 0 : 1], c);
      }
      const double x = a[std::size_t(f)], y = best[0] - best[1];
      sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, ++n;
    }
    return (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
  };
  const double jawSignal = keySignal("jaw_open"), closedSignal = keySignal("eyes_closed");
  std::printf("corr(true activation, key-region - other-region confidence): jaw_open %.2f, eyes_closed %.2f\n", jawSignal,
              closedSignal);
  // How flat the regions the performance hardly moves are: over the frames flowed for every
  // pose, the range (min..max over frames) of the median over poses, and the largest spread
  // over poses (max - min), of each region.
  for (int r = 0; r < face::kFaceRegionCount; ++r) {
    float lo = 1, hi = 0, spread = 0;
    for (int f = 0; f < d.graph.frameCount; f += 5) {
      std::vector<float> v;
      for (int s = 0; s < d.graph.curves.poses; ++s) v.push_back(d.graph.curves.at(s, r, f));
      std::sort(v.begin(), v.end());
      lo = std::min(lo, v[v.size() / 2]);
      hi = std::max(hi, v[v.size() / 2]);
      spread = std::max(spread, v.back() - v.front());
    }
    std::printf("region %-8s median over poses %.2f-%.2f, largest spread over poses %.2f\n",
                face::faceRegionNames()[std::size_t(r)], lo, hi, spread);
  }
  for (const FlowGraph* g : {&literal, &d.graph}) {
    std::printf("%s edge frames:", g == &literal ? "literal" : "median floor");
    for (const StaticEdge& e : g->staticEdges) {
      std::printf(" %s@%d(%s)", g->poseNames[std::size_t(e.pose)].c_str(), e.frame,
                  face::faceRegionNames()[std::size_t(e.region)]);
    }
    std::printf("\n");
  }
  std::vector<int> edgeFrames;
  for (const StaticEdge& e : d.graph.staticEdges) edgeFrames.push_back(e.frame);
  std::sort(edgeFrames.begin(), edgeFrames.end());
  int gap = edgeFrames.empty() ? d.graph.frameCount : std::max(edgeFrames.front(), d.graph.frameCount - 1 - edgeFrames.back());
  for (std::size_t i = 1; i < edgeFrames.size(); ++i) gap = std::max(gap, edgeFrames[i] - edgeFrames[i - 1]);
  std::printf("largest run of frames without a static edge: %d\n", gap);

  const auto idx = [&](const char* name) { return std::size_t(d.capture.staticIndex(name)); };
  const PoseEdgeScore& closed = scores[idx("eyes_closed")];
  const PoseEdgeScore& jaw = scores[idx("jaw_open")];
  const PoseEdgeScore& jawPeaks = scoresPeaks[idx("jaw_open")];
  // Eyes closed: every blink found by an eye-region edge, and the scan's edges mostly at blinks.
  ASSERT_GE(closed.events, 3);  // speech_8s blinks three times
  EXPECT_GE(closed.recall(), 0.99);
  EXPECT_GE(closed.precision(), 0.99);
  EXPECT_GT(closed.precisionAny(), 4 * closed.precisionChance);
  EXPECT_GE(closed.recall(), before[idx("eyes_closed")].recall() + 0.5);
  // Jaw open: its edges are at the jaw openings (key regions, and any region), at every one of the
  // largest openings, and more precisely than the literal vote places them.
  ASSERT_GE(jaw.events, 3);
  ASSERT_GE(jawPeaks.events, 2);
  EXPECT_GE(jaw.keyEdges, 2);
  EXPECT_GE(jaw.precision(), 0.99);
  EXPECT_GE(jaw.precisionAny(), 0.8);
  EXPECT_GT(jaw.precisionAny(), jaw.precisionChance + 0.3);
  EXPECT_GT(jaw.recall(), jaw.recallChance);
  EXPECT_GE(jawPeaks.recall(), 0.99);
  EXPECT_GT(jaw.precisionAny(), before[idx("jaw_open")].precisionAny() + 0.3);
  EXPECT_GT(jaw.keyEdges, before[idx("jaw_open")].keyEdges);
  // The other expression scans: their edges are where their pose is (any region), above chance.
  for (const char* name : {"smile", "pucker_brow_down"}) {
    const PoseEdgeScore& s = scores[idx(name)];
    if (s.events == 0 || s.edges == 0) continue;
    EXPECT_GT(s.precisionAny(), s.precisionChance + 0.2) << name;
  }
  // The key regions' confidence follows the true weights.
  EXPECT_GT(jawSignal, 0.5);
  EXPECT_GT(closedSignal, 0.2);
  // A sparse graph: far fewer static edges than candidate flows, more than one per pose; and
  // fewer than the literal vote, which gives every scan edges all over the performance.
  EXPECT_LT(d.graph.staticEdges.size(), std::size_t(240));
  EXPECT_GT(d.graph.staticEdges.size(), d.capture.statics.size());
  EXPECT_LT(d.graph.staticEdges.size(), literal.staticEdges.size());
}

std::vector<double> pooledSpearmanInput(const image::Image& confidence, const image::Image& flow, const image::Image& truth,
                                        const image::Image* mask, std::vector<double>& epe) {
  std::vector<double> oneMinus;
  for (int y = 0; y < flow.height(); ++y) {
    for (int x = 0; x < flow.width(); ++x) {
      const float tu = truth.at(x, y, 0), tv = truth.at(x, y, 1);
      if (flow::isUnknownFlow(tu, tv)) continue;
      if (mask != nullptr && mask->at(x, y) < 0.5f) continue;
      oneMinus.push_back(1.0 - confidence.at(x, y));
      epe.push_back(std::hypot(flow.at(x, y, 0) - tu, flow.at(x, y, 1) - tv));
    }
  }
  return oneMinus;
}

TEST(FlowGraphConfidence, NccFlagsFlowFailuresOnMiddlebury) {
  for (const std::string seq : {"RubberWhale", "Hydrangea"}) {
    auto a = image::loadImage(ira::test::dataPath("middlebury/" + seq + "/frame10.png"));
    auto b = image::loadImage(ira::test::dataPath("middlebury/" + seq + "/frame11.png"));
    auto truth = flow::readFlo(ira::test::dataPath("middlebury/" + seq + "/flow10.flo"));
    ASSERT_TRUE(a && b && truth);
    flow::ComputeFlowParams params;
    params.backend.method = flow::FlowMethod::kDisFast;
    auto f = flow::computeFlow(*a, *b, params);
    ASSERT_TRUE(f);
    const image::Image conf = flow::nccConfidence(*a, *b, *f);
    std::vector<double> epe;
    const std::vector<double> oneMinus = pooledSpearmanInput(conf, *f, *truth, nullptr, epe);
    const double rho = test::spearman(oneMinus, epe);
    std::printf("Middlebury %s (DIS fast): Spearman(1 - NCC confidence, EPE) = %.3f over %zu pixels\n", seq.c_str(), rho,
                epe.size());
    EXPECT_GT(rho, 0.1);
  }
}

TEST(FlowGraphConfidence, NccFlagsFlowFailuresOnStaticDynamicPairs) {
  const SpeechCapture& d = speech();
  const face::FaceModel& kit = face::ictKit();
  const PartMesh drawn = extractParts(kit, syntheticCaptureParts());
  const int view = d.capture.primaryCamera;
  const CaptureCamera quarter = scaleCamera(d.capture.views[std::size_t(view)].camera, d.graph.graphWidth, d.graph.graphHeight);
  auto frames = CaptureFrames::open(d.capture, view);
  ASSERT_TRUE(frames);
  std::vector<double> oneMinus, epe;
  const fs::path cache = d.dir / "graph" / "flows" / "quarter";
  for (const char* poseName : {"neutral", "eyes_closed", "jaw_open", "smile"}) {
    const int s = d.capture.staticIndex(poseName);
    ASSERT_GE(s, 0);
    auto staticFull = loadStaticImage(d.capture, s, view);
    auto staticPositions = readStaticPositions(d.truth, s);
    ASSERT_TRUE(staticFull && staticPositions);
    const image::Image a = image::resize(*staticFull, d.graph.graphWidth, d.graph.graphHeight);
    for (int f = 0; f < d.capture.frameCount; f += 30) {
      auto dyn = frames->frame(f);
      auto positions = readTruthPositions(d.truth, f);
      ASSERT_TRUE(dyn && positions);
      const image::Image b = image::resize(*dyn, d.graph.graphWidth, d.graph.graphHeight);
      char name[64];
      std::snprintf(name, sizeof(name), "%s_%05d.flo", poseName, f);
      auto flow = flow::readFlo(cache / name);  // the graph's own quarter-resolution flow
      ASSERT_TRUE(flow) << flow.error().message();
      const image::Image truth = trueFlow(drawn.mesh, drawn.gather(*staticPositions), drawn.gather(*positions), quarter);
      const image::Image conf = flow::nccConfidence(a, b, *flow);
      std::vector<double> e;
      const std::vector<double> o = pooledSpearmanInput(conf, *flow, truth, nullptr, e);
      oneMinus.insert(oneMinus.end(), o.begin(), o.end());
      epe.insert(epe.end(), e.begin(), e.end());
    }
  }
  const double rho = test::spearman(oneMinus, epe);
  std::printf("synthetic static-dynamic pairs (quarter resolution, graph flows): Spearman(1 - NCC, EPE) = %.3f over %zu "
              "face pixels\n", rho, epe.size());
  EXPECT_GT(rho, 0.1);
}

}  // namespace
}  // namespace ira::capture
