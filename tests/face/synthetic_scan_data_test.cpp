// Synthetic scans of the real ICT-FaceKit topology and a distorted copy of the real Lee Perry-Smith
// scan maps: the ground truth is recovered from the saved files.
#include "ira/face/synthetic_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ira/face/blendshape_rig.h"
#include "ira/face/face_regions.h"
#include "ira/face/ict_facekit.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "ira/image/sampling.h"
#include "ira/image/warp.h"
#include "ira/mesh/uv_raster.h"
#include "ict_kit.h"
#include "test_data.h"

namespace ira::face {
namespace {

// Error statistics in cm, printed in mm.
struct Stats {
  std::vector<double> errors;
  double sum = 0.0, worst = 0.0;
  std::uint32_t worstVertex = 0;
  void add(double e, std::uint32_t v) {
    errors.push_back(e);
    sum += e;
    if (e > worst) {
      worst = e;
      worstVertex = v;
    }
  }
  double mean() const { return errors.empty() ? 0.0 : sum / errors.size(); }
  double fractionWithin(double bound) const {
    return errors.empty() ? 1.0 : double(std::count_if(errors.begin(), errors.end(), [&](double e) { return e <= bound; })) / errors.size();
  }
  double percentile(double q) const {
    if (errors.empty()) return 0.0;
    std::vector<double> sorted = errors;
    std::sort(sorted.begin(), sorted.end());
    return sorted[std::size_t(q * (sorted.size() - 1))];
  }
  void print(const char* name) const {
    std::printf("[ info ]   %s %6zu: mean %.4f mm, median %.4f, p90 %.4f, p99 %.4f, max %.4f mm (vertex %u), "
                "%.1f%% within 0.05 mm\n", name, errors.size(), 10 * mean(), 10 * percentile(0.5),
                10 * percentile(0.9), 10 * percentile(0.99), 10 * worst, worstVertex, 100 * fractionWithin(0.005));
  }
};

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A test pattern albedo: smooth colour ramps with a fine checker, like skin with pores to track.
image::Image testPattern(int size) {
  image::Image img(size, size, 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (x + 0.5f) / size, v = 1.0f - (y + 0.5f) / size;
      const float checker = ((x / 16 + y / 16) % 2) ? 1.0f : 0.75f;
      const float rings = 0.5f + 0.5f * std::sin(80.0f * std::hypot(u - 0.5f, v - 0.5f));
      img.at(x, y, 0) = checker * (0.35f + 0.5f * u);
      img.at(x, y, 1) = checker * (0.2f + 0.4f * rings * v);
      img.at(x, y, 2) = checker * (0.15f + 0.3f * (1.0f - u));
    }
  }
  return img;
}

TEST(SyntheticScanData, IctFacePositionsRecoveredFromSavedPositionMap) {
  const FaceModel& m = ictKit();
  const GeometryPart* face = m.part("Face");
  ASSERT_NE(face, nullptr);
  const BlendshapeRig rig(m);
  RigPose pose;
  pose.expressionWeights.assign(m.expressions.size(), 0.0f);
  const int jaw = m.expressionIndex("jawOpen"), smile = m.expressionIndex("mouthSmile_L");
  ASSERT_GE(jaw, 0);
  ASSERT_GE(smile, 0);
  pose.expressionWeights[jaw] = 0.6f;
  pose.expressionWeights[smile] = 0.5f;
  std::vector<Vec3f> posed;
  rig.evaluate(pose, posed);

  SyntheticScanParams params;  // 1024, amplitude 0.02, 3 cycles, 1 px noise, seed 1
  const image::Image albedo = testPattern(1024);
  const auto t0 = std::chrono::steady_clock::now();
  const SyntheticScan scan =
      makeSyntheticScan(m.neutral, posed, albedo, nullptr, m.landmarks68, face->faceBegin, face->faceEnd, params);
  const double makeSeconds = seconds(t0);
  const auto dir = test::outputDir("face") / "synthetic_scan_ict";
  const auto t1 = std::chrono::steady_clock::now();
  const Status saved = saveSyntheticScan(dir, scan);
  ASSERT_TRUE(saved.ok()) << saved.error().message();
  const double saveSeconds = seconds(t1);

  const auto position = image::loadImage(dir / "position.exr");
  ASSERT_TRUE(position.ok()) << position.error().message();
  ASSERT_EQ(position->width(), 1024);

  // The scan layout rasterised again, to tell for each corner whether the 2x2 bilinear footprint
  // around its scan UV shows only faces around its own vertex (a "clean" corner) or also a face
  // that is near in UV but not in the mesh (e.g. the other lip, once the jaw opens).
  const mesh::Mesh& mesh = m.neutral;
  mesh::Mesh layout = mesh;
  for (Vec2f& uv : layout.uvs) uv = scan.distortion.apply(uv);
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(
      layout, 1024, 1024, {.faceBegin = face->faceBegin, .faceEnd = face->faceEnd, .padding = 0});
  std::vector<std::vector<std::uint32_t>> facesAt(mesh.vertexCount());
  for (std::size_t f = face->faceBegin; f < face->faceEnd; ++f)
    for (std::uint32_t k = 0; k < mesh.faceSize(f); ++k) facesAt[mesh.cornerPosition[mesh.corner(f, k)]].push_back(f);

  // Every corner of every Face face: its vertex seen at its ground-truth scan UV.
  Stats all, clean, mixed;
  for (std::size_t f = face->faceBegin; f < face->faceEnd; ++f) {
    for (std::uint32_t k = 0; k < mesh.faceSize(f); ++k) {
      const std::uint32_t c = mesh.corner(f, k);
      const std::uint32_t v = mesh.cornerPosition[c];
      const Vec2f s = layout.uvs[layout.cornerUv[c]];
      const Vec2f p(s.x() * 1024, (1.0f - s.y()) * 1024);
      float got[3];
      image::sample(*position, p.x(), p.y(), got);
      const double e = (Vec3f(got[0], got[1], got[2]) - posed[v]).norm();
      bool isClean = true;
      const int x0 = int(std::floor(p.x() - 0.5f)), y0 = int(std::floor(p.y() - 0.5f));
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int x = std::clamp(x0 + dx, 0, 1023), y = std::clamp(y0 + dy, 0, 1023);
          const int tf = raster.face[raster.index(x, y)];
          isClean = isClean && tf >= 0 &&
                    std::find(facesAt[v].begin(), facesAt[v].end(), std::uint32_t(tf)) != facesAt[v].end();
        }
      }
      all.add(e, v);
      (isClean ? clean : mixed).add(e, v);
    }
  }
  std::printf("[ info ] ICT Face 1024 scan (jawOpen 0.6, mouthSmile_L 0.5): make %.2f s, save %.2f s, %zu landmarks\n",
              makeSeconds, saveSeconds, scan.landmarks.size());
  all.print("all corners  ");
  clean.print("clean corners");
  mixed.print("mixed corners");
  // Where the corners miss 0.05 mm, by region (dominant region of the vertex).
  const FaceRegions regions = computeFaceRegions(m.neutral, m.landmarks68, *face);
  std::array<int, kFaceRegionCount> missesByRegion{};
  {
    std::size_t i = 0;
    for (std::size_t f = face->faceBegin; f < face->faceEnd; ++f) {
      for (std::uint32_t k = 0; k < mesh.faceSize(f); ++k, ++i) {
        const int r = regions.dominant[mesh.cornerPosition[mesh.corner(f, k)]];
        if (all.errors[i] > 0.005 && r >= 0) ++missesByRegion[std::size_t(r)];
      }
    }
  }
  std::printf("[ info ]   corners beyond 0.05 mm by region:");
  for (int r = 0; r < kFaceRegionCount; ++r) std::printf(" %s %d", faceRegionNames()[std::size_t(r)], missesByRegion[std::size_t(r)]);
  std::printf("\n");
  // The position map is pinned at the vertices (SyntheticScanParams::pinVertexPositions): every
  // corner whose 2x2 footprint shows only faces around its own vertex reads back exactly; the rest
  // share texels with another sheet of the surface (the open lips, nostril interiors) and get the
  // least-squares compromise (see "Accuracy" in synthetic_scan.h). Measured at 2048^2 with this
  // same pose: 99.0% of all corners within 0.05 mm, mean 0.0012 mm, max 0.23 mm.
  EXPECT_GE(clean.fractionWithin(0.005), 1.0);   // 0.05 mm, every clean corner
  EXPECT_LE(clean.worst, 0.0005);                // 0.005 mm
  EXPECT_LE(all.mean(), 0.002);                  // 0.02 mm
  EXPECT_GE(all.fractionWithin(0.005), 0.96);
  EXPECT_GT(scan.landmarks.size(), 40u);
  for (const ScanLandmark& l : scan.landmarks) {
    EXPECT_LT((l.pixel - l.truePixel).norm(), 6.0f);  // 1 px sigma
  }
}

