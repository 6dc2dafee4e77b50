#include "ira/mesh/gltf_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "geometry_fixtures.h"
#include "ira/core/atomic_file.h"
#include "ira/mesh/triangulate.h"
#include "test_data.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

using Triangle = std::array<std::array<float, 3>, 3>;

// Triangles as position triples, rotated so the smallest corner comes first (winding kept).
std::multiset<Triangle> triangles(const Mesh& mesh) {
  const Mesh t = triangulate(mesh);
  std::multiset<Triangle> out;
  for (std::size_t f = 0; f < t.faceCount(); ++f) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      const Vec3f& p = t.positions[t.cornerPosition[3 * f + static_cast<std::size_t>(k)]];
      tri[static_cast<std::size_t>(k)] = {p.x(), p.y(), p.z()};
    }
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.insert(tri);
  }
  return out;
}

// For each corner of a triangle mesh: (position, uv) pairs keyed by the triangle's positions.
void expectSameCornerUvs(const Mesh& a, const Mesh& b) {
  std::map<std::array<float, 5>, int> uvsA, uvsB;
  auto collect = [](const Mesh& m, std::map<std::array<float, 5>, int>& out) {
    const Mesh t = triangulate(m);
    for (std::size_t c = 0; c < t.cornerCount(); ++c) {
      const Vec3f& p = t.positions[t.cornerPosition[c]];
      const Vec2f& uv = t.uvs[t.cornerUv[c]];
      // Round uvs to 1e-6 so float noise from the v flip compares equal.
      ++out[{p.x(), p.y(), p.z(), std::round(uv.x() * 1e6f), std::round(uv.y() * 1e6f)}];
    }
  };
  collect(a, uvsA);
  collect(b, uvsB);
  EXPECT_EQ(uvsA, uvsB);
}

