#include "imgui_window.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "ira/image/image_io.h"

namespace ira::view {
namespace {

void checkImGuiVk(VkResult result) {
  if (result != VK_SUCCESS) std::cerr << "ira-view: ImGui Vulkan call failed: " << result << "\n";
}

// The swapchain bytes are display-encoded already: written unchanged.
Status saveSwapchainCopy(const std::filesystem::path& path, const HostBuffer& readback, VkExtent2D extent, bool bgra) {
  const auto* bytes = static_cast<const std::uint8_t*>(readback.mapped());
  image::Image out(int(extent.width), int(extent.height), 3);
  for (std::size_t i = 0; i < std::size_t(extent.width) * extent.height; ++i) {
    const std::uint8_t* p = bytes + i * 4;
    out.data()[i * 3 + 0] = float(bgra ? p[2] : p[0]) / 255.0f;
    out.data()[i * 3 + 1] = float(p[1]) / 255.0f;
    out.data()[i * 3 + 2] = float(bgra ? p[0] : p[2]) / 255.0f;
  }
  image::SaveOptions save;
  save.colorSpace = image::ColorSpace::kLinear;
  return image::saveImage(path, out, save);
}

}  // namespace

Expected<std::unique_ptr<ImGuiWindow>> ImGuiWindow::open(const std::string& title, std::uint32_t width,
                                                         std::uint32_t height, bool validation) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    return Error::unsupported("no X display: set DISPLAY or run under xvfb-run");
  }
  std::unique_ptr<ImGuiWindow> w(new ImGuiWindow());
  if (!glfwInit()) {
    const char* what = nullptr;
    glfwGetError(&what);
    return Error::unsupported(std::string("no X display: set DISPLAY or run under xvfb-run (GLFW: ") +
                              (what ? what : "init failed") + ")");
  }
  w->glfwStarted_ = true;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  w->window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!w->window_) return Error::unsupported("could not create a window on this display");
  IRA_TRY_ASSIGN(w->pc_, PresentContext::create(w->window_, validation));
  IRA_TRY(w->initImGui());
  return w;
}

Status ImGuiWindow::initImGui() {
  const VkDevice device = pc_->device();
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 16;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  IRA_VIEW_VK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &imguiPool_));

  VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cmdInfo.commandPool = pc_->commandPool();
  cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmdInfo.commandBufferCount = 1;
  IRA_VIEW_VK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd_));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  IRA_VIEW_VK(vkCreateFence(device, &fenceInfo, nullptr, &fence_));
  VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  IRA_VIEW_VK(vkCreateSemaphore(device, &semInfo, nullptr, &acquired_));

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imguiStarted_ = true;
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window_, true);
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = pc_->instance();
  init.PhysicalDevice = pc_->physicalDevice();
  init.Device = device;
  init.QueueFamily = pc_->queueFamily();
  init.Queue = pc_->queue();
  init.DescriptorPool = imguiPool_;
  init.MinImageCount = 2;
  init.ImageCount = std::max(pc_->imageCount(), 2u);
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = &checkImGuiVk;
  ImGui_ImplVulkan_Init(&init, pc_->renderPass());

  // The font atlas.
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  IRA_VIEW_VK(vkBeginCommandBuffer(cmd_, &begin));
  ImGui_ImplVulkan_CreateFontsTexture(cmd_);
  IRA_VIEW_VK(vkEndCommandBuffer(cmd_));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  IRA_VIEW_VK(vkQueueSubmit(pc_->queue(), 1, &submit, fence_));
  IRA_VIEW_VK(vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX));
  IRA_VIEW_VK(vkResetFences(device, 1, &fence_));
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return {};
}

