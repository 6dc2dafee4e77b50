// `ira-view`: the windowed viewer over ira::render (docs/viewer.md).
//   ira-view SCENE.json | --ict | --mesh M.obj  [--size WxH] [--screenshot out.png --frames N]
//            [--validation] [--data DIR] [--set KEY=VALUE ...]
//   ira-view rig RIG.glb --source P.csv|OBJ-DIR|anim.glb [--face-region face|head|all]
//            [--source-frames A:B] [--frame F] [same window options]
//   ira-view correspond SOURCE TARGET | --session S.json  [--mesh M.obj] [--preview-size N]
//            [--update] [--save-session] [same window options]   // [CORR]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "correspond_app.h"  // [CORR]
#include "rig_playback.h"
#include "viewer_app.h"
#include "viewer_scene.h"

namespace {

std::filesystem::path dataDir(const std::optional<std::filesystem::path>& option) {
  if (option) return *option;
  if (const char* env = std::getenv("IRA_DATA"); env && *env) return env;
  return IRA_DEFAULT_DATA_DIR;
}

bool parseSize(const std::string& text, std::uint32_t& w, std::uint32_t& h) {
  unsigned a = 0, b = 0;
  char x = 0;
  if (std::sscanf(text.c_str(), "%u%c%u", &a, &x, &b) != 3 || (x != 'x' && x != 'X') || a == 0 ||
      b == 0 || a > 16384 || b > 16384) {
    return false;
  }
  w = a;
  h = b;
  return true;
}

// "A:B" (B exclusive), "A:" or "all" -> [first, end), end -1 = to the last frame.
bool parseFrameRange(const std::string& text, int& first, int& end) {
  first = 0;
  end = -1;
  if (text == "all") return true;
  int a = 0, b = 0;
  char colon = 0, extra = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d%c", &a, &colon, &b, &extra);
  if (n == 2 && colon == ':' && a >= 0) {
    first = a;
    return true;
  }
  if (n != 3 || colon != ':' || a < 0 || b <= a) return false;
  first = a;
  end = b;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ira-view: interactive viewer for Ira scenes (Vulkan + Dear ImGui)"};
  std::optional<std::filesystem::path> scenePath, meshPath, data;
  bool ict = false;
  std::string size = "1280x800";
  ira::view::ViewerOptions options;
  auto* sceneOpt = app.add_option("scene", scenePath, "Scene file (docs/scene-format.md)");
  auto* ictOpt = app.add_flag("--ict", ict, "Show the ICT-FaceKit neutral head");
  auto* meshOpt = app.add_option("--mesh", meshPath, "Show one OBJ / glTF mesh (cm, +y up)");
  sceneOpt->excludes(ictOpt)->excludes(meshOpt);
  ictOpt->excludes(meshOpt);
  app.add_option("--data", data, "Shared data folder (default $IRA_DATA or the build's)");
  app.add_option("--size", size, "Window size WxH")->capture_default_str();
  app.add_option("--screenshot", options.screenshot,
                 "Save the window (viewport + panel) to this image after --frames frames, then exit");
  app.add_option("--frames", options.frames, "Frames before the screenshot")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_flag("--validation", options.validation, "Vulkan validation layers on both devices");
  app.add_option("--set", options.settings,
                 "KEY=VALUE panel edit before the first frame, e.g. skin.two_lobes=false, "
                 "sss.enabled=false, transmittance.mode=single (repeatable; docs/viewer.md)");  // [SKIN]

  ira::view::RigViewOptions rigOptions;
  std::string sourceFrames = "all";
  CLI::App* rigCmd = app.add_subcommand(
      "rig", "Play a skinned rig beside its dense source, with the rig's error as a heat map");
  rigCmd->fallthrough();  // the window options above also work after `rig`
  rigCmd->add_option("rig", rigOptions.rig, "Skinned, animated .glb / .gltf (ira rig solve --out)")
      ->required();
  rigCmd->add_option("--source", rigOptions.source,
                     "The dense animation: performance CSV (drives ICT-FaceKit), OBJ frame folder "
                     "or animated .glb/.gltf/.fbx")
      ->required();
  rigCmd->add_option("--face-region", rigOptions.faceRegion, "CSV source: face, head or all")
      ->capture_default_str();
  rigCmd->add_option("--source-frames", sourceFrames,
                     "Source frames FIRST:END (END exclusive), FIRST: or all, as given to rig solve")
      ->capture_default_str();
  rigCmd->add_option("--frame", rigOptions.startFrame, "Frame shown first (paused with --screenshot)")
      ->check(CLI::NonNegativeNumber);
  rigCmd->add_flag("--head-rotation", rigOptions.headRotation,
                   "CSV source: also apply the head rotation, as given to rig solve");
  bool play = false;
  rigCmd->add_flag("--play", play, "Play from the start also with --screenshot (default: paused then)");
  // [CORR] begin: `ira-view correspond` (correspond_app.h)
  std::optional<std::filesystem::path> corrSource, corrTarget, corrSession, corrMesh;
  int corrPreviewSize = -1;
  bool corrUpdate = false, corrSave = false;
  CLI::App* corrCmd = app.add_subcommand(
      "correspond", "Interactive scan correspondence (Vuvuzela): points, Update, blend, difference, confidence");
  corrCmd->fallthrough();
  corrCmd->add_option("source", corrSource, "Source (expression) scan folder");
  corrCmd->add_option("target", corrTarget, "Target (neutral) scan folder");
  corrCmd->add_option("--session", corrSession, "Session JSON: loaded when it exists, written by Save");
  corrCmd->add_option("--mesh", corrMesh, "Artist mesh (OBJ, UVs in the target layout) for the 3D preview");
  corrCmd->add_option("--preview-size", corrPreviewSize, "Preview resolution of Update, texels (0 = full)");
  corrCmd->add_flag("--update", corrUpdate, "Run Update before the first frame");
  corrCmd->add_flag("--save-session", corrSave, "Write the session file when the window closes");
  // [CORR] end
  CLI11_PARSE(app, argc, argv);

  if (!parseSize(size, options.width, options.height)) {
    std::cerr << "ira-view: --size '" << size << "': expected WxH, e.g. 1280x800\n";
    return 1;
  }
  if (corrCmd->parsed()) {  // [CORR]
    return ira::view::correspondMain(corrSource, corrTarget, corrSession, corrMesh, corrPreviewSize, corrUpdate,
                                     corrSave, options.width, options.height, options.screenshot, options.frames,
                                     options.validation);
  }
  if (rigCmd->parsed()) {
    if (scenePath || ict || meshPath) {
      std::cerr << "ira-view: `rig` takes no scene, --ict or --mesh\n";
      return 1;
    }
    if (!parseFrameRange(sourceFrames, rigOptions.firstFrame, rigOptions.endFrame)) {
      std::cerr << "ira-view: --source-frames '" << sourceFrames
                << "': expected FIRST:END, FIRST: or all\n";
      return 1;
    }
    rigOptions.dataDir = dataDir(data);
    rigOptions.width = options.width;
    rigOptions.height = options.height;
    rigOptions.play = !options.screenshot || play;
    ira::Expected<std::unique_ptr<ira::view::RigPlayback>> playback =
        ira::view::RigPlayback::load(rigOptions);
    if (!playback.ok()) {
      std::cerr << "ira-view: " << playback.error().message() << "\n";
      return 1;
    }
    if (!(*playback)->note().empty()) std::cout << "ira-view: " << (*playback)->note() << "\n";
    ira::view::ViewerScene scene = (*playback)->scene(rigOptions);
    scene.rig = std::move(*playback);
    try {
      const ira::Status status = ira::view::runViewer(std::move(scene), options);
      if (!status.ok()) {
        std::cerr << "ira-view: " << status.error().message() << "\n";
        return 1;
      }
    } catch (const std::exception& e) {
      std::cerr << "ira-view: " << e.what() << "\n";
      return 1;
    }
    return 0;
  }
  if (!scenePath && !ict && !meshPath) {
    std::cerr << "ira-view: give a scene file, --ict or --mesh FILE (see --help)\n";
    return 1;
  }
  ira::Expected<ira::view::ViewerScene> scene =
      scenePath ? ira::view::fileScene(*scenePath, data ? *data : std::filesystem::path())
      : ict     ? ira::view::ictScene(dataDir(data))
                : ira::view::meshScene(*meshPath);
  if (!scene.ok()) {
    std::cerr << "ira-view: " << scene.error().message() << "\n";
    return 1;
  }
  try {
    const ira::Status status = ira::view::runViewer(std::move(*scene), options);
    if (!status.ok()) {
      std::cerr << "ira-view: " << status.error().message() << "\n";
      return 1;
    }
  } catch (const std::exception& e) {  // VulkanError (lost device), contract violations
    std::cerr << "ira-view: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
