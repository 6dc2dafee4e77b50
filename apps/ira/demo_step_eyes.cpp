// Demo step 12: the eyes in close-up with and without each feature (notes 3164-3764,
// docs/eyes.md): screen-space reflections off / on, dry / wet, no refraction / parallax /
// physical refraction at a grazing view, caustics off / on under a grazing light, normal / red.
// Each pair is one scene file (settings.eyes) rendered by `ira render`; the caustics are baked
// once with `ira bake caustics` and loaded by every scene (settings.eyes.caustics_atlas). Needs
// ICT-FaceKit's eyes and the Venice probe: with the built-in head only, the step says so and
// renders nothing.

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "cmd_bake_caustics.h"
#include "demo_steps.h"
#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "ira/render/scene.h"
#include "render_scene.h"

namespace ira::cli {

Status runEyesStep(const DemoContext& context, DemoStepRecord& record);

namespace {

// The ICT head's eye region: skin, sockets, eyeballs (eye material) and tear films; a key light,
// the Venice probe; the left eye framed by a long lens.
constexpr const char* kEyeScene = R"({
  "version": 1,
  "description": "ira demo: the left eye of the ICT-FaceKit head in close-up (docs/eyes.md).",
  "materials": [
    {"name": "skin", "type": "skin", "albedo": [0.56, 0.38, 0.30], "reflectance": 0.028, "gloss": 0.337},
    {"name": "eye", "type": "eye", "albedo": [0.85, 0.85, 0.85], "gloss": 0.95}
  ],
  "meshes": [{
    "name": "ict-head", "source": "ict-facekit", "kit": "data:ict-facekit",
    "parts": ["Face", "Head and Neck", "Eye socket left", "Eye socket right", "Eyeball left",
              "Eyeball right", "Lacrimal fluid left", "Lacrimal fluid right"],
    "material": "skin",
    "part_materials": {"Eyeball left": "eye", "Eyeball right": "eye"}
  }],
  "lights": [
    {"name": "key", "type": "directional", "color": [1.0, 0.96, 0.9], "intensity": 3000, "unit": "lux",
     "direction": [-0.45, -0.35, -0.82], "shadow": true, "radius_cm": 2.0}
  ],
  "camera": {"position_cm": [6.0, 4.2, 27.0], "target_cm": [3.2, 3.6, 9.4], "up": [0, 1, 0],
             "focal_length_mm": 180, "sensor_height_mm": 24, "f_stop": 16, "near_cm": 1, "far_cm": 1000},
  "environment": {"type": "cube", "path": "data:hdr-venice-sunset-cubemap-ibl", "face_prefix": "m0_",
                  "irradiance_prefix": "i_", "specular_prefix": "m", "intensity": 1000,
                  "rotation_deg": 0, "background": true},
  "settings": {"width": 480, "height": 270, "exposure_ev100": 9.5, "tone_map_placement": 3, "fps": 30,
               "passes": {"z_prepass": true, "ssao": false, "forward": true, "sss": true,
                          "transparency": true, "tone_map": true, "smaa": true, "dof": false,
                          "bloom": false, "grain": false}}
})";

struct Variant {
  std::string name;
  std::function<void(render::Scene&)> apply;
};

struct Comparison {
  std::string name;
  std::string caption;
  std::vector<Variant> variants;
};

Status strip(const std::vector<std::filesystem::path>& images, const std::filesystem::path& out) {
  std::vector<image::Image> loaded;
  for (const auto& path : images) {
    IRA_TRY_ASSIGN(image::Image im, image::loadImage(path));
    loaded.push_back(std::move(im));
  }
  const int w = loaded[0].width(), h = loaded[0].height(), channels = loaded[0].channels();
  image::Image all(int(loaded.size()) * (w + 4) - 4, h, channels);
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < channels; ++c) all.at(int(i) * (w + 4) + x, y, c) = loaded[i].at(x, y, c);
      }
    }
  }
  return image::saveImage(out, all);
}

}  // namespace

