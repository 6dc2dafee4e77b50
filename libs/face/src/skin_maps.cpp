#include "ira/face/skin_maps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/image/filter.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "ira/mesh/uv_raster.h"

namespace ira::face {
namespace {

constexpr int kRegions = 12;
enum Region { kForehead, kBrowL, kBrowR, kEyeL, kEyeR, kNose, kCheekL, kCheekR, kMouth, kChin,
              kJawL, kJawR };

// Per-region multipliers and pore parameters (see skin_maps.h).
struct RegionSkin {
  float melanin, hemoglobin, poreDensity, poreRadiusMm, specular;
};
constexpr RegionSkin kRegionSkin[kRegions] = {
    {1.0f, 0.95f, 0.8f, 0.06f, 1.1f},   // forehead (T-zone, oilier)
    {1.25f, 0.95f, 0.5f, 0.05f, 1.0f},  // brow_L
    {1.25f, 0.95f, 0.5f, 0.05f, 1.0f},  // brow_R
    {1.3f, 1.1f, 0.0f, 0.05f, 1.0f},    // eye_L (eyelids: no pores)
    {1.3f, 1.1f, 0.0f, 0.05f, 1.0f},    // eye_R
    {1.0f, 1.4f, 1.6f, 0.09f, 1.1f},    // nose
    {1.0f, 1.35f, 1.2f, 0.08f, 1.0f},   // cheek_L
    {1.0f, 1.35f, 1.2f, 0.08f, 1.0f},   // cheek_R
    {0.6f, 3.0f, 0.0f, 0.05f, 0.9f},    // mouth (lips)
    {1.0f, 1.1f, 1.0f, 0.07f, 1.05f},   // chin
    {1.0f, 1.0f, 0.7f, 0.06f, 1.0f},    // jaw_L
    {1.0f, 1.0f, 0.7f, 0.06f, 1.0f},    // jaw_R
};
constexpr RegionSkin kGenericSkin = {1.0f, 1.1f, 1.0f, 0.07f, 1.0f};
constexpr float kMaxRegionPoreDensity = 1.6f;
constexpr float kBasePoreSpacingMm = 0.5f;  // at density 1

// ---- Noise ----------------------------------------------------------------------------------
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return x;
}
std::uint32_t hash3(std::int32_t a, std::int32_t b, std::uint32_t seed) {
  return hash(static_cast<std::uint32_t>(a) * 0x9E3779B1U ^ hash(static_cast<std::uint32_t>(b) + seed));
}
float unit(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }

// Smooth value noise in [-1, 1] at p (units of the lattice).
float valueNoise(float x, float y, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const auto v = [&](int dx, int dy) { return unit(hash3(ix + dx, iy + dy, seed)) * 2.0f - 1.0f; };
  return (v(0, 0) * (1 - tx) + v(1, 0) * tx) * (1 - ty) + (v(0, 1) * (1 - tx) + v(1, 1) * tx) * ty;
}

// Fractal sum of 4 octaves, roughly in [-1, 1]; `scale` = lattice period of the first octave.
float fbm(float x, float y, float scale, std::uint32_t seed) {
  float sum = 0, amp = 0.5f, f = 1.0f / scale;
  for (int o = 0; o < 4; ++o) {
    sum += amp * valueNoise(x * f, y * f, seed + 101u * o);
    amp *= 0.5f;
    f *= 2.0f;
  }
  return sum / 0.9375f;
}

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// Narrow periodic groove in [0,1]: 1 at t = 0 mod 1. `sharpness` = cosine power.
float groove(float t, float sharpness) {
  const float c = 0.5f + 0.5f * std::cos(2.0f * static_cast<float>(kPi) * t);
  return std::pow(c, sharpness);
}

// Fades a groove family out as its spacing (texels) approaches the Nyquist limit.
float spacingFade(float spacingTexels) { return smoothstep(2.0f, 5.0f, spacingTexels); }

// ---- Layout geometry --------------------------------------------------------------------------
struct Layout {
  mesh::UvRaster raster;
  std::vector<float> faceMmPerTexel;  // #F
  float mmPerTexel = 0;               // area-weighted mean
  // Local scale at texel i (mean where not covered).
  float scaleAt(std::size_t i) const {
    const int f = raster.face[i];
    return f >= 0 ? faceMmPerTexel[static_cast<std::size_t>(f)] : mmPerTexel;
  }
};

Layout makeLayout(const mesh::Mesh& mesh, int size) {
  IRA_CHECK(mesh.hasUvs(), "skin maps need a mesh with UVs");
  IRA_CHECK(size >= 8, "skin map size must be >= 8");
  Layout layout;
  layout.raster = mesh::rasterizeUvLayout(mesh, size, size, {.padding = 2});
  layout.faceMmPerTexel.assign(mesh.faceCount(), 0.0f);
  double sum3d = 0, sumUv = 0;
  const double texels2 = static_cast<double>(size) * size;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    double a3 = 0, auv = 0;
    const std::uint32_t c0 = mesh.corner(f, 0);
    if (mesh.cornerUv[c0] == mesh::kNoIndex) continue;
    for (std::uint32_t k = 1; k + 1 < mesh.faceSize(f); ++k) {
      const std::uint32_t c1 = mesh.corner(f, k), c2 = mesh.corner(f, k + 1);
      if (mesh.cornerUv[c1] == mesh::kNoIndex || mesh.cornerUv[c2] == mesh::kNoIndex) continue;
      const Vec3f& p0 = mesh.positions[mesh.cornerPosition[c0]];
      const Vec3f e1 = mesh.positions[mesh.cornerPosition[c1]] - p0;
      const Vec3f e2 = mesh.positions[mesh.cornerPosition[c2]] - p0;
      a3 += 0.5 * e1.cross(e2).norm() * 100.0;  // cm² -> mm²
      const Vec2f& u0 = mesh.uvs[mesh.cornerUv[c0]];
      const Vec2f d1 = mesh.uvs[mesh.cornerUv[c1]] - u0, d2 = mesh.uvs[mesh.cornerUv[c2]] - u0;
      auv += 0.5 * std::abs(d1.x() * d2.y() - d1.y() * d2.x()) * texels2;
    }
    if (auv > 1e-12) layout.faceMmPerTexel[f] = static_cast<float>(std::sqrt(a3 / auv));
    sum3d += a3;
    sumUv += auv;
  }
  layout.mmPerTexel = sumUv > 0 ? static_cast<float>(std::sqrt(sum3d / sumUv)) : 0.1f;
  for (float& s : layout.faceMmPerTexel) {
    if (!(s > 0)) s = layout.mmPerTexel;
  }
  return layout;
}

