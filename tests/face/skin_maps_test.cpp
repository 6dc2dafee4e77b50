#include "ira/face/skin_maps.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "test_data.h"

namespace ira::face {
namespace {

constexpr int kNose = 5, kMouth = 8, kForehead = 0, kEyeL = 3, kEyeR = 4;

// side x side cm plane in z = 0, (k+1)² vertices, uv = (x, y) / side, CCW quads.
mesh::Mesh plane(float sideCm, int k = 16) {
  mesh::Mesh m;
  for (int j = 0; j <= k; ++j) {
    for (int i = 0; i <= k; ++i) {
      const float u = static_cast<float>(i) / k, v = static_cast<float>(j) / k;
      m.positions.emplace_back(u * sideCm, v * sideCm, 0.0f);
      m.uvs.emplace_back(u, v);
    }
  }
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (k + 1) + i);
      const std::uint32_t b = a + 1, c = a + static_cast<std::uint32_t>(k) + 2,
                          d = a + static_cast<std::uint32_t>(k) + 1;
      m.addFace({a, b, c, d}, {a, b, c, d});
    }
  }
  return m;
}

// Left half (u < 0.5) nose, right half mouth (lips), a soft band between.
Eigen::MatrixXf noseMouthWeights(const mesh::Mesh& m) {
  Eigen::MatrixXf w = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(m.vertexCount()), 12);
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const float u = m.uvs[i].x();
    const float t = std::clamp((u - 0.45f) / 0.1f, 0.0f, 1.0f);
    w(static_cast<Eigen::Index>(i), kNose) = 1 - t;
    w(static_cast<Eigen::Index>(i), kMouth) = t;
  }
  return w;
}

// A little face layout: forehead top, eyes in the middle row, nose centre, cheeks, mouth bottom.
Eigen::MatrixXf faceLikeWeights(const mesh::Mesh& m) {
  Eigen::MatrixXf w = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(m.vertexCount()), 12);
  const auto bump = [](Vec2f p, Vec2f c, float r) {
    return std::exp(-(p - c).squaredNorm() / (r * r));
  };
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const Vec2f p = m.uvs[i];
    const auto row = static_cast<Eigen::Index>(i);
    w(row, kForehead) = bump(p, {0.5f, 0.9f}, 0.25f);
    w(row, kEyeL) = bump(p, {0.3f, 0.62f}, 0.08f);
    w(row, kEyeR) = bump(p, {0.7f, 0.62f}, 0.08f);
    w(row, kNose) = bump(p, {0.5f, 0.45f}, 0.1f);
    w(row, 6) = bump(p, {0.22f, 0.38f}, 0.15f);
    w(row, 7) = bump(p, {0.78f, 0.38f}, 0.15f);
    w(row, kMouth) = bump(p, {0.5f, 0.18f}, 0.08f);
    w(row, 9) = bump(p, {0.5f, 0.03f}, 0.1f);
    w(row, 10) = bump(p, {0.05f, 0.15f}, 0.15f);
    w(row, 11) = bump(p, {0.95f, 0.15f}, 0.15f);
  }
  return w;
}

double fractionBelow(const image::Image& h, int x0, int x1, float threshold) {
  long count = 0, total = 0;
  for (int y = 4; y < h.height() - 4; ++y) {
    for (int x = x0; x < x1; ++x) {
      count += h.at(x, y) < threshold;
      ++total;
    }
  }
  return static_cast<double>(count) / static_cast<double>(total);
}

double mean(const image::Image& im, int x0, int x1, int c = 0) {
  double s = 0;
  long n = 0;
  for (int y = 0; y < im.height(); ++y) {
    for (int x = x0; x < x1; ++x) {
      s += im.at(x, y, c);
      ++n;
    }
  }
  return s / static_cast<double>(n);
}

TEST(SkinMaps, SizesChannelsAndRanges) {
  const mesh::Mesh m = plane(4.0f);
  SkinMapParams p;
  p.size = 128;
  const SkinMaps maps = makeSkinMaps(m, nullptr, p);
  for (const image::Image* im : {&maps.melanin, &maps.hemoglobin, &maps.specular, &maps.cavity,
                                 &maps.height}) {
    EXPECT_EQ(im->width(), 128);
    EXPECT_EQ(im->height(), 128);
    EXPECT_EQ(im->channels(), 1);
  }
  EXPECT_EQ(maps.albedo.channels(), 3);
  EXPECT_EQ(maps.normal.channels(), 3);
  EXPECT_NEAR(maps.mmPerTexel, 40.0f / 128.0f, 1e-4f);
  for (float v : maps.albedo.values()) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GT(v, 0.0f);
    ASSERT_LT(v, 1.0f);
  }
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const float* n = maps.normal.pixel(x, y);
      ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-4f);
      ASSERT_GT(n[2], 0.0f);
      ASSERT_LE(maps.cavity.at(x, y), 1.0f);
      ASSERT_LE(maps.height.at(x, y), 0.0f);
    }
  }
}

