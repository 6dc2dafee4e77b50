#pragma once
// Connectivity of a polygon mesh: vertex -> faces, vertex -> one-ring, unique undirected edges
// with their incident faces, boundary edges and ordered boundary loops, non-manifold edges, and
// UV-seam edges. Built once (precompute), then queried.

#include <cstdint>
#include <span>
#include <vector>

#include "ira/mesh/mesh.h"

namespace ira::mesh {

// An undirected edge v0 < v1 between two positions.
struct MeshEdge {
  std::uint32_t v0 = kNoIndex;
  std::uint32_t v1 = kNoIndex;
  std::uint32_t faceCount = 0;      // faces that use this edge (1 = boundary, > 2 = non-manifold)
  std::uint32_t face0 = kNoIndex;   // first incident face (lowest index)
  std::uint32_t face1 = kNoIndex;   // second incident face, kNoIndex on a boundary
  std::uint32_t corner0 = kNoIndex; // corner of face0 where its half-edge along this edge starts
  std::uint32_t corner1 = kNoIndex; // same for face1
};

struct Adjacency {
  // Compressed rows: the faces of vertex v are vertexFaces[vertexFaceStart[v] ..
  // vertexFaceStart[v+1]), ascending, each face once. #V + 1 and sum of distinct face degrees.
  std::vector<std::uint32_t> vertexFaceStart;
  std::vector<std::uint32_t> vertexFaces;
  // One-ring: the positions that share an edge with v, ascending, each once (#V + 1 and 2 #E).
  std::vector<std::uint32_t> neighbourStart;
  std::vector<std::uint32_t> neighbours;
  // Unique undirected edges sorted by (v0, v1), #E. Degenerate face edges (v, v) are left out.
  std::vector<MeshEdge> edges;
  // Indices into edges with faceCount == 1, ascending.
  std::vector<std::uint32_t> boundaryEdges;
  // Closed boundary loops as position indices, each in the winding direction of its faces
  // (a hole's loop runs the opposite way round to an outer border), first vertex = the loop's
  // smallest index, loops sorted by that vertex. A boundary that cannot be closed (non-manifold
  // vertices) ends where it stops.
  std::vector<std::vector<std::uint32_t>> boundaryLoops;
  // Edges with faceCount > 2, plus edges used twice in the same direction (inconsistent
  // orientation), counted once each.
  std::size_t nonManifoldEdgeCount = 0;
  // Indices into edges with exactly two faces whose uv indices differ at v0 or at v1, ascending.
  // Empty when the mesh has no UVs.
  std::vector<std::uint32_t> uvSeamEdges;

  std::span<const std::uint32_t> facesOf(std::uint32_t v) const {
    return {vertexFaces.data() + vertexFaceStart[v], vertexFaces.data() + vertexFaceStart[v + 1]};
  }
  std::span<const std::uint32_t> neighboursOf(std::uint32_t v) const {
    return {neighbours.data() + neighbourStart[v], neighbours.data() + neighbourStart[v + 1]};
  }
  // Index into edges of the edge {a, b}, or kNoIndex. O(log #E).
  std::uint32_t findEdge(std::uint32_t a, std::uint32_t b) const;
};

// Builds the adjacency of mesh in O(C log C). Contract: mesh.validate() passes.
Adjacency computeAdjacency(const Mesh& mesh);

}  // namespace ira::mesh