// ---- Derived maps from height (shared by neutral and expression) -------------------------------
float occlusionOf(float heightMm, float poreDepthMm) {
  return std::clamp(-heightMm / std::max(poreDepthMm, 1e-6f), 0.0f, 1.0f);
}

void deriveFromHeight(const Layout& layout, const SkinMapParams& params, SkinMaps& maps) {
  const int n = params.size;
  maps.cavity = image::Image(n, n, 1, 1.0f);
  maps.normal = image::Image(n, n, 3, 0.0f);
  maps.normal.setChannelNames({"X", "Y", "Z"});
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const std::size_t i = layout.raster.index(x, y);
      float* nrm = maps.normal.pixel(x, y);
      if (layout.raster.face[i] < 0) {
        nrm[2] = 1.0f;
        continue;
      }
      const float h = maps.height.at(x, y);
      maps.cavity.at(x, y) = 1.0f - params.cavityStrength * occlusionOf(h, params.poreDepth);
      const float s = layout.scaleAt(i);
      const float dhdx = (maps.height.at(std::min(x + 1, n - 1), y) -
                          maps.height.at(std::max(x - 1, 0), y)) /
                         (static_cast<float>(std::min(x + 1, n - 1) - std::max(x - 1, 0)) * s);
      const float dhdrow = (maps.height.at(x, std::min(y + 1, n - 1)) -
                            maps.height.at(x, std::max(y - 1, 0))) /
                           (static_cast<float>(std::min(y + 1, n - 1) - std::max(y - 1, 0)) * s);
      // Rows go down, v goes up: dh/dv = -dh/drow.
      const Vec3f v = Vec3f(-dhdx, dhdrow, 1.0f).normalized();
      nrm[0] = v.x();
      nrm[1] = v.y();
      nrm[2] = v.z();
    }
  });
}

