// ira_bench_eyes: the eye passes' GPU cost (issue 6) at 1280x720 with the face in close-up: the
// ICT-FaceKit head with both eyeball shells in the "eyes" pass (physical refraction, caustics,
// reflection occlusion) and the left tear film in the "transparency" pass. Per-pass GPU ms
// (timestamps), median of 8 frames after 2 warm-up frames.
//   build/release/bench/render/ira_bench_eyes [out.json]
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/bake/eye_caustics.h"
#include "ira/core/atomic_file.h"
#include "ira/face/eye_geometry.h"
#include "ira/face/eye_maps.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/part_faces_mesh.h"
#include "ira/render/deform/tear_film_blend.h"
#include "ira/render/passes/eye_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/shading/tone_map.h"
#include "ira/render/vk/vulkan_context.h"

namespace {

int fail(const std::string& message) {
  std::cerr << "ira_bench_eyes: " << message << "\n";
  return 1;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}


}  // namespace

int main(int argc, char** argv) {
  using namespace ira;
  const char* env = std::getenv("IRA_DATA");
  const std::filesystem::path data = env && *env ? env : IRA_BENCH_DATA_DIR;
  face::IctLoadOptions load;
  load.identities = false;
  auto kit = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!kit) return fail(kit.error().message());
  render::ContextParams params;
  params.validation = false;
  auto ctx = render::VulkanContext::create(params);
  if (!ctx) return fail(ctx.error().message());
  auto renderer = render::Renderer::create(**ctx, {1280, 720});
  if (!renderer) return fail(renderer.error().message());
  render::Material skin;
  skin.albedo = {0.62f, 0.45f, 0.38f};
  for (const char* name : {"Face", "Head and Neck", "Eye socket left", "Eye socket right"}) {
    if (auto added = (*renderer)->addMesh(face::partFacesMesh(*kit, {name}), skin); !added) {
      return fail(added.error().message());
    }
  }
  auto* eyes = dynamic_cast<render::EyePass*>((*renderer)->passes().find("eyes"));
  if (eyes == nullptr) return fail("no eyes pass");
  face::EyeGeometry left;
  for (int side = 0; side < 2; ++side) {
    auto geometry = face::measureEyeGeometry(*kit, kit->neutral.positions, side == 0);
    if (!geometry) return fail(geometry.error().message());
    if (side == 0) left = *geometry;
    render::Material eyeMaterial;
    eyeMaterial.eye = side;
    eyeMaterial.castsShadow = false;
    const char* shell = side == 0 ? "Sclera left" : "Sclera right";
    if (auto added = (*renderer)->addMesh(face::partFacesMesh(*kit, {shell}), eyeMaterial);
        !added) {
      return fail(added.error().message());
    }
    render::EyeParams& eye = eyes->eye(side);
    eye.enabled = true;
    eye.centre = geometry->centre;
    eye.front = geometry->front;
    eye.limbusRadius = geometry->limbusRadius;
    eye.irisPlane = geometry->irisPlane;
    eye.eyeRadius = geometry->eyeRadius;
  }
  if (auto s = eyes->setMaps(**ctx, face::makeIrisMap(), face::makeScleraMap()); !s) {
    return fail(s.error().message());
  }
  bake::EyeCausticsParams bakeParams;
  bakeParams.eye.corneaRadius = left.corneaRadius;
  bakeParams.eye.limbusRadius = left.limbusRadius;
  bakeParams.eye.irisDepth = std::max(left.apex - left.irisPlane, bakeParams.eye.capHeight());
  bakeParams.eye.pupilRadius = 0.35f * left.limbusRadius;
  const bake::EyeCausticsVolume volume = bake::bakeEyeCaustics(bakeParams);
  if (auto s = eyes->setCaustics(**ctx, volume.slices, volume.ambient, bakeParams.maxInclination);
      !s) {
    return fail(s.error().message());
  }
  render::Material film;
  film.tearFilm = true;
  const mesh::Mesh filmMesh = face::partFacesMesh(*kit, {"Lacrimal fluid left"});
  auto added = (*renderer)->addMesh(filmMesh, film);
  if (!added) return fail(added.error().message());
  // The film's wetness blendshape on the GPU each frame (deform/tear_film_blend.h).
  auto dry = face::dryTearFilm(*kit, kit->neutral.positions, left, true);
  if (!dry) return fail(dry.error().message());
  auto blend = render::TearFilmBlend::create(**ctx, filmMesh, *dry, (*renderer)->gpuMesh(*added));
  if (!blend) return fail(blend.error().message());
  render::TearFilmBlend* b = blend->get();
  b->setWetness(0.7f);
  (*renderer)->addComputeStep([b](VkCommandBuffer cmd) { b->record(cmd); });
  render::FrameInput input;
  const Vec3f target = left.centre + 1.3f * left.front;
  input.camera.position = target + Vec3f(2.0f, 0.5f, 9.0f);
  input.camera.target = target;
  input.camera.verticalFovDegrees = 20.0f;
  input.camera.nearCm = 2.0f;
  input.camera.farCm = 40.0f;
  input.lights = {render::shading::makeDirectionalLight(Vec3f(-0.4f, -0.3f, -1.0f).normalized(),
                                                        Vec3f::Ones(), 1500.0f)};
  input.exposure = render::shading::exposureFromEv100(9.5f);
  std::vector<std::pair<std::string, std::vector<double>>> passes;
  std::vector<double> eyesWithSsr;  // the eyes pass with screen-space reflections on
  for (int f = 0; f < 16; ++f) {
    eyes->ssr().enabled = f >= 10;
    if (f >= 10) {
      if (auto s = (*renderer)->render(input); !s) return fail(s.error().message());
      if (f < 12) continue;
      for (const auto& [name, ms] : (*renderer)->lastFrame().gpu.passes) {
        if (name == "eyes") eyesWithSsr.push_back(ms);
      }
      continue;
    }
    if (auto s = (*renderer)->render(input); !s) return fail(s.error().message());
    if (f < 2) continue;
    for (const auto& [name, ms] : (*renderer)->lastFrame().gpu.passes) {
      auto it = std::find_if(passes.begin(), passes.end(),
                             [&](const auto& e) { return e.first == name; });
      if (it == passes.end()) it = passes.insert(passes.end(), {name, {}});
      it->second.push_back(ms);
    }
  }
  nlohmann::ordered_json passJson = nlohmann::ordered_json::object();
  double total = 0.0;
  for (const auto& [name, values] : passes) {
    passJson[name] = median(values);
    total += median(values);
  }
  nlohmann::ordered_json report = {{"device", (*ctx)->deviceName()},
                                   {"size", "1280x720"},
                                   {"statistic", "median of 8 frames"},
                                   {"view", "left eye close-up, 20 degree field of view"},
                                   {"gpu_pass_ms", passJson},
                                   {"gpu_total_ms", total},
                                   {"eyes_with_ssr_ms", median(eyesWithSsr)},
                                   {"eyes_with_ssr_statistic", "median of 4 frames"}};
  const std::string text = report.dump(2) + "\n";
  std::cout << text;
  if (argc > 1) {
    if (auto s = writeTextAtomic(argv[1], text); !s) return fail(s.error().message());
  }
  return 0;
}
