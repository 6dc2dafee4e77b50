// Tests of ira/mesh/obj_io.h: reading every statement form, exact write/read round trips,
// bit-exact floats, atomic writes, and an error naming the file and the line for each kind of
// bad input (inline texts and the committed corpus in tests/mesh/corpus/, which is also the
// fuzzer's seed corpus: valid_*.obj must read, bad_*.obj must fail).

#include "ira/mesh/obj_io.h"
#include "identical_meshes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "test_data.h"

namespace ira::mesh {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;


Mesh parse(std::string_view text) {
  Expected<Mesh> mesh = readObjFromMemory(text, "mem.obj");
  EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message());
  return mesh.ok() ? std::move(*mesh) : Mesh{};
}

Mesh roundTrip(const Mesh& mesh, const ObjWriteOptions& options = {}) {
  Expected<std::string> text = writeObjToString(mesh, options);
  EXPECT_TRUE(text.ok()) << (text.ok() ? "" : text.error().message());
  return text.ok() ? parse(*text) : Mesh{};
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool hasTemporaryFiles(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp") != std::string::npos) return true;
  }
  return false;
}

const std::vector<std::uint32_t> kNo3{kNoIndex, kNoIndex, kNoIndex};

TEST(ObjRead, AllCornerFormatsAndPolygonSizes) {
  const Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\nvn 0 0 -1\n"
      "f 1 2 3\n"                        // v
      "f 1/1 2/2 3/3 4/4\n"              // v/vt quad
      "f 1//1 2//1 3//2\n"               // v//vn
      "f 1/1/1 2/2/1 3/3/1 5/4/2 4/4/2\n");  // v/vt/vn pentagon
  ASSERT_EQ(mesh.vertexCount(), 5u);
  ASSERT_EQ(mesh.uvs.size(), 4u);
  ASSERT_EQ(mesh.normals.size(), 2u);
  ASSERT_EQ(mesh.faceCount(), 4u);
  EXPECT_EQ(mesh.faceStart, (std::vector<std::uint32_t>{0, 3, 7, 10, 15}));
  EXPECT_EQ(mesh.cornerPosition,
            (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 2, 3, 0, 1, 2, 0, 1, 2, 4, 3}));
  const std::uint32_t x = kNoIndex;
  EXPECT_EQ(mesh.cornerUv, (std::vector<std::uint32_t>{x, x, x, 0, 1, 2, 3, x, x, x, 0, 1, 2, 3, 3}));
  EXPECT_EQ(mesh.cornerNormal, (std::vector<std::uint32_t>{x, x, x, x, x, x, x, 0, 0, 1, 0, 0, 0, 1, 1}));
  EXPECT_TRUE(mesh.faceMaterial.empty());
  EXPECT_EQ(mesh.positions[4], Vec3f(0.5f, 1.5f, 0.0f));
  EXPECT_EQ(mesh.uvs[2], Vec2f(1.0f, 1.0f));
  EXPECT_EQ(mesh.normals[1], Vec3f(0.0f, 0.0f, -1.0f));
  EXPECT_TRUE(mesh.validate().ok());
  EXPECT_TRUE(identical(roundTrip(mesh), mesh));
}

TEST(ObjRead, AttributesStayEmptyWhenNoFaceUsesThem) {
  const Mesh mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2 3\n");
  EXPECT_EQ(mesh.uvs.size(), 1u);
  EXPECT_FALSE(mesh.hasUvs());
  EXPECT_FALSE(mesh.hasNormals());
  EXPECT_TRUE(identical(roundTrip(mesh), mesh));
}

