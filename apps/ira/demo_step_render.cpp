// Demo step 10: the digital human rendered in real time (notes 1242-4250): the ICT-FaceKit head
// through the Vulkan renderer with every pass of the notes' frame — shadow maps with PCSS, SSAO,
// the skin BRDF with microstructure and cavity, separable SSS, transmittance, the eyes pass and
// the tear films, filmic tone mapping, SMAA, bloom and film grain — next to the same head with
// plain shading (Lambert + specular, no SSS, no shadows, no eye shading), and an eye close-up.
// The scene files are written beside the images, so `ira render STEP/scene_full.json` re-renders
// them. Without ICT-FaceKit the built-in head is rendered from an OBJ.
// The notes' on/off comparisons (side by side, smaller): plain shading vs full skin, one specular
// lobe vs two, no SSS vs SSS, single- vs multi-sample transmittance (backlit), for the ICT head
// and the Lee Perry-Smith head (docs/scenes/lee-perry-smith.json; skipped without its data), and
// ambient SSS from SH off / on for the Lee Perry-Smith head (SH4 baked at load).

#include <chrono>
#include <functional>

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "ira/mesh/obj_io.h"
#include "ira/render/scene.h"
#include "render_scene.h"
#include "subject.h"

namespace ira::cli {
namespace {

// docs/scenes/ict-head.json, without the performance.
constexpr const char* kIctScene = R"({
  "version": 1,
  "description": "ira demo: the ICT-FaceKit head with skin and eye materials, a key light with PCSS shadows, a rim light and the Venice sunset probe.",
  "materials": [
    {"name": "skin", "type": "skin", "albedo": [0.56, 0.38, 0.30], "reflectance": 0.028, "gloss": 0.337},
    {"name": "eye", "type": "eye", "albedo": [0.85, 0.85, 0.85], "gloss": 0.95},
    {"name": "mouth", "type": "default", "albedo": [0.45, 0.16, 0.15], "gloss": 0.4},
    {"name": "teeth", "type": "default", "albedo": [0.85, 0.82, 0.74], "gloss": 0.7}
  ],
  "meshes": [{
    "name": "ict-head", "source": "ict-facekit", "kit": "data:ict-facekit",
    "parts": ["Face", "Head and Neck", "Mouth socket", "Eye socket left", "Eye socket right",
              "Gums and tongue", "Teeth", "Eyeball left", "Eyeball right",
              "Lacrimal fluid left", "Lacrimal fluid right"],
    "material": "skin",
    "part_materials": {"Eyeball left": "eye", "Eyeball right": "eye", "Mouth socket": "mouth",
                       "Gums and tongue": "mouth", "Teeth": "teeth"}
  }],
  "lights": [
    {"name": "key", "type": "directional", "color": [1.0, 0.96, 0.9], "intensity": 1500, "unit": "lux",
     "direction": [-0.45, -0.35, -0.82], "shadow": true, "radius_cm": 2.0},
    {"name": "rim", "type": "spot", "color": [0.8, 0.87, 1.0], "intensity": 400, "unit": "cd",
     "position_cm": [60, 40, -70], "target_cm": [0, 3, 0], "inner_angle_deg": 15, "outer_angle_deg": 25,
     "shadow": false, "radius_cm": 3.0}
  ],
  "camera": {"position_cm": [0, 3, 62], "target_cm": [0, 3, 8], "up": [0, 1, 0],
             "focal_length_mm": 50, "sensor_height_mm": 24, "f_stop": 5.6, "near_cm": 1, "far_cm": 1000},
  "environment": {"type": "cube", "path": "data:hdr-venice-sunset-cubemap-ibl", "face_prefix": "m0_",
                  "irradiance_prefix": "i_", "specular_prefix": "m", "intensity": 1000,
                  "rotation_deg": 0, "background": true},
  "settings": {"width": 960, "height": 540, "exposure_ev100": 9.5, "tone_map_placement": 3, "fps": 30,
               "passes": {"z_prepass": true, "ssao": true, "forward": true, "sss": true,
                          "transparency": true, "tone_map": true, "smaa": true, "dof": false,
                          "bloom": true, "grain": true}}
})";

