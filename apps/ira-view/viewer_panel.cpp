#include "viewer_panel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <imgui.h>

#include "heat_map.h"
#include "rig_playback.h"
#include "sss_panel.h"  // [SSS]
#include "post_panel.h"  // [POST]
#include "skin_panel.h"  // [SKIN]
#include "eye_panel.h"  // [EYES]

namespace ira::view {
namespace {

const char* lightTypeName(render::LightType type) {
  switch (type) {
    case render::LightType::kPoint: return "point";
    case render::LightType::kSpot: return "spot";
    default: return "directional";
  }
}

void drawPasses(ViewerScene& scene, render::Renderer& renderer) {
  if (!ImGui::CollapsingHeader("Passes", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (std::string_view name : renderer.passes().names()) {
    render::Pass* pass = renderer.passes().find(name);
    bool enabled = pass->enabled();
    const std::string label(name);
    if (ImGui::Checkbox(label.c_str(), &enabled)) {
      renderer.passes().setEnabled(name, enabled);
      scene.passes[std::string(name)] = enabled;
    }
  }
}

void drawLights(ViewerScene& scene) {
  if (!ImGui::CollapsingHeader("Lighting", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::SliderFloat("exposure (stops)", &scene.exposureStops, -16.0f, 8.0f, "%.2f");
  ImGui::SameLine();
  ImGui::TextDisabled("x%.3g", std::exp2(scene.exposureStops));
  ImGui::ColorEdit3("ambient (cd/m^2)", scene.ambient.data(), ImGuiColorEditFlags_Float |
                                                                  ImGuiColorEditFlags_HDR);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    ViewerLight& light = scene.lights[i];
    ImGui::PushID(static_cast<int>(i));
    const std::string header = light.name + " (" + lightTypeName(light.type) + ")";
    if (ImGui::TreeNodeEx(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Checkbox("on", &light.enabled);
      const bool directional = light.type == render::LightType::kDirectional;
      ImGui::DragFloat(directional ? "intensity (lux)" : "intensity (cd)", &light.intensity,
                       std::max(light.intensity * 0.01f, 0.01f), 0.0f, 1e6f, "%.3g");
      ImGui::ColorEdit3("colour", light.color.data(), ImGuiColorEditFlags_Float);
      if (light.type != render::LightType::kPoint) {
        ImGui::SliderFloat("yaw (deg)", &light.yawDeg, -180.0f, 180.0f, "%.1f");
        ImGui::SliderFloat("pitch (deg)", &light.pitchDeg, -89.0f, 89.0f, "%.1f");
        const Vec3f d = light.direction();
        ImGui::TextDisabled("direction (%.2f, %.2f, %.2f)", d.x(), d.y(), d.z());
      }
      if (!directional) ImGui::DragFloat3("position (cm)", light.positionCm.data(), 0.5f);
      if (light.type == render::LightType::kSpot) {
        ImGui::SliderFloat("inner (deg)", &light.innerAngleDeg, 0.0f, 89.0f, "%.1f");
        ImGui::SliderFloat("outer (deg)", &light.outerAngleDeg, 0.1f, 90.0f, "%.1f");
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (scene.lights.size() < render::gpu::kMaxLights && ImGui::Button("add directional light")) {
    ViewerLight light;
    light.name = "light" + std::to_string(scene.lights.size());
    light.intensity = scene.lights.empty() ? 4.0f : scene.lights.front().intensity;
    light.setDirection(Vec3f(0.6f, -0.3f, -0.7f).normalized());
    scene.lights.push_back(light);
  }
}

void drawCamera(OrbitCamera& orbit, PanelState& state) {
  if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::SliderFloat("FOV y (deg)", &orbit.fovYDeg, 5.0f, 90.0f, "%.1f");
  ImGui::Text("yaw %.1f  pitch %.1f  distance %.1f cm", orbit.yawDeg, orbit.pitchDeg,
              orbit.distanceCm);
  ImGui::Text("target (%.1f, %.1f, %.1f) cm", orbit.targetCm.x(), orbit.targetCm.y(),
              orbit.targetCm.z());
  if (ImGui::Button("reset camera")) state.resetCamera = true;
  ImGui::TextDisabled("left drag: orbit, right drag / wheel: dolly, middle drag: pan");
}

void drawTimings(render::Renderer& renderer, const ViewerTimes& times) {
  if (!ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const render::FrameStats& stats = renderer.lastFrame();
  if (ImGui::BeginTable("gpu", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("GPU ms");
    ImGui::TableHeadersRow();
    for (const auto& [name, ms] : stats.gpu.passes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%8.3f", ms);
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("total");
    ImGui::TableNextColumn();
    ImGui::Text("%8.3f", stats.gpu.totalMs());
    ImGui::EndTable();
  }
  ImGui::Text("renderer CPU: record %.2f  submit %.2f  wait %.2f ms", stats.cpuRecordMs,
              stats.cpuSubmitMs, stats.waitMs);
  ImGui::Text("viewer CPU: render %.1f  readback %.1f  present %.1f ms", times.renderMs,
              times.readbackMs, times.presentMs);
  if (times.poseMs > 0.0) ImGui::Text("rig pose + vertex upload %.1f ms", times.poseMs);
  ImGui::Text("frame %.1f ms (%.1f fps)", times.frameMs,
              times.frameMs > 0.0 ? 1000.0 / times.frameMs : 0.0);
}

void drawRig(RigPlayback& rig) {
  if (!ImGui::CollapsingHeader("Rig playback", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%zu vertices, %zu bones, %zu frames at %.3g fps", rig.vertexCount(), rig.boneCount(),
              rig.frameCount(), rig.frameRate());
  if (!rig.note().empty()) ImGui::TextDisabled("%s", rig.note().c_str());
  ImGui::TextDisabled("left: source   middle: rig   right: rig error");
  if (ImGui::Button(rig.playing ? "pause" : "play")) rig.playing = !rig.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &rig.loop);
  int frame = rig.frame();
  if (ImGui::SliderInt("frame", &frame, 0, int(rig.frameCount()) - 1)) rig.setFrame(frame);
  ImGui::SliderFloat("speed (x)", &rig.speed, 0.05f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("heat scale (mm)", &rig.heatScaleMm, 0.05f, 10.0f, "%.2f",
                     ImGuiSliderFlags_Logarithmic);
  // The ramp, 0 .. scale.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = 220.0f, h = 12.0f;
  constexpr int kSteps = 32;
  for (int i = 0; i < kSteps; ++i) {
    const Vec3f c = heatColor((float(i) + 0.5f) / float(kSteps));
    const ImU32 col = ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), 1.0f));
    draw->AddRectFilled(ImVec2(at.x + w * float(i) / kSteps, at.y),
                        ImVec2(at.x + w * float(i + 1) / kSteps, at.y + h), col);
  }
  ImGui::Dummy(ImVec2(w, h));
  ImGui::SameLine();
  ImGui::Text("0 .. >= %.2f mm", rig.heatScaleMm);
  const RigFrameError& now = rig.current();
  ImGui::Text("frame %d: RMSE %.4f mm, max %.4f mm", rig.frame(), now.rmseMm, now.maxMm);
  const rig::RigError& all = rig.overall();
  ImGui::Text("all frames: RMSE %.4f  p99 %.4f  max %.4f mm", all.rmseMm, all.p99Mm, all.maxMm);
}

}  // namespace

void drawPanel(const std::string& deviceName, ViewerScene& scene, OrbitCamera& orbit,
               render::Renderer& renderer, const ViewerTimes& times, PanelState& state) {
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(430.0f, std::max(display.y - 16.0f, 100.0f)),
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("ira-view");
  ImGui::PushItemWidth(220.0f);
  ImGui::TextUnformatted(scene.title.c_str());
  ImGui::TextDisabled("%s, %ux%u", deviceName.c_str(), renderer.width(), renderer.height());
  if (scene.rig) drawRig(*scene.rig);
  drawTimings(renderer, times);
  drawPasses(scene, renderer);
  drawSssPanel(renderer);  // [SSS] sss_panel.h
  drawPostPanel(renderer);  // [POST] post_panel.h
  drawSkinPanel(renderer);  // [SKIN] skin_panel.h
  drawEyePanel(renderer);  // [EYES] eye_panel.h
  drawLights(scene);
  drawCamera(orbit, state);
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace ira::view
