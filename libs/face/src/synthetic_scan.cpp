#include "ira/face/synthetic_scan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/image/image_io.h"
#include "ira/image/pin_bilinear_samples.h"
#include "ira/image/sampling.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/uv_raster.h"

namespace ira::face {
namespace {

constexpr int kGutter = 2;

// SplitMix64 for reproducible landmark noise on every platform.
class NoiseRng {
 public:
  explicit NoiseRng(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
  }
  // Two independent standard normals (Box-Muller).
  Vec2d gaussian2() {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double t = 2.0 * kPi * uniform();
    return {r * std::cos(t), r * std::sin(t)};
  }

 private:
  std::uint64_t state_;
};

// Scan UV -> image position (sampling.h convention).
Vec2f uvToPixel(const Vec2f& uv, int w, int h) { return {uv.x() * w, (1.0f - uv.y()) * h}; }

// RGB of an albedo (1, 3 or 4 channels) at canonical uv, bilinear, border clamped.
Vec3f sampleRgb(const image::Image& img, const Vec2f& uv) {
  const Vec2f p = uvToPixel(uv, img.width(), img.height());
  float v[4] = {0, 0, 0, 0};
  if (img.channels() == 1) {
    image::sample(img, p.x(), p.y(), v);
    return Vec3f::Constant(v[0]);
  }
  image::sample(img, p.x(), p.y(), v);
  return {v[0], v[1], v[2]};
}

void checkAlbedo(const image::Image& albedo) {
  IRA_CHECK(!albedo.empty(), "albedo source must be non-empty");
  IRA_CHECK(albedo.channels() == 1 || albedo.channels() == 3 || albedo.channels() == 4,
            "albedo source must have 1, 3 or 4 channels, got " + std::to_string(albedo.channels()));
}

std::string pair(float x, float y) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%.9g, %.9g]", x, y);
  return buffer;
}

}  // namespace

