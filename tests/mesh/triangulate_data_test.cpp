#include <gtest/gtest.h>

#include <set>

#include "data_meshes.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

TEST(TriangulateData, IctQuadsBecomeTwoTrianglesAndSeamsSplitVertices) {
  const Mesh& m = ictNeutral();
  ASSERT_EQ(m.countFacesOfSize(4), 25836u);
  ASSERT_EQ(m.countFacesOfSize(3), 548u);
  const Mesh t = triangulate(m);
  EXPECT_EQ(t.faceCount(), 2u * 25836u + 548u);
  EXPECT_TRUE(t.validate().ok());
  const IndexedTriangles r = toIndexedTriangles(m);
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t c = 0; c < m.cornerCount(); ++c) pairs.insert({m.cornerPosition[c], m.cornerUv[c]});
  EXPECT_EQ(r.vertexCount(), pairs.size()) << "one render vertex per (position, uv) pair";
  EXPECT_EQ(r.triangleCount(), t.faceCount());
  EXPECT_GT(r.vertexCount(), m.vertexCount());
  std::printf("ICT render form: %zu positions -> %zu vertices (%zu seam splits), %zu triangles\n", m.vertexCount(),
              r.vertexCount(), r.vertexCount() - m.vertexCount(), r.triangleCount());
}

}  // namespace
}  // namespace ira::mesh
