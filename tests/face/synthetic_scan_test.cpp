#include "ira/face/synthetic_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "ira/image/image_io.h"
#include "ira/image/sampling.h"
#include "ira/mesh/uv_raster.h"
#include "test_data.h"

namespace ira::face {
namespace {

constexpr float kCm = 10.0f;  // positions = (u, v, 0) * 10 cm

// (n+1) x (n+1) vertices, 2n^2 counter-clockwise triangles, canonical uv = uvOf(i/n, j/n),
// position = (u, v, 0) * 10 cm.
mesh::Mesh grid(int n, const std::function<Vec2f(float, float)>& uvOf) {
  mesh::Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const Vec2f uv = uvOf(float(i) / n, float(j) / n);
      m.uvs.push_back(uv);
      m.positions.push_back(Vec3f(uv.x(), uv.y(), 0.0f) * kCm);
    }
  }
  auto id = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1)}, {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.addFace({id(i, j), id(i + 1, j + 1), id(i, j + 1)}, {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

Vec2f toPixel(const Vec2f& uv, int size) { return {uv.x() * size, (1.0f - uv.y()) * size}; }

Vec3f sample3(const image::Image& img, const Vec2f& p) {
  float v[3];
  image::sample(img, p.x(), p.y(), v);
  return {v[0], v[1], v[2]};
}
Vec2f sample2(const image::Image& img, const Vec2f& p) {
  float v[2];
  image::sample(img, p.x(), p.y(), v);
  return {v[0], v[1]};
}

// A smooth colourful test pattern, W x H x 3.
image::Image pattern(int w, int h) {
  image::Image img(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = (x + 0.5f) / w, v = (y + 0.5f) / h;
      img.at(x, y, 0) = 0.5f + 0.4f * std::sin(20.0f * u) * std::cos(13.0f * v);
      img.at(x, y, 1) = 0.5f + 0.4f * std::cos(31.0f * u * v);
      img.at(x, y, 2) = ((x / 8 + y / 8) % 2) ? 0.9f : 0.1f;
    }
  }
  return img;
}

std::vector<Vec3f> positionsOf(const mesh::Mesh& m) { return m.positions; }

SyntheticScanParams smallParams() {
  SyntheticScanParams p;
  p.size = 256;
  p.distortionAmplitude = 0.02f;
  p.maxFrequency = 3;
  p.seed = 17;
  return p;
}

// Vertices placed so that their scan UVs fall on texel centres: the scan there stores exactly the
// vertex's attributes, so sampling at the vertex's scan UV returns them (to float rounding).
TEST(SyntheticScan, VertexAtTexelCentreReturnsItsPositionAndCanonicalUv) {
  const SyntheticScanParams params = smallParams();
  const int n = 31, step = 8, size = params.size;  // vertices on texel centres 4.5, 12.5, ...
  const ScanDistortion d = ScanDistortion::random(params.seed, params.distortionAmplitude, params.maxFrequency);
  const mesh::Mesh m = grid(n, [&](float a, float b) {
    const float x = 4.5f + step * std::round(a * n), y = 4.5f + step * std::round(b * n);
    return d.invert(Vec2f(x / size, 1.0f - y / size));
  });
  const std::vector<std::uint32_t> noLandmarks;
  const SyntheticScan scan = makeSyntheticScan(m, positionsOf(m), pattern(64, 64), nullptr, noLandmarks, 0,
                                               m.faceCount(), params);
  ASSERT_EQ(scan.position.width(), size);
  EXPECT_EQ(scan.distortion.toJson(), d.toJson());
  float worstPosition = 0.0f, worstUv = 0.0f;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const Vec2f p = toPixel(scan.distortion.apply(m.uvs[v]), size);
    worstPosition = std::max(worstPosition, (sample3(scan.position, p) - m.positions[v]).cwiseAbs().maxCoeff());
    worstUv = std::max(worstUv, (sample2(scan.canonicalUv, p) - m.uvs[v]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worstPosition, 1e-4f);
  EXPECT_LE(worstUv, 1e-5f);
}

// A regular canonical grid: inside a triangle (2x2 bilinear footprint in one triangle) the maps
// are linear in scan UV, so bilinear sampling is exact; at vertices the kink between triangles
// costs at most h/4 * |gradient jump|, bounded here from the distortion's second derivative.
TEST(SyntheticScan, RegularGridPositionsExactInsideTrianglesAndBoundedAtVertices) {
  SyntheticScanParams params = smallParams();
  params.pinVertexPositions = false;  // the raw rasterisation (pinning is tested below)
  const int n = 32, size = params.size;
  const mesh::Mesh m = grid(n, [](float a, float b) { return Vec2f(0.05f + 0.9f * a, 0.05f + 0.9f * b); });
  const std::vector<std::uint32_t> noLandmarks;
  const SyntheticScan scan =
      makeSyntheticScan(m, positionsOf(m), pattern(64, 64), nullptr, noLandmarks, 0, m.faceCount(), params);

  // Rasterise the scan layout again to know which triangle covers each texel.
  mesh::Mesh layout = m;
  for (Vec2f& uv : layout.uvs) uv = scan.distortion.apply(uv);
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(layout, size, size, {.padding = 0});
  int tested = 0;
  float worstInside = 0.0f;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    Vec2f s = Vec2f::Zero();
    Vec3f expected = Vec3f::Zero();
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = m.cornerPosition[m.corner(f, k)];
      s += layout.uvs[v] / 3.0f;
      expected += m.positions[v] / 3.0f;
    }
    const Vec2f p = toPixel(s, size);
    const int x0 = int(std::floor(p.x() - 0.5f)), y0 = int(std::floor(p.y() - 0.5f));
    bool one = true;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) one = one && raster.face[raster.index(x0 + dx, y0 + dy)] == int(f);
    if (!one) continue;
    ++tested;
    worstInside = std::max(worstInside, (sample3(scan.position, p) - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(tested, int(m.faceCount()) / 2);
  EXPECT_LE(worstInside, 1e-4f);

  // At vertices: |error| <= h/4 * |grad jump|, grad = 10 * (I+J)^-1, jump <= 10 * 4 |J'| T / 0.25^...;
  // a generous closed bound: 10 cm * (h / 4) * 8 * maxSecondDerivative * triangleSize.
  double second = 0.0;
  for (const DistortionComponent& k : scan.distortion.components)
    second += std::abs(k.amplitude) * kPi * kPi * (k.along + k.across) * (k.along + k.across);
  const double bound = kCm * (1.0 / size / 4.0) * 8.0 * second * (0.9 / n * std::sqrt(2.0));
  float worstVertex = 0.0f;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const Vec2f p = toPixel(layout.uvs[v], size);
    worstVertex = std::max(worstVertex, (sample3(scan.position, p) - m.positions[v]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worstVertex, bound);
  std::printf("[ info ] flat grid %dx%d at %d^2: max position error inside triangles %.2e cm (%d), at vertices %.2e cm (bound %.2e)\n",
              n, n, size, worstInside, tested, worstVertex, bound);
}

// The default pins the position map at the vertices: the same grid, now a bumpy surface so that
// the raw map misses at the kinks, reads back every vertex exactly.
TEST(SyntheticScan, PinnedPositionMapReturnsEveryVertexAtItsScanUv) {
  SyntheticScanParams params = smallParams();
  const int n = 32, size = params.size;
  mesh::Mesh m = grid(n, [](float a, float b) { return Vec2f(0.05f + 0.9f * a, 0.05f + 0.9f * b); });
  for (Vec3f& p : m.positions) p.z() = 0.8f * std::sin(0.9f * p.x()) * std::cos(0.7f * p.y());
  const std::vector<std::uint32_t> noLandmarks;
  auto worstAtVertices = [&](const SyntheticScan& scan) {
    float worst = 0.0f;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
      const Vec2f p = toPixel(scan.distortion.apply(m.uvs[v]), size);
      worst = std::max(worst, (sample3(scan.position, p) - m.positions[v]).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  params.pinVertexPositions = false;
  const float raw = worstAtVertices(
      makeSyntheticScan(m, m.positions, pattern(64, 64), nullptr, noLandmarks, 0, m.faceCount(), params));
  params.pinVertexPositions = true;
  const float pinned = worstAtVertices(
      makeSyntheticScan(m, m.positions, pattern(64, 64), nullptr, noLandmarks, 0, m.faceCount(), params));
  std::printf("[ info ] bumpy grid at %d^2: max error at vertices raw %.2e cm, pinned %.2e cm\n", size, raw, pinned);
  EXPECT_GT(raw, 1e-3f);
  EXPECT_LT(pinned, 1e-4f);
}

TEST(SyntheticScan, AlbedoIsCanonicalAlbedoAtCanonicalUv) {
  const SyntheticScanParams params = smallParams();
  const mesh::Mesh m = grid(24, [](float a, float b) { return Vec2f(a, b); });
  const image::Image canonicalAlbedo = pattern(128, 128);
  image::Image specular(32, 32, 1);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) specular.at(x, y) = float(x + 32 * y) / 1024.0f;
  const std::vector<std::uint32_t> noLandmarks;
  const SyntheticScan scan = makeSyntheticScan(m, positionsOf(m), canonicalAlbedo, &specular, noLandmarks, 0,
                                               m.faceCount(), params);
  float worst = 0.0f, worstSpec = 0.0f, worstNormal = 0.0f, worstInvert = 0.0f;
  int covered = 0;
  for (int y = 0; y < params.size; ++y) {
    for (int x = 0; x < params.size; ++x) {
      if (scan.mask.at(x, y) != 1.0f) continue;
      ++covered;
      const Vec2f c(scan.canonicalUv.at(x, y, 0), scan.canonicalUv.at(x, y, 1));
      const Vec3f expected = sample3(canonicalAlbedo, toPixel(c, 128));
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(scan.albedo.at(x, y, k) - expected[k]));
      worstSpec = std::max(worstSpec, std::abs(scan.specular.at(x, y) -
                                               image::sampleChannel(specular, c.x() * 32, (1 - c.y()) * 32, 0)));
      worstNormal = std::max(worstNormal, (Vec3f(scan.normal.pixel(x, y)) - Vec3f(0, 0, 1)).cwiseAbs().maxCoeff());
      const Vec2f s((x + 0.5f) / params.size, 1.0f - (y + 0.5f) / params.size);
      worstInvert = std::max(worstInvert, (scan.distortion.invert(s) - c).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_EQ(covered, params.size * params.size);  // the distortion maps the unit square onto itself
  EXPECT_LE(worst, 1e-6f);
  EXPECT_LE(worstSpec, 1e-6f);
  EXPECT_LE(worstNormal, 1e-6f);  // flat mesh, counter-clockwise: +z
  // Piecewise-linear ground truth vs the smooth inverse: <= |d''| T^2 / 8 per axis for triangle
  // diameter T (here sqrt(2)/24), times 2 for the inverse's curvature (|(I+J)^-1| <= 2).
  double second = 0.0;
  for (const DistortionComponent& k : scan.distortion.components)
    second = std::max(second, std::abs(k.amplitude) * kPi * kPi * (k.along + k.across) * (k.along + k.across));
  const double t = std::sqrt(2.0) / 24.0;
  EXPECT_LE(worstInvert, 6 * 2.0 * second * t * t / 8.0);
  std::printf("[ info ] |canonicalUv - invert(s)| max %.2e UV on a 24x24 grid\n", worstInvert);
}

TEST(SyntheticScan, LandmarksAreExactVertexScanPositionsPlusNoiseOfRequestedSigma) {
  SyntheticScanParams params = smallParams();
  params.landmarkNoisePixels = 2.0f;
  const int n = 64;
  const mesh::Mesh m = grid(n, [](float a, float b) { return Vec2f(a, b); });
  std::vector<std::uint32_t> landmarks(m.vertexCount());
  for (std::uint32_t v = 0; v < landmarks.size(); ++v) landmarks[v] = v;
  const SyntheticScan scan =
      makeSyntheticScan(m, positionsOf(m), pattern(16, 16), nullptr, landmarks, 0, m.faceCount(), params);
  ASSERT_EQ(scan.landmarks.size(), landmarks.size());
  Vec2d sum = Vec2d::Zero(), sumSq = Vec2d::Zero();
  for (std::size_t i = 0; i < scan.landmarks.size(); ++i) {
    const ScanLandmark& l = scan.landmarks[i];
    ASSERT_EQ(l.index, int(i));
    const Vec2f exact = toPixel(scan.distortion.apply(m.uvs[landmarks[i]]), params.size);
    ASSERT_EQ(l.truePixel, exact) << i;
    const Vec2d e = (l.pixel - l.truePixel).cast<double>();
    sum += e;
    sumSq += e.cwiseProduct(e);
  }
  const double count = double(scan.landmarks.size());
  const Vec2d mean = sum / count;
  const Vec2d sigma = (sumSq / count - mean.cwiseProduct(mean)).cwiseSqrt();
  // 4225 samples: standard error of the mean 2/65 = 0.031 px, of sigma ~1.1%.
  EXPECT_LE(mean.cwiseAbs().maxCoeff(), 0.15);
  EXPECT_NEAR(sigma.x(), 2.0, 0.1);
  EXPECT_NEAR(sigma.y(), 2.0, 0.1);
  std::printf("[ info ] landmark noise: mean (%.3f, %.3f) px, sigma (%.3f, %.3f) px (asked 2)\n", mean.x(), mean.y(),
              sigma.x(), sigma.y());

  params.landmarkNoisePixels = 0.0f;
  const SyntheticScan exact =
      makeSyntheticScan(m, positionsOf(m), pattern(16, 16), nullptr, landmarks, 0, m.faceCount(), params);
  for (const ScanLandmark& l : exact.landmarks) ASSERT_EQ(l.pixel, l.truePixel);
}

TEST(SyntheticScan, MaskCoversOnlyTheScannedFaces) {
  SyntheticScanParams params = smallParams();
  params.size = 128;
  const int n = 8;
  const mesh::Mesh m = grid(n, [](float a, float b) { return Vec2f(a, b); });
  // Only the bottom row of cells (faces [0, 2n)): v in [0, 1/8] canonically.
  const std::vector<std::uint32_t> landmarks = {0, std::uint32_t(m.vertexCount() - 1)};
  const SyntheticScan scan = makeSyntheticScan(m, positionsOf(m), pattern(16, 16), nullptr, landmarks, 0, 2 * n, params);
  ASSERT_EQ(scan.landmarks.size(), 1u);  // the top corner vertex is not in the scanned faces
  EXPECT_EQ(scan.landmarks[0].index, 0);
  for (int y = 0; y < params.size; ++y) {
    for (int x = 0; x < params.size; ++x) {
      const float cv = scan.canonicalUv.at(x, y, 1);
      if (scan.mask.at(x, y) == 1.0f) {
        EXPECT_LE(cv, 1.0f / n + 1e-5f);
      } else {
        EXPECT_EQ(scan.mask.at(x, y), 0.0f);
      }
    }
  }
}

TEST(SyntheticScan, SavedFolderRoundTrips) {
  const SyntheticScanParams params = smallParams();
  const mesh::Mesh m = grid(16, [](float a, float b) { return Vec2f(a, b); });
  const std::vector<std::uint32_t> landmarks = {0, 5, 100};
  const SyntheticScan scan =
      makeSyntheticScan(m, positionsOf(m), pattern(64, 64), nullptr, landmarks, 0, m.faceCount(), params);
  const auto dir = test::scratchDir() / "scan";
  ASSERT_TRUE(saveSyntheticScan(dir, scan).ok());
  for (const char* name : {"albedo.exr", "specular.exr", "normal.exr", "position.exr", "canonical_uv.exr", "mask.png",
                           "landmarks.json", "albedo.png", "normal.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  const auto position = image::loadImage(dir / "position.exr");
  ASSERT_TRUE(position.ok()) << position.error().message();
  EXPECT_EQ(position->values(), scan.position.values());
  const auto uv = image::loadImage(dir / "canonical_uv.exr");
  ASSERT_TRUE(uv.ok());
  EXPECT_EQ(uv->values(), scan.canonicalUv.values());
  EXPECT_EQ(uv->channelNames(), (std::vector<std::string>{"u", "v"}));
  const auto mask = image::loadImage(dir / "mask.png", {.colorSpace = image::ColorSpace::kLinear});
  ASSERT_TRUE(mask.ok());
  EXPECT_EQ(mask->values(), scan.mask.values());

  const auto text = readTextFile(dir / "landmarks.json");
  ASSERT_TRUE(text.ok());
  const nlohmann::json j = nlohmann::json::parse(*text);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["image_size"], nlohmann::json::array({params.size, params.size}));
  ASSERT_EQ(j["landmarks"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(j["landmarks"][i]["index"], scan.landmarks[i].index);
    EXPECT_FLOAT_EQ(j["landmarks"][i]["pixel"][0].get<float>(), scan.landmarks[i].pixel.x());
    EXPECT_FLOAT_EQ(j["landmarks"][i]["true_pixel"][1].get<float>(), scan.landmarks[i].truePixel.y());
  }
  // The distortion can be rebuilt from the file exactly.
  ScanDistortion rebuilt;
  for (const auto& c : j["distortion"]["components"]) {
    rebuilt.components.push_back({c["axis"].get<int>(), c["amplitude"].get<double>(), c["along"].get<int>(),
                                  c["across"].get<int>(), c["phase"].get<double>()});
  }
  EXPECT_EQ(j["distortion"]["seed"], params.seed);
  const Vec2f probe(0.37f, 0.61f);
  EXPECT_EQ(rebuilt.apply(probe), scan.distortion.apply(probe));
}

TEST(SyntheticScan, ContractViolationsThrow) {
  const mesh::Mesh m = grid(2, [](float a, float b) { return Vec2f(a, b); });
  const std::vector<std::uint32_t> none;
  const SyntheticScanParams params = smallParams();
  std::vector<Vec3f> tooFew(m.vertexCount() - 1, Vec3f::Zero());
  EXPECT_THROW(makeSyntheticScan(m, tooFew, pattern(4, 4), nullptr, none, 0, m.faceCount(), params), ContractViolation);
  EXPECT_THROW(makeSyntheticScan(m, m.positions, image::Image(), nullptr, none, 0, m.faceCount(), params),
               ContractViolation);
  EXPECT_THROW(makeSyntheticScan(m, m.positions, pattern(4, 4), nullptr, none, 0, m.faceCount() + 1, params),
               ContractViolation);
  const std::vector<std::uint32_t> bad = {999};
  EXPECT_THROW(makeSyntheticScan(m, m.positions, pattern(4, 4), nullptr, bad, 0, m.faceCount(), params),
               ContractViolation);
  EXPECT_THROW(distortRealScan(image::Image(), pattern(4, 4), params), ContractViolation);
}

TEST(SyntheticScan, RealScanVariantOnAProceduralImage) {
  SyntheticScanParams params = smallParams();
  params.size = 64;
  image::Image albedo = pattern(64, 64);
  image::Image normal(64, 64, 3, 0.5f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) normal.at(x, y, 2) = 1.0f;  // encoded +z
  const SyntheticScan scan = distortRealScan(albedo, normal, params);
  EXPECT_TRUE(scan.position.empty());
  EXPECT_TRUE(scan.specular.empty());
  EXPECT_TRUE(scan.landmarks.empty());
  float worst = 0.0f;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2f s((x + 0.5f) / 64, 1.0f - (y + 0.5f) / 64);
      const Vec2f c(scan.canonicalUv.at(x, y, 0), scan.canonicalUv.at(x, y, 1));
      worst = std::max(worst, (scan.distortion.apply(c) - s).cwiseAbs().maxCoeff());
      EXPECT_NEAR(scan.normal.at(x, y, 2), 1.0f, 1e-6f);
      EXPECT_EQ(scan.mask.at(x, y), 1.0f);
    }
  }
  EXPECT_LE(worst, 1e-6f);
}

}  // namespace
}  // namespace ira::face
