// Static images relit and rigidly posed to the dynamic frames (notes 683-689): on an uncontrolled
// synthetic capture (hard side light, head motion x2.5) the static-to-dynamic flows from relit,
// posed statics are closer to the true flow and better correlated than those from the statics at
// rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "../face/ict_kit.h"
#include "ira/capture/capture_frames.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/relit_statics.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/performance_csv.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"
#include "ira/flow/flow_field.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::capture {
namespace {

struct PairStats {
  double epe = 0, ncc = 0;
  int pixels = 0, pairs = 0;
};

TEST(RelitStatics, PosedRelitStaticsGiveBetterStaticDynamicFlowsInAnUncontrolledCapture) {
  auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
  ASSERT_TRUE(perf);
  SyntheticCaptureParams params;
  params.views = 1;
  params.width = 320;
  params.height = 180;
  params.firstFrame = 100;  // the head is turned most in frames 100-200 (x2.5 here)
  params.frameCount = 40;
  params.lighting = CaptureLighting::kUncontrolled;
  params.renderer = CaptureRenderer::kCpu;
  params.noiseSigma = 0.004f;
  params.skinMapSize = 256;
  params.video = false;
  const face::FaceModel& kit = face::ictKit();
  auto made = makeSyntheticCapture(nullptr, kit, *perf, ira::test::scratchDir() / "uncontrolled", params);
  ASSERT_TRUE(made) << made.error().message();
  const Capture& capture = made->capture;
  auto truth = loadGroundTruth(capture.groundTruth);
  ASSERT_TRUE(truth);
  auto relit = renderRelitStatics(nullptr, kit, capture, *truth, params);
  ASSERT_TRUE(relit) << relit.error().message();
  auto reread = loadRelitStatics(relit->folder);
  ASSERT_TRUE(reread) << reread.error().message();
  EXPECT_EQ(reread->poseNames, relit->poseNames);
  EXPECT_EQ(reread->keyFrame(7), 5);
  EXPECT_EQ(reread->keyFrame(8), 10);
  EXPECT_EQ(reread->keyFrame(39), 35);

  const PartMesh drawn = extractParts(kit, syntheticCaptureParts());
  const face::BlendshapeRig rig(kit);
  const CaptureCamera& camera = capture.views[0].camera;
  auto frames = CaptureFrames::open(capture, 0);
  ASSERT_TRUE(frames);
  flow::ComputeFlowParams flowParams;
  flowParams.backend.method = flow::FlowMethod::kDisMedium;
  PairStats rest, posed;
  auto accumulate = [&](PairStats& st, const image::Image& a, const image::Image& b, const std::vector<Vec3f>& pa,
                        const std::vector<Vec3f>& pb) {
    auto flow = flow::computeFlow(a, b, flowParams);
    ASSERT_TRUE(flow);
    const image::Image conf = flow::nccConfidence(a, b, *flow);
    const image::Image tf = trueFlow(drawn.mesh, drawn.gather(pa), drawn.gather(pb), camera);
    double epe = 0, ncc = 0;
    int n = 0;
    for (int y = 0; y < tf.height(); ++y) {
      for (int x = 0; x < tf.width(); ++x) {
        const float tu = tf.at(x, y, 0), tv = tf.at(x, y, 1);
        if (flow::isUnknownFlow(tu, tv)) continue;
        epe += std::hypot(flow->at(x, y, 0) - tu, flow->at(x, y, 1) - tv);
        ncc += conf.at(x, y);
        ++n;
      }
    }
    st.epe += epe / n;
    st.ncc += ncc / n;
    st.pixels += n;
    ++st.pairs;
  };
  for (const char* poseName : {"neutral", "jaw_open", "smile", "eyes_closed"}) {
    const int s = capture.staticIndex(poseName);
    ASSERT_GE(s, 0);
    auto restImage = loadStaticImage(capture, s, 0);
    auto restPositions = readStaticPositions(*truth, s);
    ASSERT_TRUE(restImage && restPositions);
    face::RigPose pose;
    pose.expressionWeights.assign(kit.expressions.size(), 0.0f);
    for (const auto& [name, w] : capture.statics[std::size_t(s)].weights) {
      pose.expressionWeights[std::size_t(kit.expressionIndex(name))] = w;
    }
    for (int f = 2; f < capture.frameCount; f += 10) {
      auto dyn = frames->frame(f);
      auto dynPositions = readTruthPositions(*truth, f);
      ASSERT_TRUE(dyn && dynPositions);
      auto relitImage = image::loadImage(relit->image(s, 0, f));
      ASSERT_TRUE(relitImage) << relitImage.error().message();
      pose.head = truth->head[std::size_t(relit->keyFrame(f))];
      std::vector<Vec3f> posedPositions;
      rig.evaluate(pose, posedPositions);
      accumulate(rest, *restImage, *dyn, *restPositions, *dynPositions);
      if (std::string(poseName) == "jaw_open" && f == 22) {  // picture: dynamic, static at rest, relit static
        const int w = dyn->width(), h = dyn->height();
        image::Image montage(3 * w, h, 3, 0.0f);
        const image::Image* images[3] = {&*dyn, &*restImage, &*relitImage};
        for (int i = 0; i < 3; ++i) {
          for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
              for (int c = 0; c < 3; ++c) montage.at(i * w + x, y, c) = images[i]->at(x, y, c);
            }
          }
        }
        ASSERT_TRUE(image::saveImage(ira::test::outputDir("capture") / "relit_statics.png", montage));
      }
      accumulate(posed, *relitImage, *dyn, posedPositions, *dynPositions);
    }
  }
  std::printf("uncontrolled capture (speech_8s frames 100-139, head x2.5, side light), %d static-dynamic pairs:\n"
              "  statics at rest:       mean EPE %.3f px, mean NCC %.3f over %d face pixels\n"
              "  relit, posed statics:  mean EPE %.3f px, mean NCC %.3f over %d face pixels\n",
              rest.pairs, rest.epe / rest.pairs, rest.ncc / rest.pairs, rest.pixels, posed.epe / posed.pairs,
              posed.ncc / posed.pairs, posed.pixels);
  EXPECT_LT(posed.epe, 0.8 * rest.epe);
  EXPECT_GT(posed.ncc, rest.ncc);
}

