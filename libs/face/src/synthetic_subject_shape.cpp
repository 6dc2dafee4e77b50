// The skin of the synthetic subject: the base grid (a superelliptic sphere-over-cylinder) and the
// analytic sculpting (face relief, eye region with lids, ears). See synthetic_subject.h.

#include <algorithm>
#include <cmath>

#include "synthetic_subject_internal.h"

namespace ira::face::synthetic {
namespace {

constexpr float kPif = static_cast<float>(kPi);
// Column warp phi(s) = pi (s (1 - b) + b s^3): the front gets 1 - b, the back 1 + 2b times the
// uniform angular density.
constexpr double kColumnWarp = 0.7;
// Row warp: rows are densest around the eyes and mouth (see rowPolarAngle).
constexpr double kRowWarp = 0.55;
constexpr double kRowWarpPhase = 0.062;
// Superellipse exponents of the cross-sections (2 = ellipse): a flatter front.
constexpr float kFrontExponent = 2.6f;
constexpr float kBackExponent = 2.2f;

// A deterministic hash in [-1, 1] for (seed, key).
float hashUnit(std::uint32_t seed, std::uint32_t key) {
  std::uint32_t h = seed * 0x9E3779B1u ^ (key + 0x7F4A7C15u) * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xFFFFFFu) / static_cast<float>(0xFFFFFF) * 2.0f - 1.0f;
}

double columnAngle(double s) { return kPi * (s * (1.0 - kColumnWarp) + kColumnWarp * s * s * s); }

// Polar angle from the crown (0) to the neck cut (theta_end) for row parameter t (0 = neck cut,
// 1 = crown): theta = E q + A/(2 pi) (sin(2 pi (q - q0)) + sin(2 pi q0)), q = 1 - t, whose
// density E + A cos(2 pi (q - q0)) is lowest (rows densest) at q = q0 + 1/2, the mid face.
double rowPolarAngle(double t, double thetaEnd) {
  const double q = 1.0 - t;
  const double amp = kRowWarp * thetaEnd;
  const double twoPi = 2.0 * kPi;
  return thetaEnd * q + amp / twoPi * (std::sin(twoPi * (q - kRowWarpPhase)) + std::sin(twoPi * kRowWarpPhase));
}

// Polar radius of a superellipse with half-axes (ax, az) and exponent n in direction (sx, cz).
float superRadius(float sx, float cz, float ax, float az, float n) {
  if (ax <= 0.0f || az <= 0.0f) return 0.0f;
  const float v = std::pow(std::abs(sx) / ax, n) + std::pow(std::abs(cz) / az, n);
  return v > 0.0f ? std::pow(v, -1.0f / n) : 0.0f;
}

// Base point at polar angle theta (0 crown, pi/2 equator, beyond: straight down the neck) and
// azimuth phi (0 front, towards +x). Above the equator a superelliptic cap; below it the union
// (smooth max of polar radii) of a lower head that narrows to the chin while staying forward and
// the neck, whose meeting line is the jaw line.
Vec3f basePoint(const Anatomy& a, double theta, double phi) {
  const float sx = static_cast<float>(std::sin(phi)), cz = static_cast<float>(std::cos(phi));
  auto radius = [&](float halfWidth, float front, float back, float frontExponent) {
    return cz >= 0.0f ? superRadius(sx, cz, halfWidth, front, frontExponent)
                      : superRadius(sx, cz, halfWidth, back, kBackExponent);
  };
  float y, r;
  if (theta <= 0.5 * kPi) {
    const float st = std::pow(static_cast<float>(std::sin(theta)), 0.8f);  // fuller than an ellipsoid
    y = a.centreY + a.crownHeight * static_cast<float>(std::cos(theta));
    r = radius(a.halfWidth * st, a.frontDepth * st, a.backDepth * st, kFrontExponent);
  } else {
    const float drop = a.crownHeight * static_cast<float>(theta - 0.5 * kPi);
    y = a.centreY - drop;
    const float rw = drop / a.jawReach, rf = drop / a.frontReach, rb = drop / a.backReach;
    const float headWidth = a.halfWidth * std::sqrt(std::max(0.0f, 1.0f - rw * rw));
    const float headFront = a.frontDepth * std::pow(std::max(0.0f, 1.0f - rf * rf * rf * rf), 0.25f);
    const float headBack = a.backDepth * std::sqrt(std::max(0.0f, 1.0f - rb * rb));
    // The front narrows from the flat upper face to a rounder (exponent 2) chin.
    const float exponent = kFrontExponent + (2.0f - kFrontExponent) * std::min(1.0f, drop / 8.0f);
    const float head = radius(headWidth, headFront, headBack, exponent);
    const float neck = radius(a.neckHalfWidth, a.neckFront, a.neckBack, 2.0f);
    r = smoothMax(head, neck, 1.2f);
  }
  return {r * sx, y, r * cz};
}

// The nose as a height (cm, along +z) over the face at (x, y).
float noseRelief(const Anatomy& a, float x, float y) {
  const float t = (a.nasionY - y) / (a.nasionY - a.noseTipY);  // 0 nasion, 1 tip
  if (t < -0.5f || t > 1.5f) return 0.0f;
  float h;
  if (t < 0.0f)
    h = 0.35f * smoothstep(-0.4f, 0.0f, t);
  else if (t <= 1.0f)
    h = 0.35f + (a.noseProtrusion - 0.35f) * std::pow(t, 1.6f);
  else
    h = a.noseProtrusion * smoothstep(1.28f, 1.0f, t);
  const float tc = std::clamp(t, 0.0f, 1.0f);
  const float w = 0.55f + 0.55f * tc * tc;
  const float u = x / w;
  const float ridge = std::abs(u) < 1.0f ? h * (1.0f - u * u) * (1.0f - u * u) * (1.0f - u * u) : 0.0f;
  const float tip = 0.35f * bump(x / 0.9f, (y - a.noseTipY) / 0.9f);
  const float alae = 0.8f * bump((std::abs(x) - a.alaX) / 0.75f, (y - (a.noseTipY - 0.45f)) / 0.65f);
  return ridge + tip + alae;
}

// The face relief (cm, along +z) before the eye region.
float faceRelief(const Anatomy& a, float x, float y) {
  const float ax = std::abs(x);
  float r = 0.0f;
  r += 0.9f * bump((ax - 2.9f) / 2.6f, (y - 5.2f) / 1.0f);   // brow ridge
  r += 0.30f * bump(x / 1.4f, (y - 4.9f) / 1.0f);            // glabella
  r += 0.60f * bump((ax - 4.0f) / 2.0f, (y - 1.8f) / 1.6f);  // cheekbones
  r += 0.80f * bump(x / 3.6f, (y - (a.mouthY + 0.2f)) / 3.2f);  // muzzle (maxilla, teeth)
  const float lf = a.lipFullness;
  r += lf * 0.45f * bump(x / (a.mouthHalfWidth - 0.1f), (y - (a.mouthY + 0.35f)) / 0.45f);  // upper lip
  r += lf * 0.50f * bump(x / (a.mouthHalfWidth - 0.3f), (y - (a.mouthY - 0.40f)) / 0.55f);  // lower lip
  r -= 0.25f * bump(x / (a.mouthHalfWidth + 0.1f), (y - a.mouthY) / 0.15f);                 // mouth line
  r -= 0.30f * bump(x / 2.0f, (y - (a.mouthY - 1.3f)) / 0.5f);                              // labiomental fold
  r += a.chinProminence * bump(x / 2.2f, (y - a.chinY) / 1.4f);                             // chin
  r += noseRelief(a, x, y);
  for (const int side : {1, -1})
    r -= a.socketDepth * bump((x - side * a.eyeX) / 2.1f, (y - a.eyeY) / 1.7f);  // eye sockets
  return r;
}

// The eye region of one eye: the lids follow a sphere slightly larger than the eyeball, and inside
// the lid opening the skin is pushed back behind the eyeball so the eye shows.
float eyeRegion(const Anatomy& a, int side, float x, float y, float z, const LidState& lids) {
  const Vec3f c = a.eyeCentre(side);
  const float dx = x - c.x(), dy = y - c.y();
  const float d = std::sqrt(dx * dx + dy * dy);
  const float lidRadius = a.eyeballRadius + a.lidClearance;
  if (d > lidRadius + 1.5f) return z;
  const float sphere = d < lidRadius ? c.z() + std::sqrt(lidRadius * lidRadius - d * d)
                                     : c.z() - 3.0f * (d - lidRadius);
  float zl = smoothMax(z, sphere, 0.3f);
  const Opening op = eyeOpening(a, side, x);
  if (op.height > 0.0f) {
    const float up = op.upper - lids.closeUpper * op.height;
    const float lo = op.lower + lids.raiseLower * op.height;
    const float eps = 0.07f;
    const float m = smoothstep(lo, lo + eps, y) * smoothstep(up, up - eps, y);
    zl += m * ((c.z() + 0.25f) - zl);
  }
  return zl;
}

}  // namespace

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float bump(float dx, float dy) {
  const float q = 1.0f - dx * dx - dy * dy;
  return q > 0.0f ? q * q * q : 0.0f;
}

