#include "correspond_app.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <vector>

#include <imgui.h>

#include "ira/image/color.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "host_buffer.h"
#include "imgui_window.h"
#include "orbit_camera.h"
#include "viewer_scene.h"

namespace ira::view {
namespace {

constexpr float kPanelWidth = 340.0f;
constexpr std::uint32_t kPreview3d = 512;  // offscreen 3D render size, pixels

// 8-bit sRGB RGB copy of a linear image (1 or >= 3 channels).
struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

Picture toPicture(const image::Image& im) {
  Picture p;
  p.width = im.width();
  p.height = im.height();
  p.rgb.resize(std::size_t(p.width) * std::size_t(p.height) * 3);
  std::uint8_t table[4096];
  for (int i = 0; i < 4096; ++i) table[i] = std::uint8_t(std::lround(255.0f * image::linearToSrgb(float(i) / 4095.0f)));
  const int c = im.channels();
  for (std::size_t i = 0; i < im.pixelCount(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float v = std::clamp(im.data()[i * std::size_t(c) + std::size_t(std::min(k, c - 1))], 0.0f, 1.0f);
      p.rgb[i * 3 + std::size_t(k)] = table[int(v * 4095.0f + 0.5f)];
    }
  }
  return p;
}

// A pane of the window and where its picture lies in it (aspect kept, centred).
struct Pane {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pane, window pixels
  float ix = 0, iy = 0, scale = 1;       // picture origin and window pixels per picture pixel
  int pw = 0, ph = 0;                    // picture size
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  void fit(int w, int h) {
    pw = w;
    ph = h;
    scale = std::min((x1 - x0 - 8) / float(std::max(w, 1)), (y1 - y0 - 28) / float(std::max(h, 1)));
    ix = x0 + 0.5f * ((x1 - x0) - scale * float(w));
    iy = y0 + 22 + 0.5f * ((y1 - y0 - 22) - scale * float(h));
  }
};

// Draws `pic` into the BGRA/RGBA canvas inside `pane` (nearest sampling).
void blitPicture(std::vector<std::uint8_t>& canvas, int cw, int ch, bool bgra, const Pane& pane, const Picture& pic) {
  if (pic.width == 0) return;
  const int x0 = std::max(0, int(pane.ix)), y0 = std::max(0, int(pane.iy));
  const int x1 = std::min(cw, int(pane.ix + pane.scale * float(pic.width)));
  const int y1 = std::min(ch, int(pane.iy + pane.scale * float(pic.height)));
  for (int y = y0; y < y1; ++y) {
    const int sy = std::clamp(int((float(y) + 0.5f - pane.iy) / pane.scale), 0, pic.height - 1);
    for (int x = x0; x < x1; ++x) {
      const int sx = std::clamp(int((float(x) + 0.5f - pane.ix) / pane.scale), 0, pic.width - 1);
      const std::uint8_t* s = &pic.rgb[(std::size_t(sy) * std::size_t(pic.width) + std::size_t(sx)) * 3];
      std::uint8_t* d = &canvas[(std::size_t(y) * std::size_t(cw) + std::size_t(x)) * 4];
      d[0] = bgra ? s[2] : s[0];
      d[1] = s[1];
      d[2] = bgra ? s[0] : s[2];
      d[3] = 255;
    }
  }
}

// The 3D preview: the artist mesh with the warped source albedo, blended geometry.
class Preview3d {
 public:
  Status init(render::VulkanContext& ctx, const CorrespondTool& tool) {
    if (tool.mesh().positions.empty()) return {};
    ctx_ = &ctx;
    scene_.title = "preview";
    ViewerMesh m;
    m.name = "artist";
    m.mesh = tool.mesh();
    m.mesh.normals.clear();  // recomputed from the blended positions
    m.mesh.cornerNormal.clear();
    scene_.meshes.push_back(std::move(m));
    ViewerLight key;
    key.name = "key";
    key.intensity = 4.0f;
    key.setDirection(Vec3f(-0.3f, -0.35f, -0.88f).normalized());
    scene_.lights.push_back(key);
    AlignedBox3f box = scene_.bounds();
    camera_ = render::Camera::framing(box, Vec3f::UnitZ(), 25.0f, 0.95f);
    orbit_ = OrbitCamera::fromCamera(camera_);
    orbit_.dolly(3.0f);  // the face, not the whole head and neck
    return rebuild(tool);
  }
  bool enabled() const { return ctx_ != nullptr; }
  OrbitCamera& orbit() { return orbit_; }

