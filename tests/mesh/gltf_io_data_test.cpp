#include <gtest/gtest.h>

#include <set>

#include "data_meshes.h"
#include "ira/mesh/gltf_io.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

std::size_t triangleCount(const Mesh& m) {
  std::size_t t = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) t += m.faceSize(f) - 2;
  return t;
}

void roundTrip(const Mesh& m, const std::string& stem) {
  const auto dir = ira::test::outputDir("mesh");
  for (const std::string ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(stem + ext);
    GltfWriteOptions options;
    options.writeTangents = true;
    options.meshName = stem;
    const Status written = writeGltf(dir / (stem + ext), m, options);
    ASSERT_TRUE(written.ok()) << written.error().message();
    const Expected<Mesh> back = readGltf(dir / (stem + ext));
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->vertexCount(), m.vertexCount());
    EXPECT_EQ(back->faceCount(), triangleCount(m));
    // UVs are deduplicated by value (ICT's OBJ repeats some vt values under different indices).
    std::set<std::pair<float, float>> uvValues;
    for (std::uint32_t t : m.cornerUv) uvValues.insert({m.uvs[t].x(), m.uvs[t].y()});
    EXPECT_EQ(back->uvs.size(), uvValues.size());
    EXPECT_EQ(back->materials, m.materials);
    // Positions come back exactly and in order of first use; compare as sets of values.
    std::set<std::array<float, 3>> a, b;
    for (const Vec3f& p : m.positions) a.insert({p.x(), p.y(), p.z()});
    for (const Vec3f& p : back->positions) b.insert({p.x(), p.y(), p.z()});
    EXPECT_EQ(a, b);
    // OBJ -> glTF -> OBJ keeps the vertex count.
    const auto obj = dir / (stem + "_from_gltf.obj");
    ASSERT_TRUE(writeObj(obj, *back).ok());
    const Expected<Mesh> again = readObj(obj);
    ASSERT_TRUE(again.ok()) << again.error().message();
    EXPECT_EQ(again->vertexCount(), m.vertexCount());
  }
}

TEST(GltfData, IctNeutralRoundTrips) { roundTrip(ictNeutral(), "ict_neutral"); }

TEST(GltfData, LeePerrySmithRoundTrips) { roundTrip(leePerrySmith(), "lee_perry_smith"); }

}  // namespace
}  // namespace ira::mesh
