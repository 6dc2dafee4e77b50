// Stress-driven detail on ICT-FaceKit: a small game rig (16 bones on a ~1500-vertex game mesh of
// the face region) of a short synthetic performance (brows up, squint, smile, jaw open, pucker,
// frown, blink), the procedural skin maps and their expression variants as the dense source's
// detail, extracted at 512². Wrinkles must appear where the course notes say (lines 75, 131-135):
// the forehead's normal-map detail energy rises in the compression maps (brows up), and so does
// the crow's-feet area's (squint). Previews go to test-output/stress/.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "ict_kit_no_identities.h"
#include "ira/face/face_regions.h"
#include "ira/face/performance.h"
#include "ira/face/performance_csv.h"
#include "ira/face/skin_maps.h"
#include "ira/image/image_io.h"
#include "ira/rig/face_sequence.h"
#include "ira/rig/game_mesh.h"
#include "ira/rig/skinning_decomposition.h"
#include "ira/stress/detail_energy.h"
#include "ira/stress/skin_detail.h"
#include "ira/stress/stress_frames.h"
#include "ira/stress/stress_maps.h"
#include "ira/stress/stress_report.h"
#include "ira/stress/stress_sequence.h"
#include "ira/stress/wrinkle_regions.h"
#include "test_data.h"

namespace ira::stress {
namespace {

constexpr int kMapSize = 512;

struct Key {
  const char* name;
  std::vector<const char*> shapes;
};
// Frame 2k+1 and 2k+2 hold key k at weight 0.5 and 1; frame 0 is neutral.
const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {"brows up", {"BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight"}},
      {"squint", {"EyeSquintLeft", "EyeSquintRight", "CheekSquintLeft", "CheekSquintRight"}},
      {"smile", {"MouthSmileLeft", "MouthSmileRight"}},
      {"jaw open", {"JawOpen"}},
      {"pucker", {"MouthPucker", "MouthFunnel"}},
      {"frown", {"BrowDownLeft", "BrowDownRight", "NoseSneerLeft", "NoseSneerRight"}},
      {"blink", {"EyeBlinkLeft", "EyeBlinkRight"}},
  };
  return k;
}

face::Performance keyPerformance() {
  face::Performance p;
  p.shapeNames = face::arkitShapeNames();
  const int frames = 1 + 2 * static_cast<int>(keys().size());
  p.weights = Eigen::MatrixXf::Zero(frames, static_cast<Eigen::Index>(p.shapeNames.size()));
  p.head = Eigen::MatrixXf::Zero(frames, 3);
  p.leftEye = Eigen::MatrixXf::Zero(frames, 3);
  p.rightEye = Eigen::MatrixXf::Zero(frames, 3);
  for (std::size_t k = 0; k < keys().size(); ++k) {
    for (const char* s : keys()[k].shapes) {
      const int column = p.shapeIndex(s);
      if (column < 0) throw std::runtime_error(std::string("no ARKit shape ") + s);
      p.weights(static_cast<Eigen::Index>(2 * k + 1), column) = 0.5f;
      p.weights(static_cast<Eigen::Index>(2 * k + 2), column) = 1.0f;
    }
  }
  return p;
}

const char* keyOfFrame(std::size_t f) {
  if (f == kRestFrame || f == 0) return "rest";
  return keys()[(f - 1) / 2].name;
}

// Side by side: the mask's bounding box (plus a margin) cut from each image.
image::Image crops(const std::vector<const image::Image*>& images, const std::vector<std::uint8_t>& mask, int margin) {
  const int w = images[0]->width(), h = images[0]->height();
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!mask[static_cast<std::size_t>(y) * w + x]) continue;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  }
  x0 = std::max(0, x0 - margin);
  y0 = std::max(0, y0 - margin);
  x1 = std::min(w - 1, x1 + margin);
  y1 = std::min(h - 1, y1 + margin);
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1, gap = 4;
  image::Image out(static_cast<int>(images.size()) * (cw + gap) - gap, ch, 3, 1.0f);
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (int y = 0; y < ch; ++y) {
      for (int x = 0; x < cw; ++x) {
        for (int c = 0; c < 3; ++c) {
          out.at(static_cast<int>(i) * (cw + gap) + x, y, c) = images[i]->at(x0 + x, y0 + y, c);
        }
      }
    }
  }
  return out;
}

