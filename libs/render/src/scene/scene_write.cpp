// saveScene / sceneToJson: Scene -> JSON with every field written.

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/render/scene.h"
#include "scene/scene_paths.h"

namespace ira::render {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

ordered_json vec(const Vec3f& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

class Writer {
 public:
  Writer(fs::path baseDir, fs::path dataDir) : baseDir_(std::move(baseDir)), dataDir_(std::move(dataDir)) {}

  std::string path(const fs::path& p) const { return detail::spellPath(p, baseDir_, dataDir_); }

  ordered_json material(const SceneMaterial& m) const {
    static const char* kTypes[] = {"default", "skin", "eye"};
    ordered_json j;
    j["name"] = m.name;
    j["type"] = kTypes[static_cast<int>(m.type)];
    const std::pair<const char*, const fs::path*> maps[] = {
        {"albedo_map", &m.albedoMap}, {"normal_map", &m.normalMap}, {"specular_map", &m.specularMap},
        {"gloss_map", &m.glossMap},   {"cavity_map", &m.cavityMap}, {"ao_map", &m.aoMap}};
    for (const auto& [key, p] : maps) {
      if (!p->empty()) j[key] = path(*p);
    }
    j["normal_space"] = m.normalMapObjectSpace ? "object" : "tangent";
    j["albedo"] = vec(m.albedo);
    j["reflectance"] = m.reflectance;
    j["gloss"] = m.gloss;
    j["specular_scale"] = m.specularScale;
    j["sss_strength"] = m.sssStrength;  // [SSS]
    j["transmittance_color"] = vec(m.transmittanceColor);  // [SHADOWS]
    j["casts_shadow"] = m.castsShadow;                     // [SHADOWS]
    if (!m.bentNormalMap.empty()) j["bent_normal_map"] = path(m.bentNormalMap);  // [SKIN]
    j["microstructure_strength"] = m.microstructureStrength;                    // [SKIN]
    j["microstructure_frequency"] = m.microstructureFrequency;                  // [SKIN]
    j["cavity_strength"] = m.cavityStrength;                                    // [SKIN]
    if (m.bakeShTransmittance) j["sh_transmittance"] = "bake";                  // [SKIN]
    if (!m.shTransmittanceFile.empty()) j["sh_transmittance"] = path(m.shTransmittanceFile);
    j["ambient_sss_strength"] = m.ambientSssStrength;                           // [SKIN]
    if (!m.stressMaps.empty()) {  // [STRESS]
      j["stress_maps"] = path(m.stressMaps);
      j["stress_compression_range"] = m.stressCompressionRange;
      j["stress_stretch_range"] = m.stressStretchRange;
      j["stress_blend"] = m.stressBlend;
      j["stress_parallax_scale"] = m.stressParallaxScale;
      j["stress_dead_zone"] = m.stressDeadZone;
    }
    return j;
  }

  ordered_json mesh(const SceneMesh& m) const {
    ordered_json j;
    j["name"] = m.name;
    switch (m.source) {
      case MeshSource::kFile:
        j["source"] = "file";
        j["file"] = path(m.file);
        break;
      case MeshSource::kIctFaceKit:
        j["source"] = "ict-facekit";
        j["kit"] = path(m.file);
        break;
      case MeshSource::kSyntheticSubject:
        j["source"] = "synthetic-subject";
        break;
    }
    if (m.source != MeshSource::kFile) {
      j["parts"] = m.parts;
      ordered_json pm = ordered_json::object();
      for (const auto& [part, material] : m.partMaterials) pm[part] = material;
      j["part_materials"] = pm;
      if (!m.performance.empty()) j["performance"] = path(m.performance);
    }
    const Quatf& q = m.transform.rotation;
    j["transform"] = {{"translation_cm", vec(m.transform.translationCm)},
                      {"rotation_quat", {q.x(), q.y(), q.z(), q.w()}},
                      {"scale", vec(m.transform.scale)}};
    j["material"] = m.material;
    j["visible"] = m.visible;
    return j;
  }

  static ordered_json light(const SceneLight& l) {
    ordered_json j;
    j["name"] = l.name;
    static const char* kTypes[] = {"directional", "point", "spot"};
    static const char* kUnits[] = {"lux", "cd", "lm"};
    j["type"] = kTypes[static_cast<int>(l.type)];
    j["color"] = vec(l.color);
    j["intensity"] = l.intensity;
    j["unit"] = kUnits[static_cast<int>(l.unit)];
    if (l.type != LightType::kDirectional) j["position_cm"] = vec(l.positionCm);
    if (l.type != LightType::kPoint) j["direction"] = vec(l.direction);
    if (l.type == LightType::kSpot) {
      j["inner_angle_deg"] = l.innerAngleDeg;
      j["outer_angle_deg"] = l.outerAngleDeg;
    }
    if (l.type != LightType::kDirectional) j["range_cm"] = l.rangeCm;
    j["shadow"] = l.shadow;
    j["radius_cm"] = l.radiusCm;
    return j;
  }

  static ordered_json camera(const SceneCamera& c) {
    ordered_json j;
    if (c.orbit) {
      j["orbit"] = {{"yaw_deg", c.yawDeg}, {"pitch_deg", c.pitchDeg}, {"distance_cm", c.distanceCm}};
    } else {
      j["position_cm"] = vec(c.positionCm);
    }
    j["target_cm"] = vec(c.targetCm);
    j["up"] = vec(c.up);
    j["focal_length_mm"] = c.focalLengthMm;
    j["sensor_height_mm"] = c.sensorHeightMm;
    j["f_stop"] = c.fStop;
    j["focus_distance_cm"] = c.focusDistanceCm;
    j["near_cm"] = c.nearCm;
    j["far_cm"] = c.farCm;
    return j;
  }

  ordered_json environment(const SceneEnvironment& e) const {
    ordered_json j;
    static const char* kTypes[] = {"none", "cube", "equirect"};
    j["type"] = kTypes[static_cast<int>(e.kind)];
    if (e.kind != EnvironmentKind::kNone) j["path"] = path(e.path);
    if (e.kind == EnvironmentKind::kCubeFaces) {
      j["face_prefix"] = e.facePrefix;
      if (!e.irradiancePrefix.empty()) j["irradiance_prefix"] = e.irradiancePrefix;
      if (!e.specularPrefix.empty()) j["specular_prefix"] = e.specularPrefix;
    }
    j["intensity"] = e.intensity;
    j["rotation_deg"] = e.rotationDeg;
    j["background"] = e.background;
    return j;
  }

  static ordered_json settings(const RenderSettings& s) {
    ordered_json j;
    j["width"] = s.width;
    j["height"] = s.height;
    j["exposure_ev100"] = s.exposureEv100;
    j["tone_map_placement"] = static_cast<int>(s.toneMapPlacement);
    j["fps"] = s.fps;
    const RenderPasses& p = s.passes;
    j["passes"] = {{"z_prepass", p.zPrepass}, {"ssao", p.ssao},   {"forward", p.forward}, {"sss", p.sss},
                   {"transparency", p.transparency}, {"tone_map", p.toneMap}, {"smaa", p.smaa},
                   {"dof", p.dof},             {"bloom", p.bloom}, {"grain", p.grain}};
    {  // [SKIN]
      const SsaoParams& q = s.ssao;
      j["ssao"] = {{"radius_cm", q.radiusCm}, {"intensity", q.intensity}, {"bias_cm", q.biasCm},
                   {"samples", q.samples},    {"power", q.power},         {"blur_radius", q.blurRadius},
                   {"blur_sharpness", q.blurSharpness}};
      static const char* kAoModes[] = {"regular", "saturated", "color_bleed"};
      const SkinSettings& k = s.skin;
      j["skin"] = {{"ssao", k.ssao}, {"baked_ao", k.bakedAo}, {"specular_occlusion_power", k.specularOcclusionPower},
                   {"ao_mode", kAoModes[static_cast<int>(k.aoMode)]}, {"color_bleed_strength", vec(k.colorBleedStrength)},
                   {"ao_saturation", k.aoSaturation}, {"variance_to_gloss", k.varianceToGloss},
                   {"bent_normals", k.bentNormals}, {"cavity_in_fresnel", k.cavityInFresnel},
                   {"two_lobes", k.twoLobes}, {"ambient_sss", k.ambientSss},
                   {"ambient_sss_bands", k.ambientSssBands}, {"ambient_sss_strength", k.ambientSssStrength}};
    }
    {  // [SKIN] the shadows pass's transmittance mode
      static const char* kModes[] = {"off", "single", "multi"};
      j["transmittance"] = {{"mode", kModes[static_cast<int>(s.transmittanceMode)]},
                            {"samples", s.transmittanceSamples}};
    }
    {  // [POST]
      const PostSettings& q = s.post;
      static const char* kAa[] = {"smaa", "t2x", "auto"};
      static const char* kEdges[] = {"luma", "color", "depth"};
      j["post"] = {{"aa", kAa[static_cast<int>(q.aa)]}, {"edge_detection", kEdges[static_cast<int>(q.edges)]},
                   {"smaa_diagonals", q.smaaDiagonals},  // [POST] diagonals
                   {"bloom_threshold", q.bloomThreshold}, {"bloom_sigma_px", q.bloomSigmaPx},
                   {"bloom_intensity", q.bloomIntensity}, {"grain_intensity", q.grainIntensity},
                   {"dof_max_radius_px", q.dofMaxRadiusPx}};
    }
    j["eyes"] = eyeSettingsJson(s.eyes);  // [EYES]
    {  // [SSS]
      static const char* kJitter[] = {"separable", "jittered", "hybrid"};
      static const char* kTexturing[] = {"post", "pre", "sqrt"};
      const SssParams& q = s.sss;
      j["sss"] = {{"wide_radius_cm", vec(q.profile.wideRadiusCm)}, {"narrow_radius", q.profile.narrowRadius},
                  {"narrow_strength", vec(q.profile.narrowStrength)}, {"samples", q.sampleCount},
                  {"jitter", kJitter[static_cast<int>(q.jitter)]}, {"hybrid_factor", q.hybridFactor},
                  {"follow_surface", q.followSurface}, {"texturing", kTexturing[static_cast<int>(q.texturing)]},
                  {"specular_aware_scale", q.specularAwareScale}};
    }
    return j;
  }

 private:
  fs::path baseDir_;
  fs::path dataDir_;
};

}  // namespace

std::string sceneToJson(const Scene& scene, const fs::path& baseDir, const fs::path& dataDir) {
  std::error_code ec;
  const fs::path base = fs::absolute(baseDir, ec).lexically_normal();
  const Writer w(base, detail::findDataDir(dataDir, base));
  ordered_json j;
  j["version"] = scene.version;
  if (!scene.description.empty()) j["description"] = scene.description;
  j["meshes"] = ordered_json::array();
  for (const SceneMesh& m : scene.meshes) j["meshes"].push_back(w.mesh(m));
  j["materials"] = ordered_json::array();
  for (const SceneMaterial& m : scene.materials) j["materials"].push_back(w.material(m));
  j["lights"] = ordered_json::array();
  for (const SceneLight& l : scene.lights) j["lights"].push_back(Writer::light(l));
  j["camera"] = Writer::camera(scene.camera);
  j["environment"] = w.environment(scene.environment);
  j["settings"] = Writer::settings(scene.settings);
  return j.dump(2) + "\n";
}

Status saveScene(const fs::path& path, const Scene& scene, const fs::path& dataDir) {
  // A unit that does not fit the light type would not load back: refuse it here.
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const SceneLight& l = scene.lights[i];
    const bool directional = l.type == LightType::kDirectional;
    if (directional != (l.unit == LightUnit::kLux)) {
      return Error::invalidInput(directional ? "a directional light's intensity is in lux"
                                             : "a point or spot light's intensity is in cd or lm, not lux")
          .inFile(path).atField("lights[" + std::to_string(i) + "].unit");
    }
  }
  return writeTextAtomic(path, sceneToJson(scene, path.parent_path(), dataDir));
}

}  // namespace ira::render
