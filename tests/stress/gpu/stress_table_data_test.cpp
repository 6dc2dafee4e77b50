// The must-show table of stress-driven detail (docs/stress.md): on 12 frames of
// performances/expressive_6s.csv (every 15th), the game rig rendered with its stress-blended
// maps is closer to the dense posed source (ICT-FaceKit's face region through the blendshape rig,
// with the expression variants of its skin maps) than the game rig with its rest maps only: PSNR
// and SSIM over the face, same camera and lights. Reduced sizes to stay fast: a 1500-vertex,
// 16-bone rig and 256² maps (`ira stress extract` and the bench run the 70-bone / 2K case), 256²
// renders. The GPU stress (edge length) is the measure the maps were extracted with. The blend's
// rest dead zone is the rig's measured stress noise (stressNoiseRms against the transferred dense
// motion); parallax is off (docs/stress.md: parallax by the baked displacement makes even the rest
// pose worse, 41.29 -> 41.01 dB at frame 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "ict_kit_no_identities.h"
#include "ira/core/timer.h"
#include "ira/face/face_regions.h"
#include "ira/face/performance_csv.h"
#include "ira/image/image_io.h"
#include "ira/rig/face_sequence.h"
#include "ira/rig/game_mesh.h"
#include "ira/rig/skinning_decomposition.h"
#include "ira/stress/skin_detail.h"
#include "ira/stress/stress_frames.h"
#include "ira/stress/stress_noise.h"
#include "ira/stress/gpu/stress_comparison.h"
#include "ira/stress/stress_sequence.h"
#include "test_data.h"
#include "vk_fixture.h"