void albedoFromChromophores(SkinMaps& maps) {
  const SkinAlbedoLut& lut = defaultSkinAlbedoLut();
  const int n = maps.melanin.width();
  maps.albedo = image::Image(n, n, 3, 0.0f);
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const Vec3f a = lut.lookup(maps.melanin.at(x, y), maps.hemoglobin.at(x, y));
      float* p = maps.albedo.pixel(x, y);
      p[0] = a.x();
      p[1] = a.y();
      p[2] = a.z();
    }
  });
}

// ---- Pores ------------------------------------------------------------------------------------
struct Pore {
  float x = 0, y = 0;          // texel coordinates of the centre
  float invTwoSigma2 = 0;      // 1 / (2 sigma²), sigma in texels
  float depth = 0;             // mm (after prefiltering), 0 = no pore
};

}  // namespace

SkinMaps makeSkinMaps(const mesh::Mesh& mesh, const Eigen::MatrixXf* regionWeights,
                      const SkinMapParams& params) {
  if (regionWeights) {
    IRA_CHECK(regionWeights->rows() == static_cast<Eigen::Index>(mesh.vertexCount()) &&
                  regionWeights->cols() == kRegions,
              "region weights must be #V x 12");
  }
  const Layout layout = makeLayout(mesh, params.size);
  const mesh::UvRaster& r = layout.raster;
  const int n = params.size;
  const std::size_t texels = static_cast<std::size_t>(n) * n;
  const std::uint32_t seed = hash(params.seed * 0x51ED27u + 17u);

  // Per-texel region weights (normalised) and the blended regional skin.
  std::vector<std::array<float, kRegions>> weights(regionWeights ? texels : 0);
  std::vector<RegionSkin> skin(texels, kGenericSkin);
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const std::size_t i = r.index(x, y);
      if (!regionWeights || r.face[i] < 0) continue;
      std::array<float, kRegions> w{};
      float total = 0;
      for (int k = 0; k < 3; ++k) {
        const auto v = static_cast<Eigen::Index>(mesh.cornerPosition[r.corners[i][k]]);
        for (int g = 0; g < kRegions; ++g) w[g] += r.barycentric[i][k] * (*regionWeights)(v, g);
      }
      for (float& wg : w) {
        wg = std::max(wg, 0.0f);
        total += wg;
      }
      if (total < 1e-6f) continue;
      RegionSkin s{0, 0, 0, 0, 0};
      for (int g = 0; g < kRegions; ++g) {
        w[g] /= total;
        s.melanin += w[g] * kRegionSkin[g].melanin;
        s.hemoglobin += w[g] * kRegionSkin[g].hemoglobin;
        s.poreDensity += w[g] * kRegionSkin[g].poreDensity;
        s.poreRadiusMm += w[g] * kRegionSkin[g].poreRadiusMm;
        s.specular += w[g] * kRegionSkin[g].specular;
      }
      weights[i] = w;
      skin[i] = s;
    }
  });

  SkinMaps maps;
  maps.mmPerTexel = layout.mmPerTexel;
  maps.melanin = image::Image(n, n, 1, params.melanin);
  maps.hemoglobin = image::Image(n, n, 1, params.hemoglobin);
  maps.specular = image::Image(n, n, 1, 1.0f);
  maps.height = image::Image(n, n, 1, 0.0f);

  // --- Pores: one jittered candidate per cell of a grid sized for the densest region. ----------
  const float maxDensity = kMaxRegionPoreDensity * std::max(params.poreDensity, 0.0f);
  std::vector<Pore> pores;
  int cells = 0;
  float cellTexels = 1;
  int reach = 0;
  if (maxDensity > 0 && params.poreDepth > 0) {
    const float spacingMm = kBasePoreSpacingMm / std::sqrt(maxDensity);
    cellTexels = std::max(spacingMm / layout.mmPerTexel, 1.0f);
    cells = static_cast<int>(std::ceil(static_cast<float>(n) / cellTexels));
    pores.resize(static_cast<std::size_t>(cells) * cells);
    float maxReach = 0;
    parallelFor(0, static_cast<std::size_t>(cells), [&](std::size_t cyy) {
      const int cy = static_cast<int>(cyy);
      for (int cx = 0; cx < cells; ++cx) {
        const std::uint32_t h0 = hash3(cx, cy, seed);
        const float px = (static_cast<float>(cx) + unit(h0)) * cellTexels;
        const float py = (static_cast<float>(cy) + unit(hash(h0 ^ 0xA511E9B3u))) * cellTexels;
        const int tx = std::clamp(static_cast<int>(px), 0, n - 1);
        const int ty = std::clamp(static_cast<int>(py), 0, n - 1);
        const std::size_t i = r.index(tx, ty);
        if (r.face[i] < 0) continue;
        const RegionSkin& s = skin[i];
        const float density = s.poreDensity * params.poreDensity;
        if (unit(hash(h0 ^ 0x68E31DA4u)) >= density / maxDensity) continue;
        const float scale = layout.scaleAt(i);
        const float radiusMm = s.poreRadiusMm * params.poreSize * (0.6f + 0.8f * unit(hash(h0 + 3u)));
        const float sigmaPhys = 0.5f * radiusMm / scale;  // texels
        const float sigma = std::max(sigmaPhys, 0.5f);
        Pore& p = pores[static_cast<std::size_t>(cy) * cells + cx];
        p.x = px;
        p.y = py;
        p.invTwoSigma2 = 1.0f / (2.0f * sigma * sigma);
        p.depth = params.poreDepth * (0.5f + unit(hash(h0 + 5u))) * (sigmaPhys * sigmaPhys) /
                  (sigma * sigma);
      }
    });
    for (const Pore& p : pores) {
      if (p.depth > 0) maxReach = std::max(maxReach, 3.0f / std::sqrt(2.0f * p.invTwoSigma2));
    }
    reach = static_cast<int>(std::ceil(maxReach / cellTexels));
  }

  // Crow's feet: centroid of each eye region and the radius (texels) of its core (weight > 0.5),
  // lateral side away from the midline.
  struct Eye {
    Vec2f centre = Vec2f::Zero();
    float radius = 0;
    float lateral = 0;  // +1: lines on the +x side, -1: on the -x side, 0: no eye
  };
  std::array<Eye, 2> eyes;
  if (regionWeights) {
    std::array<double, 2> mass{}, sx{}, sy{}, core{};
    double midSum = 0, midMass = 0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const std::size_t i = r.index(x, y);
        if (r.coverage[i] != 1) continue;
        midSum += x;
        midMass += 1;
        for (int e = 0; e < 2; ++e) {
          const double w = weights[i][kEyeL + e];
          mass[e] += w;
          sx[e] += w * x;
          sy[e] += w * y;
          core[e] += w > 0.5 ? 1.0 : 0.0;
        }
      }
    }
    const double midX = midMass > 0 ? midSum / midMass : n * 0.5;
    for (int e = 0; e < 2; ++e) {
      if (mass[e] < 4.0) continue;
      const double cx = sx[e] / mass[e], cy = sy[e] / mass[e];
      eyes[e].centre = Vec2f(static_cast<float>(cx), static_cast<float>(cy));
      // The radius of a disc with the area where the eye region dominates (weight > 0.5).
      eyes[e].radius = static_cast<float>(std::sqrt(std::max(core[e], 1.0) / kPi));
      eyes[e].lateral = cx >= midX ? 1.0f : -1.0f;
    }
  }

  // --- Per texel: chromophores, height, specular. -------------------------------------------
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const std::size_t i = r.index(x, y);
      if (r.face[i] < 0) continue;
      const RegionSkin& s = skin[i];
      const float scale = layout.scaleAt(i);
      // Physical position (mm) for noise; the mean scale keeps noise continuous across faces.
      const float pxMm = (static_cast<float>(x) + 0.5f) * layout.mmPerTexel;
      const float pyMm = (static_cast<float>(y) + 0.5f) * layout.mmPerTexel;

      const float m = params.mottling;
      const float mel = params.melanin * s.melanin *
                        (1.0f + m * (0.12f * fbm(pxMm, pyMm, 12.0f, seed + 11u) +
                                     0.06f * fbm(pxMm, pyMm, 2.5f, seed + 12u)));
      const float hb = params.hemoglobin * s.hemoglobin *
                       (1.0f + m * (0.2f * fbm(pxMm, pyMm, 18.0f, seed + 13u) +
                                    0.08f * fbm(pxMm, pyMm, 3.0f, seed + 14u)));
      maps.melanin.at(x, y) = std::clamp(mel, 0.0f, 1.0f);
      maps.hemoglobin.at(x, y) = std::clamp(hb, 0.0f, 1.0f);

      float h = 0;
      // Pores.
      if (!pores.empty()) {
        const int cx = static_cast<int>((static_cast<float>(x) + 0.5f) / cellTexels);
        const int cy = static_cast<int>((static_cast<float>(y) + 0.5f) / cellTexels);
        for (int qy = std::max(cy - reach, 0); qy <= std::min(cy + reach, cells - 1); ++qy) {
          for (int qx = std::max(cx - reach, 0); qx <= std::min(cx + reach, cells - 1); ++qx) {
            const Pore& p = pores[static_cast<std::size_t>(qy) * cells + qx];
            if (p.depth <= 0) continue;
            const float dx = static_cast<float>(x) + 0.5f - p.x, dy = static_cast<float>(y) + 0.5f - p.y;
            const float e = (dx * dx + dy * dy) * p.invTwoSigma2;
            if (e < 4.5f) h -= p.depth * std::exp(-e);
          }
        }
      }
      // Micro-relief: two families of furrows crossing at ~70 degrees, 0.4 mm apart.
      if (params.microReliefDepth > 0) {
        const float spacing = 0.4f;
        const float fade = spacingFade(spacing / scale);
        if (fade > 0) {
          const float wob = 0.15f * fbm(pxMm, pyMm, 1.5f, seed + 21u);
          const float t1 = (0.819f * pxMm + 0.574f * pyMm) / spacing + wob;
          const float t2 = (0.819f * pxMm - 0.574f * pyMm) / spacing - wob;
          const float a1 = 0.5f + 0.5f * fbm(pxMm, pyMm, 3.0f, seed + 22u);
          const float a2 = 0.5f + 0.5f * fbm(pxMm, pyMm, 3.0f, seed + 23u);
          h -= params.microReliefDepth * fade * (a1 * groove(t1, 6.0f) + a2 * groove(t2, 6.0f));
        }
      }
      if (regionWeights && params.fineLineDepth > 0) {
        const auto& w = weights[i];
        // Forehead lines: horizontal, ~7 mm apart, broken up along their length.
        const float fw = w[kForehead];
        if (fw > 0.01f) {
          const float spacing = 7.0f;
          const float t = (pyMm + 1.5f * fbm(pxMm, 0.0f, 25.0f, seed + 31u)) / spacing;
          const float along = smoothstep(-0.2f, 0.5f, fbm(pxMm, pyMm, 15.0f, seed + 32u));
          const float sharp = std::clamp(spacing / scale / 3.0f, 4.0f, 60.0f);
          h -= params.fineLineDepth * fw * along * groove(t, sharp);
        }
        // Crow's feet: radial lines on the outer side of each eye.
        for (const Eye& eye : eyes) {
          if (eye.lateral == 0) continue;
          const Vec2f d = Vec2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) - eye.centre;
          const float dist = d.norm();
          if (dist < 1e-3f) continue;
          const float side = smoothstep(0.2f, 0.7f, eye.lateral * d.x() / dist);
          // From the eye region's edge outwards for about 15 mm (crow's feet reach 1-2 cm
          // beyond the outer canthus).
          const float outsideMm = (dist - eye.radius) * layout.mmPerTexel;
          const float ring = smoothstep(0.0f, 3.0f, outsideMm) * (1.0f - smoothstep(9.0f, 16.0f, outsideMm));
          const float mask = side * ring * (1.0f - w[kMouth] - w[kNose]);
          if (mask <= 0) continue;
          const float angle = std::atan2(d.y(), eye.lateral * d.x());
          const float arcSpacingMm = 2.5f;
          const float t = angle * (eye.radius * 1.3f * layout.mmPerTexel) / arcSpacingMm +
                          0.3f * fbm(pxMm, pyMm, 6.0f, seed + 41u);
          const float sharp = std::clamp(arcSpacingMm / scale / 3.0f, 4.0f, 40.0f);
          h -= params.fineLineDepth * 0.8f * mask * groove(t, sharp);
        }
      }
      maps.height.at(x, y) = h;
      maps.specular.at(x, y) =
          s.specular * (1.0f - params.specularOcclusion * occlusionOf(h, params.poreDepth));
    }
  });

  deriveFromHeight(layout, params, maps);
  albedoFromChromophores(maps);
  return maps;
}