// Everything the tests share, built once: dense sequence, game rig, regions, neutral skin maps.
struct IctStressCase {
  rig::MeshSequence dense;
  rig::SkinnedRig rig;
  Eigen::MatrixXf weights;  // dense #V x 12 region weights
  face::SkinMapParams skin;
  face::SkinMaps neutral;
  std::vector<float> forehead, crows;  // per dense vertex
  std::vector<std::uint8_t> foreheadMask, crowsMask;
};

const IctStressCase& ictCase() {
  static const IctStressCase s = [] {
    IctStressCase out;
    const face::FaceModel& model = test::ictKitWithoutIdentities();
    auto dense = rig::makeFaceSequence(model, keyPerformance());
    if (!dense) throw std::runtime_error(dense.error().message());
    out.dense = std::move(*dense);
    rig::GameMeshParams gp;
    gp.targetVertexCount = 1500;
    const auto game = rig::makeGameMesh(out.dense.restMesh, gp);
    if (!game) throw std::runtime_error(game.error().message());
    const auto moved = rig::transferSequence(out.dense, *game);
    if (!moved) throw std::runtime_error(moved.error().message());
    rig::SkinningParams sp;
    sp.bones = 16;
    sp.maxIterations = 8;
    auto solved = rig::decomposeSkinning(*moved, sp);
    if (!solved) throw std::runtime_error(solved.error().message());
    out.rig = std::move(solved->rig);
    std::printf("rig: %zu vertices, %zu bones, %zu frames, RMSE %.3f mm\n", out.rig.vertexCount(),
                out.rig.boneCount(), out.rig.frameCount(), solved->rmseHistoryMm.back());
    const face::FaceRegions regions = face::computeFaceRegions(model.neutral, model.landmarks68, *model.part("Face"));
    const std::size_t nv = out.dense.vertexCount();
    out.weights = regions.weights.topRows(static_cast<Eigen::Index>(nv));
    out.skin.size = kMapSize;
    out.neutral = face::makeSkinMaps(out.dense.restMesh, &out.weights, out.skin);
    const WrinkleRegions wrinkles = wrinkleRegions(out.dense.restMesh, out.weights);
    out.forehead = wrinkles.forehead;
    out.crows = wrinkles.crowsFeet;
    out.foreheadMask = uvRegionMask(out.dense.restMesh, out.forehead, kMapSize, kMapSize, 0.5f);
    out.crowsMask = uvRegionMask(out.dense.restMesh, out.crows, kMapSize, kMapSize, 0.5f);
    return out;
  }();
  return s;
}

StressMapParams mapParams(const IctStressCase& s) {
  StressMapParams mp;
  mp.width = mp.height = kMapSize;
  mp.detail = skinMapDetail(s.neutral, s.dense, s.skin);
  return mp;
}

void saveLinear(const std::filesystem::path& path, const image::Image& img) {
  image::SaveOptions linear;
  linear.colorSpace = image::ColorSpace::kLinear;
  ASSERT_TRUE(image::saveImage(path, img, linear).ok()) << path;
}

