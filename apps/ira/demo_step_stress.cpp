// Demo step 11: stress-driven detail (notes lines 75, 131-135, 4400-4493; docs/stress.md). The
// face posed by performances/expressive_6s.csv (the built-in performance without shared data)
// becomes a small game rig; `extractStressMaps` bakes its rest / compression / stretch map sets
// against the dense source and its expression skin maps (edge-length stress, the measure the GPU
// computes); then the renderer shows, for a brow raise, a squint and a smile of the performance,
// the dense source beside the rig with its stress-blended maps (GPU stress every frame) and the
// rig with its rest maps only, with PSNR / SSIM against the source over the face.

#include <algorithm>
#include <array>
#include <chrono>

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/log.h"
#include "ira/face/performance_csv.h"
#include "ira/image/image_io.h"
#include "ira/rig/face_sequence.h"
#include "ira/rig/game_mesh.h"
#include "ira/rig/skinning_decomposition.h"
#include "ira/render/vk/vulkan_context.h"
#include "ira/stress/gpu/stress_comparison.h"
#include "ira/stress/skin_detail.h"
#include "ira/stress/stress_frames.h"
#include "ira/stress/stress_sequence.h"
#include "subject.h"

namespace ira::cli {
namespace {

// A moment of the performance: the frame where `shapes` sum highest; when the performance never
// uses them (expressive_6s.csv has no squint or smile columns above 0), the closest shapes it has.
struct Moment {
  const char* name;
  std::vector<const char*> shapes;
  const char* fallbackName;
  std::vector<const char*> fallback;
};
const std::array<Moment, 3> kMoments = {{
    {"brow raise", {"BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight"}, "", {}},
    {"squint", {"EyeSquintLeft", "EyeSquintRight", "CheekSquintLeft", "CheekSquintRight"},
     "no squint in the performance: brows down + nose sneer",
     {"BrowDownLeft", "BrowDownRight", "NoseSneerLeft", "NoseSneerRight"}},
    {"smile", {"MouthSmileLeft", "MouthSmileRight"}, "no smile in the performance: mouth stretch + upper lip up",
     {"MouthStretchLeft", "MouthStretchRight", "MouthUpperUpLeft", "MouthUpperUpRight"}},
}};

// (frame, peak sum) of the shapes' sum; frame = the middle one when they are absent.
std::pair<int, float> peak(const face::Performance& p, const std::vector<const char*>& shapes) {
  int best = p.frameCount() / 2;
  float bestSum = 0.0f;
  for (int f = 0; f < p.frameCount(); ++f) {
    float sum = 0.0f;
    for (const char* s : shapes) {
      const int column = p.shapeIndex(s);
      if (column >= 0) sum += p.weights(f, column);
    }
    if (sum > bestSum) {
      bestSum = sum;
      best = f;
    }
  }
  return {best, bestSum};
}

// The moment's frame and a note on which shapes chose it.
std::pair<int, std::string> momentFrame(const face::Performance& p, const Moment& m) {
  const auto [frame, sum] = peak(p, m.shapes);
  if (sum > 0.05f || m.fallback.empty()) return {frame, ""};
  return {peak(p, m.fallback).first, m.fallbackName};
}

// Rows `frames` of p.
face::Performance selectFrames(const face::Performance& p, const std::vector<int>& frames) {
  face::Performance out;
  out.fps = p.fps;
  out.shapeNames = p.shapeNames;
  const auto n = static_cast<Eigen::Index>(frames.size());
  auto rows = [&](const Eigen::MatrixXf& m) {
    Eigen::MatrixXf r(n, m.cols());
    for (Eigen::Index i = 0; i < n; ++i) r.row(i) = m.row(frames[static_cast<std::size_t>(i)]);
    return r;
  };
  out.weights = rows(p.weights);
  out.head = rows(p.head);
  out.leftEye = rows(p.leftEye);
  out.rightEye = rows(p.rightEye);
  return out;
}

}  // namespace

Status runStressStep(const DemoContext& context, DemoStepRecord& record) {
  const auto start = std::chrono::steady_clock::now();
  const std::string dir = record.id + "/";
  const std::filesystem::path ict = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  std::filesystem::path csv;
  if (!context.dataRoot.empty() && std::filesystem::exists(context.dataRoot / "performances/expressive_6s.csv")) {
    csv = context.dataRoot / "performances/expressive_6s.csv";
  }
  IRA_TRY_ASSIGN(const Subject subject, loadSubject(ict.empty() ? std::filesystem::path() : ict.parent_path().parent_path()));
  face::Performance performance;
  if (!csv.empty()) {
    IRA_TRY_ASSIGN(performance, face::readPerformanceCsv(csv));
  } else {
    performance = makeBuiltInPerformance(60);
  }
  // The three moments, plus every 15th frame, make the rig's and the extraction's frames.
  std::vector<int> frames;
  for (int f = 0; f < performance.frameCount(); f += 15) frames.push_back(f);
  std::array<std::size_t, 3> momentIndex{};
  std::array<std::string, 3> momentNote;
  for (std::size_t m = 0; m < kMoments.size(); ++m) {
    momentIndex[m] = frames.size();
    auto [frame, note] = momentFrame(performance, kMoments[m]);
    frames.push_back(frame);
    momentNote[m] = note;
  }
  rig::FaceSequenceOptions sequenceOptions;
  sequenceOptions.region = ict.empty() ? rig::FaceRegionSubset::kAll : rig::FaceRegionSubset::kFace;
  IRA_TRY_ASSIGN(const rig::MeshSequence dense,
                 rig::makeFaceSequence(subject.model, selectFrames(performance, frames), sequenceOptions));
  rig::GameMeshParams gameParams;
  gameParams.targetVertexCount = ict.empty() ? 1500 : 2000;
  IRA_TRY_ASSIGN(const mesh::Mesh game, rig::makeGameMesh(dense.restMesh, gameParams));
  IRA_TRY_ASSIGN(const rig::MeshSequence moved, rig::transferSequence(dense, game));
  rig::SkinningParams skinning;
  skinning.bones = ict.empty() ? 12 : 24;
  skinning.maxIterations = 10;
  IRA_TRY_ASSIGN(const rig::SkinningResult solved, rig::decomposeSkinning(moved, skinning));
  const rig::SkinnedRig& rig = solved.rig;
  logInfo("  stress: rig {} vertices, {} bones, RMSE {:.3f} mm", rig.vertexCount(), rig.boneCount(),
          solved.rmseHistoryMm.back());

  const std::size_t nv = dense.vertexCount();
  const Eigen::MatrixXf regions = subject.regions.weights.rows() >= static_cast<Eigen::Index>(nv)
                                      ? Eigen::MatrixXf(subject.regions.weights.topRows(static_cast<Eigen::Index>(nv)))
                                      : Eigen::MatrixXf();
  face::SkinMapParams skin;
  skin.size = ict.empty() ? 256 : (context.full ? 1024 : 512);
  const face::SkinMaps neutral = face::makeSkinMaps(dense.restMesh, regions.size() ? &regions : nullptr, skin);
  stress::StressParams measure;
  measure.measure = stress::StressMeasure::kEdgeLengthRatio;  // the GPU's measure
  const std::vector<stress::BoneStressFrames> chosen =
      stress::selectStressFrames(stress::measureStressSequence(rig, measure), rig);
  stress::StressMapParams mapParams;
  mapParams.width = mapParams.height = skin.size;
  mapParams.detail = stress::skinMapDetail(neutral, dense, skin);
  IRA_TRY_ASSIGN(const stress::StressMaps maps, stress::extractStressMaps(rig, dense, chosen, mapParams));

  render::ContextParams contextParams;
  IRA_TRY_ASSIGN(auto vulkan, render::VulkanContext::create(contextParams));
  const auto size = static_cast<std::uint32_t>(context.previewSize());
  constexpr float kStressRange = 0.2f;
  IRA_TRY_ASSIGN(auto comparison,
                 stress::StressComparison::create(*vulkan, dense, rig, maps, neutral, skin, size, kStressRange));
  double psnrStress = 0, psnrRest = 0, ssimStress = 0, ssimRest = 0;
  for (std::size_t m = 0; m < kMoments.size(); ++m) {
    IRA_TRY_ASSIGN(const stress::CompareFrame images, comparison->render(momentIndex[m]));
    const stress::CompareScores s = stress::StressComparison::score(images);
    psnrStress += s.psnrStress / 3.0;
    psnrRest += s.psnrRest / 3.0;
    ssimStress += s.ssimStress / 3.0;
    ssimRest += s.ssimRest / 3.0;
    std::string file = std::string(kMoments[m].name);
    std::replace(file.begin(), file.end(), ' ', '_');
    file = dir + file + ".png";
    IRA_TRY(image::saveImage(context.out / file,
                             stress::sideBySide({&images.source, &images.stressed, &images.restOnly})));
    record.images.emplace_back(file, std::string(kMoments[m].name) + " (frame " +
                                         std::to_string(frames[momentIndex[m]]) +
                                         (momentNote[m].empty() ? "" : "; " + momentNote[m]) +
                                         "), left to right: dense source, rig with stress maps, rig with rest maps "
                                         "only (PSNR " + fixed(s.psnrStress, 2) + " / " + fixed(s.psnrRest, 2, "dB") + ")");
  }
  comparison.reset();
  record.summary =
      "The face posed by " + (csv.empty() ? std::string("a built-in performance") : csv.filename().string()) +
      " became a " + std::to_string(rig.boneCount()) + "-bone game rig; its rest, compression and stretch map sets were "
      "baked against the dense source and its expression skin maps at the frames of maximum compression and "
      "stretch per bone (edge-length stress), and composited by the skinning weights (notes 4446-4493). At run "
      "time the GPU measures the stress of the skinned positions every frame and the forward pass blends the "
      "three sets per pixel (normal, albedo and parallax from displacement; notes 131-135).";
  record.numbers = {
      {"rig", withThousands(rig.vertexCount()) + " vertices, " + std::to_string(rig.boneCount()) + " bones"},
      {"maps", std::to_string(skin.size) + "^2, " + std::to_string(maps.bakedFrames.size()) + " frames baked"},
      {"PSNR stress / rest only", fixed(psnrStress, 2) + " / " + fixed(psnrRest, 2, "dB")},
      {"SSIM stress / rest only", fixed(ssimStress, 4) + " / " + fixed(ssimRest, 4)},
      {"time", fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1, "s")},
  };
  return {};
}

}  // namespace ira::cli
