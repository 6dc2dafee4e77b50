// ira-view's live toggles, scripted: `ira-view SCENE --set KEY=VALUE --screenshot PNG` under
// xvfb-run writes the same state the panel's widgets write (apps/ira-view/viewer_settings.h), and
// the screenshot's viewport changes when a toggle changes (and not between two runs with the same
// settings). Skips when xvfb-run or the ira-view binary (built beside `ira`) is missing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "ira/mesh/mesh.h"
#include "ira/mesh/obj_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira::test {
namespace {

namespace fs = std::filesystem;

// The window: the panel is an overlay at x 8..438; columns >= kViewportX are pure viewport.
constexpr int kWidth = 800, kHeight = 400, kViewportX = 450;

using ShellRun = CommandResult;

fs::path viewerPath() { return fs::path(IRA_EXECUTABLE).parent_path() / "ira-view"; }

bool haveXvfb() { return runShell("command -v xvfb-run").exitCode == 0; }

// A UV sphere of radius 5 cm (CCW outside, per-vertex normals), in OBJ.
mesh::Mesh sphere() {
  mesh::Mesh m;
  const int segments = 48, rings = 24;
  for (int r = 0; r <= rings; ++r) {
    const float theta = 3.14159265f * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * 3.14159265f * float(s) / float(segments);
      const Vec3f n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      m.positions.push_back(5.0f * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(s) / float(segments), 1.0f - float(r) / float(rings));
    }
  }
  auto index = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      std::vector<std::uint32_t> face = {index(r, s), index(r + 1, s), index(r + 1, s + 1),
                                         index(r, s + 1)};
      if (r == 0) face = {index(r, s), index(r + 1, s), index(r + 1, s + 1)};
      if (r == rings - 1) face = {index(r, s), index(r + 1, s), index(r, s + 1)};
      m.addFace(face, face, face);
    }
  }
  return m;
}

// A skin sphere right of the window's centre (clear of the panel), a hard side light.
constexpr const char* kScene = R"({
  "version": 1,
  "materials": [{"name": "skin", "type": "skin", "albedo": [0.7, 0.45, 0.35], "gloss": 0.6}],
  "meshes": [{"name": "ball", "file": "sphere.obj", "material": "skin"}],
  "lights": [{"name": "key", "type": "directional", "intensity": 2000, "unit": "lux",
              "direction": [0.6, -0.3, -0.75], "shadow": false}],
  "camera": {"position_cm": [-8, 0, 40], "target_cm": [-8, 0, 0], "up": [0, 1, 0],
             "focal_length_mm": 45, "sensor_height_mm": 24, "near_cm": 1, "far_cm": 200},
  "environment": {"type": "none"},
  "settings": {"width": 800, "height": 400, "exposure_ev100": 10}
})";

class ViewerToggleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    if (!fs::exists(viewerPath())) {
      GTEST_SKIP() << "ira-view is not built at " << viewerPath() << " (build the ira-view target)";
    }
    dir_ = scratchDir() / "viewer_toggle";
    fs::create_directories(dir_);
    ASSERT_TRUE(mesh::writeObj(dir_ / "sphere.obj", sphere()));
    ASSERT_TRUE(writeTextAtomic(dir_ / "scene.json", kScene));
  }

  // One ira-view run; returns the screenshot (empty on failure, with the output in `log`).
  image::Image shot(const std::string& name, const std::string& settings, std::string* log) {
    const fs::path png = dir_ / (name + ".png");
    fs::remove(png);
    const std::string command = "cd '" + dir_.string() + "' && xvfb-run -a -s '-screen 0 " +
                                std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                "x24' '" + viewerPath().string() + "' scene.json --size " +
                                std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                " --frames 2 --screenshot '" + png.string() + "' " + settings;
    const ShellRun run = runShell(command);
    if (log) *log = run.output;
    if (run.exitCode != 0) return {};
    auto image = image::loadImage(png);
    if (!image) return {};
    const fs::path out = outputDir("viewer");
    fs::create_directories(out);
    fs::copy_file(png, out / (name + ".png"), fs::copy_options::overwrite_existing);
    return *image;
  }

  // Viewport pixels (columns x >= kViewportX) whose colour differs by more than 1.5 / 255.
  static int changedPixels(const image::Image& a, const image::Image& b) {
    int changed = 0;
    for (int y = 0; y < a.height(); ++y) {
      for (int x = kViewportX; x < a.width(); ++x) {
        float d = 0.0f;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.at(x, y, c) - b.at(x, y, c)));
        if (d > 1.5f / 255.0f) ++changed;
      }
    }
    return changed;
  }

  fs::path dir_;
};