// A graph is built from relit statics only when every pose is drawn at every key frame: a set
// drawn for one graph's static edges (RelitStaticsParams::pairs, relit.json rendered_pairs) is
// refused with the file named, the complete set builds (tiny capture: 1 view, 96 x 54, 7 frames).
TEST(RelitStatics, GraphBuildNeedsEveryPoseAtEveryKeyFrame) {
  auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
  ASSERT_TRUE(perf);
  SyntheticCaptureParams params;
  params.views = 1;
  params.width = 96;
  params.height = 54;
  params.firstFrame = 100;
  params.frameCount = 7;
  params.renderer = CaptureRenderer::kCpu;
  params.skinMapSize = 64;
  params.video = false;
  const face::FaceModel& kit = face::ictKit();
  auto made = makeSyntheticCapture(nullptr, kit, *perf, ira::test::scratchDir() / "tiny", params);
  ASSERT_TRUE(made) << made.error().message();
  const Capture& capture = made->capture;
  auto truth = loadGroundTruth(capture.groundTruth);
  ASSERT_TRUE(truth);
  GraphBuildParams build;
  build.minHeight = 0;
  build.scale = 1.0f;
  build.relitStatics = capture.folder / "static_relit";

  RelitStaticsParams some;
  some.pairs = {{0, 0}, {1, 5}};
  auto partial = renderRelitStatics(nullptr, kit, capture, *truth, params, some);
  ASSERT_TRUE(partial) << partial.error().message();
  auto refused = buildFlowGraph(capture, build);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message().find("rendered_pairs"), std::string::npos) << refused.error().message();
  EXPECT_NE(refused.error().message().find("relit.json"), std::string::npos) << refused.error().message();

  auto every = renderRelitStatics(nullptr, kit, capture, *truth, params);
  ASSERT_TRUE(every) << every.error().message();
  auto graph = buildFlowGraph(capture, build);
  ASSERT_TRUE(graph) << graph.error().message();
  EXPECT_FALSE(graph->staticEdges.empty());
}

}  // namespace
}  // namespace ira::capture
