#include <gtest/gtest.h>

#include "data_meshes.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/tangents.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

void expectValidFrames(const Mesh& input, const char* name) {
  Mesh m = input;
  assignVertexNormals(m);
  const std::vector<Vec4f> t = cornerTangents(m);
  ASSERT_EQ(t.size(), m.cornerCount());
  float worstUnit = 0.0f, worstDot = 0.0f;
  std::size_t positive = 0;
  for (std::size_t c = 0; c < t.size(); ++c) {
    const Vec3f n = m.normals[m.cornerNormal[c]];
    worstUnit = std::max(worstUnit, std::abs(t[c].head<3>().norm() - 1.0f));
    worstDot = std::max(worstDot, std::abs(t[c].head<3>().dot(n)));
    ASSERT_TRUE(t[c].w() == 1.0f || t[c].w() == -1.0f);
    positive += t[c].w() > 0.0f ? 1 : 0;
  }
  std::printf("%s: %zu corners, max | |t| - 1 | = %.2g, max |t.n| = %.2g, w = +1 on %.1f%%\n", name, t.size(),
              worstUnit, worstDot, 100.0 * static_cast<double>(positive) / static_cast<double>(t.size()));
  EXPECT_LT(worstUnit, 1e-5f);
  EXPECT_LT(worstDot, 1e-5f);
}

TEST(CornerTangentsData, IctFramesAreUnitAndOrthogonal) { expectValidFrames(ictNeutral(), "ICT"); }

TEST(CornerTangentsData, LeePerrySmithFramesAreUnitAndOrthogonal) {
  expectValidFrames(leePerrySmith(), "Lee Perry-Smith");
}

TEST(CornerTangentsData, IctFaceTangentsRunAcrossTheFace) {
  // ICT's face chart maps +u to the subject's left (+x) and +v up (+y) near the front of the
  // face, so tangents there point along +x and bitangents along +y with w = +1.
  Mesh m = ictNeutral();
  assignVertexNormals(m);
  const std::vector<Vec4f> t = cornerTangents(m);
  const std::uint32_t face = materialIndex(m, "M_Face");
  std::size_t total = 0, along = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.faceMaterial[f] != face) continue;
    for (std::uint32_t c = m.faceStart[f]; c < m.faceStart[f + 1]; ++c) {
      const Vec3f& p = m.positions[m.cornerPosition[c]];
      if (!(p.y() > 5.0f && p.y() < 10.0f && std::abs(p.x()) < 4.0f && p.z() > 8.0f)) continue;  // forehead
      const Vec3f n = m.normals[m.cornerNormal[c]];
      const Vec3f b = n.cross(t[c].head<3>()) * t[c].w();
      ++total;
      along += (t[c].x() > 0.7f && b.y() > 0.7f) ? 1 : 0;
    }
  }
  ASSERT_GT(total, 50u);
  EXPECT_GT(static_cast<double>(along), 0.95 * static_cast<double>(total)) << along << " of " << total;
}

}  // namespace
}  // namespace ira::mesh
