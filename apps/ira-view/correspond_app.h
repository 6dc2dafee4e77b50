#pragma once
// The window of `ira-view correspond SOURCE TARGET` (docs/correspondence.md "Interactive tool"):
// source and target albedo side by side with their corresponding points, the result pane (blend,
// difference or confidence) and a 3D preview of the artist mesh wearing the warped source albedo,
// blended towards the source geometry; an ImGui panel with Update, the views, the blend slider and
// session saving. Left click adds a pair (or drags a point), right click deletes the pair,
// Ctrl+click pins / unpins it, U runs Update; left drag in the 3D pane turns the head.
//
// Presentation: the panes are composited on the CPU into a window-sized RGBA8 buffer that is
// copied into the swapchain image, then ImGui (panel and point markers) draws on top; the 3D pane
// comes from an offscreen ira::render::Renderer, redrawn only when it changes.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "correspond_tool.h"
#include "ira/core/error.h"

namespace ira::view {

struct CorrespondAppOptions {
  std::uint32_t width = 1600, height = 900;  // window, pixels
  std::optional<std::filesystem::path> screenshot;  // save the window after `frames` frames, exit
  int frames = 3;
  bool updateFirst = false;  // run Update before the first frame (scripted sessions)
  std::filesystem::path sessionPath;  // where Save writes (and --save-session with screenshots)
  bool saveOnExit = false;            // write the session to sessionPath when the loop ends
  bool validation = false;
};

// Errors: no display ("run under xvfb-run"), no Vulkan device, render failures, Update errors in
// scripted mode (interactive Update errors are shown in the panel).
Status runCorrespondApp(CorrespondTool& tool, const CorrespondAppOptions& options);

// The `ira-view correspond` command: builds the session (the --session file when it exists, else
// SOURCE TARGET with their landmarks.json; command-line values override the file's), loads the
// tool and runs the window. Returns the process exit code (messages on stderr).
int correspondMain(const std::optional<std::filesystem::path>& source, const std::optional<std::filesystem::path>& target,
                   const std::optional<std::filesystem::path>& session, const std::optional<std::filesystem::path>& mesh,
                   int previewSize, bool update, bool saveSession, std::uint32_t width, std::uint32_t height,
                   const std::optional<std::filesystem::path>& screenshot, int frames, bool validation);

}  // namespace ira::view
