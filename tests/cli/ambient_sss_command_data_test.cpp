// Ambient SSS from SH through `ira render` (docs/skin.md): a material's "sh_transmittance" names
// an `ira bake sh4` CSV (or "bake"); the render with it differs from the one with
// settings.skin.ambient_sss false, and a CSV of another mesh is an error naming the file.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

// A closed box 6 x 6 x 0.1 cm (a thin slab), outward CCW faces.
std::string slabObj() {
  return "v -3 -3 -0.05\nv 3 -3 -0.05\nv 3 3 -0.05\nv -3 3 -0.05\n"
         "v -3 -3 0.05\nv 3 -3 0.05\nv 3 3 0.05\nv -3 3 0.05\n"
         "f 5 6 7 8\nf 4 3 2 1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
}

// The slab in front of a uniform-radiance probe (equirect "uniform.exr" written by the test).
std::string scene(const std::string& sh, bool ambientSss) {
  std::ostringstream s;
  s << R"({"version": 1,
  "materials": [{"name": "skin", "type": "skin", "albedo": [0.8, 0.6, 0.5],
                 "transmittance_color": [1, 0.3, 0.1], "sh_transmittance": ")"
    << sh << R"("}],
  "meshes": [{"name": "slab", "file": "slab.obj", "material": "skin"}],
  "lights": [],
  "camera": {"position_cm": [0, 0, 20], "target_cm": [0, 0, 0], "up": [0, 1, 0],
             "focal_length_mm": 50, "sensor_height_mm": 24, "near_cm": 1, "far_cm": 100},
  "environment": {"type": "equirect", "path": "uniform.exr", "intensity": 1, "background": false},
  "settings": {"width": 64, "height": 64, "exposure_ev100": 0,
               "passes": {"ssao": false, "sss": false, "smaa": false, "bloom": false, "grain": false},
               "skin": {"ambient_sss": )"
    << (ambientSss ? "true" : "false") << "}}}";
  return s.str();
}

TEST(AmbientSssCommand, BakedCsvReachesTheRenderAndAWrongCsvIsAnError) {
  const fs::path dir = test::scratchDir() / "ambient_sss_cli";
  fs::create_directories(dir);
  ASSERT_TRUE(writeTextAtomic(dir / "slab.obj", slabObj()));
  ASSERT_TRUE(image::saveImage(dir / "uniform.exr", image::Image(32, 16, 3, 1.0f)));
  const std::string d = "'" + dir.string() + "/";

  test::CommandResult bake =
      test::runIra("bake sh4 " + d + "slab.obj' --out " + d + "slab_sh4.csv' --samples 64");
  ASSERT_EQ(bake.exitCode, 0) << bake.output;

  ASSERT_TRUE(writeTextAtomic(dir / "on.json", scene("slab_sh4.csv", true)));
  ASSERT_TRUE(writeTextAtomic(dir / "off.json", scene("slab_sh4.csv", false)));
  test::CommandResult on = test::runIra("render " + d + "on.json' --out " + d + "on.exr'");
  ASSERT_EQ(on.exitCode, 0) << on.output;
  test::CommandResult off = test::runIra("render " + d + "off.json' --out " + d + "off.exr'");
  ASSERT_EQ(off.exitCode, 0) << off.output;
  auto a = image::loadImage(dir / "on.exr");
  auto b = image::loadImage(dir / "off.exr");
  ASSERT_TRUE(a && b);
  // The slab's centre: the transmitted ambient light adds red (colour 1, 0.3, 0.1).
  const float added = a->at(32, 32, 0) - b->at(32, 32, 0);
  std::printf("slab centre red: ambient SSS on %.4f, off %.4f\n", a->at(32, 32, 0), b->at(32, 32, 0));
  EXPECT_GT(added, 0.0f);
  EXPECT_GT(added, a->at(32, 32, 2) - b->at(32, 32, 2));

  // A CSV of another mesh (one row): the error names the file and the counts.
  ASSERT_TRUE(writeTextAtomic(dir / "short.csv", "vertex,sh0,sh1,sh2,sh3\n0,1,0,0,0\n"));
  ASSERT_TRUE(writeTextAtomic(dir / "bad.json", scene("short.csv", true)));
  test::CommandResult bad = test::runIra("render " + d + "bad.json' --out " + d + "bad.exr'");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("short.csv"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("1 rows for a mesh of 8 vertices"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace ira