SkinMaps makeExpressionSkinMaps(const SkinMaps& neutralMaps, const mesh::Mesh& neutralMesh,
                                const std::vector<Vec3f>& posedPositions,
                                const SkinMapParams& params) {
  IRA_CHECK(posedPositions.size() == neutralMesh.vertexCount(),
            "posed positions must have one entry per neutral vertex");
  const int n = params.size;
  IRA_CHECK(neutralMaps.height.width() == n && neutralMaps.height.height() == n &&
                neutralMaps.hemoglobin.width() == n && neutralMaps.melanin.width() == n &&
                neutralMaps.specular.width() == n,
            "neutral maps must be params.size square");
  const Layout layout = makeLayout(neutralMesh, n);
  const mesh::UvRaster& r = layout.raster;

  // Per-vertex UV metric tensors (xx, xy, yy) of the neutral and posed surface, UV-area weighted.
  const std::size_t nv = neutralMesh.vertexCount();
  std::vector<Vec3f> metric0(nv, Vec3f::Zero()), metric1(nv, Vec3f::Zero());
  std::vector<float> weightSum(nv, 0.0f);
  const auto metricOf = [](const Vec3f& e1, const Vec3f& e2, const Eigen::Matrix2f& uvInverse) {
    Eigen::Matrix<float, 3, 2> e;
    e.col(0) = e1;
    e.col(1) = e2;
    const Eigen::Matrix<float, 3, 2> j = e * uvInverse;
    const Eigen::Matrix2f g = j.transpose() * j;
    return Vec3f(g(0, 0), g(0, 1), g(1, 1));
  };
  for (std::size_t f = 0; f < neutralMesh.faceCount(); ++f) {
    const std::uint32_t c0 = neutralMesh.corner(f, 0);
    for (std::uint32_t k = 1; k + 1 < neutralMesh.faceSize(f); ++k) {
      const std::uint32_t c[3] = {c0, neutralMesh.corner(f, k), neutralMesh.corner(f, k + 1)};
      if (neutralMesh.cornerUv[c[0]] == mesh::kNoIndex || neutralMesh.cornerUv[c[1]] == mesh::kNoIndex ||
          neutralMesh.cornerUv[c[2]] == mesh::kNoIndex) {
        continue;
      }
      Eigen::Matrix2f uv;
      uv.col(0) = neutralMesh.uvs[neutralMesh.cornerUv[c[1]]] - neutralMesh.uvs[neutralMesh.cornerUv[c[0]]];
      uv.col(1) = neutralMesh.uvs[neutralMesh.cornerUv[c[2]]] - neutralMesh.uvs[neutralMesh.cornerUv[c[0]]];
      const float det = uv.determinant();
      if (std::abs(det) < 1e-12f) continue;
      const Eigen::Matrix2f inv = uv.inverse();
      const std::uint32_t v[3] = {neutralMesh.cornerPosition[c[0]], neutralMesh.cornerPosition[c[1]],
                                  neutralMesh.cornerPosition[c[2]]};
      const Vec3f g0 = metricOf(neutralMesh.positions[v[1]] - neutralMesh.positions[v[0]],
                                neutralMesh.positions[v[2]] - neutralMesh.positions[v[0]], inv);
      const Vec3f g1 = metricOf(posedPositions[v[1]] - posedPositions[v[0]],
                                posedPositions[v[2]] - posedPositions[v[0]], inv);
      const float a = 0.5f * std::abs(det);
      for (std::uint32_t vi : v) {
        metric0[vi] += a * g0;
        metric1[vi] += a * g1;
        weightSum[vi] += a;
      }
    }
  }

  SkinMaps maps = neutralMaps;
  image::Image compression(n, n, 1, 0.0f);  // w in [0,1]
  image::Image stretch(n, n, 1, 0.0f);
  std::vector<Vec2f> direction(static_cast<std::size_t>(n) * n, Vec2f(1, 0));  // image space
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const std::size_t i = r.index(x, y);
      if (r.face[i] < 0) continue;
      // Weighted sums interpolate like means: the common factor cancels in the eigenproblem.
      const Vec3f m0 = r.interpolateVertexAttribute(neutralMesh, metric0, x, y);
      const Vec3f m1 = r.interpolateVertexAttribute(neutralMesh, metric1, x, y);
      Eigen::Matrix2f g0, g1;
      g0 << m0[0], m0[1], m0[1], m0[2];
      g1 << m1[0], m1[1], m1[1], m1[2];
      if (!(g0.determinant() > 0)) continue;
      // Generalised eigenproblem g1 v = lambda g0 v via the Cholesky factor of g0.
      const Eigen::Matrix2f l = g0.llt().matrixL();
      const Eigen::Matrix2f li = l.inverse();
      const Eigen::Matrix2f a = li * g1 * li.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> eig(a);
      const float lmin = std::max(eig.eigenvalues()[0], 0.0f);
      const float lmax = std::max(eig.eigenvalues()[1], 0.0f);
      const float s1 = std::sqrt(lmin);
      const float area = std::sqrt(lmin * lmax);
      compression.at(x, y) = smoothstep(0.02f, params.fullCompression, 1.0f - s1);
      stretch.at(x, y) = smoothstep(0.02f, 0.3f, area - 1.0f);
      Vec2f d = li.transpose() * eig.eigenvectors().col(0);  // UV direction of s1
      Vec2f img(d.x(), -d.y());                                   // v up -> rows down
      if (img.squaredNorm() > 0) img.normalize();
      if (img.x() < 0 || (img.x() == 0 && img.y() < 0)) img = -img;
      direction[i] = img;
    }
  });

  // Redness rim: compression blurred by rimWidth, minus the compressed core. The blur runs at a
  // reduced resolution so that its sigma stays a few texels.
  image::Image rim(n, n, 1, 0.0f);
  if (params.rednessRim > 0 && compression.values() != rim.values()) {
    const float sigmaTexels = params.rimWidth / layout.mmPerTexel;
    int factor = 1;
    while (sigmaTexels / static_cast<float>(factor) > 4.0f && n / (factor * 2) >= 8) factor *= 2;
    const int m = n / factor;
    image::Image small = image::resize(compression, m, m);
    small = image::gaussianBlur(small, sigmaTexels / static_cast<float>(factor));
    const image::Image blurred = image::resize(small, n, n, image::Interpolation::kBilinear);
    for (std::size_t k = 0; k < rim.valueCount(); ++k) {
      rim.values()[k] = std::max(blurred.values()[k] - compression.values()[k], 0.0f);
    }
  }

  const std::uint32_t seed = hash(params.seed * 0x51ED27u + 99u);
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t yy) {
    const int y = static_cast<int>(yy);
    for (int x = 0; x < n; ++x) {
      const std::size_t i = r.index(x, y);
      if (r.face[i] < 0) continue;
      const float w = compression.at(x, y);
      const float st = stretch.at(x, y);
      const float rm = rim.at(x, y);
      if (w == 0 && st == 0 && rm == 0) continue;  // unchanged texel: keep neutral values exactly
      const float scale = layout.scaleAt(i);
      const float pxMm = (static_cast<float>(x) + 0.5f) * layout.mmPerTexel;
      const float pyMm = (static_cast<float>(y) + 0.5f) * layout.mmPerTexel;
      float h = neutralMaps.height.at(x, y);
      const float occ0 = occlusionOf(h, params.poreDepth);
      if (w > 0) {
        // Groove phase measured from the centres of the 2x2 nearest cells (4 spacings wide, each
        // with a random phase), blended: a phase p.d from one global origin would fan out into
        // fringes wherever the direction field turns.
        const Vec2f& d = direction[i];
        const float cell = 4.0f * params.wrinkleSpacing;
        const float gx = pxMm / cell - 0.5f, gy = pyMm / cell - 0.5f;
        const float fx = std::floor(gx), fy = std::floor(gy);
        const float wob = 0.35f * fbm(pxMm, pyMm, 4.0f, seed + 1u);
        const float sharp = std::clamp(params.wrinkleSpacing / scale / 3.0f, 2.0f, 12.0f);
        float g = 0, gw = 0;
        for (int k = 0; k < 4; ++k) {
          const float cx = fx + static_cast<float>(k & 1), cy = fy + static_cast<float>(k >> 1);
          const float bw = (1.0f - std::abs(gx - cx)) * (1.0f - std::abs(gy - cy));
          const float phase = unit(hash3(static_cast<std::int32_t>(cx), static_cast<std::int32_t>(cy), seed));
          const float t = (d.x() * (pxMm - (cx + 0.5f) * cell) + d.y() * (pyMm - (cy + 0.5f) * cell)) /
                              params.wrinkleSpacing + phase + wob;
          g += bw * bw * groove(t, sharp);
          gw += bw * bw;
        }
        const float along = 0.6f + 0.4f * fbm(pxMm, pyMm, 3.0f, seed + 2u);
        h = h * (1.0f + 0.5f * w) - params.wrinkleDepth * w * along * (g / gw) *
                                        spacingFade(params.wrinkleSpacing / scale);
      }
      maps.height.at(x, y) = h;
      maps.specular.at(x, y) = neutralMaps.specular.at(x, y) *
                               (1.0f - params.specularOcclusion * occlusionOf(h, params.poreDepth)) /
                               (1.0f - params.specularOcclusion * occ0);
      maps.hemoglobin.at(x, y) =
          std::clamp(neutralMaps.hemoglobin.at(x, y) * (1.0f - params.blanching * w) *
                         (1.0f - params.stretchBlanching * st) * (1.0f + params.rednessRim * rm),
                     0.0f, 1.0f);
    }
  });
  deriveFromHeight(layout, params, maps);
  albedoFromChromophores(maps);
  return maps;
}

