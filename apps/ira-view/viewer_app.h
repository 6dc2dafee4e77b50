#pragma once
// The viewer's window loop: GLFW window, renderer, presentation, ImGui panel, orbit camera.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "viewer_scene.h"

namespace ira::view {

struct ViewerOptions {
  std::uint32_t width = 1280, height = 800;  // initial window size, pixels
  // Save the composited window (viewport + panel) as this image after `frames` frames and exit.
  std::optional<std::filesystem::path> screenshot;
  int frames = 5;  // >= 1; with screenshot only
  bool validation = false;  // VK_LAYER_KHRONOS_validation on both devices
  // [SKIN] "KEY=VALUE" panel edits applied to every renderer the viewer creates, before its first
  // frame (viewer_settings.h; `--set`).
  std::vector<std::string> settings;
};

// Opens the window and runs until it is closed (or the screenshot is written). Errors: no display
// ("no X display: set DISPLAY or run under xvfb-run"), no Vulkan device, renderer failures.
Status runViewer(ViewerScene scene, const ViewerOptions& options);

}  // namespace ira::view
