#include "ira/correspond/correspond_scans.h"

#include "ira/correspond/correspond_preview.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "ira/face/synthetic_scan.h"

namespace ira::correspond {
namespace {

// (n+1)^2 vertices on the UV unit square, 2 n^2 triangles, position = (u, v, 0) * 10 cm.
mesh::Mesh flatGrid(int n) {
  mesh::Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const Vec2f uv(float(i) / n, float(j) / n);
      m.uvs.push_back(uv);
      m.positions.push_back(Vec3f(uv.x(), uv.y(), 0.0f) * 10.0f);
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

float hash01(std::uint32_t x, std::uint32_t y, std::uint32_t s) {
  std::uint32_t h = x * 374761393u + y * 668265263u + s * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return float((h ^ (h >> 16)) & 0xffffffu) / float(0xffffff);
}

// Smooth value noise with cells of `cell` texels.
float valueNoise(float x, float y, float cell, std::uint32_t s) {
  const float fx = x / cell, fy = y / cell;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  float tx = fx - ix, ty = fy - iy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  auto v = [&](int a, int b) { return hash01(std::uint32_t(ix + a), std::uint32_t(iy + b), s); };
  return (v(0, 0) * (1 - tx) + v(1, 0) * tx) * (1 - ty) + (v(0, 1) * (1 - tx) + v(1, 1) * tx) * ty;
}

// A high-frequency "skin-like" albedo: value noise at 3 scales, size x size x 3.
image::Image proceduralAlbedo(int size) {
  image::Image img(size, size, 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float n = 0.5f * valueNoise(x + 0.5f, y + 0.5f, 3.0f, 1) + 0.3f * valueNoise(x + 0.5f, y + 0.5f, 7.0f, 2) +
                      0.2f * valueNoise(x + 0.5f, y + 0.5f, 17.0f, 3);
      img.at(x, y, 0) = 0.2f + 0.6f * n;
      img.at(x, y, 1) = 0.15f + 0.5f * n;
      img.at(x, y, 2) = 0.1f + 0.4f * n;
    }
  }
  return img;
}

struct Fixture {
  face::SyntheticScan source, target;
  LandmarkPairs pairs;
};

// Two scans of one flat textured square, layouts distorted with different seeds; landmarks =
// a k x k grid of mesh vertices, paired by index, at their exact (true) pixels.
Fixture makeFixture(int size, int k, const image::Image* canonicalAlbedo = nullptr) {
  const int n = 32;
  const mesh::Mesh m = flatGrid(n);
  const image::Image albedo = canonicalAlbedo ? *canonicalAlbedo : proceduralAlbedo(size);
  std::vector<std::uint32_t> lm;
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) {
      const int vi = (i + 1) * n / (k + 1), vj = (j + 1) * n / (k + 1);
      lm.push_back(std::uint32_t(vj * (n + 1) + vi));
    }
  }
  face::SyntheticScanParams p;
  p.size = size;
  p.distortionAmplitude = 0.02f;
  p.maxFrequency = 3;
  p.landmarkNoisePixels = 0.0f;
  Fixture f;
  p.seed = 3;
  f.target = face::makeSyntheticScan(m, m.positions, albedo, nullptr, lm, 0, m.faceCount(), p);
  p.seed = 11;
  f.source = face::makeSyntheticScan(m, m.positions, albedo, nullptr, lm, 0, m.faceCount(), p);
  for (const auto& s : f.source.landmarks) {
    for (const auto& t : f.target.landmarks) {
      if (s.index != t.index) continue;
      f.pairs.source.push_back(s.truePixel);
      f.pairs.target.push_back(t.truePixel);
      f.pairs.pinned.push_back(false);
    }
  }
  return f;
}

ScanMaps mapsOf(const face::SyntheticScan& s) {
  return {s.albedo, s.specular, s.normal, s.position, s.mask};
}

