#include "viewer_app.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <imgui.h>

#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "host_buffer.h"
#include "imgui_window.h"
#include "orbit_camera.h"
#include "rig_playback.h"
#include "skin_panel.h"  // [SKIN]
#include "viewer_settings.h"  // [SKIN]
#include "viewer_panel.h"

namespace ira::view {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Everything sized by the window: the renderer (fixed size), the staging buffer and viewport
// image that carry its output to the presentation device.
struct Sized {
  std::unique_ptr<render::Renderer> renderer;
  HostBuffer staging;
  TransferImage viewport;
};

Status makeSized(render::VulkanContext& ctx, const PresentContext& pc, const ViewerScene& scene,
                 VkExtent2D extent, Sized& out) {
  if (out.staging.buffer() || out.viewport.image()) vkDeviceWaitIdle(pc.device());
  out.staging.destroy();
  out.viewport.destroy();
  out.renderer.reset();
  IRA_TRY_ASSIGN(out.renderer, render::Renderer::create(ctx, {extent.width, extent.height}));
  IRA_TRY(scene.upload(*out.renderer));
  if (scene.rig) scene.rig->invalidate();  // the new renderer holds the rest pose
  IRA_TRY_ASSIGN(out.staging, HostBuffer::create(pc, VkDeviceSize(extent.width) * extent.height * 4,
                                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
  IRA_TRY_ASSIGN(out.viewport, TransferImage::create(pc, extent.width, extent.height));
  return {};
}

// Copies the staged renderer output into the viewport image and blits it over the swapchain image.
void recordViewport(VkCommandBuffer cmd, const Sized& sized, VkImage target, VkExtent2D extent) {
  const TransferImage& vp = sized.viewport;
  imageBarrier(cmd, vp.image(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {vp.width(), vp.height(), 1};
  vkCmdCopyBufferToImage(cmd, sized.staging.buffer(), vp.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  imageBarrier(cmd, vp.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int(vp.width()), int(vp.height()), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {int(extent.width), int(extent.height), 1};
  vkCmdBlitImage(cmd, vp.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &blit, VK_FILTER_LINEAR);
}

}  // namespace

Status runViewer(ViewerScene scene, const ViewerOptions& options) {
  IRA_TRY_ASSIGN(auto window, ImGuiWindow::open("ira-view - " + scene.title, options.width, options.height,
                                                options.validation));
  PresentContext& pc = window->present();
  render::ContextParams params;
  params.validation = options.validation;
  params.applicationName = "ira-view";
  IRA_TRY_ASSIGN(auto ctx, render::VulkanContext::create(params));

  Sized sized;
  IRA_TRY(makeSized(*ctx, pc, scene, pc.extent(), sized));

  const OrbitCamera initialOrbit = OrbitCamera::fromCamera(scene.camera);
  OrbitCamera orbit = initialOrbit;
  ViewerTimes times;
  PanelState panel;
  const render::Renderer* scripted = nullptr;  // [SKIN] the renderer --set was applied to
  const std::string deviceName = ctx->deviceName();
  auto frameStart = Clock::now();
  for (int frame = 1; !window->shouldClose(); ++frame) {
    times.frameMs = msSince(frameStart);
    frameStart = Clock::now();
    bool resized = false;
    IRA_TRY_ASSIGN(const bool visible, window->poll(resized));
    if (!visible) continue;
    if (resized) IRA_TRY(makeSized(*ctx, pc, scene, pc.extent(), sized));
    render::Renderer& renderer = *sized.renderer;
    if (&renderer != scripted) {  // [SKIN] --set edits, as the panel would make them
      IRA_TRY(applyViewerSettings(renderer, options.settings));
      scripted = &renderer;
    }

    window->beginImGui();
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureMouse) {
      if (io.MouseDown[0]) orbit.rotate(io.MouseDelta.x, io.MouseDelta.y);
      if (io.MouseDown[1]) orbit.dolly(-io.MouseDelta.y * 0.05f);
      if (io.MouseDown[2]) orbit.pan(io.MouseDelta.x, io.MouseDelta.y, float(renderer.height()));
      if (io.MouseWheel != 0.0f) orbit.dolly(io.MouseWheel);
    }
    if (scene.rig) {  // posed before the panel, so that it shows the errors of the frame drawn
      const auto poseStart = Clock::now();
      const int shown = scene.rig->frame();
      scene.rig->advance(times.frameMs / 1000.0);
      IRA_TRY(scene.rig->update(renderer));
      if (scene.rig->frame() != shown || frame == 1) times.poseMs = msSince(poseStart);
    }
    drawPanel(deviceName, scene, orbit, renderer, times, panel);
    if (panel.resetCamera) {
      const float fov = orbit.fovYDeg;
      orbit = initialOrbit;
      orbit.fovYDeg = fov;
      panel.resetCamera = false;
    }
    ImGui::Render();

    auto t0 = Clock::now();
    render::FrameInput input;
    input.camera = orbit.camera();
    input.lights = scene.gpuLights();
    input.exposure = std::exp2(scene.exposureStops);
    input.ambient = scene.ambient.cwiseMax(0.0f);
    input.skin = viewerSkinSettings();  // [SKIN] skin_panel.h
    if (scene.rig) {  // the panel's frame / scale edits
      IRA_TRY(scene.rig->update(renderer));
    }
    IRA_TRY(renderer.render(input));
    times.renderMs = msSince(t0);
    t0 = Clock::now();
    IRA_TRY_ASSIGN(const std::vector<std::byte> pixels,
                   render::readbackImage(*ctx, renderer.targets().output));
    times.readbackMs = msSince(t0);
    t0 = Clock::now();
    std::memcpy(sized.staging.mapped(), pixels.data(),
                std::min<std::size_t>(pixels.size(), std::size_t(sized.staging.size())));

    const bool capture = options.screenshot && frame >= options.frames;
    IRA_TRY_ASSIGN(const ImGuiWindow::Shown shown,
                   window->present([&](VkCommandBuffer cmd, VkImage target,
                                       VkExtent2D extent) { recordViewport(cmd, sized, target, extent); },
                                   capture ? options.screenshot : std::nullopt));
    times.presentMs = msSince(t0);
    if (shown.recreated) IRA_TRY(makeSized(*ctx, pc, scene, pc.extent(), sized));
    if (shown.captured) {
      std::cout << "wrote " << options.screenshot->string() << " (" << pc.extent().width << "x"
                << pc.extent().height << ", " << frame << " frames, " << deviceName << ")\n";
      break;
    }
  }

  vkDeviceWaitIdle(pc.device());
  ctx->waitIdle();
  if (options.validation) {
    std::cout << "validation: " << ctx->warningCount() + ctx->errorCount()
              << " renderer messages, " << window->validationMessages() << " viewer messages\n";
  }
  return {};
}

}  // namespace ira::view
