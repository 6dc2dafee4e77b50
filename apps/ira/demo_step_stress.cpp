// Demo step 11: stress-driven detail (notes lines 75, 131-135, 4400-4493; docs/stress.md). The
// face posed by performances/expressive_6s.csv (every 15th frame and its brow raise) and by the
// smile and the squint of performances/speech_8s.csv (expressive_6s has neither: its EyeSquint
// stays below 0.2, CheekSquint and MouthSmile at 0) becomes a small game rig (the built-in
// performance without shared data); `extractStressMaps` bakes its rest / compression / stretch
// map sets against the dense source and its expression skin maps (edge-length stress, the measure
// the GPU computes); then the renderer shows, for the brow raise, the squint and the smile, the
// dense source beside the rig with its stress-blended maps (GPU stress every frame, the rig's
// stress noise as the rest dead zone, no parallax) and the rig with its rest maps only, with
// PSNR / SSIM against the source over the face.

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
#include "ira/stress/stress_noise.h"
#include "ira/stress/stress_sequence.h"
#include "subject.h"

namespace ira::cli {
namespace {

// A moment: the frame of `performance` where `shapes` sum highest (0 = expressive_6s or the
// built-in performance, 1 = speech_8s).
struct Moment {
  const char* name;
  std::vector<const char*> shapes;
  int performance;
};
const std::array<Moment, 3> kMoments = {{
    {"brow raise", {"BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight"}, 0},
    {"squint", {"EyeSquintLeft", "EyeSquintRight", "CheekSquintLeft", "CheekSquintRight"}, 1},
    {"smile", {"MouthSmileLeft", "MouthSmileRight"}, 1},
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

// One performance frame of the rig's sequence: (performance index, frame).
struct SourceFrame {
  int performance;
  int frame;
};

// The rows `frames` of `performances`, the shape columns matched by name into the first one's.
face::Performance selectFrames(const std::vector<const face::Performance*>& performances,
                               const std::vector<SourceFrame>& frames) {
  const face::Performance& first = *performances[0];
  face::Performance out;
  out.fps = first.fps;
  out.shapeNames = first.shapeNames;
  const auto n = static_cast<Eigen::Index>(frames.size());
  out.weights = Eigen::MatrixXf::Zero(n, first.weights.cols());
  out.head = Eigen::MatrixXf::Zero(n, first.head.cols());
  out.leftEye = Eigen::MatrixXf::Zero(n, first.leftEye.cols());
  out.rightEye = Eigen::MatrixXf::Zero(n, first.rightEye.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    const SourceFrame& sf = frames[static_cast<std::size_t>(i)];
    const face::Performance& p = *performances[static_cast<std::size_t>(sf.performance)];
    for (std::size_t c = 0; c < out.shapeNames.size(); ++c) {
      const int column = p.shapeIndex(out.shapeNames[c]);
      if (column >= 0) out.weights(i, static_cast<Eigen::Index>(c)) = p.weights(sf.frame, column);
    }
    if (p.head.cols() == out.head.cols()) out.head.row(i) = p.head.row(sf.frame);
    if (p.leftEye.cols() == out.leftEye.cols()) out.leftEye.row(i) = p.leftEye.row(sf.frame);
    if (p.rightEye.cols() == out.rightEye.cols()) out.rightEye.row(i) = p.rightEye.row(sf.frame);
  }
  return out;
}

}  // namespace

Status runStressStep(const DemoContext& context, DemoStepRecord& record) {
  const auto start = std::chrono::steady_clock::now();
  const std::string dir = record.id + "/";
  const std::filesystem::path ict = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  std::filesystem::path csv, speechCsv;
  if (!context.dataRoot.empty() && std::filesystem::exists(context.dataRoot / "performances/expressive_6s.csv") &&
      std::filesystem::exists(context.dataRoot / "performances/speech_8s.csv")) {
    csv = context.dataRoot / "performances/expressive_6s.csv";
    speechCsv = context.dataRoot / "performances/speech_8s.csv";
  }
  IRA_TRY_ASSIGN(const Subject subject, loadSubject(ict.empty() ? std::filesystem::path() : ict.parent_path().parent_path()));
  face::Performance performance, speech;
  if (!csv.empty()) {
    IRA_TRY_ASSIGN(performance, face::readPerformanceCsv(csv));
    IRA_TRY_ASSIGN(speech, face::readPerformanceCsv(speechCsv));
  } else {
    performance = makeBuiltInPerformance(60);
  }
  // Without shared data every moment comes from the built-in performance.
  const std::vector<const face::Performance*> performances = {&performance, csv.empty() ? &performance : &speech};
  const std::array<std::string, 2> performanceName = {
      csv.empty() ? std::string("the built-in performance") : csv.filename().string(),
      csv.empty() ? std::string("the built-in performance") : speechCsv.filename().string()};
  // Every 15th frame of the first performance plus the three moments make the rig's and the
  // extraction's frames.
  std::vector<SourceFrame> frames;
  for (int f = 0; f < performance.frameCount(); f += 15) frames.push_back({0, f});
  std::array<std::size_t, 3> momentIndex{};
  std::array<float, 3> momentWeight{};
  for (std::size_t m = 0; m < kMoments.size(); ++m) {
    momentIndex[m] = frames.size();
    const int which = kMoments[m].performance;
    const auto [frame, sum] = peak(*performances[static_cast<std::size_t>(which)], kMoments[m].shapes);
    frames.push_back({which, frame});
    momentWeight[m] = sum;
  }
  rig::FaceSequenceOptions sequenceOptions;
  sequenceOptions.region = ict.empty() ? rig::FaceRegionSubset::kAll : rig::FaceRegionSubset::kFace;
  IRA_TRY_ASSIGN(const rig::MeshSequence dense,
                 rig::makeFaceSequence(subject.model, selectFrames(performances, frames), sequenceOptions));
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
  const stress::StressSequence rigStress = stress::measureStressSequence(rig, measure);
  const std::vector<stress::BoneStressFrames> chosen = stress::selectStressFrames(rigStress, rig);
  // The rest dead zone: the rig's stress noise against the motion it was solved from.
  const float deadZone = stress::stressNoiseRms(rigStress, stress::measureStressSequence(moved, measure));
  stress::StressMapParams mapParams;
  mapParams.width = mapParams.height = skin.size;
  mapParams.detail = stress::skinMapDetail(neutral, dense, skin);
  IRA_TRY_ASSIGN(const stress::StressMaps maps, stress::extractStressMaps(rig, dense, chosen, mapParams));

  render::ContextParams contextParams;
  IRA_TRY_ASSIGN(auto vulkan, render::VulkanContext::create(contextParams));
  const auto size = static_cast<std::uint32_t>(context.previewSize());
  constexpr float kStressRange = 0.2f;
  IRA_TRY_ASSIGN(auto comparison,
                 stress::StressComparison::create(*vulkan, dense, rig, maps, neutral, skin, size,
                                                  {.range = kStressRange,
                                                   .deadZone = std::min(deadZone, 0.5f * kStressRange),
                                                   .parallax = false}));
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
    const SourceFrame& sf = frames[momentIndex[m]];
    record.images.emplace_back(file, std::string(kMoments[m].name) + " (" +
                                         performanceName[static_cast<std::size_t>(sf.performance)] + " frame " +
                                         std::to_string(sf.frame) + ", shape weights summing to " +
                                         fixed(momentWeight[m], 2) +
                                         "), left to right: dense source, rig with stress maps, rig with rest maps "
                                         "only (PSNR " + fixed(s.psnrStress, 2) + " / " + fixed(s.psnrRest, 2, "dB") + ")");
  }
  comparison.reset();
  record.summary =
      "The face posed by " +
      (csv.empty() ? std::string("a built-in performance")
                   : csv.filename().string() + " (its brow raise) and " + speechCsv.filename().string() +
                         " (its smile and squint)") +
      " became a " + std::to_string(rig.boneCount()) + "-bone game rig; its rest, compression and stretch map sets were "
      "baked against the dense source and its expression skin maps at the frames of maximum compression and "
      "stretch per bone (edge-length stress), and composited by the skinning weights (notes 4446-4493). At run "
      "time the GPU measures the stress of the skinned positions every frame and the forward pass blends the "
      "three sets per pixel (normal and albedo; notes 131-135), with the rig's measured stress noise as a rest "
      "dead zone; parallax by the displacement sets is off (it measured worse than none, docs/stress.md).";
  record.numbers = {
      {"rig", withThousands(rig.vertexCount()) + " vertices, " + std::to_string(rig.boneCount()) + " bones"},
      {"maps", std::to_string(skin.size) + "^2, " + std::to_string(maps.bakedFrames.size()) + " frames baked"},
      {"PSNR stress / rest only", fixed(psnrStress, 2) + " / " + fixed(psnrRest, 2, "dB")},
      {"SSIM stress / rest only", fixed(ssimStress, 4) + " / " + fixed(ssimRest, 4)},
      {"rest dead zone (rig stress noise)", fixed(deadZone, 4)},
      {"time", fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1, "s")},
  };
  return {};
}

}  // namespace ira::cli
