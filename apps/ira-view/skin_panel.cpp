#include "skin_panel.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include <imgui.h>

#include "ira/render/passes/shadow_pass.h"
#include "ira/render/passes/ssao_pass.h"

namespace ira::view {
namespace {

render::ShadowPass* findShadowPass(render::Renderer& renderer) {
  return dynamic_cast<render::ShadowPass*>(renderer.passes().find("shadows"));
}

Error badValue(std::string_view key, std::string_view value, std::string_view expected) {
  return Error::invalidInput("--set " + std::string(key) + "=" + std::string(value) + ": expected " +
                             std::string(expected));
}

}  // namespace

render::SkinSettings& viewerSkinSettings() {
  static render::SkinSettings settings;
  return settings;
}

bool& skinPanelOpen() {
  static bool open = false;
  return open;
}

void drawSkinPanel(render::Renderer& renderer) {
  if (skinPanelOpen()) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Skin detail and occlusion")) return;
  render::SkinSettings& s = viewerSkinSettings();
  if (render::SsaoPass* ssao = render::findSsaoPass(renderer.passes())) {
    bool enabled = ssao->enabled();
    if (ImGui::Checkbox("SSAO pass", &enabled)) ssao->setEnabled(enabled);
    render::SsaoParams& p = ssao->params();
    ImGui::SliderFloat("radius (cm)", &p.radiusCm, 0.1f, 10.0f, "%.2f");
    ImGui::SliderFloat("intensity", &p.intensity, 0.0f, 4.0f, "%.2f");
    ImGui::SliderInt("samples", &p.samples, 1, 32);
    ImGui::SliderInt("blur radius (px)", &p.blurRadius, 0, 16);
  }
  ImGui::Checkbox("use SSAO", &s.ssao);
  ImGui::Checkbox("use baked AO (min)", &s.bakedAo);
  const char* modes[] = {"regular", "saturated", "colour bleed"};
  int mode = static_cast<int>(s.aoMode);
  if (ImGui::Combo("AO variant", &mode, modes, 3)) s.aoMode = static_cast<render::AoMode>(mode);
  if (s.aoMode == render::AoMode::kSaturated) {
    ImGui::SliderFloat("saturation", &s.aoSaturation, 0.0f, 4.0f, "%.2f");
  }
  if (s.aoMode == render::AoMode::kColorBleed) {
    ImGui::SliderFloat3("bleed strength RGB", s.colorBleedStrength.data(), 0.0f, 0.95f, "%.2f");
  }
  ImGui::SliderFloat("specular occlusion power", &s.specularOcclusionPower, 0.0f, 16.0f, "%.1f");
  ImGui::Checkbox("variance to gloss", &s.varianceToGloss);
  ImGui::Checkbox("bent normals", &s.bentNormals);
  ImGui::Checkbox("cavity inside Fresnel", &s.cavityInFresnel);
  ImGui::Checkbox("two specular lobes", &s.twoLobes);
  ImGui::Checkbox("ambient SSS from SH", &s.ambientSss);
  const char* bands[] = {"SH1 (ambient term)", "SH4 x SH4"};
  int band = s.ambientSssBands == 1 ? 0 : 1;
  if (ImGui::Combo("ambient SSS bands", &band, bands, 2)) s.ambientSssBands = band + 1;
  ImGui::SliderFloat("ambient SSS strength", &s.ambientSssStrength, 0.0f, 4.0f, "%.2f");
  if (render::ShadowPass* shadows = findShadowPass(renderer)) {
    render::shading::TransmittanceParams& t = shadows->params().transmittance;
    const char* tModes[] = {"off", "single sample", "multi sample"};
    int tMode = static_cast<int>(t.mode);
    if (ImGui::Combo("transmittance", &tMode, tModes, 3)) {
      t.mode = static_cast<render::shading::TransmittanceMode>(tMode);
    }
    const int counts[] = {1, 2, 4, 8, 16};
    int index = 0;
    while (index < 4 && counts[index] < t.sampleCount) ++index;
    const std::string shown = std::to_string(counts[index]);  // the slider moves over 2^k
    if (ImGui::SliderInt("transmittance samples", &index, 0, 4, shown.c_str())) {
      t.sampleCount = counts[index];
    }
    ImGui::SliderFloat("transmittance strength", &shadows->params().transmittanceStrength, 0.0f,
                       4.0f, "%.2f");
  }
}

Expected<bool> parseBoolSetting(std::string_view key, std::string_view value) {
  if (value == "true" || value == "1" || value == "on") return true;
  if (value == "false" || value == "0" || value == "off") return false;
  return badValue(key, value, "true or false");
}

Expected<float> parseNumberSetting(std::string_view key, std::string_view value) {
  const std::string text(value);
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    return badValue(key, value, "a number");
  }
  return v;
}

