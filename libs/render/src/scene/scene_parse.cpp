// loadScene / parseScene: JSON -> Scene with errors naming the file, line and key.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <system_error>

#include "ira/core/atomic_file.h"
#include "ira/core/json_config.h"
#include "ira/face/face_model.h"
#include "ira/render/scene.h"
#include "scene/json_key_lines.h"
#include "scene/scene_paths.h"

namespace ira::render {

namespace fs = std::filesystem;
using Keys = std::initializer_list<std::string_view>;

namespace {

// A JsonConfig that remembers its dotted key prefix, so the parser's own errors name full keys
// exactly as JsonConfig's do ("lights[2].intensity").
class Section : public JsonConfig {
 public:
  Section(nlohmann::json value, const std::string& source, std::string prefix)
      : JsonConfig(std::move(value), source, prefix), prefix_(std::move(prefix)) {}
  const std::string& keyPrefix() const { return prefix_; }

 private:
  std::string prefix_;
};

// Edit distance (insert, delete, substitute, adjacent swap), for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// " (did you mean 'x'?)" for the closest candidate within a small distance, else "".
template <class Range>
std::string suggestion(std::string_view word, const Range& candidates) {
  std::string best;
  std::size_t bestDistance = 1000;
  for (const auto& candidate : candidates) {
    const std::string_view c(candidate);
    // A known word that starts the typed one or the other way round ("spotlight" -> "spot").
    const bool prefix = word.size() >= 3 && c.size() >= 3 && (word.rfind(c, 0) == 0 || c.rfind(word, 0) == 0);
    const std::size_t d = prefix ? 1 : editDistance(word, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = std::string(candidate);
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return (!best.empty() && bestDistance <= limit) ? " (did you mean '" + best + "'?)" : "";
}

template <class Range>
std::string joinQuoted(const Range& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "'" : ", '") + std::string(w) + "'";
  return out;
}

const std::vector<std::string> kSyntheticParts = {  // face/synthetic_subject.h "parts"
    "Face", "Eyeball left", "Eyeball right", "Sclera left", "Iris left", "Sclera right", "Iris right"};

class Parser {
 public:
  Parser(std::string source, const SceneLoadOptions& options) : source_(std::move(source)), options_(options) {
    std::error_code ec;
    baseDir_ = fs::absolute(fs::path(source_).parent_path(), ec).lexically_normal();
  }

  Expected<Scene> parse(const JsonConfig& config) {
    const Section root(config.json(), source_, "");
    Scene scene;
    IRA_TRY(checkKeys(root, {"version", "description", "meshes", "materials", "lights", "camera", "environment",
                             "settings"}));
    if (!root.has("version")) {
      return error("version", "required key is missing; add \"version\": " + std::to_string(kSceneVersion));
    }
    IRA_TRY_ASSIGN(scene.version, root.get<int>("version"));
    if (scene.version != kSceneVersion) {
      return error("version", "unsupported scene version " + std::to_string(scene.version) + "; this Ira reads version " +
                                  std::to_string(kSceneVersion));
    }
    IRA_TRY_ASSIGN(scene.description, root.getOr<std::string>("description", ""));

    // Materials first: meshes refer to them by name.
    if (root.has("materials")) {
      IRA_TRY_ASSIGN(const Section list, arrayAt(root, "materials"));
      std::set<std::string> names;
      for (std::size_t i = 0; i < list.json().size(); ++i) {
        IRA_TRY_ASSIGN(const Section item, objectAt(list, "[" + std::to_string(i) + "]"));
        IRA_TRY_ASSIGN(SceneMaterial material, parseMaterial(item));
        if (!names.insert(material.name).second) return error(item, "name", "duplicate material name '" + material.name + "'");
        scene.materials.push_back(std::move(material));
      }
    }
    if (scene.material("default") == nullptr) {
      SceneMaterial fallback;
      fallback.name = "default";
      scene.materials.push_back(fallback);
    }
    if (root.has("meshes")) {
      IRA_TRY_ASSIGN(const Section list, arrayAt(root, "meshes"));
      std::set<std::string> names;
      for (std::size_t i = 0; i < list.json().size(); ++i) {
        IRA_TRY_ASSIGN(const Section item, objectAt(list, "[" + std::to_string(i) + "]"));
        IRA_TRY_ASSIGN(SceneMesh mesh, parseMesh(item, i, scene));
        if (!names.insert(mesh.name).second) return error(item, "name", "duplicate mesh name '" + mesh.name + "'");
        scene.meshes.push_back(std::move(mesh));
      }
    }
    if (root.has("lights")) {
      IRA_TRY_ASSIGN(const Section list, arrayAt(root, "lights"));
      std::set<std::string> names;
      for (std::size_t i = 0; i < list.json().size(); ++i) {
        IRA_TRY_ASSIGN(const Section item, objectAt(list, "[" + std::to_string(i) + "]"));
        IRA_TRY_ASSIGN(SceneLight light, parseLight(item, i));
        if (!names.insert(light.name).second) return error(item, "name", "duplicate light name '" + light.name + "'");
        scene.lights.push_back(std::move(light));
      }
    }
    if (root.has("camera")) {
      IRA_TRY_ASSIGN(const Section camera, objectAt(root, "camera"));
      IRA_TRY_ASSIGN(scene.camera, parseCamera(camera));
    }
    if (root.has("environment")) {
      IRA_TRY_ASSIGN(const Section environment, objectAt(root, "environment"));
      IRA_TRY_ASSIGN(scene.environment, parseEnvironment(environment));
    }
    if (root.has("settings")) {
      IRA_TRY_ASSIGN(const Section settings, objectAt(root, "settings"));
      IRA_TRY_ASSIGN(scene.settings, parseSettings(settings));
    }
    return scene;
  }

 private:
  // --- errors and generic readers ---

  static std::string keyOf(const Section& c, std::string_view key) {
    const std::string prefix = c.keyPrefix();
    if (prefix.empty()) return std::string(key);
    if (key.empty()) return prefix;
    if (key.front() == '[') return prefix + std::string(key);
    return prefix + "." + std::string(key);
  }

  Error error(const Section& c, std::string_view key, const std::string& what) const {
    return Error::invalidInput(what).inFile(source_).atField(keyOf(c, key));
  }
  Error error(std::string_view key, const std::string& what) const {
    return Error::invalidInput(what).inFile(source_).atField(std::string(key));
  }

  Status checkKeys(const Section& c, Keys allowed) const {
    if (!c.json().is_object()) return error(c, "", "expected an object");
    for (const auto& [name, unused] : c.json().items()) {
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        return error(c, name, "unknown key '" + name + "'" + suggestion(name, allowed) + "; known keys: " +
                                  joinQuoted(allowed));
      }
    }
    return {};
  }

  Expected<Section> objectAt(const Section& c, const std::string& key) const {
    IRA_TRY_ASSIGN(JsonConfig child, c.child(key));
    if (!child.json().is_object()) return error(c, key, "expected an object");
    return Section(child.json(), source_, keyOf(c, key));
  }

  Expected<Section> arrayAt(const Section& c, const std::string& key) const {
    IRA_TRY_ASSIGN(JsonConfig child, c.child(key));
    if (!child.json().is_array()) return error(c, key, "expected an array");
    return Section(child.json(), source_, keyOf(c, key));
  }

  // Integral values without a decimal point ("-3", not "-3.0"); others as JSON writes them.
  static std::string numberText(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    nlohmann::json j = v;
    return j.dump();
  }

  // A number in [lo, hi] (bounds inclusive unless open*), or fallback when absent.
  Expected<float> number(const Section& c, std::string_view key, float fallback, double lo = -HUGE_VAL,
                         double hi = HUGE_VAL, bool openLo = false, bool openHi = false) const {
    IRA_TRY_ASSIGN(const double v, c.getOr<double>(key, fallback));
    const bool tooLow = openLo ? !(v > lo) : !(v >= lo);
    const bool tooHigh = openHi ? !(v < hi) : !(v <= hi);
    if (!std::isfinite(v) || tooLow || tooHigh) {
      std::string range;
      if (lo != -HUGE_VAL && hi != HUGE_VAL) {
        range = std::string("in ") + (openLo ? "(" : "[") + numberText(lo) + ", " + numberText(hi) + (openHi ? ")" : "]");
      } else if (lo != -HUGE_VAL) {
        range = std::string(openLo ? "> " : ">= ") + numberText(lo);
      } else if (hi != HUGE_VAL) {
        range = std::string(openHi ? "< " : "<= ") + numberText(hi);
      } else {
        range = "that is finite";
      }
      return error(c, key, "expected a number " + range + ", got " + numberText(v));
    }
    return static_cast<float>(v);
  }

  Expected<Vec3f> vec3(const Section& c, std::string_view key, const Vec3f& fallback, double lo = -HUGE_VAL) const {
    if (!c.has(key)) return fallback;
    const nlohmann::json& j = c.json().at(std::string(key));
    if (!j.is_array() || j.size() != 3 || !std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number(); })) {
      return error(c, key, "expected an array of 3 numbers, got " + j.dump());
    }
    Vec3f out;
    for (int i = 0; i < 3; ++i) {
      const double v = j[static_cast<std::size_t>(i)].get<double>();
      if (!std::isfinite(v) || v < lo) {
        return error(c, std::string(key) + "[" + std::to_string(i) + "]",
                     "expected a number >= " + numberText(lo) + ", got " + numberText(v));
      }
      out[i] = static_cast<float>(v);
    }
    return out;
  }