Status saveSkinMaps(const std::filesystem::path& dir, const SkinMaps& maps) {
  const auto scaled = [](const image::Image& im, float mul, float add) {
    image::Image out = im;
    for (float& v : out.values()) v = v * mul + add;
    return out;
  };
  const image::SaveOptions linear{.colorSpace = image::ColorSpace::kLinear};
  IRA_TRY(image::saveImage(dir / "melanin.exr", maps.melanin));
  IRA_TRY(image::saveImage(dir / "hemoglobin.exr", maps.hemoglobin));
  IRA_TRY(image::saveImage(dir / "albedo.exr", maps.albedo));
  IRA_TRY(image::saveImage(dir / "specular.exr", maps.specular));
  IRA_TRY(image::saveImage(dir / "cavity.exr", maps.cavity));
  IRA_TRY(image::saveImage(dir / "height.exr", maps.height));
  IRA_TRY(image::saveImage(dir / "normal.exr", maps.normal));
  IRA_TRY(image::saveImage(dir / "albedo.png", maps.albedo));
  IRA_TRY(image::saveImage(dir / "normal.png", scaled(maps.normal, 0.5f, 0.5f), linear));
  IRA_TRY(image::saveImage(dir / "melanin.png", scaled(maps.melanin, 1.0f / 0.2f, 0.0f), linear));
  IRA_TRY(image::saveImage(dir / "hemoglobin.png", scaled(maps.hemoglobin, 1.0f / 0.1f, 0.0f), linear));
  IRA_TRY(image::saveImage(dir / "specular.png", scaled(maps.specular, 1.0f / 1.2f, 0.0f), linear));
  IRA_TRY(image::saveImage(dir / "cavity.png", maps.cavity, linear));
  IRA_TRY(image::saveImage(dir / "height.png", scaled(maps.height, 1.0f / 0.1f, 0.5f), linear));
  return {};
}

}  // namespace ira::face
