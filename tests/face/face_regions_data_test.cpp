// The twelve facial regions on the real ICT-FaceKit neutral: sizes, left/right mirror
// consistency, landmarks in their regions, and a UV-space picture saved for a person to look at.
#include "ira/face/face_regions.h"

#include <gtest/gtest.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ira/face/ict_facekit.h"
#include "ict_kit.h"
#include "test_data.h"

namespace ira::face {
namespace {

const FaceRegions& regions() {
  static const FaceRegions r = [] {
    const FaceModel& m = ictKit();
    const auto t0 = std::chrono::steady_clock::now();
    FaceRegions out = computeFaceRegions(m.neutral, m.landmarks68, *m.part("Face"));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("computeFaceRegions on ICT (%u face vertices): %.1f ms\n", m.part("Face")->vertexCount(), ms);
    return out;
  }();
  return r;
}

TEST(FaceRegionsData, EveryRegionHasManyVertices) {
  const FaceRegions& r = regions();
  const GeometryPart& face = *ictKit().part("Face");
  std::size_t total = 0;
  for (int k = 0; k < kFaceRegionCount; ++k) {
    const std::size_t count = r.dominantCount(k);
    std::printf("  %-9s %5zu vertices\n", faceRegionNames()[static_cast<std::size_t>(k)], count);
    EXPECT_GT(count, 100u) << faceRegionNames()[static_cast<std::size_t>(k)];
    total += count;
  }
  EXPECT_EQ(total, face.vertexCount());
  for (std::uint32_t v = face.vertexEnd; v < ictKit().vertexCount(); v += 97) EXPECT_EQ(r.dominant[v], -1);
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
    ASSERT_NEAR(r.weights.row(v).sum(), 1.0f, 1e-5f) << v;
  }
}

TEST(FaceRegionsData, LandmarksFallInTheirRegions) {
  const FaceRegions& r = regions();
  auto at = [&](int landmark) { return r.dominant[ictKit().landmarks68[static_cast<std::size_t>(landmark)]]; };
  EXPECT_EQ(at(30), kRegionNose);
  EXPECT_EQ(at(8), kRegionChin);
  // Multi-PIE 17-21 is the subject's right brow; on ICT the subject's left is +x.
  ASSERT_LT(ictKit().neutral.positions[ictKit().landmarks68[19]].x(), 0.0f);
  EXPECT_EQ(at(19), kRegionBrowR);
  EXPECT_EQ(at(24), kRegionBrowL);
  EXPECT_EQ(at(37), kRegionEyeR);
  EXPECT_EQ(at(44), kRegionEyeL);
  EXPECT_EQ(at(62), kRegionMouth);
  // The left regions lie at +x.
  const GeometryPart& face = *ictKit().part("Face");
  for (int k : {kRegionBrowL, kRegionEyeL, kRegionCheekL, kRegionJawL}) {
    double sumX = 0.0;
    for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
      if (r.dominant[v] == k) sumX += ictKit().neutral.positions[v].x();
    }
    EXPECT_GT(sumX, 0.0) << faceRegionNames()[static_cast<std::size_t>(k)];
  }
}

TEST(FaceRegionsData, LeftAndRightRegionsMirror) {
  const FaceRegions& r = regions();
  const GeometryPart& face = *ictKit().part("Face");
  const auto& p = ictKit().neutral.positions;
  std::size_t agree = 0;
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
    const Vec3f mirrored(-p[v].x(), p[v].y(), p[v].z());
    std::uint32_t best = v;
    float bestSq = std::numeric_limits<float>::infinity();
    for (std::uint32_t w = face.vertexBegin; w < face.vertexEnd; ++w) {
      const float sq = (p[w] - mirrored).squaredNorm();
      if (sq < bestSq) {
        bestSq = sq;
        best = w;
      }
    }
    agree += (r.dominant[best] == mirroredFaceRegion(r.dominant[v])) ? 1 : 0;
  }
  const double fraction = static_cast<double>(agree) / face.vertexCount();
  std::printf("mirror-consistent face vertices: %.2f%%\n", 100.0 * fraction);
  EXPECT_GT(fraction, 0.95);
}

// Rasterises the face part's UV triangles with the interpolated region colours.
TEST(FaceRegionsData, SavesUvPicture) {
  const FaceModel& m = ictKit();
  const mesh::Mesh& mesh = m.neutral;
  ASSERT_TRUE(mesh.hasUvs());
  const GeometryPart& face = *m.part("Face");
  const std::vector<Vec3f> colors = regionColors(regions());
  constexpr int kSize = 512;
  std::vector<unsigned char> pixels(kSize * kSize * 3, 255);
  std::size_t covered = 0;
  auto toPixel = [](const Vec2f& uv) { return Vec2f(uv.x() * kSize, (1.0f - uv.y()) * kSize); };
  for (std::uint32_t f = face.faceBegin; f < face.faceEnd; ++f) {
    const std::uint32_t c0 = mesh.corner(f, 0);
    for (std::uint32_t k = 1; k + 1 < mesh.faceSize(f); ++k) {
      const std::uint32_t cs[3] = {c0, mesh.corner(f, k), mesh.corner(f, k + 1)};
      Vec2f q[3];
      Vec3f col[3];
      bool ok = true;
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t uv = mesh.cornerUv[cs[i]];
        ok = ok && uv != mesh::kNoIndex;
        if (!ok) break;
        q[i] = toPixel(mesh.uvs[uv]);
        col[i] = colors[mesh.cornerPosition[cs[i]]];
      }
      if (!ok) continue;
      const float area = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
      if (std::abs(area) < 1e-12f) continue;
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()}))));
      const int x1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()}))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()}))));
      const int y1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const Vec2f s(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
          auto edge = [&](const Vec2f& a, const Vec2f& b) {
            return ((b - a).x() * (s - a).y() - (b - a).y() * (s - a).x()) / area;
          };
          const float b0 = edge(q[1], q[2]);
          const float b1 = edge(q[2], q[0]);
          const float b2 = edge(q[0], q[1]);
          if (b0 < 0.0f || b1 < 0.0f || b2 < 0.0f) continue;
          const Vec3f c = b0 * col[0] + b1 * col[1] + b2 * col[2];
          unsigned char* px = &pixels[static_cast<std::size_t>((y * kSize + x) * 3)];
          for (int i = 0; i < 3; ++i) {
            px[i] = static_cast<unsigned char>(std::lround(255.0f * std::clamp(c[i], 0.0f, 1.0f)));
          }
          ++covered;
        }
      }
    }
  }
  EXPECT_GT(covered, static_cast<std::size_t>(kSize * kSize / 20));
  const std::filesystem::path out = test::outputDir("face") / "face_regions_uv.png";
  ASSERT_NE(stbi_write_png(out.string().c_str(), kSize, kSize, 3, pixels.data(), kSize * 3), 0);
  std::printf("wrote %s\n", out.string().c_str());
}

}  // namespace
}  // namespace ira::face
