// Vuvuzela correspondence on synthetic scans of the real ICT-FaceKit face (../shared/data):
// neutral (target) vs an expression (source), each in its own distorted UV layout, with the
// scans' noisy landmarks. Compares DIS-variational flow alone against the full method
// (landmark Delaunay pre-warp + masks + flow), in texels against the known answer.
#include "ira/correspond/correspond_scans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ira/face/blendshape_rig.h"
#include "ira/face/face_regions.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/skin_maps.h"
#include "ira/face/synthetic_scan.h"
#include "ira/correspond/scan_io.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::correspond {
namespace {

constexpr int kSize = 1024;

// |p + D(p) - true(p)| in texels (0 outside the mask), for a person to look at.
image::Image errorMap(const image::Image& d, const face::SyntheticScan& target, const face::ScanDistortion& dist) {
  image::Image e(d.width(), d.height(), 1);
  for (int y = 0; y < d.height(); ++y) {
    for (int x = 0; x < d.width(); ++x) {
      if (target.mask.at(x, y) < 0.5f) continue;
      const Vec2f s = dist.apply(Vec2f(target.canonicalUv.at(x, y, 0), target.canonicalUv.at(x, y, 1)));
      const Vec2f t(s.x() * d.width(), (1.0f - s.y()) * d.height());
      e.at(x, y) = (Vec2f(x + 0.5f + d.at(x, y, 0), y + 0.5f + d.at(x, y, 1)) - t).norm();
    }
  }
  return e;
}

void saveErrorPreview(const std::string& name, const image::Image& e) {
  image::Image v = e;
  for (float& x : v.values()) x = std::min(1.0f, x / 4.0f);  // white = 4 texels or more
  image::SaveOptions o;
  o.colorSpace = image::ColorSpace::kLinear;
  EXPECT_TRUE(image::saveImage(test::outputDir("correspond") / (name + ".png"), v, o).ok());
  EXPECT_TRUE(image::saveImage(test::outputDir("correspond") / (name + ".exr"), e).ok());
}

TEST(CorrespondScansData, FullMethodBeatsFlowAloneOnIctScans) {
  auto kit = face::loadIctFaceKit(test::dataPath("ict-facekit"));
  ASSERT_TRUE(kit.ok()) << kit.error().message();
  const face::FaceModel& model = *kit;
  const face::GeometryPart* part = model.part("Face");
  ASSERT_NE(part, nullptr);
  const face::FaceRegions regions = face::computeFaceRegions(model.neutral, model.landmarks68, *part);
  // The neutral with only the Face part's faces (as apps/ira/subject.cpp builds it).
  const mesh::Mesh& all = model.neutral;
  mesh::Mesh skin;
  skin.positions = all.positions;
  skin.uvs = all.uvs;
  for (std::size_t f = part->faceBegin; f < part->faceEnd; ++f) {
    const auto b = all.faceStart[f], e = all.faceStart[f + 1];
    skin.addFace({all.cornerPosition.begin() + b, all.cornerPosition.begin() + e},
                 {all.cornerUv.begin() + b, all.cornerUv.begin() + e});
  }
  face::SkinMapParams skinParams;
  skinParams.size = kSize;
  const face::SkinMaps neutralMaps = face::makeSkinMaps(skin, &regions.weights, skinParams);

  face::RigPose pose;
  pose.expressionWeights.assign(model.expressions.size(), 0.0f);
  const int smile = model.expressionIndex("mouthSmile_L"), jaw = model.expressionIndex("jawOpen");
  ASSERT_GE(smile, 0);
  ASSERT_GE(jaw, 0);
  pose.expressionWeights[std::size_t(smile)] = 0.7f;
  pose.expressionWeights[std::size_t(jaw)] = 0.3f;
  const face::BlendshapeRig rig(model);
  std::vector<Vec3f> posed;
  rig.evaluate(pose, posed);
  const face::SkinMaps exprMaps = face::makeExpressionSkinMaps(neutralMaps, skin, posed, skinParams);

  face::SyntheticScanParams sp;
  sp.size = kSize;
  sp.seed = 1;
  const face::SyntheticScan target = face::makeSyntheticScan(model.neutral, model.neutral.positions, neutralMaps.albedo,
                                                             &neutralMaps.specular, model.landmarks68, part->faceBegin,
                                                             part->faceEnd, sp);
  sp.seed = 2;
  const face::SyntheticScan source = face::makeSyntheticScan(model.neutral, posed, exprMaps.albedo, &exprMaps.specular,
                                                             model.landmarks68, part->faceBegin, part->faceEnd, sp);
  std::vector<Landmark> ls, lt;
  for (const auto& l : source.landmarks) ls.push_back({l.index, l.pixel, false});  // noisy pixels
  for (const auto& l : target.landmarks) lt.push_back({l.index, l.pixel, false});
  auto pairs = pairLandmarks(ls, lt);
  ASSERT_TRUE(pairs.ok()) << pairs.error().message();

  const ScanMaps src{source.albedo, source.specular, source.normal, source.position, source.mask};
  const ScanMaps tgt{target.albedo, target.specular, target.normal, target.position, target.mask};

  // DIS variational alone: OpenCV's default settings, no pre-warp, masks, pins or sharpening.
  CorrespondParams flowOnly;
  flowOnly.flow = flow::ComputeFlowParams{};
  flowOnly.sharpenAmount = 0.0f;
  flowOnly.localNormalizeSigma = 0.0f;
  flowOnly.flowPasses = 1;
  flowOnly.usePrewarp = false;
  flowOnly.paintMasks = false;
  flowOnly.rasterisePins = false;
  flowOnly.textureFill = 0.0f;        // none of Ira's fills either
  flowOnly.consistencyFill = false;
  auto a = correspondScans(src, tgt, *pairs, flowOnly);
  ASSERT_TRUE(a.ok()) << a.error().message();
  const WarpError ea = warpErrorAgainstTruth(a->displacement, target.canonicalUv, source.distortion, target.mask);

  // The same flow and preprocessing as the full method, without the landmark pre-warp and masks.
  CorrespondParams flowTuned;
  flowTuned.usePrewarp = false;
  flowTuned.paintMasks = false;
  auto t = correspondScans(src, tgt, *pairs, flowTuned);
  ASSERT_TRUE(t.ok()) << t.error().message();
  const WarpError et = warpErrorAgainstTruth(t->displacement, target.canonicalUv, source.distortion, target.mask);

  CorrespondParams landmarksOnly;
  landmarksOnly.useFlow = false;
  auto l = correspondScans(src, tgt, *pairs, landmarksOnly);
  ASSERT_TRUE(l.ok());
  const WarpError el = warpErrorAgainstTruth(l->displacement, target.canonicalUv, source.distortion, target.mask);

  auto full = correspondScans(src, tgt, *pairs, {});
  ASSERT_TRUE(full.ok()) << full.error().message();
  const WarpError ef = warpErrorAgainstTruth(full->displacement, target.canonicalUv, source.distortion, target.mask);

  std::printf("ICT %d^2, %zu landmark pairs (noise 1 px), texels over %zu mask pixels:\n", kSize, pairs->source.size(),
              ef.pixels);
  std::printf("  DIS-variational alone: mean %.3f p99 %.3f (%.1f s)\n", ea.mean, ea.p99, a->seconds);
  std::printf("  same flow + over-sharpening, no pre-warp/masks: mean %.3f p99 %.3f\n", et.mean, et.p99);
  std::printf("  landmarks only       : mean %.3f p99 %.3f\n", el.mean, el.p99);
  std::printf("  full method          : mean %.3f p99 %.3f (%.1f s)\n", ef.mean, ef.p99, full->seconds);
  std::printf("  ratio flow-alone / full: mean %.2f p99 %.2f\n", ea.mean / ef.mean, ea.p99 / ef.p99);
  saveErrorPreview("ict_error_flow_only", errorMap(a->displacement, target, source.distortion));
  saveErrorPreview("ict_error_landmarks_only", errorMap(l->displacement, target, source.distortion));
  saveErrorPreview("ict_error_full", errorMap(full->displacement, target, source.distortion));
  const Status saved = saveCorrespondResult(test::outputDir("correspond") / "ict_full", *full);
  EXPECT_TRUE(saved.ok()) << saved.error().message();

  EXPECT_GT(ef.pixels, std::size_t(kSize) * kSize / 10);
  // Measured (1024^2, texels, mean / p99): DIS variational alone 1.44 / 23.8; the same tuned flow
  // (over-sharpening, local contrast normalisation, two passes) without pre-warp and masks
  // 0.18 / 1.17; landmarks only 7.7 / 24; full 0.25 / 2.4 (0.19 / 1.46 with the border points,
  // noise floor and fills of docs/correspondence.md). On these scans (no occlusion, layout
  // change <= 20 px) the noisy-landmark pre-warp does not help the tuned flow; the preprocessing
  // of the flow inputs does.
  EXPECT_LT(ef.mean, 0.5);
  EXPECT_LT(ef.p99, 4.0);
  EXPECT_LT(ef.mean, 0.5 * ea.mean);
  EXPECT_LT(ef.mean, 0.2 * el.mean);
  EXPECT_LT(ef.mean, 1.5 * et.mean);
}

}  // namespace
}  // namespace ira::correspond
