#include "sss_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "ira/render/passes/sss_pass.h"
#include "skin_panel.h"

namespace ira::view {

bool& sssPanelOpen() {
  static bool open = false;
  return open;
}

void drawSssPanel(render::Renderer& renderer) {
  auto* pass = dynamic_cast<render::SssPass*>(renderer.passes().find("sss"));
  if (pass == nullptr) return;
  if (sssPanelOpen()) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Subsurface scattering")) return;
  render::SssParams& p = pass->params();
  ImGui::Checkbox("enabled##sss", &p.enabled);
  // Wide radius in mm for the slider (the parameter is in cm).
  float wideMm[3] = {p.profile.wideRadiusCm.x() * 10.0f, p.profile.wideRadiusCm.y() * 10.0f,
                     p.profile.wideRadiusCm.z() * 10.0f};
  if (ImGui::DragFloat3("wide radius RGB (mm)", wideMm, 0.01f, 0.01f, 20.0f, "%.2f")) {
    for (int c = 0; c < 3; ++c) p.profile.wideRadiusCm[c] = std::max(wideMm[c], 0.01f) * 0.1f;
  }
  ImGui::SliderFloat("narrow radius (x wide)", &p.profile.narrowRadius, 0.01f, 1.0f, "%.2f");
  ImGui::ColorEdit3("narrow strength RGB", p.profile.narrowStrength.data(),
                    ImGuiColorEditFlags_Float);
  int samples = p.sampleCount;
  if (ImGui::SliderInt("samples", &samples, 3, render::shading::kSssMaxSamples)) {
    p.sampleCount = samples | 1;  // odd
  }
  const char* jitters[] = {"separable", "jittered", "hybrid"};
  int jitter = static_cast<int>(p.jitter);
  if (ImGui::Combo("axes", &jitter, jitters, 3)) p.jitter = static_cast<render::SssJitter>(jitter);
  if (p.jitter == render::SssJitter::kHybrid) {
    ImGui::SliderFloat("hybrid factor", &p.hybridFactor, 0.1f, 8.0f, "%.2f");
  }
  ImGui::SliderFloat("follow surface (1/cm)", &p.followSurface, 0.0f, 20.0f, "%.2f");
  const char* texturings[] = {"post-scatter", "pre-scatter", "sqrt (mixed)"};
  int texturing = static_cast<int>(p.texturing);
  if (ImGui::Combo("texturing", &texturing, texturings, 3)) {
    p.texturing = static_cast<render::SssTexturing>(texturing);
  }
  ImGui::DragFloat("specular-aware scale", &p.specularAwareScale, 0.1f, 0.0f, 1000.0f, "%.2f");
  const render::shading::SssKernel& k = pass->kernel();
  if (!k.taps.empty()) {
    ImGui::TextDisabled("%d taps over +-%.2f mm; centre weight %.3f %.3f %.3f",
                        int(k.taps.size()), k.rangeCm * 10.0f, k.taps[0].weight.x(),
                        k.taps[0].weight.y(), k.taps[0].weight.z());
  }
}

Status applySssSetting(render::Renderer& renderer, std::string_view key, std::string_view value) {
  auto* pass = dynamic_cast<render::SssPass*>(renderer.passes().find("sss"));
  if (pass == nullptr) return Error::invalidInput("--set " + std::string(key) + ": no sss pass");
  render::SssParams& p = pass->params();
  const std::string text(value);
  auto bad = [&](const char* expected) {
    return Error::invalidInput("--set " + std::string(key) + "=" + text + ": expected " + expected);
  };
  auto rgb = [&](Vec3f& out, float scale) -> Status {
    float r = 0, g = 0, b = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &extra) != 3) return bad("R,G,B");
    out = Vec3f(r, g, b) * scale;
    return {};
  };
  if (key == "panel.sss_open") {
    IRA_TRY_ASSIGN(sssPanelOpen(), parseBoolSetting(key, value));
  } else if (key == "sss.enabled") {
    IRA_TRY_ASSIGN(p.enabled, parseBoolSetting(key, value));
  } else if (key == "sss.wide_radius_mm") {  // the panel's mm slider; the parameter is in cm
    IRA_TRY(rgb(p.profile.wideRadiusCm, 0.1f));
    p.profile.wideRadiusCm = p.profile.wideRadiusCm.cwiseMax(0.001f);
  } else if (key == "sss.narrow_radius") {
    IRA_TRY_ASSIGN(p.profile.narrowRadius, parseNumberSetting(key, value));
    p.profile.narrowRadius = std::clamp(p.profile.narrowRadius, 0.01f, 1.0f);
  } else if (key == "sss.narrow_strength") {
    IRA_TRY(rgb(p.profile.narrowStrength, 1.0f));
  } else if (key == "sss.samples") {
    IRA_TRY_ASSIGN(const float n, parseNumberSetting(key, value));
    if (n < 3 || n > render::shading::kSssMaxSamples || int(n) % 2 == 0) return bad("an odd count");
    p.sampleCount = int(n);
  } else if (key == "sss.jitter") {
    if (text == "separable") p.jitter = render::SssJitter::kSeparable;
    else if (text == "jittered") p.jitter = render::SssJitter::kJittered;
    else if (text == "hybrid") p.jitter = render::SssJitter::kHybrid;
    else return bad("separable, jittered or hybrid");
  } else {
    return Error::invalidInput("--set " + std::string(key) + ": unknown key (sss panel)");
  }
  return {};
}

}  // namespace ira::view