TEST(SkinMaps, PoresFollowRegionDensityAndChromophoresFollowRegions) {
  // 2 cm square at 512: 0.039 mm per texel, pores resolved.
  const mesh::Mesh m = plane(2.0f);
  const Eigen::MatrixXf w = noseMouthWeights(m);
  SkinMapParams p;
  p.size = 512;
  const SkinMaps maps = makeSkinMaps(m, &w, p);
  const double nosePores = fractionBelow(maps.height, 8, 220, -0.01f);
  const double lipPores = fractionBelow(maps.height, 292, 504, -0.01f);
  EXPECT_GT(nosePores, 0.03);
  EXPECT_LT(lipPores, 0.001);
  EXPECT_LT(mean(maps.cavity, 8, 220), mean(maps.cavity, 292, 504));
  // Lips: more blood, less melanin, redder albedo.
  EXPECT_GT(mean(maps.hemoglobin, 292, 504), 1.5 * mean(maps.hemoglobin, 8, 220));
  EXPECT_LT(mean(maps.melanin, 292, 504), 0.7 * mean(maps.melanin, 8, 220));
  const double lipRg = mean(maps.albedo, 292, 504, 0) / mean(maps.albedo, 292, 504, 1);
  const double noseRg = mean(maps.albedo, 8, 220, 0) / mean(maps.albedo, 8, 220, 1);
  EXPECT_GT(lipRg, noseRg);
  // No pores at all when density is 0.
  SkinMapParams none = p;
  none.poreDensity = 0.0f;
  EXPECT_LT(fractionBelow(makeSkinMaps(m, &w, none).height, 8, 220, -0.01f), 0.001);
}

TEST(SkinMaps, DeterministicAndSeedDependent) {
  const mesh::Mesh m = plane(2.0f);
  SkinMapParams p;
  p.size = 96;
  const SkinMaps a = makeSkinMaps(m, nullptr, p);
  const SkinMaps b = makeSkinMaps(m, nullptr, p);
  EXPECT_EQ(a.height.values(), b.height.values());
  p.seed = 8;
  EXPECT_NE(makeSkinMaps(m, nullptr, p).height.values(), a.height.values());
}

TEST(SkinMaps, TexelsOutsideIslandsAreNeutral) {
  mesh::Mesh m = plane(2.0f, 4);
  for (Vec2f& uv : m.uvs) uv *= 0.5f;  // island covers the lower-left quarter
  SkinMapParams p;
  p.size = 64;
  const SkinMaps maps = makeSkinMaps(m, nullptr, p);
  EXPECT_FLOAT_EQ(maps.height.at(60, 2), 0.0f);
  EXPECT_FLOAT_EQ(maps.cavity.at(60, 2), 1.0f);
  EXPECT_FLOAT_EQ(maps.specular.at(60, 2), 1.0f);
  EXPECT_FLOAT_EQ(maps.normal.at(60, 2, 2), 1.0f);
  EXPECT_FLOAT_EQ(maps.melanin.at(60, 2), p.melanin);
  EXPECT_FLOAT_EQ(maps.hemoglobin.at(60, 2), p.hemoglobin);
}

TEST(SkinMaps, ExpressionUnchangedPoseGivesIdenticalMaps) {
  const mesh::Mesh m = plane(3.0f);
  const Eigen::MatrixXf w = faceLikeWeights(m);
  SkinMapParams p;
  p.size = 128;
  const SkinMaps neutral = makeSkinMaps(m, &w, p);
  const SkinMaps same = makeExpressionSkinMaps(neutral, m, m.positions, p);
  EXPECT_EQ(same.height.values(), neutral.height.values());
  EXPECT_EQ(same.hemoglobin.values(), neutral.hemoglobin.values());
  EXPECT_EQ(same.albedo.values(), neutral.albedo.values());
  EXPECT_EQ(same.normal.values(), neutral.normal.values());
  EXPECT_EQ(same.cavity.values(), neutral.cavity.values());
  EXPECT_EQ(same.specular.values(), neutral.specular.values());
  // A rigid motion is no deformation either.
  std::vector<Vec3f> moved = m.positions;
  const Mat3f rot = Eigen::AngleAxisf(0.4f, Vec3f(0.2f, 1.0f, 0.3f).normalized()).toRotationMatrix();
  for (Vec3f& q : moved) q = rot * q + Vec3f(1, 2, 3);
  const SkinMaps rigid = makeExpressionSkinMaps(neutral, m, moved, p);
  double diff = 0;
  for (std::size_t i = 0; i < rigid.height.valueCount(); ++i) {
    diff = std::max(diff, static_cast<double>(std::abs(rigid.height.values()[i] - neutral.height.values()[i])));
  }
  EXPECT_LT(diff, 1e-6);
}