// docs/scenes/lee-perry-smith.json (the scan with its away3d maps), at the demo's size.
constexpr const char* kLpsScene = R"({
  "version": 1,
  "description": "ira demo: Lee Perry-Smith head scan (Infinite-Realities, CC BY 3.0; 'Infinite, 3D Head Scan by Lee Perry-Smith is licensed under a Creative Commons Attribution 3.0 Unported License. Based on a work at www.triplegangers.com.') with its away3d albedo, normal, specular and AO maps; scale 4 (docs/scenes/lee-perry-smith.json).",
  "materials": [
    {"name": "lps-skin", "type": "skin",
     "albedo_map": "data:lee-perry-smith-head/away3d/head_diffuse.jpg",
     "normal_map": "data:lee-perry-smith-head/away3d/head_normals.jpg", "normal_space": "tangent",
     "specular_map": "data:lee-perry-smith-head/away3d/head_specular.jpg",
     "ao_map": "data:lee-perry-smith-head/away3d/head_AO.jpg",
     "reflectance": 0.028, "gloss": 0.337, "specular_scale": 1.0}
  ],
  "meshes": [{"name": "lee-perry-smith", "file": "data:lee-perry-smith-head/away3d/head.obj",
              "material": "lps-skin", "transform": {"scale": 4.0}}],
  "lights": [
    {"name": "key", "type": "directional", "color": [1.0, 0.96, 0.9], "intensity": 1500, "unit": "lux",
     "direction": [-0.45, -0.35, -0.82], "shadow": true, "radius_cm": 2.0},
    {"name": "fill", "type": "point", "color": [0.9, 0.95, 1.0], "intensity": 1200, "unit": "lm",
     "position_cm": [70, 10, 60], "range_cm": 0, "shadow": false, "radius_cm": 5.0}
  ],
  "camera": {"orbit": {"yaw_deg": 20, "pitch_deg": 5, "distance_cm": 55}, "target_cm": [0, 6, 0], "up": [0, 1, 0],
             "focal_length_mm": 50, "sensor_height_mm": 24, "f_stop": 5.6, "near_cm": 1, "far_cm": 1000},
  "environment": {"type": "cube", "path": "data:hdr-venice-sunset-cubemap-ibl", "face_prefix": "m0_",
                  "irradiance_prefix": "i_", "specular_prefix": "m", "intensity": 1000,
                  "rotation_deg": 0, "background": true},
  "settings": {"width": 960, "height": 540, "exposure_ev100": 9.3, "tone_map_placement": 3, "fps": 30,
               "passes": {"z_prepass": true, "ssao": true, "forward": true, "sss": true,
                          "transparency": true, "tone_map": true, "smaa": true, "dof": false,
                          "bloom": true, "grain": true}}
})";

// The built-in head (no shared data): a file mesh with skin, no probe.
constexpr const char* kBuiltInScene = R"({
  "version": 1,
  "description": "ira demo: Ira's built-in head (no shared data found).",
  "materials": [{"name": "skin", "type": "skin", "albedo": [0.56, 0.38, 0.30], "reflectance": 0.028, "gloss": 0.337}],
  "meshes": [{"name": "head", "source": "file", "file": "built_in_head.obj", "material": "skin"}],
  "lights": [
    {"name": "key", "type": "directional", "color": [1.0, 0.96, 0.9], "intensity": 1500, "unit": "lux",
     "direction": [-0.45, -0.35, -0.82], "shadow": true, "radius_cm": 2.0}
  ],
  "camera": {"position_cm": [0, 3, 62], "target_cm": [0, 3, 8], "up": [0, 1, 0],
             "focal_length_mm": 50, "sensor_height_mm": 24, "f_stop": 5.6, "near_cm": 1, "far_cm": 1000},
  "environment": {"type": "none"},
  "settings": {"width": 960, "height": 540, "exposure_ev100": 9.5, "tone_map_placement": 3, "fps": 30,
               "passes": {"z_prepass": true, "ssao": true, "forward": true, "sss": true,
                          "transparency": true, "tone_map": true, "smaa": true, "dof": false,
                          "bloom": true, "grain": true}}
})";