// What the source gives at single frames: every bone set to one frame makes the "compression"
// set that frame's maps. Forehead detail rises with the brows up, crow's-feet detail with a squint.
TEST(StressMapsIct, ForeheadWrinklesWithBrowsUpAndCrowsFeetWithASquint) {
  const IctStressCase& s = ictCase();
  const std::size_t browsUp = 2, squint = 4;  // the keys at weight 1
  ASSERT_STREQ(keyOfFrame(browsUp), "brows up");
  ASSERT_STREQ(keyOfFrame(squint), "squint");
  std::vector<BoneStressFrames> frames(s.rig.boneCount());
  for (BoneStressFrames& b : frames) {
    b.compressionFrame = browsUp;
    b.stretchFrame = squint;
  }
  const auto maps = extractStressMaps(s.rig, s.dense, frames, mapParams(s));
  ASSERT_TRUE(maps.ok()) << maps.error().message();
  const double fRest = normalDetailEnergy(maps->rest.normal, s.foreheadMask);
  const double fBrows = normalDetailEnergy(maps->compression.normal, s.foreheadMask);
  const double fSquint = normalDetailEnergy(maps->stretch.normal, s.foreheadMask);
  const double cRest = normalDetailEnergy(maps->rest.normal, s.crowsMask);
  const double cBrows = normalDetailEnergy(maps->compression.normal, s.crowsMask);
  const double cSquint = normalDetailEnergy(maps->stretch.normal, s.crowsMask);
  std::printf("single frames, normal detail energy (x1e4)  rest / brows up / squint\n");
  std::printf("  forehead    %.3f / %.3f / %.3f  (brows up / rest %.2f)\n", 1e4 * fRest, 1e4 * fBrows, 1e4 * fSquint,
              fBrows / fRest);
  std::printf("  crow's feet %.3f / %.3f / %.3f  (squint / rest %.2f)\n", 1e4 * cRest, 1e4 * cBrows, 1e4 * cSquint,
              cSquint / cRest);
  EXPECT_GT(fBrows, 2.0 * fRest);
  EXPECT_GT(cSquint, 1.5 * cRest);
  // Each expression wrinkles its own region more than the other expression does.
  EXPECT_GT(fBrows, fSquint);
  EXPECT_GT(cSquint, cBrows);
  const auto out = ira::test::outputDir("stress");
  saveLinear(out / "forehead_rest_browsup.png", crops({&maps->rest.normal, &maps->compression.normal}, s.foreheadMask, 8));
  saveLinear(out / "crows_feet_rest_squint.png", crops({&maps->rest.normal, &maps->stretch.normal}, s.crowsMask, 8));
}

