#include "ira/render/eye_settings.h"

#include <array>
#include <string>

namespace ira::render {
namespace {

constexpr std::array<const char*, 3> kRefraction = {"none", "parallax", "physical"};

Status rangeError(const JsonConfig& section, const std::string& key, const std::string& what) {
  return Error::invalidInput("'" + key + "': " + what).inFile(section.source()).atField(key);
}

Expected<float> number(const JsonConfig& s, const std::string& key, float fallback, float lo,
                       float hi) {
  IRA_TRY_ASSIGN(const double value, s.getOr<double>(key, fallback));
  if (!(value >= lo && value <= hi)) {
    return rangeError(s, key, "expected a number in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "], got " + std::to_string(value))
        .error();
  }
  return float(value);
}

Expected<Vec3f> colour(const JsonConfig& s, const std::string& key, const Vec3f& fallback) {
  if (!s.has(key)) return fallback;
  IRA_TRY_ASSIGN(const std::vector<double> v, s.get<std::vector<double>>(key));
  if (v.size() != 3) return rangeError(s, key, "expected [r, g, b]").error();
  for (double c : v) {
    if (!(c >= 0.0 && c <= 1.0)) return rangeError(s, key, "expected values in [0, 1]").error();
  }
  return Vec3f(float(v[0]), float(v[1]), float(v[2]));
}

}  // namespace

Status parseEyeSettings(const JsonConfig& s, EyeSettings& e) {
  IRA_TRY(s.checkKeys({"refraction", "iris_depth_cm", "pupil_dilation", "wetness",
                       "sclera_redness", "vein_redness", "sclera_tint", "vein_tint", "ssr",
                       "caustics", "reflection_occlusion", "caustics_atlas"}));
  const Expected<std::string> read =
      s.getOr<std::string>("refraction", kRefraction[int(e.refraction)]);
  if (!read) return read.error();
  const std::string_view refraction = *read;
  bool found = false;
  for (std::size_t i = 0; i < kRefraction.size(); ++i) {
    if (refraction == std::string_view(kRefraction[i])) {
      e.refraction = EyeRefraction(int(i));
      found = true;
    }
  }
  if (!found) {
    return rangeError(s, "refraction",
                      "expected \"none\", \"parallax\" or \"physical\", got \"" + *read + "\"");
  }
  IRA_TRY_ASSIGN(e.irisDepthCm, s.getOr<float>("iris_depth_cm", e.irisDepthCm));
  if (e.irisDepthCm > 2.0f) return rangeError(s, "iris_depth_cm", "expected <= 2 cm (< 0: measured)");
  IRA_TRY_ASSIGN(e.pupilDilation, number(s, "pupil_dilation", e.pupilDilation, 0.2f, 3.0f));
  IRA_TRY_ASSIGN(e.wetness, number(s, "wetness", e.wetness, 0.0f, 1.0f));
  IRA_TRY_ASSIGN(e.scleraRedness, number(s, "sclera_redness", e.scleraRedness, 0.0f, 1.0f));
  IRA_TRY_ASSIGN(e.veinRedness, number(s, "vein_redness", e.veinRedness, 0.0f, 1.0f));
  IRA_TRY_ASSIGN(e.scleraTint, colour(s, "sclera_tint", e.scleraTint));
  IRA_TRY_ASSIGN(e.veinTint, colour(s, "vein_tint", e.veinTint));
  IRA_TRY_ASSIGN(e.ssr, s.getOr<bool>("ssr", e.ssr));
  IRA_TRY_ASSIGN(e.caustics, s.getOr<bool>("caustics", e.caustics));
  IRA_TRY_ASSIGN(e.reflectionOcclusion, s.getOr<bool>("reflection_occlusion", e.reflectionOcclusion));
  return {};
}

nlohmann::json eyeSettingsJson(const EyeSettings& e) {
  auto vec = [](const Vec3f& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json j = {{"refraction", kRefraction[int(e.refraction)]},
                      {"iris_depth_cm", e.irisDepthCm},
                      {"pupil_dilation", e.pupilDilation},
                      {"wetness", e.wetness},
                      {"sclera_redness", e.scleraRedness},
                      {"vein_redness", e.veinRedness},
                      {"sclera_tint", vec(e.scleraTint)},
                      {"vein_tint", vec(e.veinTint)},
                      {"ssr", e.ssr},
                      {"caustics", e.caustics},
                      {"reflection_occlusion", e.reflectionOcclusion}};
  if (!e.causticsAtlas.empty()) j["caustics_atlas"] = e.causticsAtlas.generic_string();
  return j;
}

void applyEyeSettings(const EyeSettings& e, EyePass& pass, int index, float apex) {
  EyeParams& eye = pass.eye(index);
  eye.refraction = e.refraction;
  if (e.irisDepthCm >= 0.0f && apex > 0.0f) eye.irisPlane = apex - e.irisDepthCm;
  eye.pupilScale = e.pupilDilation;
  eye.wetness = e.wetness;
  eye.scleraRedness = e.scleraRedness;
  eye.veinRedness = e.veinRedness;
  eye.scleraTint = e.scleraTint;
  eye.veinTint = e.veinTint;
  eye.caustics = e.caustics;
  eye.reflectionOcclusion = e.reflectionOcclusion ? 1.0f : 0.0f;
  pass.ssr().enabled = e.ssr;
}

}  // namespace ira::render