TEST(SkinMaps, CompressionAlongXMakesWrinklesAcrossXAndBlanches) {
  const mesh::Mesh m = plane(2.0f);
  SkinMapParams p;
  p.size = 256;
  const SkinMaps neutral = makeSkinMaps(m, nullptr, p);
  std::vector<Vec3f> posed = m.positions;
  for (Vec3f& q : posed) q.x() *= 0.7f;
  const SkinMaps squeezed = makeExpressionSkinMaps(neutral, m, posed, p);

  const auto gradients = [](const image::Image& h) {
    double gx = 0, gy = 0;
    for (int y = 4; y < h.height() - 4; ++y) {
      for (int x = 4; x < h.width() - 4; ++x) {
        gx += std::abs(h.at(x + 1, y) - h.at(x, y));
        gy += std::abs(h.at(x, y + 1) - h.at(x, y));
      }
    }
    return std::pair{gx, gy};
  };
  image::Image added = squeezed.height;
  for (std::size_t i = 0; i < added.valueCount(); ++i) added.values()[i] -= neutral.height.values()[i];
  const auto [ax, ay] = gradients(added);
  const auto [gx, gy] = gradients(squeezed.height);
  const auto [nx, ny] = gradients(neutral.height);
  EXPECT_GT(ax, 3.0 * ay);  // the added relief: grooves run along y, across compression (x)
  EXPECT_GT(gx, 1.5 * gy);  // still clearly anisotropic with the pores included
  EXPECT_LT(nx, 1.3 * ny);  // the neutral pores and micro-relief are not
  EXPECT_LT(ny, 1.3 * nx);
  std::printf("gradient x/y: added %.2f, squeezed %.2f, neutral %.2f\n", ax / ay, gx / gy, nx / ny);
  // Wrinkles add (negative) relief.
  double varN = 0, varS = 0, meanN = 0, meanS = 0;
  for (float v : neutral.height.values()) meanN += v;
  for (float v : squeezed.height.values()) meanS += v;
  meanN /= static_cast<double>(neutral.height.valueCount());
  meanS /= static_cast<double>(squeezed.height.valueCount());
  for (float v : neutral.height.values()) varN += (v - meanN) * (v - meanN);
  for (float v : squeezed.height.values()) varS += (v - meanS) * (v - meanS);
  EXPECT_GT(varS, 4 * varN);
  EXPECT_LT(meanS, meanN);
  // Blood pushed out; albedo paler in red-to-green terms; melanin unchanged.
  EXPECT_LT(mean(squeezed.hemoglobin, 0, 256), 0.8 * mean(neutral.hemoglobin, 0, 256));
  EXPECT_EQ(squeezed.melanin.values(), neutral.melanin.values());
  EXPECT_LT(mean(squeezed.albedo, 0, 256, 0) / mean(squeezed.albedo, 0, 256, 1),
            mean(neutral.albedo, 0, 256, 0) / mean(neutral.albedo, 0, 256, 1));
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const float* n = squeezed.normal.pixel(x, y);
      ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-4f);
    }
  }
}

TEST(SkinMaps, StretchLowersBloodSlightly) {
  const mesh::Mesh m = plane(2.0f);
  SkinMapParams p;
  p.size = 64;
  const SkinMaps neutral = makeSkinMaps(m, nullptr, p);
  std::vector<Vec3f> posed = m.positions;
  for (Vec3f& q : posed) q *= 1.2f;  // area x 1.44, no compression
  const SkinMaps stretched = makeExpressionSkinMaps(neutral, m, posed, p);
  const double hbN = mean(neutral.hemoglobin, 0, 64), hbS = mean(stretched.hemoglobin, 0, 64);
  EXPECT_LT(hbS, hbN);
  EXPECT_GT(hbS, 0.7 * hbN);
  EXPECT_EQ(stretched.height.values(), neutral.height.values());
}

TEST(SkinMaps, SavesPreviewsOfNeutralAndCompressed) {
  // A 12 cm "face" square at 1024: 0.12 mm per texel, about a real face at 2K.
  const mesh::Mesh m = plane(12.0f, 32);
  const Eigen::MatrixXf w = faceLikeWeights(m);
  SkinMapParams p;
  p.size = 1024;
  const auto t0 = std::chrono::steady_clock::now();
  const SkinMaps neutral = makeSkinMaps(m, &w, p);
  const auto t1 = std::chrono::steady_clock::now();
  // Squeeze the upper-middle band along x (a frown between the eyes / crow's feet like).
  std::vector<Vec3f> posed = m.positions;
  for (Vec3f& q : posed) {
    const float band = std::exp(-std::pow((q.y() - 7.5f) / 1.5f, 2.0f));
    q.x() = 6.0f + (q.x() - 6.0f) * (1.0f - 0.35f * band);
  }
  const SkinMaps squeezed = makeExpressionSkinMaps(neutral, m, posed, p);
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("1K neutral %.2f s, expression %.2f s\n",
              std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  const auto dir = test::outputDir("face");
  ASSERT_TRUE(saveSkinMaps(dir / "skin_neutral", neutral).ok());
  ASSERT_TRUE(saveSkinMaps(dir / "skin_compressed", squeezed).ok());
  for (const char* name : {"melanin.exr", "hemoglobin.exr", "albedo.exr", "specular.exr",
                           "cavity.exr", "height.exr", "normal.exr", "albedo.png", "normal.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "skin_neutral" / name)) << name;
  }
}

}  // namespace
}  // namespace ira::face