// The same on real performance frames: the brow raise of expressive_6s.csv (frame 175,
// BrowInnerUp 0.77) and the squint of speech_8s.csv (frame 129, EyeSquint 0.29 + CheekSquint
// 0.49; expressive_6s has no squint). A rig of the three frames (rest, brow raise, squint), every
// bone's compression set the brow raise and its stretch set the squint.
TEST(StressMapsIct, WrinklesOnTheBrowRaiseAndSquintOfThePerformances) {
  const IctStressCase& s = ictCase();
  const auto perfDir = ira::test::dataPath("performances");
  auto expressive = face::readPerformanceCsv(perfDir / "expressive_6s.csv");
  auto speech = face::readPerformanceCsv(perfDir / "speech_8s.csv");
  ASSERT_TRUE(expressive && speech);
  face::Performance p;
  p.shapeNames = face::arkitShapeNames();
  p.weights = Eigen::MatrixXf::Zero(3, static_cast<Eigen::Index>(p.shapeNames.size()));
  p.head = p.leftEye = p.rightEye = Eigen::MatrixXf::Zero(3, 3);
  const std::pair<const face::Performance*, int> rows[2] = {{&*expressive, 175}, {&*speech, 129}};
  for (int r = 0; r < 2; ++r) {
    const auto& [src, frame] = rows[r];
    ASSERT_LT(frame, src->frameCount());
    for (std::size_t c = 0; c < p.shapeNames.size(); ++c) {
      const int column = src->shapeIndex(p.shapeNames[c]);
      if (column >= 0) p.weights(r + 1, static_cast<Eigen::Index>(c)) = src->weights(frame, column);
    }
  }
  auto weightOf = [&](int row, const char* name) { return p.weights(row, p.shapeIndex(name)); };
  std::printf("brow raise: BrowInnerUp %.2f; squint: EyeSquintLeft %.2f CheekSquintLeft %.2f\n", weightOf(1, "BrowInnerUp"),
              weightOf(2, "EyeSquintLeft"), weightOf(2, "CheekSquintLeft"));
  ASSERT_GT(weightOf(1, "BrowInnerUp"), 0.5f);
  ASSERT_GT(weightOf(2, "CheekSquintLeft"), 0.3f);
  const face::FaceModel& model = test::ictKitWithoutIdentities();
  auto dense = rig::makeFaceSequence(model, p);
  ASSERT_TRUE(dense) << dense.error().message();
  rig::GameMeshParams gp;
  gp.targetVertexCount = 1500;
  const auto game = rig::makeGameMesh(dense->restMesh, gp);
  ASSERT_TRUE(game);
  const auto moved = rig::transferSequence(*dense, *game);
  ASSERT_TRUE(moved);
  rig::SkinningParams sp;
  sp.bones = 16;
  sp.maxIterations = 8;
  auto solved = rig::decomposeSkinning(*moved, sp);
  ASSERT_TRUE(solved) << solved.error().message();
  std::vector<BoneStressFrames> frames(solved->rig.boneCount());
  for (BoneStressFrames& b : frames) {
    b.compressionFrame = 1;
    b.stretchFrame = 2;
  }
  StressMapParams mp;
  mp.width = mp.height = kMapSize;
  mp.detail = skinMapDetail(s.neutral, *dense, s.skin);
  const auto maps = extractStressMaps(solved->rig, *dense, frames, mp);
  ASSERT_TRUE(maps.ok()) << maps.error().message();
  const double fRest = normalDetailEnergy(maps->rest.normal, s.foreheadMask);
  const double fBrows = normalDetailEnergy(maps->compression.normal, s.foreheadMask);
  const double fSquint = normalDetailEnergy(maps->stretch.normal, s.foreheadMask);
  const double cRest = normalDetailEnergy(maps->rest.normal, s.crowsMask);
  const double cBrows = normalDetailEnergy(maps->compression.normal, s.crowsMask);
  const double cSquint = normalDetailEnergy(maps->stretch.normal, s.crowsMask);
  std::printf("performance frames, normal detail energy (x1e4)  rest / brow raise (expressive 175) / squint (speech 129)\n");
  std::printf("  forehead    %.3f / %.3f / %.3f  (brow raise / rest %.2f)\n", 1e4 * fRest, 1e4 * fBrows, 1e4 * fSquint,
              fBrows / fRest);
  std::printf("  crow's feet %.3f / %.3f / %.3f  (squint / rest %.2f)\n", 1e4 * cRest, 1e4 * cBrows, 1e4 * cSquint,
              cSquint / cRest);
  EXPECT_GT(fBrows, 2.0 * fRest);
  EXPECT_GT(cSquint, 1.2 * cRest);
  EXPECT_GT(fBrows, fSquint);
  EXPECT_GT(cSquint, cBrows);
  const auto out = ira::test::outputDir("stress");
  saveLinear(out / "forehead_rest_browraise175.png", crops({&maps->rest.normal, &maps->compression.normal}, s.foreheadMask, 8));
  saveLinear(out / "crows_feet_rest_squint129.png", crops({&maps->rest.normal, &maps->stretch.normal}, s.crowsMask, 8));
}