float smoothMax(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::max(a, b) + h * h * k * 0.25f;
}

Anatomy makeAnatomy(std::uint32_t seed) {
  Anatomy a;
  auto vary = [seed](std::uint32_t key, float amount) { return 1.0f + amount * hashUnit(seed, key); };
  a.halfWidth *= vary(1, 0.03f);
  a.frontDepth *= vary(2, 0.02f);
  a.crownHeight *= vary(3, 0.02f);
  a.noseProtrusion *= vary(4, 0.08f);
  a.alaX *= vary(5, 0.06f);
  a.mouthHalfWidth *= vary(6, 0.05f);
  a.lipFullness *= vary(7, 0.15f);
  a.chinProminence *= vary(8, 0.15f);
  a.socketDepth *= vary(9, 0.08f);
  return a;
}

Opening eyeOpening(const Anatomy& a, int side, float x) {
  const float u = (x - side * a.eyeX) / a.openingHalfWidth;
  if (std::abs(u) >= 1.0f) return {};
  const float f = 1.0f - u * u;
  Opening op;
  op.upper = a.eyeY + a.openingUpper * f;
  op.lower = a.eyeY - a.openingLower * f;
  op.height = op.upper - op.lower;
  return op;
}

float lidSlide(const Anatomy& a, int side, const Vec3f& base, const LidState& lids) {
  if (base.z() <= 0.0f) return 0.0f;
  const Opening op = eyeOpening(a, side, base.x());
  if (op.height <= 0.0f) return 0.0f;
  const float du = -lids.closeUpper * op.height;
  const float dl = lids.raiseLower * op.height;
  const float y = base.y();
  constexpr float kUpperBand = 1.0f, kLowerBand = 0.8f;
  float slide;
  if (y >= op.upper)
    slide = du * (1.0f - smoothstep(op.upper, op.upper + kUpperBand, y));
  else if (y <= op.lower)
    slide = dl * (1.0f - smoothstep(op.lower, op.lower - kLowerBand, y));
  else
    slide = dl + (du - dl) * (y - op.lower) / op.height;
  return slide * smoothstep(0.5f, 4.0f, base.z());
}