TEST(SyntheticScanData, LeePerrySmithDistortedScanMatchesWarpedSource) {
  const auto root = test::dataPath("lee-perry-smith-head/away3d");
  const auto diffuse = image::loadImage(root / "head_diffuse.jpg");
  ASSERT_TRUE(diffuse.ok()) << diffuse.error().message();
  const auto normals = image::loadImage(root / "head_normals.jpg", {.colorSpace = image::ColorSpace::kLinear});
  ASSERT_TRUE(normals.ok()) << normals.error().message();
  ASSERT_EQ(diffuse->width(), 2048);
  const image::Image albedo = image::downsample2(*diffuse), normal = image::downsample2(*normals);

  SyntheticScanParams params;
  params.seed = 3;
  const auto t0 = std::chrono::steady_clock::now();
  const SyntheticScan scan = distortRealScan(albedo, normal, params);
  const double makeSeconds = seconds(t0);
  const int n = params.size;
  ASSERT_EQ(scan.albedo.width(), n);

  // canonicalUv is the distortion's inverse; the albedo is the source warped by it.
  image::Image displacement(n, n, 2);
  float worstUv = 0.0f;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const Vec2f s((x + 0.5f) / n, 1.0f - (y + 0.5f) / n);
      const Vec2f c(scan.canonicalUv.at(x, y, 0), scan.canonicalUv.at(x, y, 1));
      worstUv = std::max(worstUv, (scan.distortion.apply(c) - s).cwiseAbs().maxCoeff());
      displacement.at(x, y, 0) = c.x() * albedo.width() - (x + 0.5f);
      displacement.at(x, y, 1) = (1.0f - c.y()) * albedo.height() - (y + 0.5f);
    }
  }
  EXPECT_LE(worstUv, 1e-5f);
  const image::WarpResult warped = image::warpImage(albedo, displacement);
  float worstWarp = 0.0f;
  for (std::size_t i = 0; i < warped.image.valueCount(); ++i)
    worstWarp = std::max(worstWarp, std::abs(warped.image.values()[i] - scan.albedo.values()[i]));
  EXPECT_LE(worstWarp, 1e-4f);

  // Against the full-resolution source at the same canonical UVs: only interpolation and
  // downsampling differ.
  double diff = 0.0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      float full[3];
      image::sample(*diffuse, scan.canonicalUv.at(x, y, 0) * 2048, (1.0f - scan.canonicalUv.at(x, y, 1)) * 2048, full);
      for (int k = 0; k < 3; ++k) diff += std::abs(full[k] - scan.albedo.at(x, y, k));
    }
  }
  const double meanDiff = diff / (3.0 * n * n);
  EXPECT_LE(meanDiff, 0.02);
  // The distortion really moved the texture.
  double moved = 0.0;
  for (std::size_t i = 0; i < albedo.valueCount(); ++i) moved += std::abs(albedo.values()[i] - scan.albedo.values()[i]);
  moved /= double(albedo.valueCount());
  EXPECT_GT(moved, 3 * meanDiff);
  std::printf("[ info ] Lee Perry-Smith 1024: |apply(canonicalUv)-s| max %.2e UV, vs warpImage max %.2e, "
              "vs 2048 source mean %.4f, undistorted vs distorted mean %.4f; %.2f s\n",
              worstUv, worstWarp, meanDiff, moved, makeSeconds);
  const Status saved = saveSyntheticScan(test::outputDir("face") / "synthetic_scan_lee_perry_smith", scan);
  ASSERT_TRUE(saved.ok()) << saved.error().message();
}

}  // namespace
}  // namespace ira::face
