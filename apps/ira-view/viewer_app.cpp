#include "viewer_app.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "ira/image/image_io.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "orbit_camera.h"
#include "present_context.h"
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

Status vkStatus(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return {};
  return Error::io(std::string(what) + " failed (VkResult " + std::to_string(int(result)) + ")");
}
#define IRA_VIEW_VK(call) IRA_TRY(vkStatus((call), #call))

void checkImGuiVk(VkResult result) {
  if (result != VK_SUCCESS) std::cerr << "ira-view: ImGui Vulkan call failed: " << result << "\n";
}

void barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                       0, 0, nullptr, 0, nullptr, 1, &b);
}

// A host-visible buffer or a device-local image on the presentation device.
struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

Expected<HostBuffer> createHostBuffer(const PresentContext& pc, VkDeviceSize size,
                                      VkBufferUsageFlags usage) {
  HostBuffer b;
  b.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  IRA_VIEW_VK(vkCreateBuffer(pc.device(), &info, nullptr, &b.buffer));
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(pc.device(), b.buffer, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = pc.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (alloc.memoryTypeIndex == UINT32_MAX) return Error::unsupported("no host-visible memory");
  IRA_VIEW_VK(vkAllocateMemory(pc.device(), &alloc, nullptr, &b.memory));
  IRA_VIEW_VK(vkBindBufferMemory(pc.device(), b.buffer, b.memory, 0));
  IRA_VIEW_VK(vkMapMemory(pc.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  return b;
}

void destroyHostBuffer(const PresentContext& pc, HostBuffer& b) {
  if (b.buffer) vkDestroyBuffer(pc.device(), b.buffer, nullptr);
  if (b.memory) vkFreeMemory(pc.device(), b.memory, nullptr);
  b = {};
}

struct ViewportImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  std::uint32_t width = 0, height = 0;
};

Expected<ViewportImage> createViewportImage(const PresentContext& pc, std::uint32_t w,
                                            std::uint32_t h) {
  ViewportImage v;
  v.width = w;
  v.height = h;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  // UNORM holding the renderer's sRGB-encoded bytes; the blit to the UNORM swapchain copies them.
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {w, h, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  IRA_VIEW_VK(vkCreateImage(pc.device(), &info, nullptr, &v.image));
  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(pc.device(), v.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = pc.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (alloc.memoryTypeIndex == UINT32_MAX) alloc.memoryTypeIndex = pc.memoryType(req.memoryTypeBits, 0);
  IRA_VIEW_VK(vkAllocateMemory(pc.device(), &alloc, nullptr, &v.memory));
  IRA_VIEW_VK(vkBindImageMemory(pc.device(), v.image, v.memory, 0));
  return v;
}

void destroyViewportImage(const PresentContext& pc, ViewportImage& v) {
  if (v.image) vkDestroyImage(pc.device(), v.image, nullptr);
  if (v.memory) vkFreeMemory(pc.device(), v.memory, nullptr);
  v = {};
}

// Everything sized by the window: the renderer (fixed size), the staging buffer and viewport
// image that carry its output to the presentation device.
struct Sized {
  std::unique_ptr<render::Renderer> renderer;
  HostBuffer staging;
  ViewportImage viewport;
};

Status makeSized(render::VulkanContext& ctx, const PresentContext& pc, const ViewerScene& scene,
                 VkExtent2D extent, Sized& out) {
  if (out.staging.buffer || out.viewport.image) vkDeviceWaitIdle(pc.device());
  destroyHostBuffer(pc, out.staging);
  destroyViewportImage(pc, out.viewport);
  out.renderer.reset();
  IRA_TRY_ASSIGN(out.renderer, render::Renderer::create(ctx, {extent.width, extent.height}));
  IRA_TRY(scene.upload(*out.renderer));
  if (scene.rig) scene.rig->invalidate();  // the new renderer holds the rest pose
  IRA_TRY_ASSIGN(out.staging, createHostBuffer(pc, VkDeviceSize(extent.width) * extent.height * 4,
                                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
  IRA_TRY_ASSIGN(out.viewport, createViewportImage(pc, extent.width, extent.height));
  return {};
}

Status saveScreenshot(const std::filesystem::path& path, const HostBuffer& readback,
                      VkExtent2D extent, VkFormat format) {
  const auto* bytes = static_cast<const std::uint8_t*>(readback.mapped);
  const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
  image::Image out(int(extent.width), int(extent.height), 3);
  for (std::uint32_t y = 0; y < extent.height; ++y) {
    for (std::uint32_t x = 0; x < extent.width; ++x) {
      const std::uint8_t* p = bytes + (std::size_t(y) * extent.width + x) * 4;
      float* q = out.pixel(int(x), int(y));
      q[0] = float(bgra ? p[2] : p[0]) / 255.0f;
      q[1] = float(p[1]) / 255.0f;
      q[2] = float(bgra ? p[0] : p[2]) / 255.0f;
    }
  }
  // The swapchain bytes are display-encoded already: write them unchanged.
  image::SaveOptions save;
  save.colorSpace = image::ColorSpace::kLinear;
  return image::saveImage(path, out, save);
}

struct GlfwSession {
  GLFWwindow* window = nullptr;
  ~GlfwSession() {
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
  }
};

}  // namespace

Status runViewer(ViewerScene scene, const ViewerOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    return Error::unsupported("no X display: set DISPLAY or run under xvfb-run");
  }
  if (!glfwInit()) {
    const char* what = nullptr;
    glfwGetError(&what);
    return Error::unsupported(std::string("no X display: set DISPLAY or run under xvfb-run (GLFW: ") +
                              (what ? what : "init failed") + ")");
  }
  GlfwSession glfw;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  const std::string title = "ira-view - " + scene.title;
  glfw.window = glfwCreateWindow(int(options.width), int(options.height), title.c_str(), nullptr, nullptr);
  if (!glfw.window) return Error::unsupported("could not create a window on this display");

  render::ContextParams params;
  params.validation = options.validation;
  params.applicationName = "ira-view";
  IRA_TRY_ASSIGN(auto ctx, render::VulkanContext::create(params));
  IRA_TRY_ASSIGN(auto pc, PresentContext::create(glfw.window, options.validation));

  Sized sized;
  IRA_TRY(makeSized(*ctx, *pc, scene, pc->extent(), sized));

  // Dear ImGui.
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 16;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  VkDescriptorPool imguiPool = VK_NULL_HANDLE;
  IRA_VIEW_VK(vkCreateDescriptorPool(pc->device(), &poolInfo, nullptr, &imguiPool));
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(glfw.window, true);
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = pc->instance();
  init.PhysicalDevice = pc->physicalDevice();
  init.Device = pc->device();
  init.QueueFamily = pc->queueFamily();
  init.Queue = pc->queue();
  init.DescriptorPool = imguiPool;
  init.MinImageCount = 2;
  init.ImageCount = std::max(pc->imageCount(), 2u);
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = &checkImGuiVk;
  ImGui_ImplVulkan_Init(&init, pc->renderPass());

  VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cmdInfo.commandPool = pc->commandPool();
  cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmdInfo.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  IRA_VIEW_VK(vkAllocateCommandBuffers(pc->device(), &cmdInfo, &cmd));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  IRA_VIEW_VK(vkCreateFence(pc->device(), &fenceInfo, nullptr, &fence));
  VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore acquired = VK_NULL_HANDLE;
  IRA_VIEW_VK(vkCreateSemaphore(pc->device(), &semInfo, nullptr, &acquired));
  // One "rendered" semaphore per swapchain image: presentation may still hold the previous one.
  std::vector<VkSemaphore> renderedPerImage;

  {  // font atlas upload
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    IRA_VIEW_VK(vkBeginCommandBuffer(cmd, &begin));
    ImGui_ImplVulkan_CreateFontsTexture(cmd);
    IRA_VIEW_VK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    IRA_VIEW_VK(vkQueueSubmit(pc->queue(), 1, &submit, fence));
    IRA_VIEW_VK(vkWaitForFences(pc->device(), 1, &fence, VK_TRUE, UINT64_MAX));
    IRA_VIEW_VK(vkResetFences(pc->device(), 1, &fence));
    ImGui_ImplVulkan_DestroyFontUploadObjects();
  }

  HostBuffer screenshotBuffer;
  const OrbitCamera initialOrbit = OrbitCamera::fromCamera(scene.camera);
  OrbitCamera orbit = initialOrbit;
  ViewerTimes times;
  PanelState panel;
  const render::Renderer* scripted = nullptr;  // [SKIN] the renderer --set was applied to
  const std::string deviceName = ctx->deviceName();
  Status result;
  auto frameStart = Clock::now();
  for (int frame = 1; !glfwWindowShouldClose(glfw.window); ++frame) {
    times.frameMs = msSince(frameStart);
    frameStart = Clock::now();
    glfwPollEvents();
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(glfw.window, &fbw, &fbh);
    if (fbw == 0 || fbh == 0) {  // minimised
      glfwWaitEvents();
      continue;
    }
    if (std::uint32_t(fbw) != pc->extent().width || std::uint32_t(fbh) != pc->extent().height) {
      IRA_TRY(pc->recreateSwapchain());
      IRA_TRY(makeSized(*ctx, *pc, scene, pc->extent(), sized));
    }
    render::Renderer& renderer = *sized.renderer;
    if (&renderer != scripted) {  // [SKIN] --set edits, as the panel would make them
      IRA_TRY(applyViewerSettings(renderer, options.settings));
      scripted = &renderer;
    }

    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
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

    std::uint32_t imageIndex = 0;
    const VkResult acquire = vkAcquireNextImageKHR(pc->device(), pc->swapchain(), UINT64_MAX,
                                                   acquired, VK_NULL_HANDLE, &imageIndex);
    if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
      IRA_TRY(pc->recreateSwapchain());
      IRA_TRY(makeSized(*ctx, *pc, scene, pc->extent(), sized));
      continue;
    }
    if (acquire != VK_SUBOPTIMAL_KHR) IRA_VIEW_VK(acquire);
    std::memcpy(sized.staging.mapped, pixels.data(),
                std::min<std::size_t>(pixels.size(), std::size_t(sized.staging.size)));

    const bool capture = options.screenshot && frame >= options.frames;
    const VkExtent2D extent = pc->extent();
    if (capture) {
      IRA_TRY_ASSIGN(screenshotBuffer, createHostBuffer(*pc, VkDeviceSize(extent.width) * extent.height * 4,
                                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT));
    }
    VkImage target = pc->image(imageIndex);
    while (renderedPerImage.size() <= imageIndex) {
      VkSemaphore s = VK_NULL_HANDLE;
      IRA_VIEW_VK(vkCreateSemaphore(pc->device(), &semInfo, nullptr, &s));
      renderedPerImage.push_back(s);
    }
    VkSemaphore rendered = renderedPerImage[imageIndex];
    IRA_VIEW_VK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    IRA_VIEW_VK(vkBeginCommandBuffer(cmd, &begin));
    const ViewportImage& vp = sized.viewport;
    barrier(cmd, vp.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {vp.width, vp.height, 1};
    vkCmdCopyBufferToImage(cmd, sized.staging.buffer, vp.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &copy);
    barrier(cmd, vp.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    barrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = {int(vp.width), int(vp.height), 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.dstOffsets[1] = {int(extent.width), int(extent.height), 1};
    vkCmdBlitImage(cmd, vp.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
    barrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderPassBeginInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    rp.renderPass = pc->renderPass();
    rp.framebuffer = pc->framebuffer(imageIndex);
    rp.renderArea.extent = extent;
    vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
    if (capture) {
      barrier(cmd, target, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      VkBufferImageCopy back{};
      back.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      back.imageExtent = {extent.width, extent.height, 1};
      vkCmdCopyImageToBuffer(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             screenshotBuffer.buffer, 1, &back);
      barrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    }
    IRA_VIEW_VK(vkEndCommandBuffer(cmd));
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &acquired;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &rendered;
    IRA_VIEW_VK(vkQueueSubmit(pc->queue(), 1, &submit, fence));
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered;
    present.swapchainCount = 1;
    VkSwapchainKHR swapchain = pc->swapchain();
    present.pSwapchains = &swapchain;
    present.pImageIndices = &imageIndex;
    const VkResult presented = vkQueuePresentKHR(pc->queue(), &present);
    // One frame in flight: the staging buffer, the command buffer and both semaphores are reused.
    IRA_VIEW_VK(vkWaitForFences(pc->device(), 1, &fence, VK_TRUE, UINT64_MAX));
    IRA_VIEW_VK(vkResetFences(pc->device(), 1, &fence));
    times.presentMs = msSince(t0);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
      IRA_TRY(pc->recreateSwapchain());
      IRA_TRY(makeSized(*ctx, *pc, scene, pc->extent(), sized));
    } else if (presented != VK_SUCCESS) {
      IRA_VIEW_VK(presented);
    }
    if (capture) {
      result = saveScreenshot(*options.screenshot, screenshotBuffer, extent, pc->format());
      destroyHostBuffer(*pc, screenshotBuffer);
      if (result.ok()) {
        std::cout << "wrote " << options.screenshot->string() << " (" << extent.width << "x"
                  << extent.height << ", " << frame << " frames, " << deviceName << ")\n";
      }
      break;
    }
  }

  vkDeviceWaitIdle(pc->device());
  ctx->waitIdle();
  if (options.validation) {
    std::cout << "validation: " << ctx->warningCount() + ctx->errorCount()
              << " renderer messages, " << pc->messageCount() << " viewer messages\n";
  }
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroySemaphore(pc->device(), acquired, nullptr);
  for (VkSemaphore s : renderedPerImage) vkDestroySemaphore(pc->device(), s, nullptr);
  vkDestroyFence(pc->device(), fence, nullptr);
  vkFreeCommandBuffers(pc->device(), pc->commandPool(), 1, &cmd);
  vkDestroyDescriptorPool(pc->device(), imguiPool, nullptr);
  destroyHostBuffer(*pc, sized.staging);
  destroyViewportImage(*pc, sized.viewport);
  sized.renderer.reset();
  return result;
}

}  // namespace ira::view
