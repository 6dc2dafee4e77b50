// Blendshape export by UV lookup: known position maps give back known positions and offsets, faces
// out of range keep the neutral, files re-read, and the artist-layout warp is exact on ramps.
#include "ira/correspond/blendshape_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "ira/core/check.h"
#include "ira/mesh/obj_io.h"
#include "ira/mesh/uv_raster.h"
#include "test_data.h"

namespace ira::correspond {
namespace {

constexpr int kMap = 128;

// A G x G grid of quads, UVs from uvOf(i, j); positions (10 u, 10 v, random z) cm.
template <class UvOf>
mesh::Mesh grid(int g, UvOf uvOf, std::uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> z(-1.0f, 1.0f);
  mesh::Mesh m;
  for (int j = 0; j < g; ++j) {
    for (int i = 0; i < g; ++i) {
      const Vec2f uv = uvOf(i, j);
      m.uvs.push_back(uv);
      m.positions.emplace_back(10.0f * uv.x(), 10.0f * uv.y(), z(rng));
    }
  }
  for (int j = 0; j + 1 < g; ++j) {
    for (int i = 0; i + 1 < g; ++i) {
      const auto a = static_cast<std::uint32_t>(j * g + i);
      const auto gg = static_cast<std::uint32_t>(g);
      const std::vector<std::uint32_t> q{a, a + 1, a + 1 + gg, a + gg};
      m.addFace(q, q);
    }
  }
  return m;
}

// Vertices at texel centres of a kMap map: x = 8 + 14 i, row y = 8 + 14 j.
mesh::Mesh centredGrid() {
  return grid(9, [](int i, int j) {
    return Vec2f((8 + 14 * i + 0.5f) / kMap, 1.0f - (8 + 14 * j + 0.5f) / kMap);
  });
}

// Vertices off the texel centres (jittered), inside [0.1, 0.9].
mesh::Mesh jitteredGrid() {
  return grid(9, [](int i, int j) {
    return Vec2f(0.1f + 0.1f * i + 0.013f * std::sin(1.7f * j + 0.3f * i),
                 0.1f + 0.1f * j + 0.011f * std::cos(2.3f * i + 0.5f * j));
  });
}

// The position map of `m` in its own UV layout (padding 2), plus a constant offset.
image::Image positionMap(const mesh::Mesh& m, const Vec3f& offset = Vec3f::Zero()) {
  const mesh::UvRaster r = mesh::rasterizeUvLayout(m, kMap, kMap);
  image::Image img(kMap, kMap, 3, 0.0f);
  for (int y = 0; y < kMap; ++y) {
    for (int x = 0; x < kMap; ++x) {
      if (r.face[r.index(x, y)] < 0) continue;
      const Vec3f p = r.interpolateVertexAttribute(m, m.positions, x, y) + offset;
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = p[c];
    }
  }
  return img;
}

TEST(BlendshapeExport, LookupAtTexelCentresGivesBackThePositions) {
  const mesh::Mesh truth = centredGrid();
  mesh::Mesh artist = truth;  // artist neutral differs from the map: the lookup must win
  for (Vec3f& p : artist.positions) p.z() += 0.5f;
  const image::Image map = positionMap(truth);
  const auto shape = exportBlendshape(artist, map, map, "same");
  ASSERT_TRUE(shape.ok()) << shape.error().message();
  ASSERT_EQ(shape->positions.size(), truth.vertexCount());
  for (std::size_t v = 0; v < truth.vertexCount(); ++v) {
    EXPECT_EQ(shape->lookedUp[v], 1);
    EXPECT_LT((shape->positions[v] - truth.positions[v]).norm(), 1e-4f) << "vertex " << v;
  }
  EXPECT_TRUE(shape->delta.empty());
  EXPECT_EQ(shape->name, "same");
}

TEST(BlendshapeExport, ConstantOffsetMapGivesThatDeltaEverywhere) {
  const mesh::Mesh m = jitteredGrid();  // vertices between texel centres: the lookup bias cancels
  const Vec3f offset(1.5f, -2.0f, 0.25f);
  const image::Image neutral = positionMap(m);
  const image::Image shapeMap = positionMap(m, offset);
  const auto shape = exportBlendshape(m, neutral, shapeMap, "offset");
  ASSERT_TRUE(shape.ok()) << shape.error().message();
  ASSERT_EQ(shape->delta.size(), m.vertexCount());
  for (std::size_t k = 0; k < shape->delta.size(); ++k) {
    EXPECT_EQ(shape->delta.vertices[k], k);
    EXPECT_LT((shape->delta.offsets[k] - offset).norm(), 1e-5f) << "vertex " << k;
  }
  // The raw lookup is piecewise-linear interpolation: close to the vertex, not exact at kinks.
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    EXPECT_LT((shape->positions[v] - (m.positions[v] + offset)).norm(), 0.1f) << "vertex " << v;
  }
}

TEST(BlendshapeExport, FacesOutOfRangeKeepTheNeutral) {
  const mesh::Mesh truth = centredGrid();
  mesh::Mesh artist = truth;
  for (Vec3f& p : artist.positions) p.z() += 0.5f;
  const Vec3f offset(0.0f, 0.0f, 1.0f);
  ExportParams params;
  params.faceBegin = 0;
  params.faceEnd = 32;  // the first 4 rows of the 8 x 8 quads: vertex rows 0..4
  const auto shape =
      exportBlendshape(artist, positionMap(truth), positionMap(truth, offset), "half", params);
  ASSERT_TRUE(shape.ok()) << shape.error().message();
  for (std::size_t v = 0; v < artist.vertexCount(); ++v) {
    const bool inRange = v / 9 <= 4;
    EXPECT_EQ(shape->lookedUp[v], inRange ? 1 : 0) << "vertex " << v;
    if (inRange) {
      EXPECT_LT((shape->positions[v] - (truth.positions[v] + offset)).norm(), 1e-4f) << "vertex " << v;
    } else {
      EXPECT_EQ(shape->positions[v], artist.positions[v]) << "vertex " << v;
    }
  }
  ASSERT_EQ(shape->delta.size(), 45u);
  for (std::size_t k = 0; k < shape->delta.size(); ++k) {
    EXPECT_LT(shape->delta.vertices[k], 45u);
    EXPECT_LT((shape->delta.offsets[k] - offset).norm(), 1e-5f);
  }
}

TEST(BlendshapeExport, SeamVertexAveragesItsUvs) {
  // One vertex with two UVs whose map values differ: the export takes their mean.
  mesh::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.uvs = {{0.25f, 0.25f}, {0.5f, 0.25f}, {0.25f, 0.5f}, {0.5f, 0.5f}, {0.75f, 0.75f}};
  m.addFace({0, 1, 2}, {0, 1, 2});
  m.addFace({1, 3, 2}, {1, 3, 4});  // vertex 2 has UV 2 here and UV 4 in the other face
  image::Image map(4, 4, 3, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) map.at(x, y, 0) = static_cast<float>(x + 10 * y);
  const auto shape = exportBlendshape(m, map, map, "seam");
  ASSERT_TRUE(shape.ok());
  // UV (0.25, 0.5) is image position (1, 2) and UV (0.75, 0.75) is (3, 1), both texel corners.
  float a[3], b[3];
  image::sample(map, 1.0f, 2.0f, a);
  image::sample(map, 3.0f, 1.0f, b);
  ASSERT_NE(a[0], b[0]);  // the two UVs see different values
  EXPECT_FLOAT_EQ(shape->positions[2].x(), 0.5f * (a[0] + b[0]));
}

TEST(BlendshapeExport, NonFiniteMapIsAnError) {
  const mesh::Mesh m = centredGrid();
  image::Image map = positionMap(m);
  map.at(8, 8, 1) = std::nanf("");
  const auto shape = exportBlendshape(m, positionMap(m), map, "bad");
  ASSERT_FALSE(shape.ok());
  EXPECT_EQ(shape.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(shape.error().message().find("vertex 0"), std::string::npos) << shape.error().message();
}

TEST(BlendshapeExport, ContractViolations) {
  const mesh::Mesh m = centredGrid();
  const image::Image map = positionMap(m);
  EXPECT_THROW((void)exportBlendshape(m, map, image::Image(64, 64, 3), "x"), ContractViolation);
  EXPECT_THROW((void)exportBlendshape(m, image::Image(kMap, kMap, 2), image::Image(kMap, kMap, 2), "x"),
               ContractViolation);
  mesh::Mesh noUv = m;
  noUv.cornerUv.clear();
  noUv.uvs.clear();
  EXPECT_THROW((void)exportBlendshape(noUv, map, map, "x"), ContractViolation);
}

TEST(BlendshapeExport, WriteBlendshapesRereads) {
  const mesh::Mesh m = jitteredGrid();
  const image::Image neutral = positionMap(m);
  std::vector<ExportedShape> shapes;
  shapes.push_back(*exportBlendshape(m, neutral, positionMap(m, {0, 0, 1}), "up"));
  shapes.push_back(*exportBlendshape(m, neutral, positionMap(m, {0.5f, 0, 0}), "side"));
  const auto dir = test::scratchDir() / "shapes";
  const Status st = writeBlendshapes(dir, m, shapes);
  ASSERT_TRUE(st.ok()) << st.error().message();
  for (const ExportedShape& s : shapes) {
    const auto read = mesh::readObj(dir / (s.name + ".obj"));
    ASSERT_TRUE(read.ok()) << read.error().message();
    // The OBJ holds the artist neutral plus the delta, like the glTF.
    std::vector<Vec3f> expected = m.positions;
    for (std::size_t k = 0; k < s.delta.vertices.size(); ++k) expected[s.delta.vertices[k]] += s.delta.offsets[k];
    EXPECT_EQ(read->positions, expected);
    EXPECT_EQ(read->faceStart, m.faceStart);
    EXPECT_EQ(read->cornerUv, m.cornerUv);
  }
  std::ifstream glb(dir / "blendshapes.glb", std::ios::binary);
  ASSERT_TRUE(glb.good());
  char header[12] = {};
  glb.read(header, 12);
  ASSERT_TRUE(glb.good());
  EXPECT_EQ(std::memcmp(header, "glTF", 4), 0);
  std::uint32_t version = 0, length = 0;
  std::memcpy(&version, header + 4, 4);
  std::memcpy(&length, header + 8, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, std::filesystem::file_size(dir / "blendshapes.glb"));
  // Both target names are in the JSON chunk.
  std::string all((std::istreambuf_iterator<char>(glb)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("\"up\""), std::string::npos);
  EXPECT_NE(all.find("\"side\""), std::string::npos);
}

TEST(BlendshapeExport, WriteBlendshapesRejectsBadShapes) {
  const mesh::Mesh m = jitteredGrid();
  const image::Image neutral = positionMap(m);
  const ExportedShape s = *exportBlendshape(m, neutral, positionMap(m, {0, 0, 1}), "up");
  const auto dir = test::scratchDir();
  EXPECT_FALSE(writeBlendshapes(dir / "a", m, {s, s}).ok());  // repeated name
  ExportedShape bad = s;
  bad.name = "../up";
  EXPECT_FALSE(writeBlendshapes(dir / "b", m, {bad}).ok());
  bad = s;
  bad.positions.pop_back();
  const Status st = writeBlendshapes(dir / "c", m, {bad});
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("'up'"), std::string::npos) << st.error().message();
  EXPECT_FALSE(std::filesystem::exists(dir / "c" / "up.obj"));
}

TEST(BlendshapeExport, WarpToArtistLayoutIsExactForALinearRamp) {
  // Artist layout: a regular grid; target layout: the same faces with smoothly moved UVs.
  const mesh::Mesh artist = grid(9, [](int i, int j) { return Vec2f(0.1f + 0.1f * i, 0.1f + 0.1f * j); });
  mesh::Mesh target = artist;
  for (Vec2f& uv : target.uvs) {
    uv += Vec2f(0.03f * std::sin(5.0f * uv.y()), 0.025f * std::cos(4.0f * uv.x())) ;
  }
  const auto ramp = [](const Vec2f& uv) { return Vec3f(3.0f * uv.x() + 1.0f, 2.0f * uv.y() - uv.x(), 5.0f); };
  image::Image map(256, 256, 3);
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const Vec3f f = ramp({(x + 0.5f) / 256, 1.0f - (y + 0.5f) / 256});
      for (int c = 0; c < 3; ++c) map.at(x, y, c) = f[c];
    }
  }
  const image::Image out = warpMapToArtistLayout(map, target, artist, kMap);
  ASSERT_EQ(out.width(), kMap);
  ASSERT_EQ(out.channels(), 3);
  // Expected: the per-vertex ramp values of the target UVs interpolated in the artist layout.
  std::vector<Vec3f> perVertex;
  for (const Vec2f& uv : target.uvs) perVertex.push_back(ramp(uv));  // uv index == vertex index
  const mesh::UvRaster r = mesh::rasterizeUvLayout(artist, kMap, kMap);
  int checked = 0;
  for (int y = 0; y < kMap; ++y) {
    for (int x = 0; x < kMap; ++x) {
      if (r.face[r.index(x, y)] < 0) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(out.at(x, y, c), 0.0f);
        continue;
      }
      const Vec3f e = r.interpolateVertexAttribute(artist, perVertex, x, y);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(x, y, c), e[c], 2e-5f) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, kMap * kMap / 2);
  // An empty face range rasterises nothing: all zero.
  const image::Image none = warpMapToArtistLayout(map, target, artist, kMap, 0, 0);
  EXPECT_EQ(*std::max_element(none.values().begin(), none.values().end()), 0.0f);
  mesh::Mesh other = artist;
  other.addFace({0, 1, 2}, {0, 1, 2});
  EXPECT_THROW((void)warpMapToArtistLayout(map, other, artist, kMap), ContractViolation);
}

}  // namespace
}  // namespace ira::correspond