TEST(Gltf, RoundTripKeepsTrianglesPositionsUvsAndMaterialsInEveryContainer) {
  Mesh m = sphere(16, 8, 2.0f);
  m.materials = {"skin", "eyes"};
  m.faceMaterial.assign(m.faceCount(), 0);
  for (std::size_t f = 0; f < m.faceCount(); f += 3) m.faceMaterial[f] = 1;
  const auto dir = ira::test::scratchDir();
  for (const char* name : {"sphere.gltf", "sphere_embedded.gltf", "sphere.glb"}) {
    SCOPED_TRACE(name);
    GltfWriteOptions options;
    options.embedBuffers = std::string(name).find("embedded") != std::string::npos;
    options.writeTangents = true;
    ASSERT_TRUE(writeGltf(dir / name, m, options).ok());
    const Expected<Mesh> back = readGltf(dir / name);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_TRUE(back->validate().ok());
    EXPECT_EQ(back->vertexCount(), m.vertexCount()) << "positions welded again";
    EXPECT_EQ(back->uvs.size(), std::set<std::uint32_t>(m.cornerUv.begin(), m.cornerUv.end()).size())
        << "every used uv once";
    EXPECT_EQ(triangles(*back), triangles(m));
    expectSameCornerUvs(*back, m);
    EXPECT_EQ(back->materials, m.materials);
    // Face materials: count per material survives (2 triangles per quad).
    const Mesh tri = triangulate(m);
    for (std::uint32_t mat = 0; mat < 2; ++mat) {
      EXPECT_EQ(std::count(back->faceMaterial.begin(), back->faceMaterial.end(), mat),
                std::count(tri.faceMaterial.begin(), tri.faceMaterial.end(), mat));
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "sphere.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir / "sphere_embedded.bin"));
}

TEST(Gltf, JsonHasGeneratorMinMaxPrimitivesPerMaterialAndFlippedV) {
  const Mesh m = cube(true, true);
  const auto path = ira::test::scratchDir() / "cube.gltf";
  ASSERT_TRUE(writeGltf(path, m).ok());
  const Expected<std::string> text = readTextFile(path);
  ASSERT_TRUE(text.ok());
  const nlohmann::json json = nlohmann::json::parse(*text);
  EXPECT_EQ(json["asset"]["generator"], "Ira");
  EXPECT_EQ(json["asset"]["version"], "2.0");
  const auto& primitives = json["meshes"][0]["primitives"];
  ASSERT_EQ(primitives.size(), 2u) << "one primitive per material";
  const auto& position = json["accessors"][primitives[0]["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(position["min"], nlohmann::json::array({-1.0, -1.0, -1.0}));
  EXPECT_EQ(position["max"], nlohmann::json::array({1.0, 1.0, 1.0}));
  EXPECT_EQ(position["count"], 24) << "vertices split along the cube's seams";
  EXPECT_TRUE(primitives[0]["attributes"].contains("NORMAL")) << "normals computed when absent";
  EXPECT_FALSE(primitives[0]["attributes"].contains("TANGENT"));
  EXPECT_EQ(json["buffers"][0]["uri"], "cube.bin");
  // TEXCOORD_0 in the .bin: v flipped to glTF's top-left origin.
  const int texcoord = primitives[0]["attributes"]["TEXCOORD_0"].get<int>();
  const auto& view = json["bufferViews"][json["accessors"][texcoord]["bufferView"].get<int>()];
  const Expected<std::string> bin = readTextFile(path.parent_path() / "cube.bin");
  ASSERT_TRUE(bin.ok());
  std::set<std::pair<float, float>> written, expected;
  for (std::size_t i = 0; i < 24; ++i) {
    float uv[2];
    std::memcpy(uv, bin->data() + view["byteOffset"].get<std::size_t>() + 8 * i, 8);
    written.insert({uv[0], uv[1]});
  }
  for (const Vec2f& uv : m.uvs) expected.insert({uv.x(), 1.0f - uv.y()});
  EXPECT_EQ(written, expected);
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

TEST(Gltf, ReadsForeignFilesWithNodeTransformsAndNoIndices) {
  // One triangle without indices, instanced by a child node translated by (10, 0, 0) under a
  // parent scaled by 2; uvs in glTF convention.
  const float data[] = {0, 0, 0, 1, 0, 0, 0, 1, 0,  // positions
                        0.0f, 0.25f, 1.0f, 0.25f, 0.0f, 1.0f};
  const std::string bytes(reinterpret_cast<const char*>(data), sizeof(data));
  nlohmann::json json = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"children", {1}}, {"scale", {2.0, 2.0, 2.0}}}, {{"mesh", 0}, {"translation", {10.0, 0.0, 0.0}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}}}}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                      {"min", {0.0, 0.0, 0.0}}, {"max", {1.0, 1.0, 0.0}}},
                     {{"bufferView", 0}, {"byteOffset", 36}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", sizeof(data)}}}},
      {"buffers", {{{"byteLength", sizeof(data)}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}}};
  const auto path = ira::test::scratchDir() / "foreign.gltf";
  ASSERT_TRUE(writeTextAtomic(path, json.dump()).ok());
  const Expected<Mesh> m = readGltf(path);
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->faceCount(), 1u);
  EXPECT_EQ(m->positions[m->cornerPosition[1]], Vec3f(22, 0, 0));
  EXPECT_EQ(m->positions[m->cornerPosition[2]], Vec3f(20, 2, 0));
  EXPECT_EQ(m->uvs[m->cornerUv[0]], Vec2f(0.0f, 0.75f)) << "v flipped back to OBJ's bottom-left origin";
  EXPECT_TRUE(m->materials.empty());
}

TEST(Gltf, ErrorsNameTheFile) {
  const auto dir = ira::test::scratchDir();
  const Expected<Mesh> missing = readGltf(dir / "nope.gltf");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  EXPECT_NE(missing.error().message().find("nope.gltf"), std::string::npos);

  ASSERT_TRUE(writeTextAtomic(dir / "garbage.gltf", "{ not json").ok());
  const Expected<Mesh> garbage = readGltf(dir / "garbage.gltf");
  ASSERT_FALSE(garbage.ok());
  EXPECT_EQ(garbage.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(garbage.error().message().find("garbage.gltf"), std::string::npos);

  const Status badExtension = writeGltf(dir / "cube.fbx", cube());
  ASSERT_FALSE(badExtension.ok());
  EXPECT_EQ(badExtension.error().code(), ErrorCode::kUnsupported);
  EXPECT_FALSE(writeGltf(dir / "empty.glb", Mesh{}).ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.glb"));
}

TEST(Gltf, CoincidentButDistinctVerticesSurviveThroughVertexIds) {
  // Two triangles that touch along an edge with duplicated (coincident) positions.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.addFace({0, 1, 2});
  m.addFace({3, 5, 4});
  const auto dir = ira::test::scratchDir();
  ASSERT_TRUE(writeGltf(dir / "ids.glb", m).ok());
  EXPECT_EQ(readGltf(dir / "ids.glb")->vertexCount(), 6u);
  GltfWriteOptions noIds;
  noIds.writeVertexIds = false;
  ASSERT_TRUE(writeGltf(dir / "noids.glb", m, noIds).ok());
  EXPECT_EQ(readGltf(dir / "noids.glb")->vertexCount(), 4u) << "welded by exact position";
}

}  // namespace
}  // namespace ira::mesh