TEST(CorrespondScans, RecoversTheTrueWarpOfTwoSyntheticScansToHalfATexel) {
  const Fixture f = makeFixture(256, 4);
  ASSERT_EQ(f.pairs.source.size(), 16u);
  const ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);

  CorrespondParams full;
  auto r = correspondScans(src, tgt, f.pairs, full);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const WarpError e = warpErrorAgainstTruth(r->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);

  CorrespondParams landmarksOnly;
  landmarksOnly.useFlow = false;
  auto rl = correspondScans(src, tgt, f.pairs, landmarksOnly);
  ASSERT_TRUE(rl.ok());
  const WarpError el = warpErrorAgainstTruth(rl->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);

  CorrespondParams identity;  // the error of doing nothing, for scale
  identity.useFlow = false;
  identity.usePrewarp = false;
  auto ri = correspondScans(src, tgt, f.pairs, identity);
  ASSERT_TRUE(ri.ok());
  const WarpError ei = warpErrorAgainstTruth(ri->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);

  std::printf("warp error (texels, 256^2, 16 landmarks): none mean %.3f p99 %.3f | landmarks only mean %.3f p99 %.3f"
              " | full mean %.3f p99 %.3f (%.2f s)\n",
              ei.mean, ei.p99, el.mean, el.p99, e.mean, e.p99, r->seconds);
  EXPECT_GT(e.pixels, 256u * 256u / 2);
  EXPECT_LT(e.mean, 0.5);
  EXPECT_GT(el.mean, 2.0 * e.mean);
  EXPECT_GT(ei.mean, el.mean);

  // The result's maps are the source warped by D, and match the target where correspondence holds.
  ASSERT_EQ(r->warped.albedo.width(), 256);
  ASSERT_EQ(r->warped.position.channels(), 3);
  ASSERT_EQ(r->confidence.channels(), 1);
  double diff = 0.0, diffLandmarks = 0.0;
  std::size_t count = 0;
  for (int y = 8; y < 248; ++y) {
    for (int x = 8; x < 248; ++x) {
      diff += r->difference.at(x, y, 0);
      diffLandmarks += rl->difference.at(x, y, 0);
      ++count;
    }
  }
  EXPECT_LT(diff, 0.5 * diffLandmarks);
  // Positions (u, v, 0) * 10 cm: the warped point cloud shows the canonical point of the target.
  double posErr = 0.0;
  for (int y = 8; y < 248; ++y) {
    for (int x = 8; x < 248; ++x) {
      const Vec3f want(f.target.canonicalUv.at(x, y, 0) * 10.0f, f.target.canonicalUv.at(x, y, 1) * 10.0f, 0.0f);
      posErr += (Vec3f(r->warped.position.at(x, y, 0), r->warped.position.at(x, y, 1), r->warped.position.at(x, y, 2)) -
                 want).norm();
    }
  }
  EXPECT_LT(posErr / double(count), 0.5 * 10.0 / 256.0);  // < half a texel (cm)
}