// The "plain shading" variant: default materials, no SSS / SSAO / shadows / post.
render::Scene plainVariant(render::Scene scene) {
  for (render::SceneMaterial& m : scene.materials) {
    m.type = render::MaterialType::kDefault;
    m.sssStrength = 0.0f;
    m.transmittanceColor = Vec3f::Zero();
    m.microstructureStrength = 0.0f;
  }
  for (render::SceneLight& light : scene.lights) light.shadow = false;
  scene.settings.passes.sss = false;
  scene.settings.passes.ssao = false;
  scene.settings.passes.smaa = false;
  scene.settings.passes.bloom = false;
  scene.settings.passes.grain = false;
  return scene;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// a | b side by side (same size) as one image.
Status sideBySide(const std::filesystem::path& a, const std::filesystem::path& b,
                  const std::filesystem::path& out) {
  IRA_TRY_ASSIGN(const image::Image left, image::loadImage(a));
  IRA_TRY_ASSIGN(const image::Image right, image::loadImage(b));
  if (left.width() != right.width() || left.height() != right.height() ||
      left.channels() != right.channels()) {
    return Error::invalidInput("side-by-side images differ in size").inFile(b);
  }
  image::Image both(2 * left.width(), left.height(), left.channels());
  for (int y = 0; y < left.height(); ++y) {
    for (int x = 0; x < left.width(); ++x) {
      for (int c = 0; c < left.channels(); ++c) {
        both.at(x, y, c) = left.at(x, y, c);
        both.at(left.width() + x, y, c) = right.at(x, y, c);
      }
    }
  }
  return image::saveImage(out, both);
}

// The backlit variant for transmittance: the key light from behind the head, towards the camera.
render::Scene backlit(render::Scene scene) {
  for (render::SceneLight& light : scene.lights) {
    if (light.name == "key") light.direction = Vec3f(0.25f, -0.2f, 0.95f).normalized();
  }
  return scene;
}

// Ambient SSS from SH on: the skin's SH4 transmittance baked at load, the probe turned so that
// the bright sunset is behind the head.
render::Scene ambientSssOn(render::Scene scene) {
  scene.environment.rotationDeg = 180.0f;
  for (render::SceneMaterial& m : scene.materials) {
    if (m.type == render::MaterialType::kSkin) m.bakeShTransmittance = true;
  }
  scene.settings.skin.ambientSss = true;
  return scene;
}

// The notes' on/off comparisons of one head at `size`: each a side-by-side image "A | B" in
// `dir`, named <tag>_<what>.png, added to the record.
Status renderComparisons(const std::filesystem::path& dir, const std::string& stepId,
                         const std::string& tag, const std::string& label,
                         const render::Scene& full, const std::string& size, bool ambientSss,
                         DemoStepRecord& record) {
  struct Variant {
    std::string name;   // file stem
    std::string caption;
    std::function<render::Scene()> left, right;  // right empty: the full scene (rendered once)
  };
  const std::vector<Variant> variants = {
      {"plain_full", "plain shading | full skin", [&] { return plainVariant(full); }, {}},
      {"lobes", "one specular lobe | two lobes (85 % / 15 %)",
       [&] {
         render::Scene s = full;
         s.settings.skin.twoLobes = false;
         return s;
       },
       {}},
      {"sss", "no SSS | separable SSS",
       [&] {
         render::Scene s = full;
         s.settings.passes.sss = false;
         return s;
       },
       {}},
      {"transmittance", "backlit: single-sample | 16-sample transmittance",
       [&] {
         render::Scene s = backlit(full);
         s.settings.transmittanceMode = render::shading::TransmittanceMode::kSingle;
         return s;
       },
       [&] {
         render::Scene s = backlit(full);
         s.settings.transmittanceMode = render::shading::TransmittanceMode::kMulti;
         s.settings.transmittanceSamples = 16;
         return s;
       }},
  };
  std::vector<Variant> all = variants;
  if (ambientSss) {
    all.push_back({"ambient_sss", "backlit by the probe: ambient SSS from SH off | on (SH4)",
                   [&] {
                     render::Scene s = ambientSssOn(full);
                     s.settings.skin.ambientSss = false;
                     return s;
                   },
                   [&] { return ambientSssOn(full); }});
  }
  const std::filesystem::path fullImage = dir / (tag + "_full.png");
  IRA_TRY(render::saveScene(dir / (tag + "_full.json"), full));
  IRA_TRY(renderSceneFile(dir / (tag + "_full.json"), fullImage, size));
  for (const Variant& v : all) {
    const std::filesystem::path a = dir / (tag + "_" + v.name + "_a.png");
    std::filesystem::path b = fullImage;
    IRA_TRY(render::saveScene(dir / (tag + "_" + v.name + "_a.json"), v.left()));
    IRA_TRY(renderSceneFile(dir / (tag + "_" + v.name + "_a.json"), a, size));
    if (v.right) {
      b = dir / (tag + "_" + v.name + "_b.png");
      IRA_TRY(render::saveScene(dir / (tag + "_" + v.name + "_b.json"), v.right()));
      IRA_TRY(renderSceneFile(dir / (tag + "_" + v.name + "_b.json"), b, size));
    }
    const std::string name = tag + "_" + v.name + ".png";
    IRA_TRY(sideBySide(a, b, dir / name));
    record.images.emplace_back(stepId + "/" + name, label + ": " + v.caption);
  }
  return {};
}

}  // namespace

