#pragma once
// The eyes of a scene (scene file "settings.eyes", docs/scene-format.md and docs/eyes.md): the
// switches and looks of the "eyes" pass (passes/eye_pass.h) and the tear films, applied to both
// eyes. Geometry (centre, axis, limbus, iris plane) is measured from the mesh, not set here.
//   "eyes": {"refraction": "none" | "parallax" | "physical", "iris_depth_cm": -1 (measured),
//            "pupil_dilation": 1, "wetness": 0.5, "sclera_redness": 0, "vein_redness": 0,
//            "sclera_tint": [r, g, b], "vein_tint": [r, g, b], "ssr": true, "caustics": true,
//            "reflection_occlusion": true, "caustics_atlas": "PATH.exr" (an `ira bake caustics`
//            output; absent: baked at load)}

#include <filesystem>

#include <nlohmann/json.hpp>

#include "ira/core/error.h"
#include "ira/core/json_config.h"
#include "ira/core/math.h"
#include "ira/render/passes/eye_pass.h"

namespace ira::render {

struct EyeSettings {
  EyeRefraction refraction = EyeRefraction::kPhysical;
  float irisDepthCm = -1.0f;     // iris plane below the cornea apex; < 0: as measured
  float pupilDilation = 1.0f;    // EyeParams::pupilScale, (0.2, 3)
  float wetness = 0.5f;          // [0, 1]: the wetness bump layer and the tear-film blendshape
  float scleraRedness = 0.0f;    // [0, 1]
  float veinRedness = 0.0f;      // [0, 1]
  Vec3f scleraTint = EyeParams{}.scleraTint;
  Vec3f veinTint = EyeParams{}.veinTint;
  bool ssr = true;               // screen-space reflections (EyeSsrParams::enabled)
  bool caustics = true;
  bool reflectionOcclusion = true;
  std::filesystem::path causticsAtlas;  // resolved by the scene parser; empty: bake at load

  bool operator==(const EyeSettings&) const = default;
};

// Reads the keys above except "caustics_atlas" (a path: the scene parser resolves it). Errors
// name the key: unknown keys, wrong types, values out of range.
Status parseEyeSettings(const JsonConfig& section, EyeSettings& settings);

// The "eyes" object of a scene file (caustics_atlas as given, when set).
nlohmann::json eyeSettingsJson(const EyeSettings& settings);

// Applies the settings to eye `index` of the pass (and the pass's SSR switch). The iris depth
// moves the iris plane to apex - irisDepthCm when `apex` (cm from the eye centre) is > 0.
void applyEyeSettings(const EyeSettings& settings, EyePass& pass, int index, float apex = -1.0f);

}  // namespace ira::render
