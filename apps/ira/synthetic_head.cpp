#include "synthetic_head.h"

#include <cmath>

namespace ira::cli {

mesh::Mesh makeSyntheticHead(int rings, int segments) {
  mesh::Mesh m;
  const float rx = 7.5f, ry = 11.0f, rz = 9.0f;  // half-axes in cm
  // Interior rings only; poles are single vertices.
  for (int r = 1; r < rings; ++r) {
    const float theta = float(kPi) * r / rings;  // 0 at top
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * float(kPi) * s / segments;  // 0 at the front (+z)
      Vec3f p(rx * std::sin(theta) * std::sin(phi), ry * std::cos(theta), rz * std::sin(theta) * std::cos(phi));
      // Nose: a bump on the front, a little below the middle.
      const float dy = (p.y() + 1.0f) / 3.0f;
      const float dx = p.x() / 1.6f;
      if (p.z() > 0) p.z() += 2.2f * std::exp(-(dx * dx + dy * dy)) * (p.z() / rz);
      m.positions.push_back(p);
    }
  }
  const auto top = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0.0f, ry, 0.0f);
  const auto bottom = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0.0f, -ry, 0.0f);
  // UVs: (segments + 1) columns j with u = j / segments, so the back seam has two UV columns.
  for (int r = 0; r <= rings; ++r) {
    for (int j = 0; j <= segments; ++j) m.uvs.emplace_back(float(j) / segments, 1.0f - float(r) / rings);
  }
  auto vertex = [&](int r, int s) { return static_cast<std::uint32_t>((r - 1) * segments + (s % segments)); };
  auto uv = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  // Segment s (front at s = 0) maps to UV column (s + segments/2) mod segments, putting the front
  // at u = 0.5; the face just before the wrap uses the duplicate column `segments`.
  auto uvColumn = [&](int s) { return (s + segments / 2) % segments; };
  for (int s = 0; s < segments; ++s) {
    const int u0 = uvColumn(s);
    const int u1 = u0 + 1;
    // Counter-clockwise seen from outside (outward normals).
    m.addFace({top, vertex(1, s), vertex(1, s + 1)}, {uv(0, u0), uv(1, u0), uv(1, u1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.addFace({vertex(r, s), vertex(r + 1, s), vertex(r + 1, s + 1), vertex(r, s + 1)},
                {uv(r, u0), uv(r + 1, u0), uv(r + 1, u1), uv(r, u1)});
    }
    m.addFace({bottom, vertex(rings - 1, s + 1), vertex(rings - 1, s)},
              {uv(rings, u0), uv(rings - 1, u1), uv(rings - 1, u0)});
  }
  return m;
}

image::Image makeSyntheticAlbedo(int size) {
  image::Image albedo(size, size, 3);
  auto hash = [](int x, int y) {
    unsigned h = static_cast<unsigned>(x) * 374761393u + static_cast<unsigned>(y) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return float(h & 0xffffu) / 65535.0f;
  };
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      // Two octaves of value noise for mottling, plus fine pore speckle.
      const float coarse = hash(x / 32, y / 32) * 0.5f + hash(x / 8, y / 8) * 0.3f;
      const float pore = hash(x, y) > 0.97f ? -0.15f : 0.0f;
      const float k = 0.85f + 0.15f * coarse + pore;
      // Linear skin reflectance (roughly a medium skin tone).
      albedo.at(x, y, 0) = 0.42f * k;
      albedo.at(x, y, 1) = 0.24f * k;
      albedo.at(x, y, 2) = 0.18f * k;
    }
  }
  return albedo;
}

}  // namespace ira::cli
