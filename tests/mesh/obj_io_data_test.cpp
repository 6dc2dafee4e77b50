// ira/mesh/obj_io.h on real OBJ files from ../shared/data (ICT-FaceKit, Lee Perry-Smith head):
// known element counts, exact write/re-read round trips, and atomic writes of large meshes.
// These tests fail (never skip) when the shared data is missing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ira/mesh/obj_io.h"
#include "identical_meshes.h"
#include "test_data.h"

namespace ira::mesh {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;


std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Mesh readOrFail(const fs::path& path) {
  Expected<Mesh> mesh = readObj(path);
  EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message());
  return mesh.ok() ? std::move(*mesh) : Mesh{};
}

// Writes mesh to test-output/mesh/<name>, reads it back and expects it identical; the written
// text must also equal writeObjToString.
void expectRoundTrip(const Mesh& mesh, const std::string& name) {
  const fs::path path = test::outputDir("mesh") / name;
  ASSERT_TRUE(writeObj(path, mesh).ok());
  const Mesh back = readOrFail(path);
  EXPECT_TRUE(identical(back, mesh)) << path;
  Expected<std::string> text = writeObjToString(mesh);
  ASSERT_TRUE(text.ok());
  EXPECT_TRUE(readFile(path) == *text) << "file and string writers differ";
}

TEST(ObjData, IctFaceKitNeutralMesh) {
  const Mesh mesh = readOrFail(test::dataPath("ict-facekit/FaceXModel/generic_neutral_mesh.obj"));
  EXPECT_EQ(mesh.vertexCount(), 26719u);
  EXPECT_EQ(mesh.uvs.size(), 28911u);
  EXPECT_EQ(mesh.normals.size(), 0u);
  EXPECT_EQ(mesh.faceCount(), 26384u);
  EXPECT_EQ(mesh.countFacesOfSize(4), 25836u);
  EXPECT_EQ(mesh.countFacesOfSize(3), 548u);
  EXPECT_EQ(mesh.cornerCount(), 25836u * 4 + 548u * 3);
  EXPECT_TRUE(mesh.hasUvs());
  EXPECT_FALSE(mesh.hasNormals());
  EXPECT_EQ(mesh.materials.size(), 12u);
  ASSERT_FALSE(mesh.materials.empty());
  EXPECT_EQ(mesh.materials.front(), "M_Face");
  EXPECT_EQ(mesh.materialLibrary, "ICTFaceModelMaterial.mtl");
  ASSERT_EQ(mesh.faceMaterial.size(), mesh.faceCount());
  for (std::uint32_t m : mesh.faceMaterial) ASSERT_NE(m, kNoIndex);  // usemtl precedes every face
  for (std::uint32_t uv : mesh.cornerUv) ASSERT_NE(uv, kNoIndex);
  // Centimetres: a head is a few tens of centimetres across.
  const Vec3f size = mesh.bounds().sizes();
  EXPECT_GT(size.maxCoeff(), 10.0f);
  EXPECT_LT(size.maxCoeff(), 100.0f);
  expectRoundTrip(mesh, "ict_neutral_roundtrip.obj");
}

TEST(ObjData, IctFaceKitShapesShareTheNeutralTopology) {
  const fs::path dir = test::dataPath("ict-facekit/FaceXModel");
  const Mesh neutral = readOrFail(dir / "generic_neutral_mesh.obj");
  int shapes = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".obj") continue;
    const Mesh shape = readOrFail(entry.path());
    EXPECT_EQ(shape.vertexCount(), neutral.vertexCount()) << entry.path();
    EXPECT_EQ(shape.faceStart, neutral.faceStart) << entry.path();
    EXPECT_EQ(shape.cornerPosition, neutral.cornerPosition) << entry.path();
    EXPECT_EQ(shape.cornerUv, neutral.cornerUv) << entry.path();
    ++shapes;
  }
  EXPECT_GE(shapes, 60);
}

TEST(ObjData, LeePerrySmithAway3dHead) {
  const Mesh mesh = readOrFail(test::dataPath("lee-perry-smith-head/away3d/head.obj"));
  EXPECT_EQ(mesh.vertexCount(), 8844u);
  EXPECT_EQ(mesh.uvs.size(), 8937u);
  EXPECT_EQ(mesh.normals.size(), 8844u);
  EXPECT_EQ(mesh.faceCount(), 17684u);
  EXPECT_EQ(mesh.countFacesOfSize(3), 17684u);
  EXPECT_TRUE(mesh.hasUvs());
  EXPECT_TRUE(mesh.hasNormals());
  EXPECT_TRUE(mesh.materials.empty());
  expectRoundTrip(mesh, "lps_away3d_roundtrip.obj");
}

TEST(ObjData, LeePerrySmithMcGuireHeadWithCrlf) {
  const Mesh mesh = readOrFail(test::dataPath("lee-perry-smith-head/mcguire_obj/head.obj"));
  EXPECT_EQ(mesh.vertexCount(), 8844u);
  EXPECT_EQ(mesh.uvs.size(), 35368u);
  EXPECT_EQ(mesh.faceCount(), 8842u);
  EXPECT_EQ(mesh.countFacesOfSize(4), 8842u);
  EXPECT_EQ(mesh.materials, std::vector<std::string>{"defaultMat"});
  EXPECT_EQ(mesh.materialLibrary, "head.mtl");
  // Every corner has its own UV (35,368 = 4 x 8,842): the seams are fully split in UV space.
  std::vector<std::uint32_t> sorted = mesh.cornerUv;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  expectRoundTrip(mesh, "lps_mcguire_roundtrip.obj");
}

TEST(ObjData, FailingWriteOfALargeMeshKeepsTheOldFile) {
  Mesh mesh = readOrFail(test::dataPath("ict-facekit/FaceXModel/generic_neutral_mesh.obj"));
  ASSERT_GT(mesh.faceCount(), 0u);
  const fs::path dir = test::scratchDir();
  const fs::path path = dir / "neutral.obj";
  ASSERT_TRUE(writeObj(path, mesh).ok());
  const std::string before = readFile(path);
  // The last face loses the UV of one corner: OBJ cannot store that, and the writer finds it only
  // after megabytes of output.
  mesh.cornerUv[mesh.faceStart[mesh.faceCount() - 1]] = kNoIndex;
  Status status = writeObj(path, mesh);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error().message(), HasSubstr("neutral.obj"));
  EXPECT_THAT(status.error().message(), HasSubstr("face " + std::to_string(mesh.faceCount() - 1)));
  EXPECT_TRUE(readFile(path) == before);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "neutral.obj") << "left behind: " << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 1);
  // A fresh path: nothing at all is left.
  ASSERT_FALSE(writeObj(dir / "fresh.obj", mesh).ok());
  EXPECT_FALSE(fs::exists(dir / "fresh.obj"));
}

}  // namespace
}  // namespace ira::mesh