// The stress-driven composite: with the notes' 1D area strain, the forehead bones' frame of
// maximum stretch is the brows-up frame (the brow skin stretches as it rises) and the forehead's
// detail lands in the stretch set; the crow's feet are compressed (their bones' frame of maximum
// compression wrinkles them) and their detail lands in the compression set.
TEST(StressMapsIct, StressSelectedCompositesCarryTheWrinkles) {
  const IctStressCase& s = ictCase();
  const StressSequence stress = measureStressSequence(s.rig);
  const std::vector<BoneStressFrames> frames = selectStressFrames(stress, s.rig);
  for (std::size_t b = 0; b < frames.size(); ++b) {
    std::printf("bone %2zu: compression frame %2d (%-8s, %.3f)  stretch frame %2d (%-8s, %.3f)\n", b,
                frames[b].compressionFrame == kRestFrame ? -1 : static_cast<int>(frames[b].compressionFrame),
                keyOfFrame(frames[b].compressionFrame), frames[b].compressionScore,
                frames[b].stretchFrame == kRestFrame ? -1 : static_cast<int>(frames[b].stretchFrame),
                keyOfFrame(frames[b].stretchFrame), frames[b].stretchScore);
  }
  const auto maps = extractStressMaps(s.rig, s.dense, frames, mapParams(s));
  ASSERT_TRUE(maps.ok()) << maps.error().message();
  std::printf("extracted %zu frames + rest at %d²: %.2f s (bake %.2f, detail %.2f, composite %.2f)\n",
              maps->bakedFrames.size(), kMapSize, maps->seconds, maps->bakeSeconds, maps->detailSeconds,
              maps->compositeSeconds);
  for (double h : maps->hitFraction) EXPECT_GT(h, 0.97);

  const double fRest = normalDetailEnergy(maps->rest.normal, s.foreheadMask);
  const double fComp = normalDetailEnergy(maps->compression.normal, s.foreheadMask);
  const double fStretch = normalDetailEnergy(maps->stretch.normal, s.foreheadMask);
  const double cRest = normalDetailEnergy(maps->rest.normal, s.crowsMask);
  const double cComp = normalDetailEnergy(maps->compression.normal, s.crowsMask);
  const double cStretch = normalDetailEnergy(maps->stretch.normal, s.crowsMask);
  std::printf("composites, normal detail energy (x1e4)  rest / compression / stretch\n");
  std::printf("  forehead    %.3f / %.3f / %.3f  (stretch / rest %.2f)\n", 1e4 * fRest, 1e4 * fComp, 1e4 * fStretch,
              fStretch / fRest);
  std::printf("  crow's feet %.3f / %.3f / %.3f  (compression / rest %.2f)\n", 1e4 * cRest, 1e4 * cComp,
              1e4 * cStretch, cComp / cRest);
  EXPECT_GT(fStretch, 2.0 * fRest);
  EXPECT_GT(cComp, 1.5 * cRest);

  // The bone carrying most of the forehead chose the brows-up key for its stretch frame.
  std::vector<double> foreheadWeight(s.rig.boneCount(), 0.0);
  const std::size_t nv = s.dense.vertexCount();
  for (std::size_t gv = 0; gv < s.rig.vertexCount(); ++gv) {
    // Game vertices are dense vertices (makeGameMesh moves none): the nearest dense vertex is it.
    std::size_t best = 0;
    float bestD = 1e30f;
    for (std::size_t v = 0; v < nv; ++v) {
      const float d = (s.dense.restMesh.positions[v] - s.rig.mesh.positions[gv]).squaredNorm();
      if (d < bestD) {
        bestD = d;
        best = v;
      }
    }
    for (int k = 0; k < s.rig.influences; ++k) {
      foreheadWeight[s.rig.joints[gv * s.rig.influences + k]] += s.forehead[best] * s.rig.weights[gv * s.rig.influences + k];
    }
  }
  const std::size_t foreheadBone =
      static_cast<std::size_t>(std::max_element(foreheadWeight.begin(), foreheadWeight.end()) - foreheadWeight.begin());
  std::printf("forehead bone %zu: compression from '%s', stretch from '%s'\n", foreheadBone,
              keyOfFrame(frames[foreheadBone].compressionFrame), keyOfFrame(frames[foreheadBone].stretchFrame));
  EXPECT_STREQ(keyOfFrame(frames[foreheadBone].stretchFrame), "brows up");

  const auto out = ira::test::outputDir("stress");
  ASSERT_TRUE(saveStressMaps(out / "maps", *maps).ok());
  std::ofstream(out / "maps" / "report.json") << stressReportJson(s.rig, stress.measure, frames, *maps).dump(2);
  saveLinear(out / "forehead_rest_compression_stretch.png",
             crops({&maps->rest.normal, &maps->compression.normal, &maps->stretch.normal}, s.foreheadMask, 8));
  saveLinear(out / "crows_feet_rest_compression_stretch.png",
             crops({&maps->rest.normal, &maps->compression.normal, &maps->stretch.normal}, s.crowsMask, 8));
  image::Image masks(kMapSize, kMapSize, 3);
  for (std::size_t i = 0; i < masks.pixelCount(); ++i) {
    masks.data()[3 * i] = s.foreheadMask[i];
    masks.data()[3 * i + 1] = s.crowsMask[i];
    masks.data()[3 * i + 2] = maps->coverage.data()[i] * 0.3f;
  }
  saveLinear(out / "region_masks.png", masks);
}

}  // namespace
}  // namespace ira::stress
