#pragma once
// Small meshes with known answers for the geometry tests (triangulate, normals, tangents,
// adjacency, glTF, simplify, mesh_query), and the shared-data meshes they read.

#include <cmath>
#include <cstdint>
#include <vector>

#include "ira/mesh/mesh.h"

namespace ira::mesh::test {

// Axis-aligned cube [-1,1]^3 of 6 outward CCW quads; 8 positions. With perFaceUvs every face has
// its own 4 uvs (24 uvs, every edge a UV seam); otherwise no uvs. Material = face index % 2
// ("even", "odd") when withMaterials.
inline Mesh cube(bool perFaceUvs = true, bool withMaterials = false) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.emplace_back((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
  }
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  if (withMaterials) m.materials = {"even", "odd"};
  for (std::uint32_t f = 0; f < 6; ++f) {
    std::vector<std::uint32_t> uv;
    if (perFaceUvs) {
      const float u0 = 0.1f * static_cast<float>(f);
      for (auto [du, dv] : {std::pair{0.f, 0.f}, {0.1f, 0.f}, {0.1f, 0.1f}, {0.f, 0.1f}}) {
        uv.push_back(static_cast<std::uint32_t>(m.uvs.size()));
        m.uvs.emplace_back(u0 + du, 0.5f + dv);
      }
    }
    m.addFace({faces[f][0], faces[f][1], faces[f][2], faces[f][3]}, uv, {},
              withMaterials ? f % 2 : kNoIndex);
  }
  return m;
}

// nx by ny quads over [0,nx] x [0,ny] in the plane z = height(x, y), CCW seen from +z, with uvs
// (x/nx, y/ny) shared between faces (one uv per position, no seams). Vertex (i, j) has index
// j * (nx + 1) + i.
template <class Height>
Mesh grid(int nx, int ny, Height height) {
  Mesh m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const float x = static_cast<float>(i), y = static_cast<float>(j);
      m.positions.emplace_back(x, y, height(x, y));
      m.uvs.emplace_back(x / static_cast<float>(nx), y / static_cast<float>(ny));
    }
  }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      std::vector<std::uint32_t> q{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      m.addFace(q, q);
    }
  }
  return m;
}
inline Mesh grid(int nx, int ny) {
  return grid(nx, ny, [](float, float) { return 0.0f; });
}

// Latitude-longitude sphere of radius r: `slices` x `stacks` quads (triangles at the poles),
// outward CCW, positions welded along the u = 0/1 seam while uvs are split there.
inline Mesh sphere(int slices, int stacks, float r = 1.0f) {
  Mesh m;
  const double pi = 3.14159265358979323846;
  m.positions.emplace_back(0.f, 0.f, -r);  // south pole 0
  for (int j = 1; j < stacks; ++j) {
    const double theta = pi * j / stacks - pi / 2;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2 * pi * i / slices;
      m.positions.emplace_back(static_cast<float>(r * std::cos(theta) * std::cos(phi)),
                               static_cast<float>(r * std::cos(theta) * std::sin(phi)),
                               static_cast<float>(r * std::sin(theta)));
    }
  }
  const auto north = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0.f, 0.f, r);
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i <= slices; ++i) {
      m.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(slices),
                         static_cast<float>(j) / static_cast<float>(stacks));
    }
  }
  auto pos = [&](int i, int j) -> std::uint32_t {
    if (j == 0) return 0;
    if (j == stacks) return north;
    return static_cast<std::uint32_t>(1 + (j - 1) * slices + (i % slices));
  };
  auto uv = [&](int i, int j) { return static_cast<std::uint32_t>(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      if (j == 0) {
        m.addFace({pos(i, 0), pos(i + 1, 1), pos(i, 1)}, {uv(i, 0), uv(i + 1, 1), uv(i, 1)});
      } else if (j == stacks - 1) {
        m.addFace({pos(i, j), pos(i + 1, j), pos(i, j + 1)}, {uv(i, j), uv(i + 1, j), uv(i, j + 1)});
      } else {
        m.addFace({pos(i, j), pos(i + 1, j), pos(i + 1, j + 1), pos(i, j + 1)},
                  {uv(i, j), uv(i + 1, j), uv(i + 1, j + 1), uv(i, j + 1)});
      }
    }
  }
  return m;
}

}  // namespace ira::mesh::test