TEST_F(ViewerToggleTest, ScreenshotChangesWhenAToggleChanges) {
  std::string log;
  const image::Image base = shot("base", "", &log);
  ASSERT_FALSE(base.empty()) << log;
  ASSERT_EQ(base.width(), kWidth);
  const image::Image again = shot("again", "", &log);
  ASSERT_FALSE(again.empty()) << log;
  const image::Image oneLobe = shot("one_lobe", "--set skin.two_lobes=false", &log);
  ASSERT_FALSE(oneLobe.empty()) << log;
  // The SSS kernel's wide radius (the panel's first SSS parameter) 10x the default: the blur
  // shows on this 5 cm ball; then the pass switched off with the same kernel.
  const std::string wideKernel = "--set sss.wide_radius_mm=15.7,4.8,2.4 ";
  const image::Image wide = shot("sss_wide", wideKernel, &log);
  ASSERT_FALSE(wide.empty()) << log;
  const image::Image noSss = shot("sss_wide_off", wideKernel + "--set sss.enabled=false", &log);
  ASSERT_FALSE(noSss.empty()) << log;
  const int same = changedPixels(base, again);
  const int lobes = changedPixels(base, oneLobe);
  const int kernel = changedPixels(base, wide);
  const int sss = changedPixels(wide, noSss);
  std::printf("viewport pixels changed (of %d): same settings %d, two_lobes off %d, SSS wide "
              "radius x10 %d, then SSS off %d\n",
              (kWidth - kViewportX) * kHeight, same, lobes, kernel, sss);
  EXPECT_EQ(same, 0);  // the viewport is deterministic run to run
  EXPECT_GT(lobes, 100);
  EXPECT_GT(kernel, 10);  // the default kernel already blurs; 10x wider moves a few edges
  EXPECT_GT(sss, 100);
}

// The eye panel's keys act on the ICT head's eyes, which ira-view draws through the "eyes" pass
// like `ira render` (viewer_scene.cpp): docs/scenes/ict-head.json with the camera on the left eye.
TEST_F(ViewerToggleTest, EyeSettingsChangeTheIctEyes) {
  const fs::path kit = dataPath("ict-facekit");
  if (!fs::exists(kit)) GTEST_SKIP() << "no ICT-FaceKit in the shared data";
  auto scene = nlohmann::json::parse(std::ifstream(sourceDir() / "docs" / "scenes" / "ict-head.json"));
  scene["camera"]["position_cm"] = {-1.1, 3.5, 25.0};  // the eye (x ~ 3.3 cm) right of the panel
  scene["camera"]["target_cm"] = {-1.1, 3.5, 8.0};
  ASSERT_TRUE(writeTextAtomic(dir_ / "scene.json", scene.dump(2)));
  const std::string data = "--data '" + dataDir().string() + "' ";
  std::string log;
  const image::Image base = shot("eyes_base", data, &log);
  ASSERT_FALSE(base.empty()) << log;
  const image::Image dilated = shot("eyes_pupil", data + "--set eyes.pupil_dilation=2.8", &log);
  ASSERT_FALSE(dilated.empty()) << log;
  const image::Image flat = shot("eyes_no_refraction", data + "--set eyes.refraction=none", &log);
  ASSERT_FALSE(flat.empty()) << log;
  const int pupil = changedPixels(base, dilated), refraction = changedPixels(base, flat);
  std::printf("ICT eye close-up, viewport pixels changed: pupil dilation 1 -> 2.8 %d, refraction "
              "physical -> none %d\n", pupil, refraction);
  EXPECT_GT(pupil, 100);
  EXPECT_GT(refraction, 100);
}

// The post panel's keys: SMAA off changes the ball's silhouette, a strong bloom the whole glow,
// the tone-map placement what bloom and SMAA see.
TEST_F(ViewerToggleTest, PostSettingsChangeTheFrame) {
  std::string log;
  const image::Image base = shot("post_base", "", &log);
  ASSERT_FALSE(base.empty()) << log;
  const image::Image noSmaa = shot("post_no_smaa", "--set post.smaa=false", &log);
  ASSERT_FALSE(noSmaa.empty()) << log;
  const image::Image bloom = shot("post_bloom", "--set post.bloom_intensity=2 --set post.bloom_threshold=0", &log);
  ASSERT_FALSE(bloom.empty()) << log;
  const int smaa = changedPixels(base, noSmaa), glow = changedPixels(base, bloom);
  std::printf("viewport pixels changed: SMAA off %d, bloom intensity 2 / threshold 0 %d\n", smaa, glow);
  EXPECT_GT(smaa, 5);  // 12 measured: the ball is one smooth silhouette
  EXPECT_GT(glow, 1000);
  EXPECT_TRUE(shot("post_bad", "--set post.aa=4x", &log).empty());
  EXPECT_NE(log.find("1x or t2x"), std::string::npos) << log;
}

TEST_F(ViewerToggleTest, UnknownKeyOrBadValueFails) {
  std::string log;
  EXPECT_TRUE(shot("bad_key", "--set skin.no_such_switch=1", &log).empty());
  EXPECT_NE(log.find("skin.no_such_switch"), std::string::npos) << log;
  EXPECT_TRUE(shot("bad_value", "--set transmittance.mode=double", &log).empty());
  EXPECT_NE(log.find("off, single or multi"), std::string::npos) << log;
}

}  // namespace
}  // namespace ira::test
