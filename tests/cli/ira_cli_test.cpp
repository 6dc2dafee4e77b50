// The `ira` tool as a user meets it: help, version, info, convert and their errors.

#include <gtest/gtest.h>

#include <fstream>

#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "ira/mesh/obj_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const char* kQuadObj =
    "mtllib m.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
    "usemtl skin\n"
    "f 1/1 2/2 3/3 4/4\n"
    "f 2/2 5/5 3/3\n";

TEST(IraCli, HelpListsTheStages) {
  test::CommandResult r = test::runIra("--help");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  for (const char* command : {"version", "info", "convert", "demo"}) {
    EXPECT_TRUE(contains(r.output, command)) << command << " missing from:\n" << r.output;
  }
}

TEST(IraCli, VersionPrintsTheVersion) {
  test::CommandResult r = test::runIra("version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(contains(r.output, "ira 0.")) << r.output;
  EXPECT_TRUE(contains(r.output, "OpenImageIO")) << r.output;
}

TEST(IraCli, UnknownCommandIsAUsageError) {
  test::CommandResult r = test::runIra("frobnicate");
  EXPECT_NE(r.exitCode, 0);
}

TEST(IraCli, InfoReportsMeshCountsAndBounds) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(writeTextAtomic(dir / "quad.obj", kQuadObj));
  test::CommandResult r = test::runIra("info '" + (dir / "quad.obj").string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "5 vertices")) << r.output;
  EXPECT_TRUE(contains(r.output, "1 quads, 1 triangles")) << r.output;
  EXPECT_TRUE(contains(r.output, "cm")) << r.output;

  test::CommandResult j = test::runIra("info --json '" + (dir / "quad.obj").string() + "'");
  EXPECT_EQ(j.exitCode, 0) << j.output;
  EXPECT_TRUE(contains(j.output, "\"quads\":1")) << j.output;
  EXPECT_TRUE(contains(j.output, "\"size\":[2.0,1.0,0.0]")) << j.output;
}

TEST(IraCli, InfoReportsImageChannels) {
  const fs::path dir = test::scratchDir();
  image::Image img(8, 4, 3, 0.25f);
  img.at(0, 0, 2) = 1.0f;
  ASSERT_TRUE(image::saveImage(dir / "img.exr", img));
  test::CommandResult r = test::runIra("info --json '" + (dir / "img.exr").string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "\"width\":8")) << r.output;
  EXPECT_TRUE(contains(r.output, "\"channels\":3")) << r.output;
  EXPECT_TRUE(contains(r.output, "\"max\":1.0")) << r.output;
}

TEST(IraCli, InfoOnBadFilesNamesTheFileAndLine) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(writeTextAtomic(dir / "bad.obj", "v 0 0 0\nv 1 0\n"));
  test::CommandResult r = test::runIra("info '" + (dir / "bad.obj").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "bad.obj:2")) << r.output;

  ASSERT_TRUE(writeTextAtomic(dir / "bad.png", "not a png at all"));
  r = test::runIra("info '" + (dir / "bad.png").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "bad.png")) << r.output;

  r = test::runIra("info '" + (dir / "notes.txt").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown file type")) << r.output;
}

TEST(IraCli, ConvertObjToGlbAndBack) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(writeTextAtomic(dir / "quad.obj", kQuadObj));
  test::CommandResult r = test::runIra("convert '" + (dir / "quad.obj").string() + "' '" + (dir / "quad.glb").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = test::runIra("convert '" + (dir / "quad.glb").string() + "' '" + (dir / "back.obj").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Expected<mesh::Mesh> back = mesh::readObj(dir / "back.obj");
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->vertexCount(), 5u);
  EXPECT_EQ(back->countFacesOfSize(3), 3u) << "glTF stores triangles: the quad comes back as two";
}

TEST(IraCli, ConvertImageBitDepthAndData) {
  const fs::path dir = test::scratchDir();
  image::Image img(16, 16, 3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) img.at(x, y, 0) = img.at(x, y, 1) = img.at(x, y, 2) = float(x + 16 * y) / 255.0f;
  }
  ASSERT_TRUE(image::saveImage(dir / "ramp.exr", img));
  test::CommandResult r = test::runIra("convert --data --depth 16 '" + (dir / "ramp.exr").string() + "' '" + (dir / "ramp.png").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Expected<image::Image> back = image::loadImage(dir / "ramp.png", {image::ColorSpace::kLinear});
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->at(5, 3, 0), img.at(5, 3, 0), 1.0 / 65535.0);
}

TEST(IraCli, ConvertRefusesMeshToImageAndLeavesNoOutput) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(writeTextAtomic(dir / "quad.obj", kQuadObj));
  test::CommandResult r = test::runIra("convert '" + (dir / "quad.obj").string() + "' '" + (dir / "quad.png").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "quad.png"));
}

TEST(IraCli, ConvertOfTruncatedObjLeavesNoOutput) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(writeTextAtomic(dir / "cut.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n"));
  test::CommandResult r = test::runIra("convert '" + (dir / "cut.obj").string() + "' '" + (dir / "cut.glb").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cut.obj:4")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "cut.glb"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
}

}  // namespace
}  // namespace ira
