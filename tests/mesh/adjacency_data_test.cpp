#include <gtest/gtest.h>

#include <algorithm>

#include "data_meshes.h"
#include "ira/mesh/adjacency.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

TEST(AdjacencyData, IctBoundariesAreTheNeckThroatAndEyeParts) {
  const Mesh& m = ictNeutral();
  const Adjacency a = computeAdjacency(m);
  EXPECT_EQ(a.nonManifoldEdgeCount, 0u);
  // ICT's face is welded to its mouth bag and eye sockets, so the skin's only opening is the neck;
  // the mouth bag ends at the throat; the eye blend, occlusion, lacrimal and eyelash strips are
  // open sheets around each eye; eyeballs and teeth are closed.
  EXPECT_EQ(a.boundaryLoops.size(), 23u);
  EXPECT_EQ(a.boundaryEdges.size(), 1040u);
  std::size_t loopVertices = 0;
  for (const auto& loop : a.boundaryLoops) {
    loopVertices += loop.size();
    EXPECT_NE(a.findEdge(loop.back(), loop.front()), kNoIndex) << "every loop closes";
  }
  EXPECT_EQ(loopVertices, a.boundaryEdges.size()) << "loops are simple";
  // The neck: the lowest loop, on the back-head material.
  auto lowest = [&](const std::vector<std::uint32_t>& loop) {
    float y = 1e9f;
    for (std::uint32_t v : loop) y = std::min(y, m.positions[v].y());
    return y;
  };
  const auto neck = std::min_element(a.boundaryLoops.begin(), a.boundaryLoops.end(),
                                     [&](const auto& x, const auto& y) { return lowest(x) < lowest(y); });
  EXPECT_EQ(neck->size(), 54u);
  EXPECT_LT(lowest(*neck), -15.0f);
  EXPECT_EQ(m.faceMaterial[a.facesOf((*neck)[0])[0]], materialIndex(m, "M_BackHead"));
  // Materials whose faces have no boundary edge are closed.
  std::vector<bool> open(m.materials.size(), false);
  for (std::uint32_t e : a.boundaryEdges) open[m.faceMaterial[a.edges[e].face0]] = true;
  for (const char* closed : {"M_Face", "M_ScleraLeft", "M_ScleraRight", "M_IrisLeft", "M_IrisRight", "M_Teeth"}) {
    EXPECT_FALSE(open[materialIndex(m, closed)]) << closed;
  }
  for (const char* sheet : {"M_BackHead", "M_EyeLashes", "M_LacrimalFluid", "M_EyeOcclusion", "M_EyeBlend"}) {
    EXPECT_TRUE(open[materialIndex(m, sheet)]) << sheet;
  }
  EXPECT_FALSE(a.uvSeamEdges.empty());
  std::printf("ICT: %zu edges, %zu boundary edges in %zu loops, %zu UV-seam edges\n", a.edges.size(),
              a.boundaryEdges.size(), a.boundaryLoops.size(), a.uvSeamEdges.size());
}

TEST(AdjacencyData, LeePerrySmithIsAClosedSphere) {
  const Mesh& m = leePerrySmith();
  const Adjacency a = computeAdjacency(m);
  EXPECT_TRUE(a.boundaryEdges.empty());
  EXPECT_EQ(a.nonManifoldEdgeCount, 0u);
  // Euler characteristic V - E + F = 2 (genus 0).
  EXPECT_EQ(static_cast<long>(m.vertexCount()) - static_cast<long>(a.edges.size()) + static_cast<long>(m.faceCount()), 2);
  for (std::uint32_t v = 0; v < m.vertexCount(); ++v) ASSERT_GE(a.neighboursOf(v).size(), 3u);
}

}  // namespace
}  // namespace ira::mesh