// Texture only in the middle of the canonical square, flat colour elsewhere (a photographed
// texture's background), and independent sensor noise in each scan: outside the middle the flow
// can only follow the noise; the texture fill replaces it there by a smooth continuation of the
// textured middle.
TEST(CorrespondScans, TheTextureFillHelpsWhereTheAlbedoIsFlatAndNoisy) {
  const int size = 192;
  image::Image albedo = proceduralAlbedo(size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (x + 0.5f) / float(size), v = (y + 0.5f) / float(size);
      if (u > 0.25f && u < 0.75f && v > 0.25f && v < 0.75f) continue;
      for (int c = 0; c < 3; ++c) albedo.at(x, y, c) = 0.4f;
    }
  }
  const Fixture f = makeFixture(size, 2, &albedo);
  ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);
  const auto addNoise = [](image::Image& im, std::uint32_t seed) {
    for (int y = 0; y < im.height(); ++y) {
      for (int x = 0; x < im.width(); ++x) {
        for (int c = 0; c < im.channels(); ++c) {
          im.at(x, y, c) += 0.01f * (hash01(std::uint32_t(x), std::uint32_t(y), seed + std::uint32_t(c)) - 0.5f);
        }
      }
    }
  };
  addNoise(src.albedo, 100);
  addNoise(tgt.albedo, 200);
  CorrespondParams with, without;
  without.textureFill = 0.0f;
  auto rw = correspondScans(src, tgt, f.pairs, with);
  auto ro = correspondScans(src, tgt, f.pairs, without);
  ASSERT_TRUE(rw.ok() && ro.ok());
  const WarpError ew = warpErrorAgainstTruth(rw->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  const WarpError eo = warpErrorAgainstTruth(ro->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  std::printf("flat + noisy outside the middle (192^2): texture fill mean %.3f p99 %.3f | without mean %.3f p99 %.3f texels\n",
              ew.mean, ew.p99, eo.mean, eo.p99);
  EXPECT_LT(ew.mean, eo.mean);
}

TEST(CorrespondScans, PinnedDotsAndMasksKeepTheAnswer) {
  Fixture f = makeFixture(128, 3);
  f.pairs.pinned.assign(f.pairs.source.size(), true);
  const ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);
  auto r = correspondScans(src, tgt, f.pairs, {});
  ASSERT_TRUE(r.ok()) << r.error().message();
  const WarpError e = warpErrorAgainstTruth(r->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  EXPECT_LT(e.mean, 0.75);
  // Identical scans with identical landmarks: the composed warp stays ~0.
  auto same = correspondScans(tgt, tgt, LandmarkPairs{f.pairs.target, f.pairs.target, f.pairs.pinned}, {});
  ASSERT_TRUE(same.ok());
  double m = 0.0;
  for (float v : same->displacement.values()) m += std::abs(v);
  EXPECT_LT(m / double(same->displacement.valueCount()), 0.05);
}

TEST(CorrespondScans, PreviewModeWarpsTheAlbedoOnlyAndStaysWithinATexel) {
  const Fixture f = makeFixture(256, 4);
  const ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);
  const CorrespondParams preview = previewCorrespondParams();
  EXPECT_EQ(preview.flowPasses, 1);
  auto r = correspondScans(src, tgt, f.pairs, preview);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const WarpError e = warpErrorAgainstTruth(r->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  CorrespondParams landmarksOnly;
  landmarksOnly.useFlow = false;
  auto rl = correspondScans(src, tgt, f.pairs, landmarksOnly);
  ASSERT_TRUE(rl.ok());
  const WarpError el = warpErrorAgainstTruth(rl->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  std::printf("preview: mean %.3f p99 %.3f texels (landmarks only %.3f)\n", e.mean, e.p99, el.mean);
  EXPECT_LT(e.mean, 1.0);
  EXPECT_LT(e.mean, 0.5 * el.mean);
  EXPECT_FALSE(r->warped.albedo.empty());
  EXPECT_FALSE(r->warped.mask.empty());
  EXPECT_TRUE(r->warped.position.empty());
  EXPECT_TRUE(r->warped.normal.empty());
  EXPECT_EQ(r->confidence.channels(), 1);
  EXPECT_GE(r->timings.flow, 0.0);
  EXPECT_LE(r->timings.prewarp + r->timings.flow + r->timings.warp + r->timings.confidence, r->seconds + 1e-6);
}

TEST(CorrespondScans, ACachedTargetInputGivesTheSameAnswer) {
  Fixture f = makeFixture(128, 3);
  f.pairs.pinned[1] = true;
  const ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);
  const CorrespondParams params = previewCorrespondParams();
  auto a = correspondScans(src, tgt, f.pairs, params);
  const image::Image input = prepareTargetFlowInput(tgt, f.pairs, params);
  auto b = correspondScans(src, tgt, f.pairs, params, input);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->displacement.valueCount(), b->displacement.valueCount());
  for (std::size_t i = 0; i < a->displacement.valueCount(); ++i) {
    ASSERT_EQ(a->displacement.data()[i], b->displacement.data()[i]) << i;
  }
}