  // New renderer with the current warped (or target) albedo: after an Update.
  Status rebuild(const CorrespondTool& tool) {
    albedo_ = std::make_shared<image::Image>(tool.solved() ? tool.result().warped.albedo : tool.targetImage());
    scene_.meshes[0].maps = {albedo_};
    scene_.meshes[0].material.albedoMap = albedo_.get();
    scene_.meshes[0].material.albedo = Vec3f::Ones();
    renderer_.reset();
    IRA_TRY_ASSIGN(renderer_, render::Renderer::create(*ctx_, {kPreview3d, kPreview3d}));
    IRA_TRY(scene_.upload(*renderer_));
    blend_ = -1.0f;
    return {};
  }

  // Renders (blended positions at t) into `pic`.
  Status render(const CorrespondTool& tool, float t, Picture& pic) {
    if (t != blend_) {
      mesh::Mesh m = scene_.meshes[0].mesh;
      m.positions = tool.blendedPositions(t);
      const render::MeshVertices v = render::buildMeshVertices(m);
      IRA_TRY(render::uploadBuffer(*ctx_, renderer_->gpuMesh(0).vertices,
                                   std::as_bytes(std::span<const float>(v.interleaved))));
      blend_ = t;
    }
    render::FrameInput input;
    input.camera = orbit_.camera();
    input.lights = scene_.gpuLights();
    input.exposure = 1.0f;
    input.ambient = Vec3f::Constant(0.12f);
    IRA_TRY(renderer_->render(input));
    IRA_TRY_ASSIGN(const std::vector<std::byte> bytes, render::readbackImage(*ctx_, renderer_->targets().output));
    pic.width = int(kPreview3d);
    pic.height = int(kPreview3d);
    pic.rgb.resize(std::size_t(kPreview3d) * kPreview3d * 3);
    for (std::size_t i = 0; i < std::size_t(kPreview3d) * kPreview3d; ++i) {
      for (int k = 0; k < 3; ++k) pic.rgb[i * 3 + std::size_t(k)] = std::uint8_t(bytes[i * 4 + std::size_t(k)]);
    }
    return {};
  }
  void release() { renderer_.reset(); }

