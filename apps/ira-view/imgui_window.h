#pragma once
// The window every ira-view tool draws into (the scene viewer and `ira-view correspond`): a GLFW
// window, its presentation device (present_context.h), Dear ImGui on both, and one frame in flight.
// A frame is: poll() -> beginImGui() -> the tool's ImGui calls -> ImGui::Render() -> present(),
// where the tool records what lies under the ImGui draw data (a copy into the swapchain image).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "host_buffer.h"
#include "ira/core/error.h"
#include "present_context.h"

struct GLFWwindow;

namespace ira::view {

class ImGuiWindow {
 public:
  // Errors: no display ("no X display: set DISPLAY or run under xvfb-run"), no window, no device
  // that presents to it, Vulkan failures. `validation` turns on VK_LAYER_KHRONOS_validation.
  static Expected<std::unique_ptr<ImGuiWindow>> open(const std::string& title, std::uint32_t width,
                                                     std::uint32_t height, bool validation);
  ~ImGuiWindow();  // waits for the device, shuts ImGui down, destroys the window
  ImGuiWindow(const ImGuiWindow&) = delete;
  ImGuiWindow& operator=(const ImGuiWindow&) = delete;

  PresentContext& present() { return *pc_; }
  const PresentContext& present() const { return *pc_; }
  VkExtent2D extent() const { return pc_->extent(); }
  // True when the swapchain stores blue first (B8G8R8A8), so CPU-composited bytes must be swapped.
  bool bgra() const;
  bool shouldClose() const;

  // Polls window events and follows the framebuffer size. Returns false while the window is
  // minimised (the caller skips the frame); sets `resized` when the swapchain was recreated.
  Expected<bool> poll(bool& resized);
  void beginImGui();  // the ImGui backends' NewFrame and ImGui::NewFrame

  // Records the part of the frame under ImGui: it receives the acquired swapchain image in
  // VK_IMAGE_LAYOUT_UNDEFINED and must leave it in VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL.
  using RecordBelow = std::function<void(VkCommandBuffer cmd, VkImage swapchainImage, VkExtent2D extent)>;
  struct Shown {
    bool recreated = false;  // the swapchain was recreated (the caller resizes what follows it)
    bool captured = false;   // `screenshot` was written
  };
  // Acquires, records `below` then the ImGui draw data of ImGui::Render(), presents and waits.
  // With `screenshot`, the presented image is also written there (display-encoded RGB).
  Expected<Shown> present(const RecordBelow& below, const std::optional<std::filesystem::path>& screenshot);

  std::size_t validationMessages() const { return pc_->messageCount(); }

 private:
  ImGuiWindow() = default;
  Status initImGui();

  GLFWwindow* window_ = nullptr;
  bool glfwStarted_ = false, imguiStarted_ = false;
  std::unique_ptr<PresentContext> pc_;
  VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  // One "rendered" semaphore per swapchain image: presentation may still hold the previous one.
  std::vector<VkSemaphore> renderedPerImage_;
};

}  // namespace ira::view
