#include "ira/mesh/mesh_difference.h"

#include <gtest/gtest.h>

namespace ira::mesh {
namespace {

Mesh square() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.materials = {"skin"};
  m.addFace({0, 1, 2, 3}, {0, 1, 2, 3}, {}, 0);
  return m;
}

TEST(MeshDifference, EqualMeshesHaveNone) { EXPECT_EQ(meshDifference(square(), square()), ""); }

TEST(MeshDifference, NamesTheFirstDifferingArray) {
  Mesh b = square();
  b.uvs[2].x() = 0.5f;
  EXPECT_EQ(meshDifference(square(), b), "uvs differ in value");
  Mesh c = square();
  c.positions[0].z() = -0.0f;  // bit-exact: -0 is not +0
  EXPECT_EQ(meshDifference(square(), c), "positions differ in value");
  Mesh d = square();
  d.positions.emplace_back(2, 2, 2);
  EXPECT_EQ(meshDifference(square(), d), "positions differ (4 vs 5 entries)");
  Mesh e = square();
  e.materialLibrary = "head.mtl";
  EXPECT_NE(meshDifference(square(), e).find("materialLibrary"), std::string::npos);
}

}  // namespace
}  // namespace ira::mesh