TEST(ObjRead, NegativeIndicesAreRelativeToWhatIsDefinedSoFar) {
  const Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf -3/-3 -2/-2 -1/-1\n"
      "v 0 1 0\nvt 0 1\nf -4/-4 -2/-2 -1/-1\n");
  EXPECT_EQ(mesh.cornerPosition, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(mesh.cornerUv, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  // Written back with absolute indices, read back the same.
  Expected<std::string> text = writeObjToString(mesh);
  ASSERT_TRUE(text.ok());
  EXPECT_THAT(*text, HasSubstr("f 1/1 3/3 4/4\n"));
  EXPECT_TRUE(identical(parse(*text), mesh));
}

TEST(ObjRead, UvSeamsKeepTheirOwnIndices) {
  // Two quads sharing the edge 2-3 in position but not in UV (a seam).
  const Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 0.6 0\nvt 1 0\nvt 1 1\nvt 0.6 1\n"
      "f 1/1 2/2 3/3 4/4\nf 2/5 5/6 6/7 3/8\n");
  EXPECT_EQ(mesh.cornerPosition[1], mesh.cornerPosition[4]);
  EXPECT_NE(mesh.cornerUv[1], mesh.cornerUv[4]);
  const Mesh back = roundTrip(mesh);
  EXPECT_TRUE(identical(back, mesh));
  EXPECT_EQ(back.cornerUv, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(ObjRead, MaterialsInFirstUseOrderAndLibraries) {
  const Mesh mesh = parse(
      "mtllib a.mtl\nmtllib b.mtl\nmtllib a.mtl\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f 1 2 3\n"
      "usemtl unused\n"      // superseded before any face uses it
      "usemtl skin  front\n"  // inner blanks kept
      "f 1 2 3\nf 1 2 3\n"
      "usemtl eye # a comment\n"
      "f 1 2 3\n"
      "usemtl skin  front\n"
      "f 1 2 3\n"
      "usemtl\n"             // bare: no material
      "f 1 2 3\n");
  EXPECT_EQ(mesh.materialLibrary, "a.mtl b.mtl a.mtl");
  EXPECT_EQ(mesh.materials, (std::vector<std::string>{"skin  front", "eye"}));
  EXPECT_EQ(mesh.faceMaterial, (std::vector<std::uint32_t>{kNoIndex, 0, 0, 1, 0, kNoIndex}));
  EXPECT_TRUE(identical(roundTrip(mesh), mesh));
}

TEST(ObjRead, CrlfCommentsContinuationsAndIgnoredStatements) {
  const Mesh mesh = parse(
      "# header comment\r\n"
      "o head\r\ng skin group\r\ns 1\r\ns off\r\n"
      "   v 1 2 3   # trailing comment\r\n"
      "v 4 \\\r\n 5 6\r\n"          // continuation with CRLF
      "v\t7\t8\t9\\\n"               // continuation right after a number
      "\r\n"
      "vp 0.5 0.5\r\n"
      "l 1 2\r\np 1\r\n"
      "# a comment ending in a backslash does not continue \\\r\n"
      "f 1 2 \\\n 3\r\n"
      "cstype bezier\r\ndeg 3\r\nend\r\n"
      "v 0 0 1");                     // no newline at the end
  ASSERT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.positions[0], Vec3f(1, 2, 3));
  EXPECT_EQ(mesh.positions[1], Vec3f(4, 5, 6));
  EXPECT_EQ(mesh.positions[2], Vec3f(7, 8, 9));
  EXPECT_EQ(mesh.positions[3], Vec3f(0, 0, 1));
  EXPECT_EQ(mesh.faceCount(), 1u);
  EXPECT_EQ(mesh.cornerPosition, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(ObjRead, OptionalComponentsAreToleratedAndIgnored) {
  const Mesh mesh = parse(
      "v 1 2 3 1.0\n"              // w
      "v 4 5 6 0.1 0.2 0.3\n"      // vertex colour
      "v 7 8 9 0.1 0.2 0.3 1\n"    // colour with alpha
      "v +1.5 -.25 1e-50\n"        // leading '+', float underflow flushed to zero
      "vt 0.25\n"                  // v defaults to 0
      "vt 0.5 0.75 0.0\n"          // w ignored
      "fo 1 2 3\n");
  ASSERT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.positions[1], Vec3f(4, 5, 6));
  EXPECT_EQ(mesh.positions[3], Vec3f(1.5f, -0.25f, 0.0f));
  EXPECT_EQ(mesh.uvs[0], Vec2f(0.25f, 0.0f));
  EXPECT_EQ(mesh.uvs[1], Vec2f(0.5f, 0.75f));
  EXPECT_EQ(mesh.faceCount(), 1u);
}

TEST(ObjRead, NulPaddingAtTheEndIsDropped) {
  // ZBrush 3.5 ends its OBJ files with a NUL byte; a NUL anywhere else is an error (see below).
  const std::string text("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n\r\n\0\0\x1a", 41);
  ASSERT_EQ(text.back(), '\x1a');
  const Mesh mesh = parse(text);
  EXPECT_EQ(mesh.faceCount(), 1u);
}

TEST(ObjRead, PointCloudWithoutFacesIsAMesh) {
  const Mesh mesh = parse("v 1 2 3\nv 4 5 6\n");
  EXPECT_EQ(mesh.vertexCount(), 2u);
  EXPECT_EQ(mesh.faceCount(), 0u);
  EXPECT_TRUE(identical(roundTrip(mesh), mesh));
}

TEST(ObjRoundTrip, FloatsAreBitExact) {
  std::mt19937 rng(12345);
  Mesh mesh;
  const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.1f, 1.0f / 3.0f,
                           std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(),
                           std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min(),
                           -std::numeric_limits<float>::denorm_min(), 16777217.0f, 1e-30f, 123456.789f};
  for (float s : special) mesh.positions.emplace_back(s, -s, s * 0.5f);
  while (mesh.positions.size() < 3000) {
    Vec3f p;
    for (int i = 0; i < 3; ++i) {
      float value = 0.0f;
      do {
        value = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
      } while (!std::isfinite(value));
      p[i] = value;
    }
    mesh.positions.push_back(p);
    mesh.uvs.emplace_back(std::bit_cast<float>(static_cast<std::uint32_t>(rng()) & 0x3FFFFFFFu),
                          std::uniform_real_distribution<float>(0.0f, 1.0f)(rng));
    mesh.normals.push_back(Vec3f::Random().normalized());
  }
  for (std::uint32_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
    const std::uint32_t t = i % static_cast<std::uint32_t>(mesh.uvs.size() - 2);
    mesh.addFace({i, i + 1, i + 2}, {t, t + 1, t + 2}, {t + 2, t + 1, t});
  }
  ASSERT_TRUE(mesh.validate().ok());
  const fs::path path = test::scratchDir() / "floats.obj";
  ASSERT_TRUE(writeObj(path, mesh).ok());
  Expected<Mesh> back = readObj(path);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_TRUE(identical(*back, mesh));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(back->positions[1].x()), 0x80000000u);  // -0 stays -0
}