Status runRenderStep(const DemoContext& context, DemoStepRecord& record) {
  const std::filesystem::path dir = context.out / record.id;
  const bool ict = !context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj").empty() &&
                   !context.asset("hdr-venice-sunset-cubemap-ibl/m0_px.hdr").empty();
  const std::filesystem::path templatePath = dir / "scene_template.json";
  if (ict) {
    IRA_TRY(writeTextAtomic(templatePath, kIctScene));
  } else {
    IRA_TRY_ASSIGN(const Subject subject, loadSubject({}));
    IRA_TRY(mesh::writeObj(dir / "built_in_head.obj", subject.model.neutral));
    IRA_TRY(writeTextAtomic(templatePath, kBuiltInScene));
  }
  render::SceneLoadOptions load;
  load.dataDir = context.dataRoot;
  IRA_TRY_ASSIGN(const render::Scene full, render::loadScene(templatePath, load));
  const render::Scene plain = plainVariant(full);
  IRA_TRY(render::saveScene(dir / "scene_full.json", full));
  IRA_TRY(render::saveScene(dir / "scene_plain.json", plain));
  const std::string size = context.full ? "1280x720" : "960x540";

  const auto fullStart = std::chrono::steady_clock::now();
  IRA_TRY(renderSceneFile(dir / "scene_full.json", dir / "full.png", size));
  const double fullSeconds = secondsSince(fullStart);
  IRA_TRY(renderSceneFile(dir / "scene_plain.json", dir / "plain.png", size));
  record.images.emplace_back(record.id + "/full.png",
                             "Full: PCSS shadows, SSAO, skin BRDF with microstructure, separable "
                             "SSS, transmittance, eyes, tear films, SMAA, bloom, grain");
  record.images.emplace_back(record.id + "/plain.png",
                             "Plain shading: Lambert + two-lobe specular, no SSS, shadows, eye "
                             "shading or post effects");
  if (ict) {  // the left eye in close-up
    render::Scene closeUp = full;
    closeUp.camera.targetCm = Vec3f(3.2f, 3.6f, 9.4f);
    closeUp.camera.positionCm = Vec3f(6.0f, 4.2f, 27.0f);
    closeUp.camera.focalLengthMm = 180.0f;
    IRA_TRY(render::saveScene(dir / "scene_eye.json", closeUp));
    IRA_TRY(renderSceneFile(dir / "scene_eye.json", dir / "eye.png", size));
    record.images.emplace_back(record.id + "/eye.png",
                               "The left eye: refraction through the cornea, caustics, wrapped "
                               "sclera, tear film, reflection occlusion");
  }
  // [SKIN] the notes' on/off comparisons, ICT and Lee Perry-Smith (when their data is there)
  const std::string compareSize = context.full ? "640x360" : "400x225";
  const auto compareStart = std::chrono::steady_clock::now();
  if (ict) {
    IRA_TRY(renderComparisons(dir, record.id, "ict", "ICT-FaceKit", full, compareSize, false, record));
  }
  const bool lps = !context.asset("lee-perry-smith-head/away3d/head.obj").empty() &&
                   !context.asset("lee-perry-smith-head/away3d/head_diffuse.jpg").empty() &&
                   !context.asset("hdr-venice-sunset-cubemap-ibl/m0_px.hdr").empty();
  if (lps) {
    const std::filesystem::path lpsTemplate = dir / "scene_lps_template.json";
    IRA_TRY(writeTextAtomic(lpsTemplate, kLpsScene));
    IRA_TRY_ASSIGN(const render::Scene lpsFull, render::loadScene(lpsTemplate, load));
    IRA_TRY(renderComparisons(dir, record.id, "lps", "Lee Perry-Smith", lpsFull, compareSize, true,
                              record));
  }
  const double compareSeconds = secondsSince(compareStart);
  record.summary =
      std::string(ict ? "The ICT-FaceKit head" : "Ira's built-in head (no shared data)") +
      " rendered headless through the Vulkan renderer in the notes' pass order (shadows, Z "
      "pre-pass, SSAO, forward skin shading, eyes, SSS, transparency, tone map, SMAA, DoF, bloom, "
      "grain), next to plain shading. Re-render with `ira render " + record.id +
      "/scene_full.json` (add --stats for per-pass GPU times).";
  record.summary += std::string(" On/off comparisons (") + compareSize + "): plain vs full skin, one lobe vs two, no SSS vs SSS, single vs multi-sample transmittance" +
                    (ict ? " of the ICT head" : "") + (lps ? (ict ? " and" : "") + std::string(" of the Lee Perry-Smith head (+ ambient SSS from SH)") : "") +
                    (!ict && !lps ? " need ICT-FaceKit or the Lee Perry-Smith head and the Venice probe (not found: skipped)" : "") + ".";
  record.numbers = {{"size", size}, {"full frame incl. probe prefilter", fixed(fullSeconds, 1, "s")},
                    {"comparisons", fixed(compareSeconds, 1, "s")}};
  record.files = {{record.id + "/scene_full.json", "the scene (docs/scene-format.md)"},
                  {record.id + "/scene_plain.json", "the plain-shading variant"}};
  return {};
}

}  // namespace ira::cli