TEST(CorrespondScans, FlowsAtAReducedSizeAreUpsampledToTheScan) {
  const Fixture f = makeFixture(256, 4);
  const ScanMaps src = mapsOf(f.source), tgt = mapsOf(f.target);
  CorrespondParams reduced;
  reduced.flowMaxSize = 128;
  auto r = correspondScans(src, tgt, f.pairs, reduced);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->displacement.width(), 256);
  ASSERT_EQ(r->flow.width(), 256);
  const WarpError e = warpErrorAgainstTruth(r->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  CorrespondParams landmarksOnly;
  landmarksOnly.useFlow = false;
  auto rl = correspondScans(src, tgt, f.pairs, landmarksOnly);
  ASSERT_TRUE(rl.ok());
  const WarpError el = warpErrorAgainstTruth(rl->displacement, f.target.canonicalUv, f.source.distortion, f.target.mask);
  std::printf("flows at 128 for 256 px: mean %.3f p99 %.3f texels (landmarks only %.3f)\n", e.mean, e.p99, el.mean);
  EXPECT_LT(e.mean, 1.0);  // in 256 px texels: the 128 px flow's half texel doubles at most
  EXPECT_LT(e.mean, 0.5 * el.mean);
  EXPECT_EQ(prepareTargetFlowInput(tgt, f.pairs, reduced).width(), 128);
}

TEST(CorrespondPreview, ResizesEveryMapAndScalesTheLandmarks) {
  const Fixture f = makeFixture(128, 3);
  const ScanMaps small = resizeScan(mapsOf(f.source), 64);
  for (const image::Image* m : {&small.albedo, &small.normal, &small.position, &small.mask}) {
    EXPECT_EQ(m->width(), 64);
    EXPECT_EQ(m->height(), 64);
  }
  for (float v : small.mask.values()) EXPECT_TRUE(v == 0.0f || v == 1.0f);
  for (int y = 0; y < 64; y += 7) {
    for (int x = 0; x < 64; x += 7) {
      const float n = Vec3f(small.normal.at(x, y, 0), small.normal.at(x, y, 1), small.normal.at(x, y, 2)).norm();
      if (small.mask.at(x, y) > 0.5f) {
        EXPECT_NEAR(n, 1.0f, 1e-4f);
      }
    }
  }
  const LandmarkPairs half = scaleLandmarkPairs(f.pairs, 128, 64);
  ASSERT_EQ(half.source.size(), f.pairs.source.size());
  EXPECT_FLOAT_EQ(half.source[2].x(), f.pairs.source[2].x() * 0.5f);
  EXPECT_FLOAT_EQ(half.target[4].y(), f.pairs.target[4].y() * 0.5f);
}

TEST(WarpErrorAgainstTruth, IsZeroForTheTrueDisplacementAndCountsTheMask) {
  const int w = 32, h = 16;
  image::Image uv(w, h, 2), d(w, h, 2), mask(w, h, 1, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uv.at(x, y, 0) = (x + 0.5f) / w;
      uv.at(x, y, 1) = 1.0f - (y + 0.5f) / h;
      d.at(x, y, 0) = 1.0f;  // one texel off everywhere
    }
  }
  mask.at(0, 0) = 0.0f;
  const WarpError e = warpErrorAgainstTruth(d, uv, face::ScanDistortion::identity(), mask);
  EXPECT_EQ(e.pixels, std::size_t(w * h - 1));
  EXPECT_NEAR(e.mean, 1.0, 1e-5);
  EXPECT_NEAR(e.p99, 1.0, 1e-5);
}

}  // namespace
}  // namespace ira::correspond