TEST(ObjRoundTrip, MeshBuiltWithAddFace) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) mesh.positions.emplace_back(float(i), float(i * i), -float(i) / 7.0f);
  for (int i = 0; i < 6; ++i) mesh.uvs.emplace_back(float(i) / 6.0f, 1.0f - float(i) / 6.0f);
  mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
  mesh.materials = {"skin", "lips"};
  mesh.materialLibrary = "face.mtl";
  mesh.addFace({0, 1, 2, 3}, {}, {}, 0);                    // no uvs, no normals
  mesh.addFace({4, 5, 6}, {0, 1, 2}, {}, 0);                // uvs
  mesh.addFace({1, 2, 7, 6, 5, 4}, {0, 1, 2, 3, 4, 5}, {0, 0, 0, 0, 0, 0}, 1);  // hexagon
  mesh.addFace({0, 3, 7}, {}, {0, 0, 0}, 0);                // normals only
  ASSERT_TRUE(mesh.validate().ok());
  const fs::path path = test::scratchDir() / "mesh.obj";
  ASSERT_TRUE(writeObj(path, mesh, {.header = "made by a test\nsecond line"}).ok());
  const std::string text = readFile(path);
  EXPECT_EQ(text.rfind("# made by a test\n# second line\nmtllib face.mtl\n", 0), 0u) << text;
  EXPECT_THAT(text, HasSubstr("vn 0 0 1\nusemtl skin\nf 1 2 3 4\nf 5/1 6/2 7/3\nusemtl lips\n"
                              "f 2/1/1 3/2/1 8/3/1 7/4/1 6/5/1 5/6/1\nusemtl skin\nf 1//1 4//1 8//1\n"));
  Expected<Mesh> back = readObj(path);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_TRUE(identical(*back, mesh));
  EXPECT_FALSE(hasTemporaryFiles(path.parent_path()));
}