 private:
  render::VulkanContext* ctx_ = nullptr;
  ViewerScene scene_;
  render::Camera camera_;
  OrbitCamera orbit_;
  std::shared_ptr<image::Image> albedo_;
  std::unique_ptr<render::Renderer> renderer_;
  float blend_ = -1.0f;
};

const char* viewLabel(CorrespondView v) {
  switch (v) {
    case CorrespondView::kDifference: return "difference (x gain)";
    case CorrespondView::kConfidence: return "NCC confidence (black 0, white 1)";
    default: return "blend target -> warped source";
  }
}

}  // namespace

Status runCorrespondApp(CorrespondTool& tool, const CorrespondAppOptions& options) {
  const std::string title = "ira-view correspond - " + tool.session().source.filename().string() + " -> " +
                            tool.session().target.filename().string();
  IRA_TRY_ASSIGN(auto window, ImGuiWindow::open(title, options.width, options.height, options.validation));
  PresentContext& pc = window->present();
  render::ContextParams params;
  params.validation = options.validation;
  params.applicationName = "ira-view correspond";
  IRA_TRY_ASSIGN(auto ctx, render::VulkanContext::create(params));

  std::string status;
  if (options.updateFirst) {
    IRA_TRY(tool.update());
    status = "Update: " + std::to_string(tool.lastSeconds()).substr(0, 5) + " s";
  }
  Preview3d preview;
  IRA_TRY(preview.init(*ctx, tool));

  const Picture sourcePic = toPicture(tool.sourceImage());
  const Picture targetPic = toPicture(tool.targetImage());
  Picture resultPic = toPicture(tool.resultImage());
  Picture preview3dPic;
  bool resultDirty = false, preview3dDirty = true, canvasDirty = true;
  HostBuffer staging;
  std::vector<std::uint8_t> canvas;
  int dragId = -1;
  bool dragSource = false;
  bool autoUpdate = false;
  char savePath[512] = {};
  std::snprintf(savePath, sizeof savePath, "%s", options.sessionPath.string().c_str());

  auto runUpdate = [&]() {
    const Status s = tool.update();
    if (!s.ok()) {
      status = "Update failed: " + s.error().message();
      return;
    }
    char line[128];
    std::snprintf(line, sizeof line, "Update %llu: %.2f s at %d px", static_cast<unsigned long long>(tool.solveCount()),
                  tool.lastSeconds(), tool.targetImage().width());
    status = line;
    resultDirty = true;
    if (preview.enabled()) {
      const Status r = preview.rebuild(tool);
      if (!r.ok()) status += " (3D: " + r.error().message() + ")";
    }
    preview3dDirty = true;
  };

  for (int frame = 1; !window->shouldClose(); ++frame) {
    bool resized = false;
    IRA_TRY_ASSIGN(const bool visible, window->poll(resized));
    if (!visible) continue;
    if (resized) canvasDirty = true;
    const VkExtent2D extent = pc.extent();
    const int cw = int(extent.width), ch = int(extent.height);
    const bool bgra = window->bgra();
    if (staging.size() != VkDeviceSize(cw) * VkDeviceSize(ch) * 4) {
      vkDeviceWaitIdle(pc.device());
      IRA_TRY_ASSIGN(staging, HostBuffer::create(pc, VkDeviceSize(cw) * VkDeviceSize(ch) * 4,
                                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
      canvasDirty = true;
    }

    // Layout: panel, then a 2 x 2 grid of panes.
    const float gx = kPanelWidth, gw = float(cw) - kPanelWidth, hh = float(ch) * 0.5f;
    Pane panes[4];
    panes[0] = {gx, 0, gx + gw * 0.5f, hh};
    panes[1] = {gx + gw * 0.5f, 0, float(cw), hh};
    panes[2] = {gx, hh, gx + gw * 0.5f, float(ch)};
    panes[3] = {gx + gw * 0.5f, hh, float(cw), float(ch)};
    panes[0].fit(sourcePic.width, sourcePic.height);
    panes[1].fit(targetPic.width, targetPic.height);
    panes[2].fit(resultPic.width, resultPic.height);
    panes[3].fit(int(kPreview3d), int(kPreview3d));
    const float toScan = float(tool.width()) / float(std::max(1, sourcePic.width));  // scan px per picture px

    window->beginImGui();
    const ImGuiIO& io = ImGui::GetIO();
    CorrespondSettings& settings = tool.session().settings;

    // Mouse on the image panes.
    if (!io.WantCaptureMouse) {
      const float mx = io.MousePos.x, my = io.MousePos.y;
      for (int p = 0; p < 2; ++p) {
        const Pane& pane = panes[p];
        if (!pane.contains(mx, my)) continue;
        const bool src = p == 0;
        const Vec2f scanPx((mx - pane.ix) / pane.scale * toScan, (my - pane.iy) / pane.scale * toScan);
        const float radius = 8.0f / pane.scale * toScan;
        const int hit = tool.pick(src, scanPx, radius);
        if (io.MouseClicked[0]) {
          if (hit >= 0 && io.KeyCtrl) {
            tool.togglePin(hit);
          } else if (hit >= 0) {
            dragId = hit;
            dragSource = src;
          } else if (scanPx.x() >= 0 && scanPx.y() >= 0 && scanPx.x() <= float(tool.width()) &&
                     scanPx.y() <= float(tool.height())) {
            dragId = tool.addPair(src, scanPx);
            dragSource = src;
          }
        }
        if (io.MouseClicked[1] && hit >= 0) tool.deletePair(hit);
        if (dragId >= 0 && dragSource == src && io.MouseDown[0]) tool.movePoint(src, dragId, scanPx);
      }
      if (panes[3].contains(mx, my) && io.MouseDown[0] && preview.enabled() &&
          (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        preview.orbit().rotate(io.MouseDelta.x, io.MouseDelta.y);
        preview3dDirty = true;
      }
      if (panes[3].contains(mx, my) && io.MouseWheel != 0.0f && preview.enabled()) {
        preview.orbit().dolly(io.MouseWheel);
        preview3dDirty = true;
      }
    }
    if (dragId >= 0 && io.MouseReleased[0]) {
      dragId = -1;
      if (autoUpdate) runUpdate();
    }
    if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) runUpdate();

    // Panel.
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(ch)));
    ImGui::Begin("Correspondence", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("source %s", tool.session().source.string().c_str());
    ImGui::TextWrapped("target %s", tool.session().target.string().c_str());
    ImGui::Text("scans %d x %d, preview %d px", tool.width(), tool.height(), tool.targetImage().width());
    int pinned = 0;
    for (const auto& l : tool.marks(true)) pinned += l.pinned ? 1 : 0;
    ImGui::Text("%zu / %zu points, %d pinned", tool.marks(true).size(), tool.marks(false).size(), pinned);
    ImGui::Separator();
    if (ImGui::Button("Update", ImVec2(120, 0))) runUpdate();
    ImGui::SameLine();
    ImGui::Checkbox("on release", &autoUpdate);
    ImGui::Checkbox("full two-pass solve", &settings.fullSolve);
    ImGui::TextWrapped("%s", status.empty() ? "press Update (or Space) to solve" : status.c_str());
    if (tool.solved()) {
      ImGui::Text("mean NCC confidence %.3f", tool.meanConfidence());
      ImGui::Text("mean |difference| %.4f", tool.meanDifference());
    }
    ImGui::Separator();
    int view = int(settings.view);
    bool changed = ImGui::RadioButton("blend", &view, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("difference", &view, 1);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("confidence", &view, 2);
    settings.view = CorrespondView(view);
    changed |= ImGui::SliderFloat("blend", &settings.blend, 0.0f, 1.0f, "%.2f");
    changed |= ImGui::SliderFloat("diff gain", &settings.differenceGain, 1.0f, 20.0f, "%.1f");
    if (changed) {
      resultDirty = true;
      preview3dDirty = true;
    }
    ImGui::Separator();
    ImGui::InputText("session", savePath, sizeof savePath);
    if (ImGui::Button("Save session")) {
      const Status s = saveCorrespondSession(savePath, tool.session(), tool.width(), tool.height());
      status = s.ok() ? std::string("saved ") + savePath : "save failed: " + s.error().message();
    }
    ImGui::Separator();
    ImGui::TextWrapped("Left click: add a pair / drag a point. Right click: delete the pair. Ctrl+click: pin. "
                       "Space: Update. 3D pane: drag to turn, wheel to zoom.");
    ImGui::End();

    // Pane titles and points (ImGui draws them over the composited panes).
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const char* titles[4] = {"source (expression)", "target (neutral)", viewLabel(settings.view),
                             preview.enabled() ? "3D: artist mesh, warped source albedo, geometry blend"
                                               : "3D: no mesh (give --mesh)"};
    for (int p = 0; p < 4; ++p) {
      dl->AddText(ImVec2(panes[p].x0 + 8, panes[p].y0 + 4), IM_COL32(230, 230, 230, 255), titles[p]);
      dl->AddRect(ImVec2(panes[p].x0, panes[p].y0), ImVec2(panes[p].x1, panes[p].y1), IM_COL32(70, 70, 70, 255));
    }
    for (int p = 0; p < 2; ++p) {
      const bool src = p == 0;
      for (const correspond::Landmark& l : tool.marks(src)) {
        const ImVec2 c(panes[p].ix + l.pixel.x() / toScan * panes[p].scale, panes[p].iy + l.pixel.y() / toScan * panes[p].scale);
        const ImU32 col = l.pinned ? IM_COL32(255, 60, 60, 255) : (l.id == dragId ? IM_COL32(255, 255, 0, 255)
                                                                                   : IM_COL32(60, 230, 120, 255));
        dl->AddCircle(c, 4.0f, col, 12, 1.5f);
        if (l.pinned) dl->AddCircleFilled(c, 2.0f, col);
      }
    }
    ImGui::Render();

    if (resultDirty) {
      resultPic = toPicture(tool.resultImage());
      resultDirty = false;
      canvasDirty = true;
    }
    if (preview3dDirty && preview.enabled()) {
      const Status s = preview.render(tool, settings.blend, preview3dPic);
      if (!s.ok()) status = "3D preview: " + s.error().message();
      preview3dDirty = false;
      canvasDirty = true;
    }
    if (canvasDirty) {
      canvas.assign(std::size_t(cw) * std::size_t(ch) * 4, 0);
      for (std::size_t i = 0; i < canvas.size(); i += 4) {
        canvas[i] = canvas[i + 1] = canvas[i + 2] = 28;
        canvas[i + 3] = 255;
      }
      blitPicture(canvas, cw, ch, bgra, panes[0], sourcePic);
      blitPicture(canvas, cw, ch, bgra, panes[1], targetPic);
      blitPicture(canvas, cw, ch, bgra, panes[2], resultPic);
      blitPicture(canvas, cw, ch, bgra, panes[3], preview3dPic);
      std::memcpy(staging.mapped(), canvas.data(), canvas.size());
      canvasDirty = false;
    }

    const bool capture = options.screenshot && frame >= options.frames;
    IRA_TRY_ASSIGN(const ImGuiWindow::Shown shown,
                   window->present(
                       [&](VkCommandBuffer cmd, VkImage target, VkExtent2D size) {
                         imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
                         VkBufferImageCopy copy{};
                         copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                         copy.imageExtent = {size.width, size.height, 1};
                         vkCmdCopyBufferToImage(cmd, staging.buffer(), target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                1, &copy);
                       },
                       capture ? options.screenshot : std::nullopt));
    if (shown.recreated) canvasDirty = true;
    if (shown.captured) {
      std::cout << "wrote " << options.screenshot->string() << " (" << cw << "x" << ch << ")\n";
      break;
    }
  }

  vkDeviceWaitIdle(pc.device());
  ctx->waitIdle();
  Status result;
  if (options.saveOnExit) {
    result = saveCorrespondSession(options.sessionPath, tool.session(), tool.width(), tool.height());
  }
  if (options.validation) {
    std::cout << "validation: " << ctx->warningCount() + ctx->errorCount() << " renderer messages, "
              << window->validationMessages() << " viewer messages\n";
  }
  preview.release();
  return result;
}

int correspondMain(const std::optional<std::filesystem::path>& source, const std::optional<std::filesystem::path>& target,
                   const std::optional<std::filesystem::path>& session, const std::optional<std::filesystem::path>& mesh,
                   int previewSize, bool update, bool saveSession, std::uint32_t width, std::uint32_t height,
                   const std::optional<std::filesystem::path>& screenshot, int frames, bool validation) {
  CorrespondSession s;
  std::error_code ec;
  if (session && std::filesystem::exists(*session, ec)) {
    Expected<CorrespondSession> loaded = loadCorrespondSession(*session);
    if (!loaded) {
      std::cerr << "ira-view correspond: " << loaded.error().message() << "\n";
      return 1;
    }
    s = std::move(*loaded);
  } else if (!source || !target) {
    std::cerr << "ira-view correspond: give SOURCE TARGET scan folders or an existing --session file\n";
    return 1;
  }
  if (source) s.source = *source;
  if (target) s.target = *target;
  if (mesh) s.mesh = *mesh;
  if (previewSize >= 0) s.settings.previewSize = previewSize;
  Expected<CorrespondTool> tool = CorrespondTool::load(std::move(s));
  if (!tool) {
    std::cerr << "ira-view correspond: " << tool.error().message() << "\n";
    return 1;
  }
  CorrespondAppOptions options;
  options.width = width;
  options.height = height;
  options.screenshot = screenshot;
  options.frames = frames;
  options.updateFirst = update;
  options.sessionPath = session ? *session : std::filesystem::path("correspond_session.json");
  options.saveOnExit = saveSession;
  options.validation = validation;
  try {
    const Status status = runCorrespondApp(*tool, options);
    if (!status.ok()) {
      std::cerr << "ira-view correspond: " << status.error().message() << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "ira-view correspond: " << e.what() << "\n";
    return 1;
  }
  if (update) {
    std::cout << "update: " << tool->lastSeconds() << " s at " << tool->targetImage().width() << " px, mean confidence "
              << tool->meanConfidence() << ", mean |difference| " << tool->meanDifference() << "\n";
  }
  return 0;
}

}  // namespace ira::view
