// `ira synth scans` on the built-in subject: the scan folders, resuming, and bad expressions.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "ira/image/image_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

TEST(IraSynth, WritesScansWithGroundTruthAndResumes) {
  const fs::path out = test::scratchDir() / "scans";
  const std::string args = "synth scans --built-in --size 128 --expressions neutral jawOpen=0.5,eyeBlink_L --out '" +
                           out.string() + "'";
  test::CommandResult r = test::runIra(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* file : {"albedo.exr", "specular.exr", "normal.exr", "position.exr", "canonical_uv.exr",
                           "landmarks.json", "mask.png", "scan.json"}) {
    EXPECT_TRUE(fs::exists(out / "jawOpen0.5+eyeBlink_L" / file)) << file;
    EXPECT_TRUE(fs::exists(out / "neutral" / file)) << file;
  }
  EXPECT_TRUE(fs::exists(out / "canonical" / "albedo.exr"));
  std::ifstream in(out / "neutral" / "landmarks.json");
  const nlohmann::json landmarks = nlohmann::json::parse(in);
  EXPECT_EQ(landmarks["landmarks"].size(), 68u);
  Expected<image::Image> position = image::loadImage(out / "neutral" / "position.exr");
  ASSERT_TRUE(position);
  EXPECT_EQ(position->width(), 128);
  EXPECT_NE(r.output.find("self-consistency"), std::string::npos) << r.output;

  test::CommandResult again = test::runIra(args);
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("2 kept"), std::string::npos) << again.output;
}

TEST(IraSynth, UnknownExpressionListsTheModelsShapes) {
  const fs::path out = test::scratchDir() / "scans";
  test::CommandResult r = test::runIra("synth scans --built-in --size 64 --expressions frown --out '" + out.string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("no expression 'frown'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("jawOpen"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "frown" / "scan.json"));
}

}  // namespace
}  // namespace ira

namespace ira {
namespace {

TEST(IraCorrespond, CorrespondsTwoSyntheticScansAndReportsTheTruthError) {
  const fs::path out = test::scratchDir();
  test::CommandResult synth = test::runIra("synth scans --built-in --size 192 --expressions neutral jawOpen=0.4 --out '" +
                                           (out / "scans").string() + "'");
  ASSERT_EQ(synth.exitCode, 0) << synth.output;
  test::CommandResult r = test::runIra("correspond '" + (out / "scans" / "jawOpen0.4").string() + "' '" +
                                       (out / "scans" / "neutral").string() + "' --out '" + (out / "corr").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("warp error against the ground truth"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "corr" / "albedo.exr")) << r.output;

  test::CommandResult exported = test::runIra(
      "correspond export '" + (out / "corr").string() + "' --artist-mesh '" +
      (out / "scans" / "neutral" / "mesh_in_scan_layout.obj").string() + "' --neutral '" +
      (out / "scans" / "neutral").string() + "' --out '" + (out / "shapes").string() + "'");
  ASSERT_EQ(exported.exitCode, 0) << exported.output;
  EXPECT_TRUE(fs::exists(out / "shapes" / "corr.obj"));
  EXPECT_TRUE(fs::exists(out / "shapes" / "blendshapes.glb"));

  test::CommandResult missing = test::runIra("correspond '" + (out / "scans" / "neutral").string() + "' '" +
                                             out.string() + "' --out '" + (out / "bad").string() + "'");
  EXPECT_EQ(missing.exitCode, 1) << missing.output;
  EXPECT_FALSE(fs::exists(out / "bad"));
}

}  // namespace
}  // namespace ira