TEST(ObjWrite, OptionsLeaveOutNormalsUvsAndMaterials) {
  const Mesh mesh = parse(
      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "usemtl a\nf 1/1/1 2/2/1 3/3/1\n");
  const Mesh noNormals = roundTrip(mesh, {.writeNormals = false});
  EXPECT_TRUE(noNormals.normals.empty());
  EXPECT_FALSE(noNormals.hasNormals());
  EXPECT_EQ(noNormals.cornerUv, mesh.cornerUv);
  const Mesh noUvs = roundTrip(mesh, {.writeUvs = false});
  EXPECT_TRUE(noUvs.uvs.empty());
  EXPECT_EQ(noUvs.cornerNormal, mesh.cornerNormal);
  const Mesh noMaterials = roundTrip(mesh, {.writeMaterials = false});
  EXPECT_TRUE(noMaterials.materials.empty());
  EXPECT_TRUE(noMaterials.faceMaterial.empty());
  EXPECT_TRUE(noMaterials.materialLibrary.empty());
  Expected<std::string> bare =
      writeObjToString(mesh, {.writeNormals = false, .writeUvs = false, .writeMaterials = false});
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(*bare, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST(ObjWrite, FailureLeavesNoFileAndKeepsAnExistingOne) {
  Mesh mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 2 3\n");
  ASSERT_TRUE(mesh.hasUvs());
  mesh.cornerUv[4] = 0;  // the second face now has a UV on one corner only: not expressible
  const fs::path dir = test::scratchDir();
  const fs::path path = dir / "out.obj";
  Status status = writeObj(path, mesh);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error().message(), HasSubstr(path.string()));
  EXPECT_THAT(status.error().message(), HasSubstr("face 1"));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(hasTemporaryFiles(dir));

  {
    std::ofstream(path) << "old content\n";
  }
  ASSERT_FALSE(writeObj(path, mesh).ok());
  EXPECT_EQ(readFile(path), "old content\n");
  EXPECT_FALSE(hasTemporaryFiles(dir));
}

TEST(ObjWrite, RejectsMeshesItCannotWrite) {
  const Mesh good = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
  for (const std::string bad : {"", "two\nlines", "hash#name", " lead", "trail ", "back\\"}) {
    Mesh mesh = good;
    mesh.materials[0] = bad;
    Expected<std::string> text = writeObjToString(mesh);
    ASSERT_FALSE(text.ok()) << "'" << bad << "'";
    EXPECT_THAT(text.error().message(), HasSubstr("materials[0]"));
  }
  Mesh library = good;
  library.materialLibrary = "x\ny.mtl";
  EXPECT_FALSE(writeObjToString(library).ok());
  EXPECT_TRUE(writeObjToString(library, {.writeMaterials = false}).ok());
  Mesh invalid = good;
  invalid.cornerPosition[2] = 7;  // out of range: Mesh::validate() fails
  Status status = writeObj(test::scratchDir() / "invalid.obj", invalid);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error().message(), HasSubstr("invalid.obj"));
  EXPECT_THAT(status.error().message(), HasSubstr("out of range"));
}

struct BadText {
  const char* text;
  long line;
  const char* expected;  // substring of the message
};

class ObjReadError : public ::testing::TestWithParam<BadText> {};

TEST_P(ObjReadError, NamesFileLineAndWhatWasExpected) {
  const BadText& bad = GetParam();
  Expected<Mesh> mesh = readObjFromMemory(bad.text, "dir/bad.obj");
  ASSERT_FALSE(mesh.ok()) << bad.text;
  EXPECT_EQ(mesh.error().file(), "dir/bad.obj");
  EXPECT_EQ(mesh.error().line(), bad.line) << mesh.error().message();
  const std::string prefix = bad.line > 0 ? "dir/bad.obj:" + std::to_string(bad.line) + ": " : "dir/bad.obj: ";
  EXPECT_EQ(mesh.error().message().rfind(prefix, 0), 0u) << mesh.error().message();
  EXPECT_THAT(mesh.error().message(), HasSubstr(bad.expected));
}

