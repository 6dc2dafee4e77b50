#include "ira/mesh/adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "geometry_fixtures.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;  // fixtures

// True when consecutive loop vertices (cyclically) are joined by boundary edges that run in
// the winding of their face.
void expectOrientedBoundaryLoop(const Mesh& m, const Adjacency& a, const std::vector<std::uint32_t>& loop) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::uint32_t from = loop[i], to = loop[(i + 1) % loop.size()];
    const std::uint32_t e = a.findEdge(from, to);
    ASSERT_NE(e, kNoIndex) << from << "-" << to;
    EXPECT_EQ(a.edges[e].faceCount, 1u);
    EXPECT_EQ(m.cornerPosition[a.edges[e].corner0], from) << "loop follows the face winding";
  }
}

TEST(Adjacency, GridCountsOneRingsAndItsBorderLoop) {
  const Mesh g = grid(3, 2);  // 12 vertices, 6 quads
  const Adjacency a = computeAdjacency(g);
  EXPECT_EQ(a.edges.size(), 3u * 3u + 4u * 2u);
  EXPECT_EQ(a.boundaryEdges.size(), 10u);
  EXPECT_EQ(a.nonManifoldEdgeCount, 0u);
  EXPECT_TRUE(a.uvSeamEdges.empty());
  // Interior vertex (1, 1) = 5: four faces, four neighbours.
  const auto faces = a.facesOf(5);
  EXPECT_EQ(std::vector<std::uint32_t>(faces.begin(), faces.end()), (std::vector<std::uint32_t>{0, 1, 3, 4}));
  const auto ring = a.neighboursOf(5);
  EXPECT_EQ(std::vector<std::uint32_t>(ring.begin(), ring.end()), (std::vector<std::uint32_t>{1, 4, 6, 9}));
  const auto corner = a.neighboursOf(0);
  EXPECT_EQ(std::vector<std::uint32_t>(corner.begin(), corner.end()), (std::vector<std::uint32_t>{1, 4}));
  ASSERT_EQ(a.boundaryLoops.size(), 1u);
  EXPECT_EQ(a.boundaryLoops[0], (std::vector<std::uint32_t>{0, 1, 2, 3, 7, 11, 10, 9, 8, 4}));
  expectOrientedBoundaryLoop(g, a, a.boundaryLoops[0]);
  for (const MeshEdge& e : a.edges) {
    EXPECT_LT(e.v0, e.v1);
    EXPECT_EQ(e.face1 == kNoIndex, e.faceCount == 1);
  }
}

TEST(Adjacency, HoleGivesASecondLoopRunningTheOtherWay) {
  Mesh g = grid(3, 3);
  Mesh holed;
  holed.positions = g.positions;
  for (std::size_t f = 0; f < g.faceCount(); ++f) {
    if (f == 4) continue;  // the middle quad
    holed.addFace(std::vector<std::uint32_t>(g.cornerPosition.begin() + g.faceStart[f],
                                             g.cornerPosition.begin() + g.faceStart[f + 1]));
  }
  const Adjacency a = computeAdjacency(holed);
  ASSERT_EQ(a.boundaryLoops.size(), 2u);
  EXPECT_EQ(a.boundaryLoops[0].size(), 12u);
  EXPECT_EQ(a.boundaryLoops[1], (std::vector<std::uint32_t>{5, 9, 10, 6})) << "the hole, clockwise seen from +z";
  expectOrientedBoundaryLoop(holed, a, a.boundaryLoops[1]);
}

TEST(Adjacency, ClosedCubeHasNoBoundaryAndPerFaceUvsMakeEveryEdgeASeam) {
  const Adjacency seams = computeAdjacency(cube(true));
  EXPECT_EQ(seams.edges.size(), 12u);
  EXPECT_TRUE(seams.boundaryEdges.empty());
  EXPECT_TRUE(seams.boundaryLoops.empty());
  EXPECT_EQ(seams.uvSeamEdges.size(), 12u);
  for (const MeshEdge& e : seams.edges) EXPECT_EQ(e.faceCount, 2u);
  for (std::uint32_t v = 0; v < 8; ++v) {
    EXPECT_EQ(seams.facesOf(v).size(), 3u);
    EXPECT_EQ(seams.neighboursOf(v).size(), 3u);
  }
  EXPECT_TRUE(computeAdjacency(cube(false)).uvSeamEdges.empty());
}

TEST(Adjacency, SphereSeamIsFoundAlongTheDateLine) {
  const Mesh s = sphere(8, 4);
  const Adjacency a = computeAdjacency(s);
  EXPECT_TRUE(a.boundaryEdges.empty());
  // The u = 0/1 seam: 4 edges from pole to pole; the pole fans also split uvs per slice, so
  // every edge at a pole is a seam (8 per pole).
  EXPECT_EQ(a.uvSeamEdges.size(), 4u - 2u + 16u);
}

TEST(Adjacency, CountsNonManifoldEdges) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.addFace({0, 1, 2});
  m.addFace({1, 0, 3});
  m.addFace({0, 1, 4});  // a third face on edge 0-1, same direction as the first
  const Adjacency a = computeAdjacency(m);
  EXPECT_EQ(a.nonManifoldEdgeCount, 1u);
  EXPECT_EQ(a.edges[a.findEdge(1, 0)].faceCount, 3u);
  EXPECT_EQ(a.findEdge(2, 3), kNoIndex);
}

}  // namespace
}  // namespace ira::mesh