  Expected<Vec3f> direction(const Section& c, std::string_view key, const Vec3f& fallback) const {
    IRA_TRY_ASSIGN(const Vec3f d, vec3(c, key, fallback));
    if (d.norm() < 1e-12f) return error(c, key, "expected a non-zero direction");
    // Already unit vectors are kept bit for bit, so a saved scene loads back equal.
    return std::abs(d.norm() - 1.0f) > 1e-6f ? Vec3f(d.normalized()) : d;
  }

  // One of `names` (values[i] for names[i]); fallback when absent.
  template <class E>
  Expected<E> choice(const Section& c, std::string_view key, const std::vector<std::string>& names,
                     const std::vector<E>& values, E fallback) const {
    if (!c.has(key)) return fallback;
    IRA_TRY_ASSIGN(const std::string name, c.get<std::string>(key));
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return values[i];
    }
    return error(c, key, "unknown value '" + name + "'" + suggestion(name, names) + "; expected one of " + joinQuoted(names));
  }

  const fs::path& dataDir() {
    if (!dataDirResolved_) {
      dataDir_ = detail::findDataDir(options_.dataDir, baseDir_);
      dataDirResolved_ = true;
    }
    return dataDir_;
  }

  enum class Need { kNothing, kFile, kFolder };

  // A path from the file (relative to the scene's folder, absolute, or data:...).
  Expected<fs::path> path(const Section& c, std::string_view key, Need need, const std::string& fallback = "") {
    IRA_TRY_ASSIGN(const std::string text, c.getOr<std::string>(key, fallback));
    if (text.empty()) {
      if (c.has(key)) return error(c, key, "expected a path, got an empty string");
      return fs::path();
    }
    fs::path resolved;
    if (text.rfind(detail::kDataPrefix, 0) == 0) {
      const std::string rel = text.substr(std::string_view(detail::kDataPrefix).size());
      if (dataDir().empty()) {
        return error(c, key, "'" + text + "' needs the shared data folder: set $IRA_DATA, pass the data folder, or put "
                             "the scene below a folder that holds shared/data");
      }
      resolved = dataDir() / fs::path(rel);
    } else {
      const fs::path p(text);
      resolved = p.is_absolute() ? p : baseDir_ / p;
    }
    resolved = resolved.lexically_normal();
    if (options_.checkFiles && need != Need::kNothing) {
      std::error_code ec;
      const bool ok = need == Need::kFile ? fs::is_regular_file(resolved, ec) : fs::is_directory(resolved, ec);
      if (!ok) {
        const bool exists = fs::exists(resolved, ec);
        return Error::notFound(std::string(exists ? "is not a " : "no such ") + (need == Need::kFile ? "file" : "folder") +
                               ": " + resolved.string() + " (from '" + text + "')")
            .inFile(source_).atField(keyOf(c, key));
      }
    }
    return resolved;
  }

  Expected<std::vector<std::string>> stringList(const Section& c, std::string_view key) const {
    std::vector<std::string> out;
    if (!c.has(key)) return out;
    const nlohmann::json& j = c.json().at(std::string(key));
    if (!j.is_array()) return error(c, key, "expected an array of strings");
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string()) return error(c, std::string(key) + "[" + std::to_string(i) + "]", "expected a string");
      out.push_back(j[i].get<std::string>());
    }
    return out;
  }

  // --- sections ---

  Expected<SceneMaterial> parseMaterial(const Section& c) {
    IRA_TRY(checkKeys(c, {"name", "type", "albedo_map", "normal_map", "normal_space", "specular_map", "gloss_map",
                          "cavity_map", "ao_map", "albedo", "reflectance", "gloss", "specular_scale",
                          "sss_strength", "transmittance_color", "casts_shadow",
                          "bent_normal_map", "microstructure_strength", "microstructure_frequency",
                          "cavity_strength", "sh_transmittance", "ambient_sss_strength",  // [SKIN]
                          "stress_maps", "stress_compression_range", "stress_stretch_range", "stress_blend",
                          "stress_parallax_scale", "stress_dead_zone"}));  // [STRESS]
    SceneMaterial m;
    if (!c.has("name")) return error(c, "name", "required key is missing: every material needs a name");
    IRA_TRY_ASSIGN(m.name, c.get<std::string>("name"));
    if (m.name.empty()) return error(c, "name", "expected a non-empty name");
    IRA_TRY_ASSIGN(m.type, choice<MaterialType>(c, "type", {"default", "skin", "eye"},
                                                {MaterialType::kDefault, MaterialType::kSkin, MaterialType::kEye},
                                                MaterialType::kDefault));
    const float defaultF0 = m.type == MaterialType::kSkin ? 0.028f : m.type == MaterialType::kEye ? 0.025f : 0.04f;
    // Skin: the notes' "Main" preset, G = 86 of 255, which "works surprisingly well" for the whole face (1851, 1873).
    float defaultGloss = m.type == MaterialType::kSkin ? 86.0f / 255.0f : m.type == MaterialType::kEye ? 0.95f : 0.5f;
    IRA_TRY_ASSIGN(m.albedoMap, path(c, "albedo_map", Need::kFile));
    IRA_TRY_ASSIGN(m.normalMap, path(c, "normal_map", Need::kFile));
    IRA_TRY_ASSIGN(m.specularMap, path(c, "specular_map", Need::kFile));
    IRA_TRY_ASSIGN(m.glossMap, path(c, "gloss_map", Need::kFile));
    IRA_TRY_ASSIGN(m.cavityMap, path(c, "cavity_map", Need::kFile));
    IRA_TRY_ASSIGN(m.aoMap, path(c, "ao_map", Need::kFile));
    IRA_TRY_ASSIGN(m.normalMapObjectSpace, choice<bool>(c, "normal_space", {"tangent", "object"}, {false, true}, false));
    // With a map the constants multiply it (ira::render::Material), so they default to 1.
    if (!m.glossMap.empty()) defaultGloss = 1.0f;
    IRA_TRY_ASSIGN(m.albedo, vec3(c, "albedo", m.albedoMap.empty() ? m.albedo : Vec3f::Ones(), 0.0));
    for (int i = 0; i < 3; ++i) {
      if (m.albedo[i] > 1.0f) return error(c, "albedo[" + std::to_string(i) + "]", "expected a number in [0, 1], got " + numberText(m.albedo[i]));
    }
    IRA_TRY_ASSIGN(m.reflectance, number(c, "reflectance", defaultF0, 0.0, 1.0));
    IRA_TRY_ASSIGN(m.gloss, number(c, "gloss", defaultGloss, 0.0, 1.0));
    IRA_TRY_ASSIGN(m.specularScale, number(c, "specular_scale", 1.0f, 0.0));
    IRA_TRY_ASSIGN(m.sssStrength, number(c, "sss_strength", m.type == MaterialType::kSkin ? 1.0f : 0.0f, 0.0, 1.0));  // [SSS]
    // [SHADOWS] transmittance colour and shadow casting (docs/shadows.md)
    IRA_TRY_ASSIGN(m.transmittanceColor, vec3(c, "transmittance_color",
                                              m.type == MaterialType::kSkin ? Vec3f(0.50f, 0.021f, 0.003f) : Vec3f::Zero(), 0.0));
    IRA_TRY_ASSIGN(m.castsShadow, c.getOr<bool>("casts_shadow", m.type != MaterialType::kEye));
    // [SKIN] docs/skin.md
    IRA_TRY_ASSIGN(m.bentNormalMap, path(c, "bent_normal_map", Need::kFile));
    IRA_TRY_ASSIGN(m.microstructureStrength,
                   number(c, "microstructure_strength", m.type == MaterialType::kSkin ? 0.5f : 0.0f, 0.0, 4.0));
    IRA_TRY_ASSIGN(m.microstructureFrequency, number(c, "microstructure_frequency", m.microstructureFrequency, 0.0, 4096.0, true));
    IRA_TRY_ASSIGN(m.cavityStrength, number(c, "cavity_strength", m.cavityStrength, 0.0, 1.0));
    {  // [SKIN] ambient SSS from SH: "bake" or an `ira bake sh4` CSV
      IRA_TRY_ASSIGN(const std::string sh, c.getOr<std::string>("sh_transmittance", ""));
      m.bakeShTransmittance = sh == "bake";
      if (!m.bakeShTransmittance) {
        IRA_TRY_ASSIGN(m.shTransmittanceFile, path(c, "sh_transmittance", Need::kFile));
      }
      IRA_TRY_ASSIGN(m.ambientSssStrength, number(c, "ambient_sss_strength", m.ambientSssStrength, 0.0));
    }
    // [STRESS] stress-blended map sets (docs/stress.md)
    IRA_TRY_ASSIGN(m.stressMaps, path(c, "stress_maps", Need::kFolder));
    IRA_TRY_ASSIGN(m.stressCompressionRange, number(c, "stress_compression_range", m.stressCompressionRange, 0.0, 10.0, true));
    IRA_TRY_ASSIGN(m.stressStretchRange, number(c, "stress_stretch_range", m.stressStretchRange, 0.0, 10.0, true));
    IRA_TRY_ASSIGN(m.stressBlend, c.getOr<bool>("stress_blend", m.stressBlend));
    IRA_TRY_ASSIGN(m.stressParallaxScale, number(c, "stress_parallax_scale", m.stressParallaxScale, 0.0, 100.0));
    IRA_TRY_ASSIGN(m.stressDeadZone, number(c, "stress_dead_zone", m.stressDeadZone, 0.0, 10.0));
    if (m.stressDeadZone >= std::min(m.stressCompressionRange, m.stressStretchRange)) {
      return error(c, "stress_dead_zone", "must be below both stress ranges (stress_compression_range, stress_stretch_range)");
    }
    return m;
  }

  Expected<SceneTransform> parseTransform(const Section& c) const {
    IRA_TRY(checkKeys(c, {"translation_cm", "rotation_deg", "rotation_quat", "scale"}));
    SceneTransform t;
    IRA_TRY_ASSIGN(t.translationCm, vec3(c, "translation_cm", t.translationCm));
    if (c.has("rotation_deg") && c.has("rotation_quat")) {
      return error(c, "rotation_quat", "give either rotation_deg or rotation_quat, not both");
    }
    if (c.has("rotation_deg")) {
      IRA_TRY_ASSIGN(const Vec3f deg, vec3(c, "rotation_deg", Vec3f::Zero()));
      const Vec3f rad = deg * static_cast<float>(std::numbers::pi / 180.0);
      t.rotation = Quatf(Eigen::AngleAxisf(rad.z(), Vec3f::UnitZ()) * Eigen::AngleAxisf(rad.y(), Vec3f::UnitY()) *
                         Eigen::AngleAxisf(rad.x(), Vec3f::UnitX()));
    } else if (c.has("rotation_quat")) {
      const nlohmann::json& j = c.json().at("rotation_quat");
      if (!j.is_array() || j.size() != 4 || !std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number(); })) {
        return error(c, "rotation_quat", "expected an array of 4 numbers [x, y, z, w], got " + j.dump());
      }
      Quatf q(j[3].get<float>(), j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
      if (!(q.norm() > 1e-6f) || !std::isfinite(q.norm())) return error(c, "rotation_quat", "expected a non-zero quaternion");
      if (std::abs(q.norm() - 1.0f) > 1e-6f) q.normalize();
      t.rotation = q;
    }
    if (c.has("scale")) {
      const nlohmann::json& j = c.json().at("scale");
      if (j.is_number()) {
        IRA_TRY_ASSIGN(const float s, number(c, "scale", 1.0f, 0.0, HUGE_VAL, true));
        t.scale = Vec3f::Constant(s);
      } else {
        IRA_TRY_ASSIGN(t.scale, vec3(c, "scale", t.scale));
        for (int i = 0; i < 3; ++i) {
          if (!(t.scale[i] > 0.0f)) return error(c, "scale[" + std::to_string(i) + "]", "expected a number > 0, got " + numberText(t.scale[i]));
        }
      }
    }
    return t;
  }

  Status checkPart(const Section& c, const std::string& key, const std::string& part, const SceneMesh& mesh) const {
    std::vector<std::string> known = kSyntheticParts;
    if (mesh.source == MeshSource::kIctFaceKit) {
      known.clear();
      for (const face::GeometryPart& p : face::ictGeometryParts()) known.push_back(p.name);
    }
    if (std::find(known.begin(), known.end(), part) == known.end()) {
      return error(c, key, "unknown geometry part '" + part + "'" + suggestion(part, known) + "; parts: " + joinQuoted(known));
    }
    return {};
  }

  Status checkMaterialName(const Section& c, const std::string& key, const std::string& name, const Scene& scene) const {
    if (scene.material(name) != nullptr) return {};
    std::vector<std::string> names;
    for (const SceneMaterial& m : scene.materials) names.push_back(m.name);
    return error(c, key, "unknown material '" + name + "'" + suggestion(name, names) + "; materials: " + joinQuoted(names));
  }

  Expected<SceneMesh> parseMesh(const Section& c, std::size_t index, const Scene& scene) {
    IRA_TRY(checkKeys(c, {"name", "source", "file", "kit", "parts", "transform", "material", "part_materials",
                          "performance", "visible"}));
    SceneMesh m;
    IRA_TRY_ASSIGN(m.name, c.getOr<std::string>("name", "mesh" + std::to_string(index)));
    IRA_TRY_ASSIGN(m.source, choice<MeshSource>(c, "source", {"file", "ict-facekit", "synthetic-subject"},
                                                {MeshSource::kFile, MeshSource::kIctFaceKit, MeshSource::kSyntheticSubject},
                                                MeshSource::kFile));
    if (m.source == MeshSource::kFile) {
      if (!c.has("file")) return error(c, "file", "required key is missing: a mesh needs \"file\" or a built-in \"source\"");
      if (c.has("kit")) return error(c, "kit", "only an \"ict-facekit\" source has a kit folder");
      IRA_TRY_ASSIGN(m.file, path(c, "file", Need::kFile));
      const std::string ext = [&] {
        std::string e = m.file.extension().string();
        for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        return e;
      }();
      if (ext != ".obj" && ext != ".gltf" && ext != ".glb") {
        return error(c, "file", "unsupported mesh file '" + m.file.filename().string() + "'; expected .obj, .gltf or .glb");
      }
      if (c.has("parts")) return error(c, "parts", "parts select geometry of a built-in face source, not of a file");
      if (c.has("part_materials")) return error(c, "part_materials", "part materials need a built-in face source");
      if (c.has("performance")) return error(c, "performance", "a performance drives a face rig: use a built-in face source");
    } else {
      if (c.has("file")) return error(c, "file", "a built-in source has no \"file\"" + std::string(m.source == MeshSource::kIctFaceKit ? " (use \"kit\" for the ICT-FaceKit folder)" : ""));
      if (m.source == MeshSource::kIctFaceKit) {
        IRA_TRY_ASSIGN(m.file, path(c, "kit", Need::kFolder, "data:ict-facekit"));
      } else if (c.has("kit")) {
        return error(c, "kit", "only an \"ict-facekit\" source has a kit folder");
      }
      IRA_TRY_ASSIGN(m.parts, stringList(c, "parts"));
      for (std::size_t i = 0; i < m.parts.size(); ++i) {
        IRA_TRY(checkPart(c, "parts[" + std::to_string(i) + "]", m.parts[i], m));
      }
      if (c.has("part_materials")) {
        IRA_TRY_ASSIGN(const Section pm, objectAt(c, "part_materials"));
        for (const auto& [part, value] : pm.json().items()) {
          IRA_TRY(checkPart(pm, part, part, m));
          if (!value.is_string()) return error(pm, part, "expected a material name (a string)");
          IRA_TRY(checkMaterialName(pm, part, value.get<std::string>(), scene));
          m.partMaterials[part] = value.get<std::string>();
        }
      }
      IRA_TRY_ASSIGN(m.performance, path(c, "performance", Need::kFile));
    }
    if (c.has("transform")) {
      IRA_TRY_ASSIGN(const Section t, objectAt(c, "transform"));
      IRA_TRY_ASSIGN(m.transform, parseTransform(t));
    }
    IRA_TRY_ASSIGN(m.material, c.getOr<std::string>("material", "default"));
    IRA_TRY(checkMaterialName(c, "material", m.material, scene));
    IRA_TRY_ASSIGN(m.visible, c.getOr<bool>("visible", true));
    return m;
  }

  Expected<SceneLight> parseLight(const Section& c, std::size_t index) {
    SceneLight l;
    IRA_TRY_ASSIGN(l.type, choice<LightType>(c, "type", {"directional", "point", "spot"},
                                             {LightType::kDirectional, LightType::kPoint, LightType::kSpot},
                                             LightType::kDirectional));
    switch (l.type) {
      case LightType::kDirectional:
        IRA_TRY(checkKeys(c, {"name", "type", "color", "intensity", "unit", "direction", "shadow", "radius_cm"}));
        break;
      case LightType::kPoint:
        IRA_TRY(checkKeys(c, {"name", "type", "color", "intensity", "unit", "position_cm", "range_cm", "shadow",
                              "radius_cm"}));
        break;
      case LightType::kSpot:
        IRA_TRY(checkKeys(c, {"name", "type", "color", "intensity", "unit", "position_cm", "direction", "target_cm",
                              "inner_angle_deg", "outer_angle_deg", "range_cm", "shadow", "radius_cm"}));
        break;
    }
    IRA_TRY_ASSIGN(l.name, c.getOr<std::string>("name", "light" + std::to_string(index)));
    IRA_TRY_ASSIGN(l.color, vec3(c, "color", l.color, 0.0));
    if (l.type == LightType::kDirectional) {
      IRA_TRY_ASSIGN(l.unit, choice<LightUnit>(c, "unit", {"lux"}, {LightUnit::kLux}, LightUnit::kLux));
    } else {
      IRA_TRY_ASSIGN(l.unit, choice<LightUnit>(c, "unit", {"cd", "lm"}, {LightUnit::kCandela, LightUnit::kLumen},
                                               LightUnit::kCandela));
    }
    const float defaultIntensity = l.type == LightType::kDirectional ? 1000.0f : l.unit == LightUnit::kLumen ? 1257.0f : 100.0f;
    IRA_TRY_ASSIGN(l.intensity, number(c, "intensity", defaultIntensity, 0.0));
    IRA_TRY_ASSIGN(l.positionCm, vec3(c, "position_cm", l.positionCm));
    if (c.has("direction") && c.has("target_cm")) {
      return error(c, "target_cm", "give either direction or target_cm, not both");
    }
    if (c.has("target_cm")) {
      IRA_TRY_ASSIGN(const Vec3f target, vec3(c, "target_cm", Vec3f::Zero()));
      const Vec3f d = target - l.positionCm;
      if (d.norm() < 1e-6f) return error(c, "target_cm", "the target is at the light's position");
      l.direction = d.normalized();
    } else {
      IRA_TRY_ASSIGN(l.direction, direction(c, "direction", l.direction));
    }
    IRA_TRY_ASSIGN(l.outerAngleDeg, number(c, "outer_angle_deg", l.outerAngleDeg, 0.0, 90.0, true));
    IRA_TRY_ASSIGN(l.innerAngleDeg, number(c, "inner_angle_deg", std::min(l.innerAngleDeg, 0.99f * l.outerAngleDeg), 0.0));
    if (!(l.innerAngleDeg < l.outerAngleDeg)) {
      return error(c, "inner_angle_deg", "expected a number < outer_angle_deg (" + numberText(l.outerAngleDeg) +
                                             "), got " + numberText(l.innerAngleDeg));
    }
    IRA_TRY_ASSIGN(l.rangeCm, number(c, "range_cm", 0.0f, 0.0));
    IRA_TRY_ASSIGN(l.shadow, c.getOr<bool>("shadow", true));
    IRA_TRY_ASSIGN(l.radiusCm, number(c, "radius_cm", l.radiusCm, 0.0));
    return l;
  }

  Expected<SceneCamera> parseCamera(const Section& c) const {
    IRA_TRY(checkKeys(c, {"position_cm", "target_cm", "up", "orbit", "focal_length_mm", "fov_y_deg",
                          "sensor_height_mm", "f_stop", "focus_distance_cm", "near_cm", "far_cm"}));
    SceneCamera cam;
    if (c.has("position_cm") && c.has("orbit")) return error(c, "orbit", "give either position_cm or orbit, not both");
    IRA_TRY_ASSIGN(cam.targetCm, vec3(c, "target_cm", cam.targetCm));
    IRA_TRY_ASSIGN(cam.positionCm, vec3(c, "position_cm", cam.positionCm));
    IRA_TRY_ASSIGN(cam.up, direction(c, "up", cam.up));
    if (c.has("orbit")) {
      IRA_TRY_ASSIGN(const Section o, objectAt(c, "orbit"));
      IRA_TRY(checkKeys(o, {"yaw_deg", "pitch_deg", "distance_cm"}));
      cam.orbit = true;
      IRA_TRY_ASSIGN(cam.yawDeg, number(o, "yaw_deg", 0.0f));
      IRA_TRY_ASSIGN(cam.pitchDeg, number(o, "pitch_deg", 0.0f, -89.0, 89.0));
      IRA_TRY_ASSIGN(cam.distanceCm, number(o, "distance_cm", cam.distanceCm, 0.0, HUGE_VAL, true));
      cam.positionCm = cam.position();
    } else if ((cam.positionCm - cam.targetCm).norm() < 1e-6f) {
      return error(c, "position_cm", "the camera position equals its target");
    }
    if (std::abs(cam.up.normalized().dot((cam.targetCm - cam.position()).normalized())) > 0.9999f) {
      return error(c, "up", "the up vector is parallel to the viewing direction");
    }
    IRA_TRY_ASSIGN(cam.sensorHeightMm, number(c, "sensor_height_mm", cam.sensorHeightMm, 0.0, HUGE_VAL, true));
    if (c.has("focal_length_mm") && c.has("fov_y_deg")) {
      return error(c, "fov_y_deg", "give either focal_length_mm or fov_y_deg, not both");
    }
    if (c.has("fov_y_deg")) {
      IRA_TRY_ASSIGN(const float fov, number(c, "fov_y_deg", 27.0f, 0.0, 179.0, true, false));
      cam.focalLengthMm = cam.sensorHeightMm / (2.0f * std::tan(fov * static_cast<float>(std::numbers::pi / 360.0)));
    } else {
      IRA_TRY_ASSIGN(cam.focalLengthMm, number(c, "focal_length_mm", cam.focalLengthMm, 0.0, HUGE_VAL, true));
    }
    IRA_TRY_ASSIGN(cam.fStop, number(c, "f_stop", cam.fStop, 0.0, HUGE_VAL, true));
    IRA_TRY_ASSIGN(cam.focusDistanceCm, number(c, "focus_distance_cm", 0.0f, 0.0));
    IRA_TRY_ASSIGN(cam.nearCm, number(c, "near_cm", cam.nearCm, 0.0, HUGE_VAL, true));
    IRA_TRY_ASSIGN(cam.farCm, number(c, "far_cm", cam.farCm, 0.0, HUGE_VAL, true));
    if (!(cam.farCm > cam.nearCm)) {
      return error(c, "far_cm", "expected a number > near_cm (" + numberText(cam.nearCm) + "), got " + numberText(cam.farCm));
    }
    return cam;
  }

  Status checkCubeFaces(const Section& c, std::string_view key, const fs::path& folder, const std::string& prefix) const {
    if (!options_.checkFiles) return {};
    for (const char* suffix : {"px", "nx", "py", "ny", "pz", "nz"}) {
      const fs::path face = folder / (prefix + suffix + ".hdr");
      std::error_code ec;
      if (!fs::is_regular_file(face, ec)) {
        return Error::notFound("cube face missing: " + face.string()).inFile(source_).atField(keyOf(c, key));
      }
    }
    return {};
  }

  Expected<SceneEnvironment> parseEnvironment(const Section& c) {
    IRA_TRY(checkKeys(c, {"type", "path", "face_prefix", "irradiance_prefix", "specular_prefix", "intensity",
                          "rotation_deg", "background"}));
    SceneEnvironment e;
    std::optional<EnvironmentKind> kind;
    if (c.has("type")) {
      IRA_TRY_ASSIGN(kind, choice<EnvironmentKind>(c, "type", {"none", "cube", "equirect"},
                                                   {EnvironmentKind::kNone, EnvironmentKind::kCubeFaces,
                                                    EnvironmentKind::kEquirect},
                                                   EnvironmentKind::kNone));
    }
    if (!kind) {  // inferred from the path: a .hdr/.exr file is a panorama, anything else a cube folder
      if (!c.has("path")) {
        kind = EnvironmentKind::kNone;
      } else {
        IRA_TRY_ASSIGN(const fs::path p, path(c, "path", Need::kNothing));
        const std::string ext = p.extension().string();
        kind = (ext == ".hdr" || ext == ".exr") ? EnvironmentKind::kEquirect : EnvironmentKind::kCubeFaces;
      }
    }
    e.kind = *kind;
    if (e.kind == EnvironmentKind::kNone) {
      for (const char* key : {"path", "face_prefix", "irradiance_prefix", "specular_prefix"}) {
        if (c.has(key)) return error(c, key, "an environment of type 'none' has no " + std::string(key));
      }
    } else {
      if (!c.has("path")) return error(c, "path", "required key is missing: the environment's folder or file");
      IRA_TRY_ASSIGN(e.path, path(c, "path", e.kind == EnvironmentKind::kCubeFaces ? Need::kFolder : Need::kFile));
    }
    if (e.kind == EnvironmentKind::kCubeFaces) {
      IRA_TRY_ASSIGN(e.facePrefix, c.getOr<std::string>("face_prefix", e.facePrefix));
      IRA_TRY_ASSIGN(e.irradiancePrefix, c.getOr<std::string>("irradiance_prefix", ""));
      IRA_TRY_ASSIGN(e.specularPrefix, c.getOr<std::string>("specular_prefix", ""));
      IRA_TRY(checkCubeFaces(c, "face_prefix", e.path, e.facePrefix));
      if (!e.irradiancePrefix.empty()) IRA_TRY(checkCubeFaces(c, "irradiance_prefix", e.path, e.irradiancePrefix));
      if (!e.specularPrefix.empty()) IRA_TRY(checkCubeFaces(c, "specular_prefix", e.path, e.specularPrefix + "0_"));
    } else {
      for (const char* key : {"face_prefix", "irradiance_prefix", "specular_prefix"}) {
        if (c.has(key)) return error(c, key, "only a cube environment has " + std::string(key));
      }
    }
    IRA_TRY_ASSIGN(e.intensity, number(c, "intensity", e.intensity, 0.0));
    IRA_TRY_ASSIGN(e.rotationDeg, number(c, "rotation_deg", 0.0f));
    IRA_TRY_ASSIGN(e.background, c.getOr<bool>("background", true));
    return e;
  }

  Expected<RenderSettings> parseSettings(const Section& c) const {
    IRA_TRY(checkKeys(c, {"width", "height", "exposure_ev100", "tone_map_placement", "passes", "fps", "sss", "ssao", "skin", "post",
                          "eyes",  // [EYES]
                          "transmittance"}));  // [SKIN] transmittance
    RenderSettings s;
    IRA_TRY_ASSIGN(s.width, c.getOr<int>("width", s.width));
    if (s.width < 1 || s.width > 16384) return error(c, "width", "expected an integer in [1, 16384], got " + std::to_string(s.width));
    IRA_TRY_ASSIGN(s.height, c.getOr<int>("height", s.height));
    if (s.height < 1 || s.height > 16384) return error(c, "height", "expected an integer in [1, 16384], got " + std::to_string(s.height));
    IRA_TRY_ASSIGN(s.exposureEv100, number(c, "exposure_ev100", s.exposureEv100, -20.0, 30.0));
    IRA_TRY_ASSIGN(const int placement, c.getOr<int>("tone_map_placement", 3));
    if (placement < 1 || placement > 3) {
      return error(c, "tone_map_placement", "expected 1, 2 or 3 (the notes' tone-mapping options), got " + std::to_string(placement));
    }
    s.toneMapPlacement = static_cast<ToneMapPlacement>(placement);
    IRA_TRY_ASSIGN(s.fps, number(c, "fps", s.fps, 0.0, 1000.0, true));
    if (c.has("passes")) {
      IRA_TRY_ASSIGN(const Section p, objectAt(c, "passes"));
      IRA_TRY(checkKeys(p, {"z_prepass", "ssao", "forward", "sss", "transparency", "tone_map", "smaa", "dof", "bloom",
                            "grain"}));
      RenderPasses& x = s.passes;
      IRA_TRY_ASSIGN(x.zPrepass, p.getOr<bool>("z_prepass", x.zPrepass));
      IRA_TRY_ASSIGN(x.ssao, p.getOr<bool>("ssao", x.ssao));
      IRA_TRY_ASSIGN(x.forward, p.getOr<bool>("forward", x.forward));
      IRA_TRY_ASSIGN(x.sss, p.getOr<bool>("sss", x.sss));
      IRA_TRY_ASSIGN(x.transparency, p.getOr<bool>("transparency", x.transparency));
      IRA_TRY_ASSIGN(x.toneMap, p.getOr<bool>("tone_map", x.toneMap));
      IRA_TRY_ASSIGN(x.smaa, p.getOr<bool>("smaa", x.smaa));
      IRA_TRY_ASSIGN(x.dof, p.getOr<bool>("dof", x.dof));
      IRA_TRY_ASSIGN(x.bloom, p.getOr<bool>("bloom", x.bloom));
      IRA_TRY_ASSIGN(x.grain, p.getOr<bool>("grain", x.grain));
    }
    if (c.has("post")) {  // [POST] docs/post.md
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "post"));
      IRA_TRY(checkKeys(q, {"aa", "edge_detection", "smaa_diagonals", "bloom_threshold", "bloom_sigma_px", "bloom_intensity",
                            "grain_intensity", "dof_max_radius_px"}));
      PostSettings& x = s.post;
      IRA_TRY_ASSIGN(x.aa, choice<PostAa>(q, "aa", {"smaa", "t2x", "auto"}, {PostAa::kSmaa1x, PostAa::kT2x, PostAa::kAuto}, x.aa));
      IRA_TRY_ASSIGN(x.edges, choice<PostEdges>(q, "edge_detection", {"luma", "color", "depth"},
                                                {PostEdges::kLuma, PostEdges::kColor, PostEdges::kDepth}, x.edges));
      IRA_TRY_ASSIGN(x.smaaDiagonals, q.getOr<bool>("smaa_diagonals", x.smaaDiagonals));  // [POST] diagonals
      IRA_TRY_ASSIGN(x.bloomThreshold, number(q, "bloom_threshold", x.bloomThreshold, 0.0));
      IRA_TRY_ASSIGN(x.bloomSigmaPx, number(q, "bloom_sigma_px", x.bloomSigmaPx, 0.0, 16.0, true));
      IRA_TRY_ASSIGN(x.bloomIntensity, number(q, "bloom_intensity", x.bloomIntensity, 0.0));
      IRA_TRY_ASSIGN(x.grainIntensity, number(q, "grain_intensity", x.grainIntensity, 0.0));
      IRA_TRY_ASSIGN(x.dofMaxRadiusPx, number(q, "dof_max_radius_px", x.dofMaxRadiusPx, 0.0, HUGE_VAL, true));
    }
    if (c.has("ssao")) {  // [SKIN] docs/skin.md
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "ssao"));
      IRA_TRY(checkKeys(q, {"radius_cm", "intensity", "bias_cm", "samples", "power", "blur_radius", "blur_sharpness"}));
      SsaoParams& x = s.ssao;
      IRA_TRY_ASSIGN(x.radiusCm, number(q, "radius_cm", x.radiusCm, 0.0, HUGE_VAL, true));
      IRA_TRY_ASSIGN(x.intensity, number(q, "intensity", x.intensity, 0.0));
      IRA_TRY_ASSIGN(x.biasCm, number(q, "bias_cm", x.biasCm, 0.0));
      IRA_TRY_ASSIGN(x.samples, q.getOr<int>("samples", x.samples));
      if (x.samples < 1 || x.samples > 32) return error(q, "samples", "expected an integer in [1, 32], got " + std::to_string(x.samples));
      IRA_TRY_ASSIGN(x.power, number(q, "power", x.power, 0.0, HUGE_VAL, true));
      IRA_TRY_ASSIGN(x.blurRadius, q.getOr<int>("blur_radius", x.blurRadius));
      if (x.blurRadius < 0 || x.blurRadius > 16) return error(q, "blur_radius", "expected an integer in [0, 16], got " + std::to_string(x.blurRadius));
      IRA_TRY_ASSIGN(x.blurSharpness, number(q, "blur_sharpness", x.blurSharpness, 0.0));
    }
    if (c.has("transmittance")) {  // [SKIN] the shadows pass's transmittance mode
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "transmittance"));
      IRA_TRY(checkKeys(q, {"mode", "samples"}));
      using shading::TransmittanceMode;
      IRA_TRY_ASSIGN(s.transmittanceMode, choice<TransmittanceMode>(q, "mode", {"off", "single", "multi"},
                                                                    {TransmittanceMode::kOff, TransmittanceMode::kSingle, TransmittanceMode::kMulti},
                                                                    s.transmittanceMode));
      IRA_TRY_ASSIGN(s.transmittanceSamples, q.getOr<int>("samples", s.transmittanceSamples));
      const int n = s.transmittanceSamples;
      if (n != 1 && n != 2 && n != 4 && n != 8 && n != 16) return error(q, "samples", "expected 1, 2, 4, 8 or 16, got " + std::to_string(n));
    }
    if (c.has("skin")) {  // [SKIN] docs/skin.md
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "skin"));
      IRA_TRY(checkKeys(q, {"ssao", "baked_ao", "specular_occlusion_power", "ao_mode", "color_bleed_strength",
                            "ao_saturation", "variance_to_gloss", "bent_normals", "cavity_in_fresnel", "two_lobes",
                            "ambient_sss", "ambient_sss_bands", "ambient_sss_strength"}));
      SkinSettings& x = s.skin;
      IRA_TRY_ASSIGN(x.ssao, q.getOr<bool>("ssao", x.ssao));
      IRA_TRY_ASSIGN(x.bakedAo, q.getOr<bool>("baked_ao", x.bakedAo));
      IRA_TRY_ASSIGN(x.specularOcclusionPower, number(q, "specular_occlusion_power", x.specularOcclusionPower, 0.0, 64.0));
      IRA_TRY_ASSIGN(x.aoMode, choice<AoMode>(q, "ao_mode", {"regular", "saturated", "color_bleed"},
                                              {AoMode::kRegular, AoMode::kSaturated, AoMode::kColorBleed}, x.aoMode));
      IRA_TRY_ASSIGN(x.colorBleedStrength, vec3(q, "color_bleed_strength", x.colorBleedStrength, 0.0));
      for (int i = 0; i < 3; ++i) {
        if (!(x.colorBleedStrength[i] < 1.0f)) return error(q, "color_bleed_strength[" + std::to_string(i) + "]", "expected a number in [0, 1)");
      }
      IRA_TRY_ASSIGN(x.aoSaturation, number(q, "ao_saturation", x.aoSaturation, 0.0));
      IRA_TRY_ASSIGN(x.varianceToGloss, q.getOr<bool>("variance_to_gloss", x.varianceToGloss));
      IRA_TRY_ASSIGN(x.bentNormals, q.getOr<bool>("bent_normals", x.bentNormals));
      IRA_TRY_ASSIGN(x.cavityInFresnel, q.getOr<bool>("cavity_in_fresnel", x.cavityInFresnel));
      IRA_TRY_ASSIGN(x.twoLobes, q.getOr<bool>("two_lobes", x.twoLobes));
      IRA_TRY_ASSIGN(x.ambientSss, q.getOr<bool>("ambient_sss", x.ambientSss));
      IRA_TRY_ASSIGN(x.ambientSssBands, q.getOr<int>("ambient_sss_bands", x.ambientSssBands));
      if (x.ambientSssBands != 1 && x.ambientSssBands != 2) return error(q, "ambient_sss_bands", "expected 1 (SH1) or 2 (SH4), got " + std::to_string(x.ambientSssBands));
      IRA_TRY_ASSIGN(x.ambientSssStrength, number(q, "ambient_sss_strength", x.ambientSssStrength, 0.0));
    }
    if (c.has("eyes")) {  // [EYES] docs/eyes.md (ira/render/eye_settings.h)
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "eyes"));
      IRA_TRY(parseEyeSettings(q, s.eyes));
      // path() caches the data folder, hence not const; parseSettings is.
      IRA_TRY_ASSIGN(s.eyes.causticsAtlas,
                     const_cast<Parser*>(this)->path(q, "caustics_atlas", Need::kFile));
    }
    if (c.has("sss")) {  // [SSS] docs/sss.md
      IRA_TRY_ASSIGN(const Section q, objectAt(c, "sss"));
      IRA_TRY(checkKeys(q, {"wide_radius_cm", "narrow_radius", "narrow_strength", "samples", "jitter", "hybrid_factor",
                            "follow_surface", "texturing", "specular_aware_scale"}));
      SssParams& x = s.sss;
      IRA_TRY_ASSIGN(x.profile.wideRadiusCm, vec3(q, "wide_radius_cm", x.profile.wideRadiusCm, 0.0));
      for (int i = 0; i < 3; ++i) {
        if (!(x.profile.wideRadiusCm[i] > 0.0f)) return error(q, "wide_radius_cm[" + std::to_string(i) + "]", "expected a number > 0");
      }
      IRA_TRY_ASSIGN(x.profile.narrowRadius, number(q, "narrow_radius", x.profile.narrowRadius, 0.0, 1.0, true));
      IRA_TRY_ASSIGN(x.profile.narrowStrength, vec3(q, "narrow_strength", x.profile.narrowStrength, 0.0));
      for (int i = 0; i < 3; ++i) {
        if (x.profile.narrowStrength[i] > 1.0f) return error(q, "narrow_strength[" + std::to_string(i) + "]", "expected a number in [0, 1]");
      }
      IRA_TRY_ASSIGN(x.sampleCount, q.getOr<int>("samples", x.sampleCount));
      if (x.sampleCount < 3 || x.sampleCount > shading::kSssMaxSamples || x.sampleCount % 2 == 0) {
        return error(q, "samples", "expected an odd integer in [3, " + std::to_string(shading::kSssMaxSamples) + "], got " + std::to_string(x.sampleCount));
      }
      IRA_TRY_ASSIGN(x.jitter, choice<SssJitter>(q, "jitter", {"separable", "jittered", "hybrid"},
                                                 {SssJitter::kSeparable, SssJitter::kJittered, SssJitter::kHybrid}, x.jitter));
      IRA_TRY_ASSIGN(x.hybridFactor, number(q, "hybrid_factor", x.hybridFactor, 0.0, HUGE_VAL, true));
      IRA_TRY_ASSIGN(x.followSurface, number(q, "follow_surface", x.followSurface, 0.0));
      IRA_TRY_ASSIGN(x.texturing, choice<SssTexturing>(q, "texturing", {"post", "pre", "sqrt"},
                                                       {SssTexturing::kPostScatter, SssTexturing::kPreScatter, SssTexturing::kSqrt},
                                                       x.texturing));
      IRA_TRY_ASSIGN(x.specularAwareScale, number(q, "specular_aware_scale", x.specularAwareScale, 0.0));
    }
    return s;
  }

  std::string source_;
  SceneLoadOptions options_;
  fs::path baseDir_;
  fs::path dataDir_;
  bool dataDirResolved_ = false;
};

}  // namespace

Expected<Scene> parseScene(std::string_view text, const std::string& sourceName, const SceneLoadOptions& options) {
  IRA_TRY_ASSIGN(const JsonConfig root, JsonConfig::parse(text, sourceName));  // syntax errors carry line/column
  Expected<Scene> scene = Parser(sourceName, options).parse(root);
  if (scene.ok()) return scene;
  Error e = scene.error();
  if (e.line() == 0 && !e.field().empty()) e.atLine(detail::lineOfKey(detail::jsonKeyLines(text), e.field()));
  if (e.file().empty()) e.inFile(sourceName);
  return e;
}

Expected<Scene> loadScene(const fs::path& path, const SceneLoadOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error::notFound("scene file does not exist").inFile(path);
  IRA_TRY_ASSIGN(const std::string text, readTextFile(path));
  return parseScene(text, path.string(), options);
}

}  // namespace ira::render
