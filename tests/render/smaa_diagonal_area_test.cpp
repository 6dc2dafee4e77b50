// SMAA's diagonal patterns (issue 7; Jimenez et al. 2012, section 3.2): the diagonal half of the
// area texture against coverage computed independently here, by clipping the pixel squares with
// the reconstructed line (polygon clipping, shoelace areas), and against the exact coverage of
// straight lines whose staircases form the patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ira/render/shading/smaa_area_texture.h"
#include "ira/render/shading/smaa_diagonal_area.h"

namespace ira::render::shading {
namespace {

using Polygon = std::vector<Vec2f>;

// Sutherland-Hodgman: the part of `poly` where side(p) >= 0 (side linear).
template <class Side>
Polygon clip(const Polygon& poly, Side side) {
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2f a = poly[i], b = poly[(i + 1) % poly.size()];
    const float sa = side(a), sb = side(b);
    if (sa >= 0.0f) out.push_back(a);
    if ((sa >= 0.0f) != (sb >= 0.0f)) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

float areaOf(const Polygon& poly) {
  float twice = 0.0f;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2f a = poly[i], b = poly[(i + 1) % poly.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5f * std::abs(twice);
}

// Coverage of the current pixel [0, 1]^2 (y down) by a polyline (x increasing; first and last
// segments extended): x = the current pixel's part above the line (y < line), y = the part of
// the pixel above, [0, 1] x [-1, 0], below the line.
Vec2f clippedCoverage(const std::vector<Vec2f>& line) {
  Vec2f area = Vec2f::Zero();
  for (std::size_t s = 0; s + 1 < line.size(); ++s) {
    const float x0 = s == 0 ? -1e3f : line[s].x();
    const float x1 = s + 2 == line.size() ? 1e3f : line[s + 1].x();
    const float lo = std::max(0.0f, x0), hi = std::min(1.0f, x1);
    if (hi <= lo) continue;
    const Vec2f a = line[s], b = line[s + 1];
    // > 0 below the line (larger y) for a segment with b.x > a.x.
    auto below = [&](const Vec2f& p) {
      return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
    };
    const Polygon current = {{lo, 0}, {hi, 0}, {hi, 1}, {lo, 1}};
    const Polygon above = {{lo, -1}, {hi, -1}, {hi, 0}, {lo, 0}};
    area.x() += areaOf(clip(current, [&](const Vec2f& p) { return -below(p); }));
    area.y() += areaOf(clip(above, below));
  }
  return area;
}

// The pattern's line from its definition (the top-left corners of the staircase pixels at the
// ends), up-right frame, current pixel's corner at the origin; down-right mirrored.
std::vector<Vec2f> patternLine(int direction, int e1, int e2, int d1, int d2, float o) {
  const Vec2f first(float(-d1), float(d1)), last(float(d2), float(-d2));  // pixel corners
  if (d1 < 0) e1 = kSmaaDiagEndHorizontal;
  Vec2f start = first + Vec2f(0.0f, 0.5f);  // left edge midpoint of the first pixel
  if (e1 == kSmaaDiagEndHorizontal) start = first + Vec2f(-1, 1);
  if (e1 == kSmaaDiagEndVertical) start = first + Vec2f(0, 1);
  Vec2f end = last + Vec2f(1.0f, -0.5f);  // base line at the last pixel's right border
  if (e2 == kSmaaDiagEndHorizontal) end = last + Vec2f(1, 0);
  if (e2 == kSmaaDiagEndVertical) end = last + Vec2f(1, -1);
  const float h1 = start.sum() - 0.5f, h2 = end.sum() - 0.5f;
  std::vector<Vec2f> line = {start};
  if (!(h1 * h2 < 0.0f)) {
    const float xm = 0.5f * (start.x() + end.x());
    line.emplace_back(xm, 0.5f - xm);
  }
  line.push_back(end);
  const Vec2f shift = direction == 0 ? Vec2f(-o, o) : Vec2f(o, o);
  for (Vec2f& p : line) p += shift;
  return line;
}

TEST(SmaaDiagonalArea, HandComputedPatterns) {
  // The middle of a long 45 degree run: the base line x + y = 1/2, two triangles of 1/8.
  const Vec2f base = smaaDiagonalArea(kSmaaDiagonalUpRight, 0, 0, 5, 5);
  EXPECT_NEAR(base.x(), 0.125f, 1e-6f);
  EXPECT_NEAR(base.y(), 0.125f, 1e-6f);
  // A long Z of horizontal ends (a line a little flatter than 45 degrees) at its middle pixel:
  // (-6, 6) -> (6, -5): y = 1/2 - 11/12 x crosses the top edge at x = 6/11: the triangle below
  // it is 6/11 * 1/2 / 2, the one above (5/11) * (5/12) / 2.
  const Vec2f z = smaaDiagonalArea(kSmaaDiagonalUpRight, kSmaaDiagEndHorizontal,
                                   kSmaaDiagEndHorizontal, 5, 5);
  EXPECT_NEAR(z.x(), 6.0f / 11.0f * 0.25f, 1e-6f);
  EXPECT_NEAR(z.y(), 5.0f / 11.0f * 5.0f / 24.0f, 1e-6f);
  // U (horizontal start, vertical end: both ends above-left of the base line) at the first
  // pixel of three: (-1, 1) -> (1, -0.5) on the base line -> (3, -3).
  const Vec2f u = smaaDiagonalArea(kSmaaDiagonalUpRight, kSmaaDiagEndHorizontal,
                                   kSmaaDiagEndVertical, 0, 2);
  EXPECT_NEAR(u.sum(), clippedCoverage({{-1, 1}, {1, -0.5f}, {3, -3}}).sum(), 1e-6f);
  // y = 1/4 - 3/4 x over the column: crosses the edge at x = 1/3.
  EXPECT_NEAR(u.x(), 0.5f / 3.0f * 0.25f, 1e-6f);
  EXPECT_NEAR(u.y(), 0.5f * 2.0f / 3.0f * 0.5f, 1e-6f);
}

TEST(SmaaDiagonalArea, SampledEntriesMatchClippedCoverage) {
  const SmaaAreaTexture texture = makeSmaaAreaTexture(16);
  ASSERT_EQ(texture.diagonalDistance, 8);
  ASSERT_EQ(texture.width, 64 + 32);
  ASSERT_EQ(texture.texels.size(), std::size_t(96 * 64 * 3));
  int checked = 0;
  for (int layer = 0; layer < kSmaaSubsampleLayers; ++layer) {
    for (int direction : {kSmaaDiagonalUpRight, kSmaaDiagonalDownRight}) {
      for (int e1 = 0; e1 < 4; ++e1) {
        for (int e2 = 0; e2 < 4; ++e2) {
          for (int d1 : {-1, 0, 1, 3, 6}) {
            for (int d2 : {0, 1, 2, 5, 7}) {
              const Vec2f entry = texture.atDiagonal(direction, e1, e2, d1, d2, layer);
              const Vec2f clipped = clippedCoverage(
                  patternLine(direction, e1, e2, d1, d2, kSmaaSubsampleOffsets[layer]));
              EXPECT_NEAR(entry.x(), clipped.x(), 1e-4f)
                  << direction << " " << e1 << e2 << " d " << d1 << "," << d2 << " L" << layer;
              EXPECT_NEAR(entry.y(), clipped.y(), 1e-4f)
                  << direction << " " << e1 << e2 << " d " << d1 << "," << d2 << " L" << layer;
              ++checked;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 2400);
  // Without an offset, the down-right patterns are the up-right ones mirrored: same areas.
  for (int e1 = 0; e1 < 4; ++e1) {
    for (int e2 = 0; e2 < 4; ++e2) {
      EXPECT_EQ(texture.atDiagonal(0, e1, e2, 2, 3), texture.atDiagonal(1, e1, e2, 2, 3));
    }
  }
  // The orthogonal half is unchanged by the diagonal half beside it.
  EXPECT_EQ(texture.at(kSmaaCrossCurrent, kSmaaCrossOther, 0, 0),
            smaaOrthogonalArea(kSmaaCrossCurrent, kSmaaCrossOther, 0, 0));
}

// Straight lines y = -m x + c (y down, other side above-left) rasterised at pixel centres: the
// pattern of each staircase pixel, read from the staircase, gives the exact coverage of the line
// in the middle of all lines with that staircase.
struct Staircase {
  float m, c;
  int row(int x) const {  // first pixel row below the line in column x
    return int(std::floor(-m * (float(x) + 0.5f) + c - 0.5f)) + 1;
  }
  bool fg(int x, int y) const { return y >= row(x); }
  bool left(int x, int y) const { return fg(x, y) != fg(x - 1, y); }
  bool top(int x, int y) const { return fg(x, y) != fg(x, y - 1); }
  bool diagonal(int x, int y) const { return left(x, y) && top(x, y); }
};

TEST(SmaaDiagonalArea, StraightLinesOfTheirStaircaseAreExact) {
  // Slope 2/3: diagonal runs of two pixels between single horizontal steps; 45 degrees.
  // c at the middle of the band of lines with the same staircase.
  for (const Staircase line : {Staircase{2.0f / 3.0f, 2.0f / 3.0f}, Staircase{1.0f, 0.5f}}) {
    int checked = 0;
    for (int x = 0; x < 12; ++x) {
      const int y = line.row(x);
      if (!line.top(x, y)) continue;
      // Walk the up-right diagonal through (x, y) (or the one after the T-only pixel).
      // An end the walk does not reach within 6 pixels has no code (as in the shader).
      int d1 = 0, d2 = 0;
      if (!line.diagonal(x, y)) {
        if (!line.diagonal(x + 1, y - 1)) continue;
        d1 = -1;
        d2 = 1;
      } else {
        while (line.diagonal(x - d1 - 1, y + d1 + 1) && d1 < 6) ++d1;
      }
      while (line.diagonal(x + d2 + 1, y - d2 - 1) && d2 < 6) ++d2;
      if (d1 + d2 + 1 < 2) continue;
      const int fx = x - d1, fy = y + d1, lx = x + d2, ly = y - d2;
      int e1 = kSmaaDiagEndHorizontal;
      if (d1 >= 0) e1 = (line.top(fx - 1, fy + 1) ? 1 : 0) + (line.left(fx, fy + 1) ? 2 : 0);
      int e2 = (line.top(lx + 1, ly) ? 1 : 0) + (line.left(lx + 1, ly - 1) ? 2 : 0);
      if (d1 == 6) e1 = kSmaaDiagEndNone;
      if (d2 == 6) e2 = kSmaaDiagEndNone;
      const Vec2f areas = smaaDiagonalArea(kSmaaDiagonalUpRight, e1, e2, d1, d2);
      // The true line relative to the pixel's corner (x, y).
      auto yAt = [&](float u) { return -line.m * (u + float(x)) + line.c - float(y); };
      const Vec2f exact = clippedCoverage({{-50.0f, yAt(-50.0f)}, {50.0f, yAt(50.0f)}});
      EXPECT_NEAR(areas.x(), exact.x(), 1e-4f) << "m " << line.m << " x " << x;
      EXPECT_NEAR(areas.y(), exact.y(), 1e-4f) << "m " << line.m << " x " << x;
      ++checked;
    }
    EXPECT_GE(checked, 6) << "m " << line.m;
  }
}

}  // namespace
}  // namespace ira::render::shading
