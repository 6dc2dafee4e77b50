#include "ira/mesh/adjacency.h"

#include <algorithm>
#include <unordered_map>

namespace ira::mesh {
namespace {

struct HalfEdge {
  std::uint32_t lo, hi;   // sorted endpoints
  std::uint32_t from;     // start position in the face's winding
  std::uint32_t face;
  std::uint32_t corner;   // corner where the half-edge starts
};

}  // namespace

std::uint32_t Adjacency::findEdge(std::uint32_t a, std::uint32_t b) const {
  if (a > b) std::swap(a, b);
  auto it = std::lower_bound(edges.begin(), edges.end(), std::pair{a, b},
                             [](const MeshEdge& e, const std::pair<std::uint32_t, std::uint32_t>& k) {
                               return e.v0 != k.first ? e.v0 < k.first : e.v1 < k.second;
                             });
  if (it == edges.end() || it->v0 != a || it->v1 != b) return kNoIndex;
  return static_cast<std::uint32_t>(it - edges.begin());
}

Adjacency computeAdjacency(const Mesh& mesh) {
  Adjacency adj;
  const std::size_t vertexCount = mesh.vertexCount();
  const std::size_t faceCount = mesh.faceCount();

  // Vertex -> faces (a face listed once per vertex even if it uses the vertex twice).
  std::vector<std::uint32_t> count(vertexCount + 1, 0);
  for (std::size_t f = 0; f < faceCount; ++f) {
    for (std::uint32_t c = mesh.faceStart[f]; c < mesh.faceStart[f + 1]; ++c) {
      bool repeated = false;
      for (std::uint32_t d = mesh.faceStart[f]; d < c; ++d) repeated |= mesh.cornerPosition[d] == mesh.cornerPosition[c];
      if (!repeated) ++count[mesh.cornerPosition[c] + 1];
    }
  }
  for (std::size_t v = 0; v < vertexCount; ++v) count[v + 1] += count[v];
  adj.vertexFaceStart = count;
  adj.vertexFaces.resize(count[vertexCount]);
  for (std::size_t f = 0; f < faceCount; ++f) {  // faces ascend because f ascends
    for (std::uint32_t c = mesh.faceStart[f]; c < mesh.faceStart[f + 1]; ++c) {
      bool repeated = false;
      for (std::uint32_t d = mesh.faceStart[f]; d < c; ++d) repeated |= mesh.cornerPosition[d] == mesh.cornerPosition[c];
      if (!repeated) adj.vertexFaces[count[mesh.cornerPosition[c]]++] = static_cast<std::uint32_t>(f);
    }
  }

  // Half-edges, sorted to group the undirected edges.
  std::vector<HalfEdge> half;
  half.reserve(mesh.cornerCount());
  for (std::size_t f = 0; f < faceCount; ++f) {
    const std::uint32_t first = mesh.faceStart[f];
    const std::uint32_t n = mesh.faceSize(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = mesh.cornerPosition[first + k];
      const std::uint32_t b = mesh.cornerPosition[first + (k + 1) % n];
      if (a == b) continue;
      half.push_back({std::min(a, b), std::max(a, b), a, static_cast<std::uint32_t>(f), first + k});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.face != y.face ? x.face < y.face : x.corner < y.corner;
  });
  std::vector<std::uint32_t> boundaryHalf;  // index into half of each boundary edge's half-edge
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i + 1;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    MeshEdge e;
    e.v0 = half[i].lo;
    e.v1 = half[i].hi;
    e.faceCount = static_cast<std::uint32_t>(j - i);
    e.face0 = half[i].face;
    e.corner0 = half[i].corner;
    if (j - i >= 2) {
      e.face1 = half[i + 1].face;
      e.corner1 = half[i + 1].corner;
    }
    const bool sameDirection = j - i == 2 && half[i].from == half[i + 1].from;
    if (j - i > 2 || sameDirection) ++adj.nonManifoldEdgeCount;
    if (j - i == 1) {
      adj.boundaryEdges.push_back(static_cast<std::uint32_t>(adj.edges.size()));
      boundaryHalf.push_back(static_cast<std::uint32_t>(i));
    }
    if (j - i == 2 && mesh.hasUvs()) {
      auto uvAt = [&](std::uint32_t corner, std::uint32_t face, std::uint32_t position) {
        for (std::uint32_t c = mesh.faceStart[face]; c < mesh.faceStart[face + 1]; ++c) {
          if (mesh.cornerPosition[c] == position) return mesh.cornerUv[c];
        }
        return mesh.cornerUv[corner];
      };
      const bool seam = uvAt(e.corner0, e.face0, e.v0) != uvAt(e.corner1, e.face1, e.v0) ||
                        uvAt(e.corner0, e.face0, e.v1) != uvAt(e.corner1, e.face1, e.v1);
      if (seam) adj.uvSeamEdges.push_back(static_cast<std::uint32_t>(adj.edges.size()));
    }
    adj.edges.push_back(e);
    i = j;
  }

  // One-ring from the edges.
  std::vector<std::uint32_t> ring(vertexCount + 1, 0);
  for (const MeshEdge& e : adj.edges) {
    ++ring[e.v0 + 1];
    ++ring[e.v1 + 1];
  }
  for (std::size_t v = 0; v < vertexCount; ++v) ring[v + 1] += ring[v];
  adj.neighbourStart = ring;
  adj.neighbours.resize(ring[vertexCount]);
  for (const MeshEdge& e : adj.edges) {
    adj.neighbours[ring[e.v0]++] = e.v1;
    adj.neighbours[ring[e.v1]++] = e.v0;
  }
  for (std::size_t v = 0; v < vertexCount; ++v) {
    std::sort(adj.neighbours.begin() + adj.neighbourStart[v], adj.neighbours.begin() + adj.neighbourStart[v + 1]);
  }

  // Boundary loops: follow boundary half-edges from their start to their end position.
  std::unordered_multimap<std::uint32_t, std::uint32_t> outgoing;  // start position -> boundary slot
  outgoing.reserve(boundaryHalf.size());
  for (std::uint32_t s = 0; s < boundaryHalf.size(); ++s) outgoing.emplace(half[boundaryHalf[s]].from, s);
  std::vector<bool> used(boundaryHalf.size(), false);
  auto endOf = [&](std::uint32_t s) {
    const HalfEdge& h = half[boundaryHalf[s]];
    return h.from == h.lo ? h.hi : h.lo;
  };
  // Start from the smallest start vertex so loops come out in a deterministic order.
  std::vector<std::uint32_t> order(boundaryHalf.size());
  for (std::uint32_t s = 0; s < order.size(); ++s) order[s] = s;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return half[boundaryHalf[a]].from < half[boundaryHalf[b]].from;
  });
  for (std::uint32_t start : order) {
    if (used[start]) continue;
    std::vector<std::uint32_t> loop;
    std::uint32_t s = start;
    while (true) {
      used[s] = true;
      loop.push_back(half[boundaryHalf[s]].from);
      const std::uint32_t next = endOf(s);
      if (next == half[boundaryHalf[start]].from) break;
      std::uint32_t found = kNoIndex;
      auto [lo, hi] = outgoing.equal_range(next);
      for (auto it = lo; it != hi; ++it) {
        if (!used[it->second] && (found == kNoIndex || it->second < found)) found = it->second;
      }
      if (found == kNoIndex) {
        loop.push_back(next);  // open chain
        break;
      }
      s = found;
    }
    adj.boundaryLoops.push_back(std::move(loop));
  }
  std::sort(adj.boundaryLoops.begin(), adj.boundaryLoops.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return adj;
}

}  // namespace ira::mesh
