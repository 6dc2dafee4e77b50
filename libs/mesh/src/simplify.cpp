#include "ira/mesh/simplify.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ira/core/check.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

// Welded positions referenced by an index buffer over the render vertices.
std::size_t weldedCount(const IndexedTriangles& render, const std::vector<unsigned>& indices,
                        std::vector<std::uint8_t>& seen) {
  seen.assign(render.sourceVertex.empty() ? 0 : *std::max_element(render.sourceVertex.begin(), render.sourceVertex.end()) + 1, 0);
  std::size_t count = 0;
  for (unsigned i : indices) {
    std::uint8_t& s = seen[render.sourceVertex[i]];
    count += s == 0 ? 1 : 0;
    s = 1;
  }
  return count;
}

Mesh buildMesh(const Mesh& input, const IndexedTriangles& render, const std::vector<unsigned>& indices,
               std::vector<std::uint32_t>& sourceVertex) {
  Mesh out;
  out.materials = input.materials;
  out.materialLibrary = input.materialLibrary;
  std::vector<std::uint32_t> positionMap(input.positions.size(), kNoIndex);
  std::vector<std::uint32_t> uvMap(input.uvs.size(), kNoIndex);
  std::vector<std::uint32_t> normalMap(input.normals.size(), kNoIndex);
  sourceVertex.clear();
  const bool hasUvs = input.hasUvs();
  const bool hasNormals = input.hasNormals();
  for (std::size_t t = 0; t < indices.size() / 3; ++t) {
    std::vector<std::uint32_t> p(3), uv, nrm;
    if (hasUvs) uv.resize(3);
    if (hasNormals) nrm.resize(3);
    for (int k = 0; k < 3; ++k) {
      const unsigned w = indices[3 * t + k];
      const std::uint32_t v = render.sourceVertex[w];
      if (positionMap[v] == kNoIndex) {
        positionMap[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(input.positions[v]);
        sourceVertex.push_back(v);
      }
      p[k] = positionMap[v];
      if (hasUvs) {
        const std::uint32_t u = render.sourceUv[w];
        if (u != kNoIndex && uvMap[u] == kNoIndex) {
          uvMap[u] = static_cast<std::uint32_t>(out.uvs.size());
          out.uvs.push_back(input.uvs[u]);
        }
        uv[k] = u == kNoIndex ? kNoIndex : uvMap[u];
      }
      if (hasNormals) {
        const std::uint32_t n = render.sourceNormal[w];
        if (n != kNoIndex && normalMap[n] == kNoIndex) {
          normalMap[n] = static_cast<std::uint32_t>(out.normals.size());
          out.normals.push_back(input.normals[n]);
        }
        nrm[k] = n == kNoIndex ? kNoIndex : normalMap[n];
      }
    }
    out.addFace(p, uv, nrm);
  }
  return out;
}

}  // namespace

SimplifyResult simplify(const Mesh& mesh, const SimplifyParams& params) {
  IRA_CHECK(params.targetVertexCount >= 3, "simplify needs a target of at least 3 vertices");
  const auto start = std::chrono::steady_clock::now();
  SimplifyResult result;
  const IndexedTriangles render = toIndexedTriangles(mesh);
  // Material of each render vertex: that of its triangles, or kMixed on a material border.
  // An output triangle takes the material of its first single-material vertex.
  constexpr std::uint32_t kUnset = kNoIndex, kMixed = kNoIndex - 1;
  std::vector<std::uint32_t> vertexMaterial(render.vertexCount(), kUnset);
  std::vector<std::uint32_t> firstMaterial(render.vertexCount(), kNoIndex);
  if (!mesh.faceMaterial.empty()) {
    for (std::size_t t = 0; t < render.triangleCount(); ++t) {
      const std::uint32_t material = mesh.faceMaterial[render.triangleFace[t]];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t w = render.indices[3 * t + k];
        if (vertexMaterial[w] == kUnset) {
          vertexMaterial[w] = material;
          firstMaterial[w] = material;
        } else if (vertexMaterial[w] != material) {
          vertexMaterial[w] = kMixed;
        }
      }
    }
  }
  const std::vector<unsigned> input(render.indices.begin(), render.indices.end());
  std::vector<std::uint8_t> seen;
  const std::size_t inputVertices = weldedCount(render, input, seen);
  const float* positions = render.positions.empty() ? nullptr : render.positions[0].data();
  const std::size_t stride = sizeof(Vec3f);
  static_assert(sizeof(Vec3f) == 3 * sizeof(float));

  std::vector<unsigned> best = input;
  std::size_t bestVertices = inputVertices;
  float bestError = 0.0f;
  if (inputVertices > params.targetVertexCount && !input.empty()) {
    const unsigned options = params.lockBorder ? static_cast<unsigned>(meshopt_SimplifyLockBorder) : 0u;
    std::vector<unsigned> output(input.size());
    // Triangle targets bracketing the vertex target: lo gives <= target vertices, hi > target.
    double lo = 0.0, hi = static_cast<double>(input.size() / 3);
    double guess = hi * static_cast<double>(params.targetVertexCount) / static_cast<double>(inputVertices);
    const double tolerance = params.vertexTolerance * static_cast<double>(params.targetVertexCount);
    bool haveBest = false;
    for (int it = 0; it < std::max(params.maxIterations, 1); ++it) {
      const std::size_t targetIndices = 3 * static_cast<std::size_t>(std::max(1.0, std::round(guess)));
      float error = 0.0f;
      const std::size_t count = meshopt_simplify(output.data(), input.data(), input.size(), positions,
                                                 render.vertexCount(), stride, targetIndices,
                                                 params.maxRelativeError, options, &error);
      ++result.iterations;
      std::vector<unsigned> candidate(output.begin(), output.begin() + static_cast<std::ptrdiff_t>(count));
      const std::size_t vertices = weldedCount(render, candidate, seen);
      const double miss = std::abs(static_cast<double>(vertices) - static_cast<double>(params.targetVertexCount));
      const double bestMiss = std::abs(static_cast<double>(bestVertices) - static_cast<double>(params.targetVertexCount));
      if (!haveBest || miss < bestMiss) {
        best = std::move(candidate);
        bestVertices = vertices;
        bestError = error;
        haveBest = true;
      }
      if (miss <= tolerance) break;
      if (vertices > params.targetVertexCount) hi = std::min(hi, guess); else lo = std::max(lo, guess);
      // Secant-like step on the (nearly linear) vertices-per-triangle ratio, kept in the bracket.
      const double next = guess * static_cast<double>(params.targetVertexCount) / std::max<double>(static_cast<double>(vertices), 1.0);
      guess = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
      if (hi - lo < 1.0) break;
    }
  }
  result.mesh = buildMesh(mesh, render, best, result.sourceVertex);
  if (!mesh.faceMaterial.empty()) {
    result.mesh.faceMaterial.resize(result.mesh.faceCount());
    for (std::size_t t = 0; t < result.mesh.faceCount(); ++t) {
      std::uint32_t material = firstMaterial[best[3 * t]];
      for (int k = 0; k < 3; ++k) {
        if (vertexMaterial[best[3 * t + k]] != kMixed) {
          material = vertexMaterial[best[3 * t + k]];
          break;
        }
      }
      result.mesh.faceMaterial[t] = material;
    }
  }
  result.vertexCount = result.mesh.vertexCount();
  result.triangleCount = result.mesh.faceCount();
  result.relativeError = bestError;
  result.absoluteError = positions ? bestError * meshopt_simplifyScale(positions, render.vertexCount(), stride) : 0.0f;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ira::mesh