SyntheticScan makeSyntheticScan(const mesh::Mesh& canonical, const std::vector<Vec3f>& posedPositions,
                                const image::Image& canonicalAlbedo, const image::Image* canonicalSpecular,
                                std::span<const std::uint32_t> landmarks, std::size_t faceBegin,
                                std::size_t faceEnd, const SyntheticScanParams& params) {
  IRA_CHECK(canonical.hasUvs(), "the canonical mesh must have UVs");
  {
    const Status valid = canonical.validate();
    IRA_CHECK(valid.ok(), "canonical mesh invalid: " + (valid.ok() ? std::string() : valid.error().message()));
  }
  IRA_CHECK(posedPositions.size() == canonical.vertexCount(),
            "posedPositions has " + std::to_string(posedPositions.size()) + " entries, the mesh " +
                std::to_string(canonical.vertexCount()) + " vertices");
  checkAlbedo(canonicalAlbedo);
  IRA_CHECK(canonicalSpecular == nullptr || !canonicalSpecular->empty(), "canonicalSpecular must be null or non-empty");
  IRA_CHECK(faceBegin <= faceEnd && faceEnd <= canonical.faceCount(), "face range outside the mesh");
  IRA_CHECK(params.size >= 1 && params.size <= 16384, "scan size must be in [1, 16384]");
  IRA_CHECK(params.landmarkNoisePixels >= 0.0f && std::isfinite(params.landmarkNoisePixels),
            "landmarkNoisePixels must be finite and >= 0");
  for (std::uint32_t v : landmarks) IRA_CHECK(v < canonical.vertexCount(), "landmark vertex index out of range");

  SyntheticScan scan;
  scan.distortion = ScanDistortion::random(params.seed, params.distortionAmplitude, params.maxFrequency);
  const int n = params.size;

  // The posed mesh in the scan layout: same topology, posed positions, distorted UVs.
  mesh::Mesh posed = canonical;
  posed.positions = posedPositions;
  for (Vec2f& uv : posed.uvs) uv = scan.distortion.apply(uv);
  const std::vector<Vec3f> normals = mesh::vertexNormals(posed);
  const mesh::UvRaster raster =
      mesh::rasterizeUvLayout(posed, n, n, {.faceBegin = faceBegin, .faceEnd = faceEnd, .padding = kGutter});

  scan.albedo = image::Image(n, n, 3);
  scan.specular = image::Image(n, n, 1);
  scan.normal = image::Image(n, n, 3);
  scan.position = image::Image(n, n, 3);
  scan.mask = image::Image(n, n, 1);
  scan.canonicalUv = image::Image(n, n, 2);
  scan.canonicalUv.setChannelNames({"u", "v"});

  parallelForRange(0, static_cast<std::size_t>(n), [&](std::size_t y0, std::size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < n; ++x) {
        const std::size_t i = raster.index(x, y);
        if (raster.face[i] < 0) continue;
        const auto& c = raster.corners[i];
        const Vec3f& b = raster.barycentric[i];
        const Vec3f p = raster.interpolateVertexAttribute(posed, posedPositions, x, y);
        Vec3f nrm = raster.interpolateVertexAttribute(posed, normals, x, y);
        const float len = nrm.norm();
        nrm = len > 0.0f ? Vec3f(nrm / len) : Vec3f(0, 0, 1);
        const Vec2f uv = canonical.uvs[canonical.cornerUv[c[0]]] * b[0] +
                         canonical.uvs[canonical.cornerUv[c[1]]] * b[1] +
                         canonical.uvs[canonical.cornerUv[c[2]]] * b[2];
        const Vec3f rgb = sampleRgb(canonicalAlbedo, uv);
        float spec = 1.0f;
        if (canonicalSpecular != nullptr) {
          const Vec2f sp = uvToPixel(uv, canonicalSpecular->width(), canonicalSpecular->height());
          spec = image::sampleChannel(*canonicalSpecular, sp.x(), sp.y(), 0);
        }
        for (int k = 0; k < 3; ++k) {
          scan.position.at(x, y, k) = p[k];
          scan.normal.at(x, y, k) = nrm[k];
          scan.albedo.at(x, y, k) = rgb[k];
        }
        scan.canonicalUv.at(x, y, 0) = uv.x();
        scan.canonicalUv.at(x, y, 1) = uv.y();
        scan.specular.at(x, y, 0) = spec;
        scan.mask.at(x, y, 0) = raster.coverage[i] == 1 ? 1.0f : 0.0f;
      }
    }
  }, 16);

  if (params.pinVertexPositions) {
    // Every scanned corner's vertex, seen at its scan UV (seams give a vertex several points).
    std::vector<Vec2f> points;
    std::vector<float> values;
    for (std::size_t f = faceBegin; f < faceEnd; ++f) {
      for (std::uint32_t k = 0; k < posed.faceSize(f); ++k) {
        const std::uint32_t corner = posed.corner(f, k);
        if (posed.cornerUv[corner] == mesh::kNoIndex) continue;
        points.push_back(uvToPixel(posed.uvs[posed.cornerUv[corner]], n, n));
        const Vec3f& p = posedPositions[posed.cornerPosition[corner]];
        values.insert(values.end(), {p.x(), p.y(), p.z()});
      }
    }
    image::pinBilinearSamples(scan.position, points, values);
  }

  // Landmarks: the first corner of a scanned face at each landmark vertex.
  std::vector<std::uint32_t> firstCorner(canonical.vertexCount(), mesh::kNoIndex);
  for (std::size_t f = faceBegin; f < faceEnd; ++f) {
    for (std::uint32_t k = 0; k < canonical.faceSize(f); ++k) {
      const std::uint32_t corner = canonical.corner(f, k);
      std::uint32_t& slot = firstCorner[canonical.cornerPosition[corner]];
      if (slot == mesh::kNoIndex && canonical.cornerUv[corner] != mesh::kNoIndex) slot = corner;
    }
  }
  NoiseRng rng(0xA11D4A2Cull ^ (static_cast<std::uint64_t>(params.seed) << 24));
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const std::uint32_t corner = firstCorner[landmarks[i]];
    if (corner == mesh::kNoIndex) continue;
    ScanLandmark l;
    l.index = static_cast<int>(i);
    l.truePixel = uvToPixel(posed.uvs[posed.cornerUv[corner]], n, n);
    const Vec2d noise = rng.gaussian2() * params.landmarkNoisePixels;
    l.pixel = l.truePixel + noise.cast<float>();
    scan.landmarks.push_back(l);
  }
  return scan;
}

