// The eyeballs of the synthetic subject: UV spheres with the pole on the gaze axis (+z); the
// sclera (rings from the iris edge to the back pole) and the iris cap (front pole to the iris
// edge) have their own vertices and UV islands. See synthetic_subject.h.

#include <cmath>
#include <string>

#include "synthetic_subject_internal.h"

namespace ira::face::synthetic {

EyeParts addEyeball(const Anatomy& a, int side, int segments, std::uint32_t material, mesh::Mesh& mesh) {
  const std::string sideName = side > 0 ? "left" : "right";
  const Vec3f c = a.eyeCentre(side);
  const float r = a.eyeballRadius;
  const int scleraRings = segments * 3 / 4;  // rings from the iris edge (included) to the back
  const int irisRings = 4;                   // rings after the front pole, the last at the iris edge
  const auto seg = static_cast<std::uint32_t>(segments);

  // Point and UV at polar angle alpha from the front pole, azimuth beta about +z. UVs: azimuthal
  // map about (0.5, 0.5); iris disc radius 0.18, sclera annulus 0.2 .. 0.5.
  auto point = [&](float alpha, float beta) {
    return Vec3f(c + r * Vec3f(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta), std::cos(alpha)));
  };
  auto uvAt = [&](float rho, float beta) { return Vec2f(0.5f + rho * std::cos(beta), 0.5f + rho * std::sin(beta)); };
  const float pi = static_cast<float>(kPi);
  auto beta = [&](int j) { return 2.0f * pi * static_cast<float>(j) / static_cast<float>(segments); };

  EyeParts parts;
  parts.eyeball.name = side > 0 ? std::string(kPartEyeballLeft) : std::string(kPartEyeballRight);
  parts.sclera.name = "Sclera " + sideName;
  parts.iris.name = "Iris " + sideName;

  // Sclera: scleraRings rings of `segments` vertices, then the back pole.
  const auto v0 = static_cast<std::uint32_t>(mesh.positions.size());
  const auto f0 = static_cast<std::uint32_t>(mesh.faceCount());
  const auto t0 = static_cast<std::uint32_t>(mesh.uvs.size());
  for (int m = 0; m < scleraRings; ++m) {
    const float alpha = a.irisAngle + (pi - a.irisAngle) * static_cast<float>(m) / static_cast<float>(scleraRings);
    const float rho = 0.2f + 0.3f * static_cast<float>(m) / static_cast<float>(scleraRings);
    for (int j = 0; j <= segments; ++j) {
      if (j < segments) mesh.positions.push_back(point(alpha, beta(j)));
      mesh.uvs.push_back(uvAt(rho, beta(j)));
    }
  }
  const std::uint32_t backPole = v0 + static_cast<std::uint32_t>(scleraRings) * seg;
  mesh.positions.push_back(c - Vec3f(0.0f, 0.0f, r));
  const auto backPoleUv = static_cast<std::uint32_t>(mesh.uvs.size());
  for (int j = 0; j < segments; ++j) mesh.uvs.push_back(uvAt(0.5f, beta(j) + pi / static_cast<float>(segments)));
  auto sv = [&](int m, int j) { return v0 + static_cast<std::uint32_t>(m) * seg + static_cast<std::uint32_t>(j % segments); };
  auto st = [&](int m, int j) { return t0 + static_cast<std::uint32_t>(m * (segments + 1) + j); };
  // Counter-clockwise seen from outside: away from the front pole, then along +azimuth.
  for (int m = 0; m + 1 < scleraRings; ++m)
    for (int j = 0; j < segments; ++j)
      mesh.addFace({sv(m, j), sv(m + 1, j), sv(m + 1, j + 1), sv(m, j + 1)},
                   {st(m, j), st(m + 1, j), st(m + 1, j + 1), st(m, j + 1)}, {}, material);
  for (int j = 0; j < segments; ++j)
    mesh.addFace({sv(scleraRings - 1, j), backPole, sv(scleraRings - 1, j + 1)},
                 {st(scleraRings - 1, j), backPoleUv + static_cast<std::uint32_t>(j), st(scleraRings - 1, j + 1)}, {},
                 material);
  const auto v1 = static_cast<std::uint32_t>(mesh.positions.size());
  const auto f1 = static_cast<std::uint32_t>(mesh.faceCount());

  // Iris: the front pole, then irisRings rings (the last on the iris edge, duplicating the
  // sclera's first ring so the parts share no vertex).
  mesh.positions.push_back(c + Vec3f(0.0f, 0.0f, r));
  const auto poleUv = static_cast<std::uint32_t>(mesh.uvs.size());
  mesh.uvs.emplace_back(0.5f, 0.5f);
  const auto t1 = static_cast<std::uint32_t>(mesh.uvs.size());
  for (int m = 1; m <= irisRings; ++m) {
    const float alpha = a.irisAngle * static_cast<float>(m) / static_cast<float>(irisRings);
    const float rho = 0.18f * static_cast<float>(m) / static_cast<float>(irisRings);
    for (int j = 0; j <= segments; ++j) {
      if (j < segments) mesh.positions.push_back(point(alpha, beta(j)));
      mesh.uvs.push_back(uvAt(rho, beta(j)));
    }
  }
  auto iv = [&](int m, int j) { return v1 + 1 + static_cast<std::uint32_t>(m - 1) * seg + static_cast<std::uint32_t>(j % segments); };
  auto it = [&](int m, int j) { return t1 + static_cast<std::uint32_t>((m - 1) * (segments + 1) + j); };
  for (int j = 0; j < segments; ++j) mesh.addFace({v1, iv(1, j), iv(1, j + 1)}, {poleUv, it(1, j), it(1, j + 1)}, {}, material);
  for (int m = 1; m < irisRings; ++m)
    for (int j = 0; j < segments; ++j)
      mesh.addFace({iv(m, j), iv(m + 1, j), iv(m + 1, j + 1), iv(m, j + 1)},
                   {it(m, j), it(m + 1, j), it(m + 1, j + 1), it(m, j + 1)}, {}, material);
  const auto v2 = static_cast<std::uint32_t>(mesh.positions.size());
  const auto f2 = static_cast<std::uint32_t>(mesh.faceCount());

  parts.sclera.vertexBegin = v0, parts.sclera.vertexEnd = v1, parts.sclera.faceBegin = f0, parts.sclera.faceEnd = f1;
  parts.iris.vertexBegin = v1, parts.iris.vertexEnd = v2, parts.iris.faceBegin = f1, parts.iris.faceEnd = f2;
  parts.eyeball.vertexBegin = v0, parts.eyeball.vertexEnd = v2, parts.eyeball.faceBegin = f0, parts.eyeball.faceEnd = f2;
  return parts;
}

}  // namespace ira::face::synthetic
