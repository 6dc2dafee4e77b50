#include "ira/render/shading/smaa_area_texture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::render::shading {
namespace {

// Independent coverage of the paper's patterns: the reconstructed silhouette height at x for a
// run of length L with end heights h1, h2 (Z: one line; L/U: through the run's middle at 0).
float silhouette(float x, float h1, float h2, float length) {
  if (h1 != 0.0f && h2 == -h1) return h1 + (h2 - h1) * x / length;
  const float half = 0.5f * length;
  return x < half ? h1 * (1.0f - x / half) : h2 * (x - half) / half;
}

// Fractions of the pixel column [d1, d1 + 1] x [-1, 1] between the edge (y = 0) and the
// silhouette, by point sampling: x below the edge, y above it. Subsample offset o: the
// silhouette moved by o along the run, crossing-end heights raised by o.
Vec2f sampledCoverage(int e1, int e2, int d1, int d2, float o = 0.0f) {
  float h1 = smaaEndHeight(e1), h2 = smaaEndHeight(e2);
  const bool z = h1 != 0.0f && h2 == -h1;
  if (h1 == 0.0f && h2 == 0.0f) return Vec2f::Zero();
  if (h1 != 0.0f) h1 += o;
  if (h2 != 0.0f) h2 += o;
  const float length = float(d1 + d2 + 1);
  constexpr int kN = 400;
  int below = 0, above = 0;
  for (int i = 0; i < kN; ++i) {
    const float x = float(d1) + (float(i) + 0.5f) / kN;
    const float u = x - o;
    if (u < 0.0f || u > length) continue;
    const float h = z ? h1 + (h2 - h1) * u / length : silhouette(u, h1, h2, length);
    for (int j = 0; j < kN; ++j) {
      const float y = (float(j) + 0.5f) / kN;  // distance from the edge, (0, 1)
      if (h < 0.0f && y < -h) ++below;
      if (h > 0.0f && y < h) ++above;
    }
  }
  return Vec2f(float(below), float(above)) / float(kN * kN);
}

TEST(SmaaAreaTexture, EndHeightsFollowTheCrossingSide) {
  EXPECT_EQ(smaaEndHeight(kSmaaCrossNone), 0.0f);
  EXPECT_EQ(smaaEndHeight(kSmaaCrossOther), 0.5f);
  EXPECT_EQ(smaaEndHeight(kSmaaCrossCurrent), -0.5f);
  EXPECT_EQ(smaaEndHeight(kSmaaCrossBoth), 0.0f);
}

TEST(SmaaAreaTexture, HandComputedPatterns) {
  // Z over one pixel: (0, -0.5) -> (1, 0.5): two triangles of 1/8.
  Vec2f z = smaaOrthogonalArea(kSmaaCrossCurrent, kSmaaCrossOther, 0, 0);
  EXPECT_NEAR(z.x(), 0.125f, 1e-6f);
  EXPECT_NEAR(z.y(), 0.125f, 1e-6f);
  // U over one pixel: (0, 0.5) -> (0.5, 0) -> (1, 0.5): 1/4 above.
  Vec2f u = smaaOrthogonalArea(kSmaaCrossOther, kSmaaCrossOther, 0, 0);
  EXPECT_NEAR(u.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(u.y(), 0.25f, 1e-6f);
  // L: (0, 0.5) -> (L/2, 0); at L = 4 the first pixel has the trapezoid (0.5 + 0.25) / 2.
  Vec2f l = smaaOrthogonalArea(kSmaaCrossOther, kSmaaCrossNone, 0, 3);
  EXPECT_NEAR(l.y(), 0.375f, 1e-6f);
  EXPECT_NEAR(smaaOrthogonalArea(kSmaaCrossOther, kSmaaCrossNone, 2, 1).y(), 0.0f, 1e-6f);
  // No crossing, or both sides at both ends: nothing to blend.
  EXPECT_EQ(smaaOrthogonalArea(kSmaaCrossNone, kSmaaCrossNone, 3, 5), Vec2f::Zero());
  EXPECT_EQ(smaaOrthogonalArea(kSmaaCrossBoth, kSmaaCrossBoth, 1, 1), Vec2f::Zero());
  // A long Z (a slope of 1 / 9): pixels sum to the two triangles of 9 * 0.5 / 2 / 2 each side.
  float below = 0.0f, above = 0.0f;
  for (int d1 = 0; d1 < 9; ++d1) {
    const Vec2f a = smaaOrthogonalArea(kSmaaCrossCurrent, kSmaaCrossOther, d1, 8 - d1);
    below += a.x();
    above += a.y();
  }
  EXPECT_NEAR(below, 9.0f * 0.25f * 0.5f, 1e-5f);
  EXPECT_NEAR(above, 9.0f * 0.25f * 0.5f, 1e-5f);
}

TEST(SmaaAreaTexture, SampledEntriesMatchAnalyticCoverage) {
  const SmaaAreaTexture texture = makeSmaaAreaTexture(16);
  ASSERT_EQ(texture.size, 64);
  ASSERT_EQ(texture.layers, kSmaaSubsampleLayers);
  ASSERT_EQ(texture.texels.size(), std::size_t(texture.width) * 64u * 3u);  // + diagonal half
  int checked = 0;
  for (int layer = 0; layer < texture.layers; ++layer)
  for (int e1 = 0; e1 < 4; ++e1) {
    for (int e2 = 0; e2 < 4; ++e2) {
      for (int d1 : {0, 1, 2, 5, 15}) {
        for (int d2 : {0, 1, 3, 8, 15}) {
          const Vec2f entry = texture.at(e1, e2, d1, d2, layer);
          const Vec2f sampled = sampledCoverage(e1, e2, d1, d2, kSmaaSubsampleOffsets[layer]);
          EXPECT_NEAR(entry.x(), sampled.x(), 4e-3f) << e1 << e2 << " d " << d1 << "," << d2;
          EXPECT_NEAR(entry.y(), sampled.y(), 4e-3f) << e1 << e2 << " d " << d1 << "," << d2;
          EXPECT_LE(entry.x(), 0.75f);
          EXPECT_LE(entry.y(), 0.75f);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 1200);
  EXPECT_EQ(smaaSubsampleLayer(-0.25f), 1);
  EXPECT_EQ(smaaSubsampleLayer(0.25f), 2);
  // An offset Z over one pixel, (0.25, -0.25) -> (1.25, 0.75): crossing at x = 0.5.
  const Vec2f zOff = smaaOrthogonalArea(kSmaaCrossCurrent, kSmaaCrossOther, 0, 0, 0.25f);
  EXPECT_NEAR(zOff.x(), 0.5f * 0.25f * 0.25f, 1e-6f);
  EXPECT_NEAR(zOff.y(), 0.5f * 0.5f * 0.5f, 1e-6f);
  // Mirror symmetry (layer 0): swapping the ends and the distances gives the same areas.
  for (int e1 = 0; e1 < 4; ++e1) {
    for (int e2 = 0; e2 < 4; ++e2) {
      const Vec2f a = texture.at(e1, e2, 2, 7);
      const Vec2f b = texture.at(e2, e1, 7, 2);
      EXPECT_NEAR(a.x(), b.x(), 1e-6f);
      EXPECT_NEAR(a.y(), b.y(), 1e-6f);
    }
  }
}

}  // namespace
}  // namespace ira::render::shading
