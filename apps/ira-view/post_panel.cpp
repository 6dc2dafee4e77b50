#include "post_panel.h"

#include <cstdint>

#include <imgui.h>

#include "ira/render/passes/bloom_pass.h"
#include "ira/render/passes/dof_pass.h"
#include "ira/render/passes/grain_pass.h"
#include "ira/render/passes/post_order.h"
#include "ira/render/passes/smaa_pass.h"
#include "skin_panel.h"  // parseBoolSetting, parseNumberSetting

namespace ira::view {

void drawPostPanel(render::Renderer& renderer) {
  render::PassGraph& graph = renderer.passes();
  auto* smaa = dynamic_cast<render::SmaaPass*>(graph.find("smaa"));
  if (smaa == nullptr) return;
  if (!ImGui::CollapsingHeader("Post effects")) return;
  render::SmaaParams& s = smaa->params();
  int mode = s.mode == render::SmaaMode::kT2x ? 1 : 0;
  const char* modes[] = {"SMAA 1x", "SMAA T2x"};
  if (ImGui::Combo("antialiasing", &mode, modes, 2)) {
    s.mode = mode == 1 ? render::SmaaMode::kT2x : render::SmaaMode::k1x;
  }
  int edges = static_cast<int>(s.edges);
  const char* edgeModes[] = {"luma", "colour", "depth"};
  if (ImGui::Combo("edges", &edges, edgeModes, 3)) s.edges = static_cast<render::SmaaEdgeMode>(edges);
  ImGui::SliderFloat("edge threshold", &s.threshold, 0.02f, 0.3f, "%.3f");
  ImGui::SliderFloat("local contrast factor", &s.localContrast, 1.0f, 4.0f, "%.2f");
  ImGui::SliderFloat("depth edge threshold", &s.depthThreshold, 0.01f, 0.5f, "%.3f");
  ImGui::Checkbox("predicated thresholding", &s.predication);
  ImGui::SliderFloat("predication depth threshold", &s.predicationThreshold, 0.001f, 0.2f, "%.3f");
  ImGui::SliderFloat("predication scale", &s.predicationScale, 1.0f, 4.0f, "%.2f");
  ImGui::SliderFloat("predication strength", &s.predicationStrength, 0.0f, 1.0f, "%.2f");
  ImGui::SliderInt("search steps", &s.searchSteps, 2, 32);
  ImGui::Checkbox("diagonal patterns", &s.diagonalDetection);
  ImGui::SliderInt("diagonal search steps", &s.diagonalSteps, 1, 14);
  ImGui::SliderInt("diagonal min length", &s.diagonalMinLength, 2, 8);
  ImGui::Checkbox("corner detection", &s.cornerDetection);
  ImGui::SliderFloat("corner rounding", &s.cornerRounding, 0.0f, 1.0f, "%.2f");
  ImGui::Checkbox("antialias depth / velocity too", &s.antialiasData);
  ImGui::SliderFloat("reprojection weight", &s.reprojectionWeight, 0.0f, 100.0f, "%.1f");
  ImGui::Checkbox("slow-pixel velocity weighting", &s.enhancedReprojection);
  ImGui::SliderFloat("slow-pixel weight (per px of speed)", &s.enhancedWeight, 0.0f, 1.0f, "%.3f");
  int history = s.historyFilter == render::SmaaHistoryFilter::kCatmullRom ? 1 : 0;
  const char* historyModes[] = {"bilinear", "Catmull-Rom"};
  if (ImGui::Combo("T2x history fetch", &history, historyModes, 2)) {
    s.historyFilter = history == 1 ? render::SmaaHistoryFilter::kCatmullRom
                                   : render::SmaaHistoryFilter::kBilinear;
  }
  if (ImGui::Button("reset T2x history")) smaa->resetHistory();
  if (auto* dof = dynamic_cast<render::DofPass*>(graph.find("dof"))) {
    render::DofParams& d = dof->params();
    ImGui::SliderFloat("focal length (mm)", &d.focalLengthMm, 10.0f, 200.0f, "%.0f");
    ImGui::SliderFloat("f-stop", &d.fStop, 0.7f, 22.0f, "%.1f");
    ImGui::SliderFloat("focus (cm)", &d.focusDistanceCm, 5.0f, 500.0f, "%.1f");
    ImGui::SliderFloat("sensor height (mm)", &d.sensorHeightMm, 4.0f, 60.0f, "%.1f");
    ImGui::SliderFloat("max blur radius (px)", &d.maxRadiusPx, 1.0f, 64.0f, "%.1f");
    ImGui::SliderInt("DoF taps", &d.taps, 1, 256);
  }
  if (auto* bloom = dynamic_cast<render::BloomPass*>(graph.find("bloom"))) {
    render::BloomParams& b = bloom->params();
    ImGui::SliderFloat("bloom threshold", &b.threshold, 0.0f, 2.0f, "%.2f");
    ImGui::SliderFloat("bloom sigma (px)", &b.sigmaPx, 0.5f, 16.0f, "%.1f");
    ImGui::SliderFloat("bloom intensity", &b.intensity, 0.0f, 2.0f, "%.2f");
  }
  if (auto* grain = dynamic_cast<render::GrainPass*>(graph.find("grain"))) {
    ImGui::SliderFloat("grain", &grain->params().intensity, 0.0f, 0.2f, "%.3f");
    int seed = static_cast<int>(grain->params().seed);
    if (ImGui::InputInt("grain seed", &seed)) grain->params().seed = static_cast<std::uint32_t>(seed);
  }
  int order = static_cast<int>(render::toneMapOrder(graph)) - 1;
  const char* orders[] = {"1: DoF, bloom, tone map, SMAA", "2: SMAA, DoF, bloom, tone map",
                          "3: tone map, SMAA, DoF, bloom"};
  if (ImGui::Combo("tone-map placement", &order, orders, 3)) {
    render::setToneMapOrder(graph, static_cast<render::ToneMapOrder>(order + 1));
  }
}

Status applyPostSetting(render::Renderer& renderer, std::string_view key, std::string_view value) {
  render::PassGraph& graph = renderer.passes();
  const std::string text(value);
  auto bad = [&](const char* expected) {
    return Error::invalidInput("--set " + std::string(key) + "=" + text + ": expected " + expected);
  };
  auto* smaa = dynamic_cast<render::SmaaPass*>(graph.find("smaa"));
  auto* dof = dynamic_cast<render::DofPass*>(graph.find("dof"));
  auto* bloom = dynamic_cast<render::BloomPass*>(graph.find("bloom"));
  auto* grain = dynamic_cast<render::GrainPass*>(graph.find("grain"));
  if (smaa == nullptr || dof == nullptr || bloom == nullptr || grain == nullptr) {
    return Error::invalidInput("--set " + std::string(key) + ": the renderer has no post passes");
  }
  render::SmaaParams& s = smaa->params();
  for (const char* pass : {"smaa", "dof", "bloom", "grain"}) {
    if (key == std::string("post.") + pass) {
      IRA_TRY_ASSIGN(const bool on, parseBoolSetting(key, value));
      graph.setEnabled(pass, on);
      return {};
    }
  }
  if (key == "post.aa") {
    if (text == "1x") s.mode = render::SmaaMode::k1x;
    else if (text == "t2x") s.mode = render::SmaaMode::kT2x;
    else return bad("1x or t2x");
  } else if (key == "post.edges") {
    if (text == "luma") s.edges = render::SmaaEdgeMode::kLuma;
    else if (text == "color") s.edges = render::SmaaEdgeMode::kColor;
    else if (text == "depth") s.edges = render::SmaaEdgeMode::kDepth;
    else return bad("luma, color or depth");
  } else if (key == "post.corner_detection") {
    IRA_TRY_ASSIGN(s.cornerDetection, parseBoolSetting(key, value));
  } else if (key == "post.predication") {
    IRA_TRY_ASSIGN(s.predication, parseBoolSetting(key, value));
  } else if (key == "post.diagonals") {
    IRA_TRY_ASSIGN(s.diagonalDetection, parseBoolSetting(key, value));
  } else if (key == "post.search_texture") {
    IRA_TRY_ASSIGN(s.searchTexture, parseBoolSetting(key, value));
  } else if (key == "post.slow_pixel_weighting") {
    IRA_TRY_ASSIGN(s.enhancedReprojection, parseBoolSetting(key, value));
  } else if (key == "post.history") {
    if (text == "bilinear") s.historyFilter = render::SmaaHistoryFilter::kBilinear;
    else if (text == "catmull-rom") s.historyFilter = render::SmaaHistoryFilter::kCatmullRom;
    else return bad("bilinear or catmull-rom");
  } else if (key == "post.dof_fstop") {
    IRA_TRY_ASSIGN(const float f, parseNumberSetting(key, value));
    if (!(f > 0.0f)) return bad("an f-number > 0");
    dof->params().fStop = f;
  } else if (key == "post.dof_focus_cm") {
    IRA_TRY_ASSIGN(const float d, parseNumberSetting(key, value));
    if (!(d > 0.0f)) return bad("a distance > 0 (cm)");
    dof->params().focusDistanceCm = d;
  } else if (key == "post.bloom_intensity") {
    IRA_TRY_ASSIGN(bloom->params().intensity, parseNumberSetting(key, value));
  } else if (key == "post.bloom_threshold") {
    IRA_TRY_ASSIGN(bloom->params().threshold, parseNumberSetting(key, value));
  } else if (key == "post.grain_intensity") {
    IRA_TRY_ASSIGN(grain->params().intensity, parseNumberSetting(key, value));
  } else if (key == "post.tonemap_order") {
    if (text != "1" && text != "2" && text != "3") return bad("1, 2 or 3");
    render::setToneMapOrder(graph, static_cast<render::ToneMapOrder>(text[0] - '0'));
  } else {
    return Error::invalidInput("--set " + std::string(key) + ": unknown key (post panel)");
  }
  return {};
}

}  // namespace ira::view