SkinGrid makeSkinGrid(const Anatomy& a, int columns) {
  SkinGrid g;
  g.columns = columns;
  g.rows = static_cast<int>(std::lround(1.25 * columns));
  const double thetaEnd = 0.5 * kPi + (a.centreY - a.neckCutY) / a.crownHeight;
  g.base.reserve(static_cast<std::size_t>(g.rows * g.columns + 1));
  for (int i = 0; i < g.rows; ++i) {
    const double theta = rowPolarAngle(static_cast<double>(i) / g.rows, thetaEnd);
    for (int j = 0; j < columns; ++j) {
      const double s = -1.0 + 2.0 * j / columns;
      g.base.push_back(basePoint(a, theta, columnAngle(s)));
    }
  }
  g.base.emplace_back(0.0f, a.centreY + a.crownHeight, 0.0f);
  return g;
}

Vec3f sculpt(const Anatomy& a, const Vec3f& base, const FaceState& state) {
  Vec3f p = base;
  const float x = base.x(), y = base.y();
  const float front = smoothstep(0.5f, 4.0f, base.z());
  if (front > 0.0f) {
    float z = base.z() + front * faceRelief(a, x, y);
    if (base.z() > 3.0f) {
      z = eyeRegion(a, 1, x, y, z, state.left);
      z = eyeRegion(a, -1, x, y, z, state.right);
    }
    p.z() = z;
  }
  // Ears: a rim with a hollow (concha), pushed out of the sides.
  const float sideWeight = smoothstep(4.5f, 6.5f, std::abs(x));
  if (sideWeight > 0.0f) {
    const float ear = 1.3f * bump((y - a.earY) / 3.0f, (base.z() - a.earZ) / 1.6f) -
                      0.6f * bump((y - (a.earY - 0.2f)) / 1.3f, (base.z() - (a.earZ + 0.2f)) / 0.8f);
    p.x() += (x > 0.0f ? 1.0f : -1.0f) * sideWeight * ear;
  }
  return p;
}

