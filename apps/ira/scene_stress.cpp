#include "scene_stress.h"

#include <filesystem>

#include "ira/image/image_io.h"

namespace ira::cli {

Expected<SceneStressMaps> loadSceneStressMaps(const render::SceneMaterial& scene) {
  SceneStressMaps out;
  if (scene.stressMaps.empty()) return out;
  const char* sets[] = {"rest", "compression", "stretch"};
  auto read = [&](const std::string& name, bool required, image::Image& into) -> Status {
    const std::filesystem::path path = scene.stressMaps / name;
    if (!std::filesystem::exists(path)) {
      if (!required) return {};
      return Error::invalidInput("stress map is missing (run `ira stress extract`)").inFile(path);
    }
    image::LoadOptions linear;
    linear.colorSpace = image::ColorSpace::kLinear;
    IRA_TRY_ASSIGN(into, image::loadImage(path, linear));
    return {};
  };
  for (int s = 0; s < 3; ++s) {
    IRA_TRY(read(std::string(sets[s]) + "_normal.exr", true, out.normal[s]));
    IRA_TRY(read(std::string(sets[s]) + "_displacement.exr", true, out.displacement[s]));
    IRA_TRY(read(std::string(sets[s]) + "_albedo.exr", false, out.albedo[s]));
  }
  const int albedos = int(!out.albedo[0].empty()) + int(!out.albedo[1].empty()) + int(!out.albedo[2].empty());
  if (albedos != 0 && albedos != 3) {
    return Error::invalidInput("stress albedo maps: all three sets or none").inFile(scene.stressMaps);
  }
  return out;
}

void applySceneStress(const render::SceneMaterial& scene, const SceneStressMaps& maps, render::Material& material) {
  if (!maps.loaded()) return;
  for (int s = 0; s < 3; ++s) {
    material.stress.normal[s] = &maps.normal[s];
    material.stress.displacement[s] = &maps.displacement[s];
    material.stress.albedo[s] = maps.albedo[s].empty() ? nullptr : &maps.albedo[s];
  }
  material.stress.compressionRange = scene.stressCompressionRange;
  material.stress.stretchRange = scene.stressStretchRange;
  material.stress.enabled = scene.stressBlend;
  material.stress.parallax = scene.stressParallaxScale > 0.0f;
  material.stress.parallaxScale = scene.stressParallaxScale;
  material.stress.deadZone = scene.stressDeadZone;
}

}  // namespace ira::cli
