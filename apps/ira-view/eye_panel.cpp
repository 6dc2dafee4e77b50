#include "eye_panel.h"

#include <algorithm>
#include <string>

#include <imgui.h>

#include "ira/render/passes/eye_pass.h"
#include "ira/render/passes/transparency_pass.h"
#include "skin_panel.h"  // parseBoolSetting, parseNumberSetting

namespace ira::view {
namespace {

render::EyePass* eyePass(render::Renderer& renderer) {
  return dynamic_cast<render::EyePass*>(renderer.passes().find("eyes"));
}

// Copies the look of eye 0 to eye 1, keeping eye 1's geometry and on/off.
void copyLook(render::EyePass& pass) {
  const render::EyeParams& a = pass.eye(0);
  render::EyeParams& b = pass.eye(1);
  const render::EyeParams geometry = b;
  b = a;
  b.enabled = geometry.enabled;
  b.centre = geometry.centre;
  b.front = geometry.front;
  b.up = geometry.up;
  b.limbusRadius = geometry.limbusRadius;
  b.limbusWidth = geometry.limbusWidth;
  b.irisPlane = geometry.irisPlane;
  b.eyeRadius = geometry.eyeRadius;
}

}  // namespace

bool& eyePanelOpen() {
  static bool open = false;
  return open;
}

void drawEyePanel(render::Renderer& renderer) {
  render::EyePass* pass = eyePass(renderer);
  if (pass == nullptr) return;
  if (eyePanelOpen()) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Eyes")) return;
  render::EyeParams& e = pass->eye(0);
  bool changed = false;
  const char* modes[] = {"none", "parallax", "physical (Snell)"};
  int mode = static_cast<int>(e.refraction);
  if (ImGui::Combo("refraction", &mode, modes, 3)) {
    e.refraction = static_cast<render::EyeRefraction>(mode);
    changed = true;
  }
  if (e.refraction == render::EyeRefraction::kParallax) {
    changed |= ImGui::SliderFloat("parallax scale", &e.parallaxScale, 0.0f, 3.0f, "%.2f");
  }
  changed |= ImGui::SliderFloat("pupil dilation", &e.pupilScale, 0.3f, 2.5f, "%.2f");
  changed |= ImGui::SliderFloat("wetness", &e.wetness, 0.0f, 1.0f, "%.2f");
  changed |= ImGui::SliderFloat("tear-film bump", &e.tearStrength, 0.0f, 0.2f, "%.3f");
  changed |= ImGui::SliderFloat("tear-film frequency", &e.tearFrequency, 0.5f, 10.0f, "%.1f");
  changed |= ImGui::SliderFloat("gloss", &e.gloss, 0.5f, 1.0f, "%.3f");
  changed |= ImGui::SliderFloat("sclera wrap", &e.wrap, 0.0f, 1.0f, "%.2f");
  changed |= ImGui::SliderFloat("sclera redness", &e.scleraRedness, 0.0f, 1.0f, "%.2f");
  changed |= ImGui::SliderFloat("vein redness", &e.veinRedness, 0.0f, 1.0f, "%.2f");
  changed |= ImGui::ColorEdit3("sclera tint", e.scleraTint.data(), ImGuiColorEditFlags_Float);
  changed |= ImGui::ColorEdit3("vein tint", e.veinTint.data(), ImGuiColorEditFlags_Float);
  changed |= ImGui::Checkbox("caustics", &e.caustics);
  changed |= ImGui::SliderFloat("reflection occlusion", &e.reflectionOcclusion, 0.0f, 1.0f, "%.2f");
  if (changed) copyLook(*pass);
  render::EyeSsrParams& ssr = pass->ssr();
  ImGui::Checkbox("screen-space reflections", &ssr.enabled);
  if (ssr.enabled) {
    ImGui::SliderFloat("SSR strength", &ssr.strength, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("SSR max distance (cm)", &ssr.maxDistance, 0.5f, 20.0f, "%.1f");
    ImGui::SliderFloat("SSR thickness (cm)", &ssr.thickness, 0.05f, 3.0f, "%.2f");
    ImGui::SliderInt("SSR steps", &ssr.steps, 4, 128);
  }
  if (auto* films = dynamic_cast<render::TransparencyPass*>(renderer.passes().find("transparency"))) {
    render::TransparencyParams& t = films->params();
    ImGui::SliderFloat("tear film softness (cm)", &t.softness, 0.01f, 1.0f, "%.2f");
    ImGui::SliderFloat("tear film opacity", &t.opacity, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("tear film blur (px)", &t.blurRadius, 0.0f, 12.0f, "%.1f");
  }
}

Status applyEyeSetting(render::Renderer& renderer, std::string_view key, std::string_view value) {
  if (key == "panel.eyes_open") {
    IRA_TRY_ASSIGN(eyePanelOpen(), parseBoolSetting(key, value));
    return {};
  }
  render::EyePass* pass = eyePass(renderer);
  if (pass == nullptr) return Error::unsupported("--set " + std::string(key) + ": no eyes pass");
  render::EyeParams& e = pass->eye(0);
  render::EyeSsrParams& ssr = pass->ssr();
  auto* films = dynamic_cast<render::TransparencyPass*>(renderer.passes().find("transparency"));
  const std::string_view k = key.starts_with("eyes.") ? key.substr(5) : std::string_view();
  if (k == "refraction") {
    if (value == "none") {
      e.refraction = render::EyeRefraction::kNone;
    } else if (value == "parallax") {
      e.refraction = render::EyeRefraction::kParallax;
    } else if (value == "physical") {
      e.refraction = render::EyeRefraction::kPhysical;
    } else {
      return Error::invalidInput("--set " + std::string(key) + "=" + std::string(value) +
                                 ": expected none, parallax or physical");
    }
  } else if (k == "caustics") {
    IRA_TRY_ASSIGN(e.caustics, parseBoolSetting(key, value));
  } else if (k == "ssr") {
    IRA_TRY_ASSIGN(ssr.enabled, parseBoolSetting(key, value));
  } else if (k == "ssr_steps") {
    IRA_TRY_ASSIGN(const float steps, parseNumberSetting(key, value));
    ssr.steps = std::clamp(int(steps), 1, 128);
  } else {
    float* target = nullptr;
    if (k == "parallax_scale") target = &e.parallaxScale;
    if (k == "pupil_dilation") target = &e.pupilScale;
    if (k == "wetness") target = &e.wetness;
    if (k == "tear_strength") target = &e.tearStrength;
    if (k == "tear_frequency") target = &e.tearFrequency;
    if (k == "gloss") target = &e.gloss;
    if (k == "wrap") target = &e.wrap;
    if (k == "sclera_redness") target = &e.scleraRedness;
    if (k == "vein_redness") target = &e.veinRedness;
    if (k == "reflection_occlusion") target = &e.reflectionOcclusion;
    if (k == "ssr_strength") target = &ssr.strength;
    if (k == "ssr_max_distance_cm") target = &ssr.maxDistance;
    if (k == "ssr_thickness_cm") target = &ssr.thickness;
    if (films != nullptr && k == "film_softness_cm") target = &films->params().softness;
    if (films != nullptr && k == "film_opacity") target = &films->params().opacity;
    if (films != nullptr && k == "film_blur_px") target = &films->params().blurRadius;
    if (target == nullptr) {
      return Error::invalidInput("--set " + std::string(key) + ": unknown eye setting");
    }
    IRA_TRY_ASSIGN(*target, parseNumberSetting(key, value));
  }
  copyLook(*pass);
  return {};
}

}  // namespace ira::view
