#include "ira/render/shading/smaa_area_texture.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"

namespace ira::render::shading {
namespace {

// Adds the parts below (x) and above (y) zero of the line (xa, ya) -> (xb, yb), clipped to the
// pixel [u0, u1], to `area`.
void addSegment(float xa, float ya, float xb, float yb, float u0, float u1, Vec2f& area) {
  const float lo = std::max(xa, u0);
  const float hi = std::min(xb, u1);
  if (hi <= lo || xb <= xa) return;
  auto height = [&](float x) { return ya + (yb - ya) * (x - xa) / (xb - xa); };
  float y0 = height(lo);
  float y1 = height(hi);
  auto add = [&](float width, float a, float b) {  // a, b share a sign (or are 0)
    const float mean = 0.5f * (a + b) * width;
    if (mean < 0.0f) area.x() -= mean;
    else area.y() += mean;
  };
  if ((y0 < 0.0f && y1 > 0.0f) || (y0 > 0.0f && y1 < 0.0f)) {
    const float xc = lo + (hi - lo) * y0 / (y0 - y1);  // zero crossing
    add(xc - lo, y0, 0.0f);
    add(hi - xc, 0.0f, y1);
  } else {
    add(hi - lo, y0, y1);
  }
}

}  // namespace

float smaaEndHeight(int crossing) {
  IRA_CHECK(crossing >= 0 && crossing <= 3, "smaaEndHeight: crossing code out of range");
  if (crossing == kSmaaCrossOther) return 0.5f;
  if (crossing == kSmaaCrossCurrent) return -0.5f;
  return 0.0f;
}

int smaaSubsampleLayer(float offset) {
  for (int k = 0; k < kSmaaSubsampleLayers; ++k) {
    if (offset == kSmaaSubsampleOffsets[k]) return k;
  }
  IRA_CHECK(false, "smaaSubsampleLayer: not a subsample offset");
  return 0;
}

Vec2f smaaOrthogonalArea(int e1, int e2, int d1, int d2, float offset) {
  IRA_CHECK(d1 >= 0 && d2 >= 0, "smaaOrthogonalArea: negative distance");
  IRA_CHECK(std::abs(offset) < 0.5f, "smaaOrthogonalArea: offset must be below half a pixel");
  float h1 = smaaEndHeight(e1);
  float h2 = smaaEndHeight(e2);
  const float length = float(d1 + d2 + 1);
  const float u0 = float(d1);
  const float u1 = u0 + 1.0f;
  Vec2f area = Vec2f::Zero();
  const bool z = h1 != 0.0f && h2 != 0.0f && h1 == -h2;
  if (h1 == 0.0f && h2 == 0.0f) return area;  // flat runs stay unfiltered (also offset)
  // The subsample offset moves the silhouette by `offset` along the run and towards the other
  // side (the T2x jitter is diagonal); the middle of L and U shapes keeps height 0 (SMAA).
  if (h1 != 0.0f) h1 += offset;
  if (h2 != 0.0f) h2 += offset;
  const float x0 = offset, x1 = 0.5f * length + offset, x2 = length + offset;
  if (z) {
    addSegment(x0, h1, x2, h2, u0, u1, area);
  } else {  // L, U (or nothing: both heights 0 give zero areas)
    addSegment(x0, h1, x1, 0.0f, u0, u1, area);
    addSegment(x1, 0.0f, x2, h2, u0, u1, area);
  }
  return area;
}

SmaaAreaTexture makeSmaaAreaTexture(int maxDistance) {
  IRA_CHECK(maxDistance >= 2 && maxDistance % 2 == 0,
            "makeSmaaAreaTexture: maxDistance must be even and >= 2");
  SmaaAreaTexture texture;
  texture.maxDistance = maxDistance;
  texture.size = 4 * maxDistance;
  texture.layers = kSmaaSubsampleLayers;
  texture.diagonalDistance = maxDistance / 2;
  texture.width = texture.size + 4 * texture.diagonalDistance;
  texture.texels.assign(std::size_t(texture.width) * std::size_t(texture.size * texture.layers),
                        Vec2f::Zero());
  const int dd = texture.diagonalDistance;
  for (int layer = 0; layer < texture.layers; ++layer) {
    const float offset = kSmaaSubsampleOffsets[layer];
    for (int e2 = 0; e2 < 4; ++e2) {
      for (int e1 = 0; e1 < 4; ++e1) {
        for (int d2 = 0; d2 < maxDistance; ++d2) {
          for (int d1 = 0; d1 < maxDistance; ++d1) {
            texture.texels[std::size_t((layer * texture.size + e2 * maxDistance + d2) *
                                           texture.width +
                                       (e1 * maxDistance + d1))] =
                smaaOrthogonalArea(e1, e2, d1, d2, offset);
          }
        }
        for (int direction : {kSmaaDiagonalUpRight, kSmaaDiagonalDownRight}) {
          const int row0 = (2 * layer + direction) * 4 * dd + e2 * dd;
          for (int d2 = 0; d2 < dd; ++d2) {
            for (int d1 = -1; d1 + 1 < dd; ++d1) {
              texture.texels[std::size_t((row0 + d2) * texture.width + texture.size +
                                         e1 * dd + d1 + 1)] =
                  smaaDiagonalArea(direction, e1, e2, d1, d2, offset);
            }
          }
        }
      }
    }
  }
  return texture;
}

}  // namespace ira::render::shading
