#pragma once
// Mesh simplification to a target vertex count for game-ready levels of detail (the ~4k-vertex
// game mesh of DESIGN.md section 1), keeping borders (eye and mouth openings) and UV seams.
//
// Based on: meshoptimizer's meshopt_simplify (quadric edge collapse, A. Kapoulkine), which keeps
// attribute seams when it is given seam-split vertices: simplify() runs it on the
// toIndexedTriangles() form, so vertices that share a position but differ in uv collapse only
// along their seam, and with meshopt_SimplifyLockBorder vertices on open borders never move.
// Collapses keep surviving vertices exactly where they were (no new positions are created).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ira/mesh/mesh.h"

namespace ira::mesh {

struct SimplifyParams {
  std::size_t targetVertexCount = 4000;  // welded positions wanted in the result
  // Largest deformation allowed, relative to the mesh extent (meshopt's target_error);
  // 1 = no limit, so the vertex count decides. Smaller values may stop above the target.
  float maxRelativeError = 1.0f;
  bool lockBorder = true;  // meshopt_SimplifyLockBorder: open borders keep every vertex
  // meshopt works on a single index buffer; the count is reached by adjusting its triangle
  // target up to this many times (each run is a full meshopt_simplify).
  int maxIterations = 8;
  // Accept a result whose vertex count is within this fraction of the target.
  float vertexTolerance = 0.02f;
};

struct SimplifyResult {
  Mesh mesh;                    // triangles; positions, uvs, normals subsets of the input's
  std::size_t vertexCount = 0;  // welded positions achieved (= mesh.vertexCount())
  std::size_t triangleCount = 0;
  float relativeError = 0.0f;   // meshopt's result_error (relative to the extent)
  float absoluteError = 0.0f;   // relativeError * meshopt_simplifyScale, centimetres
  int iterations = 0;           // meshopt_simplify runs made
  double seconds = 0.0;         // wall time of simplify()
  // For each output position, its index in the input mesh's positions (#V_out).
  std::vector<std::uint32_t> sourceVertex;
};

// Simplifies mesh (any polygons; triangulated first) towards params.targetVertexCount welded
// vertices. Output faces are triangles with the input's winding; materials carry over per face
// (materials, materialLibrary unchanged); uvs and normals are those of the surviving vertices
// (normals are not recomputed). A mesh already at or below the target comes back triangulated
// and unsimplified. The count can stay above the target when borders, seams or
// maxRelativeError do not allow more collapses.
// Contract: mesh.validate() passes; params.targetVertexCount >= 3.
SimplifyResult simplify(const Mesh& mesh, const SimplifyParams& params = {});

}  // namespace ira::mesh