Status applySkinSetting(render::Renderer& renderer, std::string_view key, std::string_view value) {
  render::SkinSettings& s = viewerSkinSettings();
  struct BoolKey {
    std::string_view name;
    bool* field;
  };
  const BoolKey bools[] = {{"skin.ssao", &s.ssao},
                           {"skin.baked_ao", &s.bakedAo},
                           {"skin.variance_to_gloss", &s.varianceToGloss},
                           {"skin.bent_normals", &s.bentNormals},
                           {"skin.cavity_in_fresnel", &s.cavityInFresnel},
                           {"skin.two_lobes", &s.twoLobes},
                           {"skin.ambient_sss", &s.ambientSss}};
  for (const BoolKey& b : bools) {
    if (key == b.name) {
      IRA_TRY_ASSIGN(*b.field, parseBoolSetting(key, value));
      return {};
    }
  }
  struct NumberKey {
    std::string_view name;
    float* field;
  };
  const NumberKey numbers[] = {{"skin.specular_occlusion_power", &s.specularOcclusionPower},
                               {"skin.ao_saturation", &s.aoSaturation},
                               {"skin.ambient_sss_strength", &s.ambientSssStrength}};
  for (const NumberKey& n : numbers) {
    if (key == n.name) {
      IRA_TRY_ASSIGN(*n.field, parseNumberSetting(key, value));
      return {};
    }
  }
  if (key == "panel.skin_open") {
    IRA_TRY_ASSIGN(skinPanelOpen(), parseBoolSetting(key, value));
    return {};
  }
  if (key == "skin.ao_mode") {
    if (value == "regular") s.aoMode = render::AoMode::kRegular;
    else if (value == "saturated") s.aoMode = render::AoMode::kSaturated;
    else if (value == "color_bleed") s.aoMode = render::AoMode::kColorBleed;
    else return badValue(key, value, "regular, saturated or color_bleed");
    return {};
  }
  if (key == "skin.ambient_sss_bands") {
    if (value != "1" && value != "2") return badValue(key, value, "1 (SH1) or 2 (SH4)");
    s.ambientSssBands = value == "1" ? 1 : 2;
    return {};
  }
  if (key.starts_with("ssao.")) {
    render::SsaoPass* ssao = render::findSsaoPass(renderer.passes());
    if (ssao == nullptr) return Error::invalidInput("--set " + std::string(key) + ": no ssao pass");
    if (key == "ssao.enabled") {
      IRA_TRY_ASSIGN(const bool on, parseBoolSetting(key, value));
      ssao->setEnabled(on);
      return {};
    }
    if (key == "ssao.radius_cm") {
      IRA_TRY_ASSIGN(ssao->params().radiusCm, parseNumberSetting(key, value));
      return {};
    }
    if (key == "ssao.intensity") {
      IRA_TRY_ASSIGN(ssao->params().intensity, parseNumberSetting(key, value));
      return {};
    }
    if (key == "ssao.samples") {
      IRA_TRY_ASSIGN(const float n, parseNumberSetting(key, value));
      if (n < 1 || n > 32 || n != std::floor(n)) return badValue(key, value, "an integer in 1..32");
      ssao->params().samples = int(n);
      return {};
    }
  }
  if (key.starts_with("transmittance.")) {
    render::ShadowPass* shadows = findShadowPass(renderer);
    if (shadows == nullptr) {
      return Error::invalidInput("--set " + std::string(key) + ": no shadows pass");
    }
    render::shading::TransmittanceParams& t = shadows->params().transmittance;
    if (key == "transmittance.mode") {
      using render::shading::TransmittanceMode;
      if (value == "off") t.mode = TransmittanceMode::kOff;
      else if (value == "single") t.mode = TransmittanceMode::kSingle;
      else if (value == "multi") t.mode = TransmittanceMode::kMulti;
      else return badValue(key, value, "off, single or multi");
      return {};
    }
    if (key == "transmittance.samples") {
      if (value != "1" && value != "2" && value != "4" && value != "8" && value != "16") {
        return badValue(key, value, "1, 2, 4, 8 or 16");
      }
      t.sampleCount = std::atoi(std::string(value).c_str());
      return {};
    }
    if (key == "transmittance.strength") {
      IRA_TRY_ASSIGN(shadows->params().transmittanceStrength, parseNumberSetting(key, value));
      return {};
    }
  }
  return Error::invalidInput("--set " + std::string(key) + ": unknown key (skin panel)");
}

}  // namespace ira::view