Status runEyesStep(const DemoContext& context, DemoStepRecord& record) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path dir = context.out / record.id;
  const std::filesystem::path kit = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  const bool ict = !kit.empty() && !context.asset("hdr-venice-sunset-cubemap-ibl/m0_px.hdr").empty();
  if (!ict) {
    record.summary = "Skipped: the eye close-ups need ICT-FaceKit's eyeballs and the Venice probe "
                     "(the built-in head has no eyes).";
    return {};
  }
  std::filesystem::create_directories(dir);
  // The caustics, baked once for every scene (ira bake caustics).
  const std::filesystem::path atlas = dir / "caustics_left.exr";
  IRA_TRY(runBakeCaustics(context.dataRoot / "ict-facekit", atlas, "32"));
  record.files.emplace_back(record.id + "/caustics_left.exr",
                            "`ira bake caustics` of ICT's left eye (16 slices + _ambient.exr + .json)");
  const std::filesystem::path templatePath = dir / "scene_template.json";
  IRA_TRY(writeTextAtomic(templatePath, kEyeScene));
  render::SceneLoadOptions load;
  load.dataDir = context.dataRoot;
  IRA_TRY_ASSIGN(render::Scene base, render::loadScene(templatePath, load));
  base.settings.eyes.causticsAtlas = atlas;
  const Vec3f target = base.camera.targetCm;
  auto grazingView = [target](render::Scene& s) {  // 55 degrees to the side
    const float a = 55.0f * float(kPi) / 180.0f;
    s.camera.positionCm = target + 17.8f * Vec3f(std::sin(a), 0.03f, std::cos(a));
  };
  auto grazingLight = [](render::Scene& s) {  // 75 degrees from the eye axis, from the right
    const float g = 75.0f * float(kPi) / 180.0f;
    s.lights[0].direction = Vec3f(-std::sin(g), -0.1f, -std::cos(g));
    s.lights[0].intensity = 6000.0f;
    s.environment.intensity = 200.0f;
  };
  const std::vector<Comparison> comparisons = {
      {"eye_reflections", "Screen-space reflections off / on (the lit face shows in the sclera)",
       {{"off", [](render::Scene& s) { s.settings.eyes.ssr = false; }},
        {"on", [](render::Scene& s) { s.settings.eyes.ssr = true; }}}},
      {"eye_wetness", "Dry / wet: the wetness bump layer (strength up, frequency down)",
       {{"dry", [](render::Scene& s) { s.settings.eyes.wetness = 0.0f; }},
        {"wet", [](render::Scene& s) { s.settings.eyes.wetness = 1.0f; }}}},
      {"eye_refraction", "No refraction / parallax / physical refraction at 55 degrees",
       {{"none", [&](render::Scene& s) { grazingView(s); s.settings.eyes.refraction = render::EyeRefraction::kNone; }},
        {"parallax", [&](render::Scene& s) { grazingView(s); s.settings.eyes.refraction = render::EyeRefraction::kParallax; }},
        {"physical", [&](render::Scene& s) { grazingView(s); s.settings.eyes.refraction = render::EyeRefraction::kPhysical; }}}},
      {"eye_caustics", "Caustics off / on under a grazing light from the right",
       {{"off", [&](render::Scene& s) { grazingLight(s); s.settings.eyes.caustics = false; }},
        {"on", [&](render::Scene& s) { grazingLight(s); s.settings.eyes.caustics = true; }}}},
      {"eye_redness", "Normal / red (sclera 0.6, veins 1.0)",
       {{"normal", [](render::Scene&) {}},
        {"red", [](render::Scene& s) { s.settings.eyes.scleraRedness = 0.6f; s.settings.eyes.veinRedness = 1.0f; }}}},
  };
  const std::string size = context.full ? "960x540" : "480x270";
  int renders = 0;
  for (const Comparison& comparison : comparisons) {
    std::vector<std::filesystem::path> images;
    for (const Variant& variant : comparison.variants) {
      render::Scene scene = base;
      variant.apply(scene);
      const std::string stem = comparison.name + "_" + variant.name;
      IRA_TRY(render::saveScene(dir / (stem + ".json"), scene));
      IRA_TRY(renderSceneFile(dir / (stem + ".json"), dir / (stem + ".png"), size));
      images.push_back(dir / (stem + ".png"));
      ++renders;
    }
    IRA_TRY(strip(images, dir / (comparison.name + ".png")));
    record.images.emplace_back(record.id + "/" + comparison.name + ".png", comparison.caption);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.numbers.emplace_back("eye close-ups rendered", std::to_string(renders) + " at " + size);
  record.numbers.emplace_back("step time", std::to_string(int(seconds + 0.5)) + " s");
  record.summary = "The left eye of the ICT-FaceKit head through `ira render` scene files whose "
                   "settings.eyes switch one feature at a time; caustics from one `ira bake "
                   "caustics` atlas shared by every scene. Each scene file is kept beside its image.";
  return {};
}

}  // namespace ira::cli