ImGuiWindow::~ImGuiWindow() {
  if (pc_) {
    const VkDevice device = pc_->device();
    vkDeviceWaitIdle(device);
    if (imguiStarted_) {
      ImGui_ImplVulkan_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    if (acquired_) vkDestroySemaphore(device, acquired_, nullptr);
    for (VkSemaphore s : renderedPerImage_) vkDestroySemaphore(device, s, nullptr);
    if (fence_) vkDestroyFence(device, fence_, nullptr);
    if (cmd_) vkFreeCommandBuffers(device, pc_->commandPool(), 1, &cmd_);
    if (imguiPool_) vkDestroyDescriptorPool(device, imguiPool_, nullptr);
    pc_.reset();
  }
  if (window_) glfwDestroyWindow(window_);
  if (glfwStarted_) glfwTerminate();
}

bool ImGuiWindow::bgra() const {
  return pc_->format() == VK_FORMAT_B8G8R8A8_UNORM || pc_->format() == VK_FORMAT_B8G8R8A8_SRGB;
}

bool ImGuiWindow::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }

Expected<bool> ImGuiWindow::poll(bool& resized) {
  resized = false;
  glfwPollEvents();
  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  if (fbw == 0 || fbh == 0) {  // minimised
    glfwWaitEvents();
    return false;
  }
  if (std::uint32_t(fbw) != pc_->extent().width || std::uint32_t(fbh) != pc_->extent().height) {
    IRA_TRY(pc_->recreateSwapchain());
    resized = true;
  }
  return true;
}

void ImGuiWindow::beginImGui() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

Expected<ImGuiWindow::Shown> ImGuiWindow::present(const RecordBelow& below,
                                                  const std::optional<std::filesystem::path>& screenshot) {
  Shown shown;
  const VkDevice device = pc_->device();
  std::uint32_t imageIndex = 0;
  const VkResult acquire = vkAcquireNextImageKHR(device, pc_->swapchain(), UINT64_MAX, acquired_, VK_NULL_HANDLE,
                                                 &imageIndex);
  if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
    IRA_TRY(pc_->recreateSwapchain());
    shown.recreated = true;
    return shown;
  }
  if (acquire != VK_SUBOPTIMAL_KHR) IRA_VIEW_VK(acquire);
  const VkExtent2D extent = pc_->extent();
  HostBuffer readback;
  if (screenshot) {
    IRA_TRY_ASSIGN(readback, HostBuffer::create(*pc_, VkDeviceSize(extent.width) * extent.height * 4,
                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT));
  }
  while (renderedPerImage_.size() <= imageIndex) {
    VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    IRA_VIEW_VK(vkCreateSemaphore(device, &semInfo, nullptr, &s));
    renderedPerImage_.push_back(s);
  }
  const VkImage target = pc_->image(imageIndex);
  IRA_VIEW_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  IRA_VIEW_VK(vkBeginCommandBuffer(cmd_, &begin));
  below(cmd_, target, extent);
  imageBarrier(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  VkRenderPassBeginInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rp.renderPass = pc_->renderPass();
  rp.framebuffer = pc_->framebuffer(imageIndex);
  rp.renderArea.extent = extent;
  vkCmdBeginRenderPass(cmd_, &rp, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd_);
  vkCmdEndRenderPass(cmd_);
  if (screenshot) {
    imageBarrier(cmd_, target, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy back{};
    back.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    back.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer(), 1, &back);
    imageBarrier(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  }
  IRA_VIEW_VK(vkEndCommandBuffer(cmd_));
  VkSemaphore rendered = renderedPerImage_[imageIndex];
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &acquired_;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &rendered;
  IRA_VIEW_VK(vkQueueSubmit(pc_->queue(), 1, &submit, fence_));
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &rendered;
  info.swapchainCount = 1;
  VkSwapchainKHR swapchain = pc_->swapchain();
  info.pSwapchains = &swapchain;
  info.pImageIndices = &imageIndex;
  const VkResult presented = vkQueuePresentKHR(pc_->queue(), &info);
  // One frame in flight: the command buffer, the semaphores and the caller's staging are reused.
  IRA_VIEW_VK(vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX));
  IRA_VIEW_VK(vkResetFences(device, 1, &fence_));
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
    IRA_TRY(pc_->recreateSwapchain());
    shown.recreated = true;
  } else if (presented != VK_SUCCESS) {
    IRA_VIEW_VK(presented);
  }
  if (screenshot) {
    IRA_TRY(saveSwapchainCopy(*screenshot, readback, extent, bgra()));
    shown.captured = true;
  }
  return shown;
}

}  // namespace ira::view