SyntheticScan distortRealScan(const image::Image& albedoSource, const image::Image& normalSource,
                              const SyntheticScanParams& params) {
  checkAlbedo(albedoSource);
  IRA_CHECK(!normalSource.empty() && normalSource.channels() >= 3, "normal source must be non-empty with >= 3 channels");
  IRA_CHECK(params.size >= 1 && params.size <= 16384, "scan size must be in [1, 16384]");
  SyntheticScan scan;
  scan.distortion = ScanDistortion::random(params.seed, params.distortionAmplitude, params.maxFrequency);
  const int n = params.size;
  scan.albedo = image::Image(n, n, 3);
  scan.normal = image::Image(n, n, 3);
  scan.mask = image::Image(n, n, 1, 1.0f);
  scan.canonicalUv = image::Image(n, n, 2);
  scan.canonicalUv.setChannelNames({"u", "v"});
  parallelForRange(0, static_cast<std::size_t>(n), [&](std::size_t y0, std::size_t y1) {
    std::vector<float> taps(static_cast<std::size_t>(normalSource.channels()));
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < n; ++x) {
        const Vec2f s((x + 0.5f) / n, 1.0f - (y + 0.5f) / n);
        const Vec2f c = scan.distortion.invert(s);
        const Vec3f rgb = sampleRgb(albedoSource, c);
        const Vec2f np = uvToPixel(c, normalSource.width(), normalSource.height());
        image::sample(normalSource, np.x(), np.y(), taps.data());
        Vec3f nrm = Vec3f(taps[0], taps[1], taps[2]) * 2.0f - Vec3f::Ones();
        const float len = nrm.norm();
        nrm = len > 0.0f ? Vec3f(nrm / len) : Vec3f(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
          scan.albedo.at(x, y, k) = rgb[k];
          scan.normal.at(x, y, k) = nrm[k];
        }
        scan.canonicalUv.at(x, y, 0) = c.x();
        scan.canonicalUv.at(x, y, 1) = c.y();
      }
    }
  }, 16);
  return scan;
}

Status saveSyntheticScan(const std::filesystem::path& dir, const SyntheticScan& scan) {
  using image::ColorSpace;
  const image::SaveOptions linear{.colorSpace = ColorSpace::kLinear};
  auto save = [&](const char* name, const image::Image& img, const image::SaveOptions& options) -> Status {
    if (img.empty()) return {};
    return image::saveImage(dir / name, img, options);
  };
  IRA_TRY(save("albedo.exr", scan.albedo, {}));
  IRA_TRY(save("specular.exr", scan.specular, {}));
  IRA_TRY(save("normal.exr", scan.normal, {}));
  IRA_TRY(save("position.exr", scan.position, {}));
  IRA_TRY(save("canonical_uv.exr", scan.canonicalUv, {}));
  IRA_TRY(save("mask.png", scan.mask, linear));
  IRA_TRY(save("albedo.png", scan.albedo, {}));
  if (!scan.normal.empty()) {
    image::Image preview = scan.normal;
    for (float& v : preview.values()) v = v * 0.5f + 0.5f;
    IRA_TRY(save("normal.png", preview, linear));
  }

  const int w = scan.albedo.width(), h = scan.albedo.height();
  std::string json = "{\n  \"version\": 1,\n  \"image_size\": [" + std::to_string(w) + ", " + std::to_string(h) +
                     "],\n  \"landmarks\": [";
  for (std::size_t i = 0; i < scan.landmarks.size(); ++i) {
    const ScanLandmark& l = scan.landmarks[i];
    json += (i ? ",\n    " : "\n    ");
    json += "{\"index\": " + std::to_string(l.index) + ", \"pixel\": " + pair(l.pixel.x(), l.pixel.y()) +
            ", \"true_pixel\": " + pair(l.truePixel.x(), l.truePixel.y()) + "}";
  }
  json += scan.landmarks.empty() ? "],\n" : "\n  ],\n";
  json += "  \"distortion\": " + scan.distortion.toJson() + "\n}\n";
  return writeTextAtomic(dir / "landmarks.json", json);
}

}  // namespace ira::face
