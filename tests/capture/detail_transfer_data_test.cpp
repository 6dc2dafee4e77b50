// Detail transfer (notes 704-716): per-vertex weights of every static pose for every frame, and
// maps blended with them. On a synthetic capture around a blink of speech_8s, the eyes-closed
// pose's weight at the eye vertices peaks at the true blink, and the blended maps there follow
// the eyes-closed pose's maps at the blink and the open poses' otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../face/ict_kit.h"
#include "ira/capture/detail_transfer.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/face/face_regions.h"
#include "ira/face/performance_csv.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::capture {
namespace {

TEST(DetailTransfer, EyesClosedWeightAtTheEyesPeaksAtTheTrueBlink) {
  auto perf = face::readPerformanceCsv(ira::test::dataPath("performances/speech_8s.csv"));
  ASSERT_TRUE(perf);
  SyntheticCaptureParams params;
  params.views = 1;
  params.width = 320;
  params.height = 180;
  params.firstFrame = 116;  // the blink at ~125
  params.frameCount = 18;
  params.renderer = CaptureRenderer::kCpu;
  params.noiseSigma = 0.004f;
  params.skinMapSize = 256;
  params.video = false;
  const face::FaceModel& kit = face::ictKit();
  auto made = makeSyntheticCapture(nullptr, kit, *perf, ira::test::scratchDir() / "blink", params);
  ASSERT_TRUE(made) << made.error().message();
  const Capture& capture = made->capture;
  auto truth = loadGroundTruth(capture.groundTruth);
  ASSERT_TRUE(truth);
  DetailTransferParams transferParams;
  auto transfer = DetailTransfer::open(capture, transferParams);
  ASSERT_TRUE(transfer) << transfer.error().message();
  const PartMesh occluder = extractParts(kit, syntheticCaptureParts());
  const face::FaceRegions regions = face::computeFaceRegions(kit.neutral, kit.landmarks68, *kit.part("Face"));
  std::vector<int> eyeVertices;  // skin vertices of the eye regions (the eyeballs hide under closed lids)
  const face::GeometryPart* facePart = kit.part("Face");
  for (Eigen::Index v = facePart->vertexBegin; v < Eigen::Index(facePart->vertexEnd); ++v) {
    if (regions.weights(v, face::kRegionEyeL) + regions.weights(v, face::kRegionEyeR) > 0.5f) eyeVertices.push_back(int(v));
  }
  ASSERT_GT(eyeVertices.size(), 50u);
  const int closed = capture.staticIndex("eyes_closed");
  const int blink = truth->shapeIndex("eyeBlink_L");
  ASSERT_GE(closed, 0);
  ASSERT_GE(blink, 0);
  std::vector<double> weightCurve, blinkCurve;
  std::vector<FrameDetailWeights> all;
  for (int f = 0; f < capture.frameCount; ++f) {
    auto positions = readTruthPositions(*truth, f);  // the "tracked" positions: the truth
    ASSERT_TRUE(positions);
    auto w = transfer->frameWeights(f, *positions, occluder);
    ASSERT_TRUE(w) << w.error().message();
    double sum = 0;
    int seen = 0;
    for (int v : eyeVertices) {
      if (w->seenViews[std::size_t(v)] == 0) continue;  // hidden (inside the closed lids): neutral fallback
      sum += w->at(closed, v);
      ++seen;
    }
    ASSERT_GT(seen, 100);
    weightCurve.push_back(sum / seen);
    blinkCurve.push_back(truth->weights(f, blink));
    // Normalised per vertex.
    double total = 0;
    for (int s = 0; s < w->poseCount; ++s) total += w->at(s, eyeVertices[0]);
    EXPECT_NEAR(total, 1.0, 1e-4);
    all.push_back(std::move(*w));
  }
  int peakWeight = 0, peakBlink = 0;
  for (int f = 0; f < capture.frameCount; ++f) {
    if (weightCurve[std::size_t(f)] > weightCurve[std::size_t(peakWeight)]) peakWeight = f;
    if (blinkCurve[std::size_t(f)] > blinkCurve[std::size_t(peakBlink)]) peakBlink = f;
  }
  double mean = 0;
  for (double x : weightCurve) mean += x / double(weightCurve.size());
  std::printf("eyes_closed weight at %zu eye vertices (frames %d-%d):", eyeVertices.size(), params.firstFrame,
              params.firstFrame + params.frameCount - 1);
  for (int f = 0; f < capture.frameCount; ++f) std::printf(" %d:%.2f/%.2f", params.firstFrame + f, weightCurve[std::size_t(f)], blinkCurve[std::size_t(f)]);
  std::printf("\npeak weight at frame %d (%.2f, mean %.2f), true blink peak at frame %d\n", params.firstFrame + peakWeight,
              weightCurve[std::size_t(peakWeight)], mean, params.firstFrame + peakBlink);
  ASSERT_GT(blinkCurve[std::size_t(peakBlink)], 0.8);
  EXPECT_LE(std::abs(peakWeight - peakBlink), 1);
  EXPECT_GT(weightCurve[std::size_t(peakWeight)], 2.0 * mean);

  // Blended maps: at the blink the eye texels follow the eyes-closed pose's displacement.
  auto statics = syntheticStaticDetailMaps(kit, capture, 128, params.seed);
  ASSERT_TRUE(statics) << statics.error().message();
  mesh::UvRasterParams rasterParams;  // the face's UV island (other parts' layouts overlap it)
  rasterParams.faceBegin = facePart->faceBegin;
  rasterParams.faceEnd = facePart->faceEnd;
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(kit.neutral, 128, 128, rasterParams);
  auto eyeTexelDistance = [&](const DetailMaps& blended, int pose) {
    double d = 0;
    int n = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x < 128; ++x) {
        if (!raster.covered(x, y)) continue;
        const std::size_t t = raster.index(x, y);
        float eye = 0;
        for (int k = 0; k < 3; ++k) {
          const auto v = kit.neutral.cornerPosition[raster.corners[t][std::size_t(k)]];
          eye += raster.barycentric[t][k] * (regions.weights(v, face::kRegionEyeL) + regions.weights(v, face::kRegionEyeR));
        }
        if (eye < 0.5f) continue;
        d += std::abs(blended.displacement.at(x, y) - (*statics)[std::size_t(pose)].displacement.at(x, y)) +
             std::abs(blended.albedo.at(x, y, 0) - (*statics)[std::size_t(pose)].albedo.at(x, y, 0));
        ++n;
      }
    }
    EXPECT_GT(n, 20);
    return d / std::max(n, 1);
  };
  const DetailMaps atBlink = blendDetailMaps(kit.neutral, raster, all[std::size_t(peakBlink)], *statics);
  const DetailMaps atOpen = blendDetailMaps(kit.neutral, raster, all[0], *statics);
  const double blinkToClosed = eyeTexelDistance(atBlink, closed), openToClosed = eyeTexelDistance(atOpen, closed);
  std::printf("eye texels, |blended - eyes_closed maps|: %.4f at the blink, %.4f at frame %d\n", blinkToClosed, openToClosed,
              params.firstFrame);
  EXPECT_LT(blinkToClosed, openToClosed);

  // Picture: the eyes-closed weight at the eye vertices (black) against the true blink (grey).
  const int px = 12, height = 100;
  image::Image plot(px * capture.frameCount, height, 3, 1.0f);
  for (int f = 0; f < capture.frameCount; ++f) {
    for (int x = f * px; x < (f + 1) * px; ++x) {
      const int yb = height - 1 - int(blinkCurve[std::size_t(f)] * (height - 1));
      for (int y = yb; y < height; ++y) {
        for (int c = 0; c < 3; ++c) plot.at(x, y, c) = 0.8f;
      }
      const int yw = height - 1 - int(std::min(1.0, weightCurve[std::size_t(f)]) * (height - 1));
      for (int y = std::max(0, yw - 1); y <= yw; ++y) {
        for (int c = 0; c < 3; ++c) plot.at(x, y, c) = 0.0f;
      }
    }
  }
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("capture") / "detail_weights_blink.png", plot));
}

}  // namespace
}  // namespace ira::capture