std::vector<Vec3f> sculptSkin(const Anatomy& a, const SkinGrid& grid, const FaceState& state) {
  std::vector<Vec3f> out(grid.base.size());
  for (std::size_t i = 0; i < grid.base.size(); ++i) {
    Vec3f b = grid.base[i];
    b.y() += lidSlide(a, 1, b, state.left) + lidSlide(a, -1, b, state.right);
    out[i] = sculpt(a, b, state);
  }
  return out;
}

void addSkinTopology(const SkinGrid& grid, mesh::Mesh& mesh) {
  const int nc = grid.columns, nr = grid.rows;
  const auto uvBase = static_cast<std::uint32_t>(mesh.uvs.size());
  // (nc + 1) UV columns per row: column nc repeats column 0's vertices at u = 1 (the back seam).
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j <= nc; ++j)
      mesh.uvs.emplace_back(static_cast<float>(j) / nc, static_cast<float>(i) / nr);
  const auto crownUv = static_cast<std::uint32_t>(mesh.uvs.size());
  for (int j = 0; j < nc; ++j) mesh.uvs.emplace_back((j + 0.5f) / nc, 1.0f);
  auto uv = [&](int i, int j) { return uvBase + static_cast<std::uint32_t>(i * (nc + 1) + j); };
  // Counter-clockwise seen from outside: +column is towards +x at the front, +row is up.
  for (int i = 0; i + 1 < nr; ++i)
    for (int j = 0; j < nc; ++j)
      mesh.addFace({grid.vertex(i, j), grid.vertex(i, j + 1), grid.vertex(i + 1, j + 1), grid.vertex(i + 1, j)},
                   {uv(i, j), uv(i, j + 1), uv(i + 1, j + 1), uv(i + 1, j)}, {}, 0);
  for (int j = 0; j < nc; ++j)
    mesh.addFace({grid.vertex(nr - 1, j), grid.vertex(nr - 1, j + 1), grid.crown()},
                 {uv(nr - 1, j), uv(nr - 1, j + 1), crownUv + static_cast<std::uint32_t>(j)}, {}, 0);
}

}  // namespace ira::face::synthetic