constexpr const char* kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

INSTANTIATE_TEST_SUITE_P(
    Texts, ObjReadError,
    ::testing::Values(
        BadText{"", 0, "empty OBJ"},
        BadText{"# only a comment\n\n", 0, "empty OBJ"},
        BadText{"vt 0 0\n", 0, "empty OBJ"},
        BadText{"v 1 2 3\nv 1 2\n", 2, "expected 3 numbers after 'v', got 2"},
        BadText{"v 1 2 3\nv 1 2", 2, "expected 3 numbers after 'v', got 2"},  // truncated last line
        BadText{"v 1 2 3 4 5\n", 1, "got 5"},
        BadText{"v 1 2 3 4 5 6 7 8\n", 1, "got 8"},
        BadText{"v 1 2 x\n", 1, "expected a number after 'v', got 'x'"},
        BadText{"v 1 2 3.0e\n", 1, "got '3.0e'"},
        BadText{"v 1,2,3\n", 1, "got '1,2,3'"},
        BadText{"v 1 nan 3\n", 1, "'nan' after 'v' is not a finite number"},
        BadText{"v 1 2 -inf\n", 1, "not a finite number"},
        BadText{"v 1 2 1e39\n", 1, "out of range for a 32-bit float"},
        BadText{"vt\n", 1, "expected 2 numbers after 'vt'"},
        BadText{"vt 1 2 3 4\n", 1, "got 4"},
        BadText{"vn 0 1\n", 1, "expected 3 numbers after 'vn', got 2"},
        BadText{"vn 0 inf 1\n", 1, "not a finite number"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, "a face needs at least 3 corners, got 2"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2", 4, "at least 3 corners"},  // truncated
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf\n", 4, "got 0"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "index 0"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "position index 4 out of range: 3 positions"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", 4, "position index -4 out of range"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", 4, "out of range"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967296\n", 4, "out of range"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", 4, "uv index 1 out of range: 0 uvs"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", 5,
                "normal index 2 out of range"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3/1\n", 5,
                "face mixes corner formats: 'v' after 'v/vt'"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2//1 3/1/1\n", 6,
                "face mixes corner formats"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n", 4, "invalid face corner '1/'"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1.5 2 3\n", 4, "invalid face corner '1.5'"},
        BadText{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n", 4, "invalid face corner 'a'"},
        BadText{"v 0 0 0\n\nhello world\n", 3, "unknown statement 'hello'"},
        BadText{"v 0 0 0\nv 0 0 0\n\xff\xfe garbage\n", 3, "unknown statement '\\xff\\xfe"},
        BadText{"call other.obj\n", 1, "'call'"},
        BadText{"v 0 0 0\nusemtl skin\\ # comment\n", 2, "cannot end with '\\'"},
        BadText{"v 0 0 0\nv 1 \\\n 2 3\nv 1 2\n", 4, "got 2"},  // lines counted across continuations
        BadText{"v 1 2 \\\n\n", 1, "got 2"}));  // error at the line where the statement starts

TEST(ObjReadError, ControlBytesAreRejectedWithTheirLine) {
  const std::string text = std::string("v 0 0 0\nv 1 0 0\nv 0 ") + '\0' + " 1\n";
  Expected<Mesh> mesh = readObjFromMemory(text, "nul.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().line(), 3);
  EXPECT_THAT(mesh.error().message(), HasSubstr("nul.obj:3: unexpected control byte 0x00"));
}

TEST(ObjReadError, MissingFileAndFolder) {
  const fs::path dir = test::scratchDir();
  Expected<Mesh> missing = readObj(dir / "none.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  EXPECT_THAT(missing.error().message(), HasSubstr("none.obj"));
  Expected<Mesh> folder = readObj(dir);
  ASSERT_FALSE(folder.ok());
  EXPECT_THAT(folder.error().message(), HasSubstr("folder"));
  {
    std::ofstream(dir / "empty.obj");
  }
  Expected<Mesh> empty = readObj(dir / "empty.obj");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().file(), (dir / "empty.obj").string());
  EXPECT_THAT(empty.error().message(), HasSubstr("empty OBJ"));
}

// The committed corpus, also the fuzzer's seeds. Each bad_*.obj is listed with the line of its
// error (0: none applies) and a part of the message.
struct CorpusCase {
  const char* file;
  long line;
  const char* expected;
};

const CorpusCase kCorpus[] = {
    {"bad_binary_garbage.obj", -1, "unexpected control byte"},  // -1: any line > 0
    {"bad_call.obj", 3, "not supported"},
    {"bad_comments_only.obj", 0, "empty OBJ"},
    {"bad_corner_syntax.obj", 5, "invalid face corner"},
    {"bad_empty.obj", 0, "empty OBJ"},
    {"bad_face_two_corners.obj", 6, "at least 3 corners, got 2"},
    {"bad_garbled.obj", 4, "expected a number after 'v', got 'O.5'"},
    {"bad_huge_index.obj", 5, "position index '123456789012345678901234567890' out of range"},
    {"bad_index_out_of_range.obj", 7, "position index 5 out of range: 4 positions"},
    {"bad_index_zero.obj", 6, "index 0"},
    {"bad_inf_coordinate.obj", 3, "not a finite number"},
    {"bad_mixed_corners.obj", 8, "face mixes corner formats"},
    {"bad_nan_coordinate.obj", 4, "'nan' after 'v' is not a finite number"},
    {"bad_negative_index.obj", 5, "position index -4 out of range"},
    {"bad_normal_count.obj", 2, "expected 3 numbers after 'vn', got 2"},
    {"bad_nul_byte.obj", 3, "unexpected control byte 0x00"},
    {"bad_number_out_of_range.obj", 2, "out of range for a 32-bit float"},
    {"bad_truncated.obj", 9, "expected 3 numbers after 'v', got 2"},
    {"bad_truncated_face.obj", 7, "at least 3 corners, got 2"},
    {"bad_unknown_statement.obj", 4, "unknown statement"},
    {"bad_uv_index_without_uvs.obj", 5, "uv index 1 out of range: 0 uvs"},
};

// tests/mesh/corpus in the source tree (__FILE__ is relative under ccache's CCACHE_BASEDIR).
fs::path corpusDir() { return test::sourceDir() / "tests" / "mesh" / "corpus"; }

TEST(ObjCorpus, EveryBadFileFailsNamingFileAndLine) {
  for (const CorpusCase& c : kCorpus) {
    const fs::path path = corpusDir() / c.file;
    ASSERT_TRUE(fs::exists(path)) << path;
    Expected<Mesh> mesh = readObj(path);
    ASSERT_FALSE(mesh.ok()) << c.file;
    const std::string message = mesh.error().message();
    EXPECT_THAT(message, HasSubstr(path.string())) << c.file;
    if (c.line > 0) {
      EXPECT_EQ(mesh.error().line(), c.line) << message;
      EXPECT_THAT(message, HasSubstr(path.string() + ":" + std::to_string(c.line) + ": "));
    } else if (c.line < 0) {
      EXPECT_GT(mesh.error().line(), 0) << message;
    } else {
      EXPECT_EQ(mesh.error().line(), 0) << message;
    }
    EXPECT_THAT(message, HasSubstr(c.expected)) << c.file;
  }
}

TEST(ObjCorpus, EveryFileIsCovered) {
  std::set<std::string> listed;
  for (const CorpusCase& c : kCorpus) listed.insert(c.file);
  int valid = 0;
  for (const auto& entry : fs::directory_iterator(corpusDir())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("valid_", 0) == 0) {
      ++valid;
      Expected<Mesh> mesh = readObj(entry.path());
      ASSERT_TRUE(mesh.ok()) << mesh.error().message();
      EXPECT_GT(mesh->faceCount(), 0u) << name;
      EXPECT_TRUE(identical(roundTrip(*mesh), *mesh)) << name;
    } else {
      EXPECT_TRUE(listed.count(name) == 1) << name << " is in the corpus but not checked here";
    }
  }
  EXPECT_GE(valid, 2);
}

}  // namespace
}  // namespace ira::mesh