namespace ira::stress {
namespace {

constexpr int kStep = 15;        // frames of the 30 fps performance between samples
constexpr int kMapSize = 256;
constexpr std::uint32_t kImage = 256;
constexpr float kStressRange = 0.2f;  // log units of edge-length stress for the full sets
constexpr int kMinFramesCloser = 10;  // the must-show: stress maps closer on at least 10 frames

face::Performance everyNth(const face::Performance& p, int step) {
  face::Performance out;
  out.fps = p.fps / step;
  out.shapeNames = p.shapeNames;
  const int n = (p.frameCount() + step - 1) / step;
  auto rows = [&](const Eigen::MatrixXf& m) {
    Eigen::MatrixXf r(n, m.cols());
    for (int i = 0; i < n; ++i) r.row(i) = m.row(i * step);
    return r;
  };
  out.weights = rows(p.weights);
  out.head = rows(p.head);
  out.leftEye = rows(p.leftEye);
  out.rightEye = rows(p.rightEye);
  return out;
}

using StressTable = render::test::VulkanTest;

TEST_F(StressTable, StressMapsBringTheRigCloserToTheDenseSource) {
  Timer timer;
  const face::FaceModel& model = ira::test::ictKitWithoutIdentities();
  auto performance = face::readPerformanceCsv(ira::test::dataPath("performances") / "expressive_6s.csv");
  ASSERT_TRUE(performance) << performance.error().message();
  auto dense = rig::makeFaceSequence(model, everyNth(*performance, kStep));
  ASSERT_TRUE(dense) << dense.error().message();
  rig::GameMeshParams gp;
  gp.targetVertexCount = 1500;
  auto game = rig::makeGameMesh(dense->restMesh, gp);
  ASSERT_TRUE(game);
  auto moved = rig::transferSequence(*dense, *game);
  ASSERT_TRUE(moved);
  rig::SkinningParams sp;
  sp.bones = 16;
  sp.maxIterations = 8;
  auto solved = rig::decomposeSkinning(*moved, sp);
  ASSERT_TRUE(solved) << solved.error().message();
  const rig::SkinnedRig& rig = solved->rig;
  std::printf("%zu frames; rig %zu vertices, %zu bones, RMSE %.3f mm (%.1f s)\n", dense->frameCount(),
              rig.vertexCount(), rig.boneCount(), solved->rmseHistoryMm.back(), timer.seconds());

  const face::FaceRegions regions = face::computeFaceRegions(model.neutral, model.landmarks68, *model.part("Face"));
  const Eigen::MatrixXf weights = regions.weights.topRows(static_cast<Eigen::Index>(dense->vertexCount()));
  face::SkinMapParams skin;
  skin.size = kMapSize;
  const face::SkinMaps neutral = face::makeSkinMaps(dense->restMesh, &weights, skin);
  StressParams measure;
  measure.measure = StressMeasure::kEdgeLengthRatio;  // what the GPU computes at run time
  const StressSequence rigStress = measureStressSequence(rig, measure);
  const std::vector<BoneStressFrames> frames = selectStressFrames(rigStress, rig);
  // The rig's stress noise: its vertex stress against that of the motion it was solved from.
  const float deadZone = stressNoiseRms(rigStress, measureStressSequence(*moved, measure));
  std::printf("rig stress noise (RMS vs the transferred dense motion) %.4f = the blend's dead zone\n", deadZone);
  ASSERT_GT(deadZone, 0.0f);
  ASSERT_LT(deadZone, kStressRange);
  StressMapParams mp;
  mp.width = mp.height = kMapSize;
  mp.detail = skinMapDetail(neutral, *dense, skin);
  auto maps = extractStressMaps(rig, *dense, frames, mp);
  ASSERT_TRUE(maps) << maps.error().message();
  std::printf("extracted %zu frames + rest at %d^2 in %.1f s (total %.1f s)\n", maps->bakedFrames.size(), kMapSize,
              maps->seconds, timer.seconds());

  auto compare = StressComparison::create(ctx(), *dense, rig, *maps, neutral, skin, kImage,
                                          {.range = kStressRange, .deadZone = deadZone, .parallax = false});
  ASSERT_TRUE(compare) << compare.error().message();
  std::printf("frame  PSNR stress  PSNR rest  SSIM stress  SSIM rest  mean|s|  w_comp  w_str  (dB over the face, %u px)\n",
              kImage);
  double psnrStress = 0, psnrRest = 0, ssimStress = 0, ssimRest = 0;
  std::size_t better = 0;
  const auto out = ira::test::outputDir("stress");
  std::ofstream table(out / "stress_table.txt");
  for (std::size_t f = 0; f < dense->frameCount(); ++f) {
    auto images = (*compare)->render(f);
    ASSERT_TRUE(images) << images.error().message();
    const CompareScores s = StressComparison::score(*images);
    // The frame's rig stress and mean blend weights over the vertices (CPU, as the GPU blends).
    double meanAbs = 0, wc = 0, ws = 0;
    for (std::size_t v = 0; v < rigStress.vertexCount; ++v) {
      const float x = rigStress.value[f * rigStress.vertexCount + v];
      const float shrunk = x < 0 ? std::min(x + deadZone, 0.0f) : std::max(x - deadZone, 0.0f);
      meanAbs += std::abs(x);
      wc += std::clamp(-shrunk / (kStressRange - deadZone), 0.0f, 1.0f);
      ws += std::clamp(shrunk / (kStressRange - deadZone), 0.0f, 1.0f);
    }
    const double nv = double(rigStress.vertexCount);
    char line[200];
    std::snprintf(line, sizeof(line), "%5zu  %11.2f  %9.2f  %11.4f  %9.4f  %7.4f  %6.3f  %5.3f\n", f * kStep, s.psnrStress,
                  s.psnrRest, s.ssimStress, s.ssimRest, meanAbs / nv, wc / nv, ws / nv);
    std::fputs(line, stdout);
    table << line;
    psnrStress += s.psnrStress;
    psnrRest += s.psnrRest;
    ssimStress += s.ssimStress;
    ssimRest += s.ssimRest;
    better += s.psnrStress > s.psnrRest;
    ASSERT_TRUE(image::saveImage(out / ("compare_" + std::to_string(f * kStep) + ".png"),
                                 sideBySide({&images->source, &images->stressed, &images->restOnly}))
                    .ok());
  }
  const double n = double(dense->frameCount());
  std::printf(" mean  %11.2f  %9.2f  %11.4f  %9.4f   stress better on %zu of %zu frames (%.1f s)\n", psnrStress / n,
              psnrRest / n, ssimStress / n, ssimRest / n, better, dense->frameCount(), timer.seconds());
  ASSERT_GE(dense->frameCount(), 12u);
  EXPECT_GE(better, std::size_t(kMinFramesCloser));
  EXPECT_GT(psnrStress, psnrRest);
  EXPECT_GT(ssimStress, ssimRest);
}

}  // namespace
}  // namespace ira::stress
