#include "ira/render/shading/smaa_diagonal_area.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ira/core/check.h"

namespace ira::render::shading {
namespace {

// Sorts v[0, n) ascending (n <= 5; insertion sort, no std::sort on a fixed array).
void sortSmall(float* v, int n) {
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]);
  }
}

// Integral over [a, b] of clamp(f, 0, 1) and clamp(-f, 0, 1) for the linear f with f(a) = fa,
// f(b) = fb, added to (below, above). Split where f crosses -1, 0 or 1, so each piece is linear
// (trapezoid rule exact).
void addClamped(float a, float b, float fa, float fb, Vec2f& area) {
  if (b <= a) return;
  float cuts[5] = {a, b, a, a, a};
  int n = 2;
  for (float level : {-1.0f, 0.0f, 1.0f}) {
    if ((fa - level) * (fb - level) < 0.0f) cuts[n++] = a + (b - a) * (level - fa) / (fb - fa);
  }
  sortSmall(cuts, n);
  auto f = [&](float x) { return fa + (fb - fa) * (x - a) / (b - a); };
  for (int i = 0; i + 1 < n; ++i) {
    const float x0 = cuts[i], x1 = cuts[i + 1];
    const float y0 = f(x0), y1 = f(x1);
    area.x() += 0.5f * (std::clamp(y0, 0.0f, 1.0f) + std::clamp(y1, 0.0f, 1.0f)) * (x1 - x0);
    area.y() += 0.5f * (std::clamp(-y0, 0.0f, 1.0f) + std::clamp(-y1, 0.0f, 1.0f)) * (x1 - x0);
  }
}

}  // namespace

SmaaDiagonalLine smaaDiagonalLine(int direction, int e1, int e2, int d1, int d2, float offset) {
  IRA_CHECK(direction == kSmaaDiagonalUpRight || direction == kSmaaDiagonalDownRight,
            "smaaDiagonalLine: direction must be 0 or 1");
  IRA_CHECK(e1 >= 0 && e1 <= 3 && e2 >= 0 && e2 <= 3, "smaaDiagonalLine: end code out of range");
  IRA_CHECK(d1 >= -1 && d2 >= 0, "smaaDiagonalLine: distance out of range");
  IRA_CHECK(std::abs(offset) < 0.5f, "smaaDiagonalLine: offset must be below half a pixel");
  if (d1 < 0) e1 = kSmaaDiagEndHorizontal;  // the T-only pixel before a horizontal start
  const float a = float(d1), b = float(d2);
  // Start (bottom-left) and end (top-right) points, the current pixel's corner at the origin;
  // every diagonal pixel's top-left corner has x + y = 0, the base line x + y = 1/2.
  Vec2f start(-a, a + 0.5f), end(b + 1.0f, -b - 0.5f);
  if (e1 == kSmaaDiagEndHorizontal) start = Vec2f(-a - 1.0f, a + 1.0f);
  if (e1 == kSmaaDiagEndVertical) start = Vec2f(-a, a + 1.0f);
  if (e2 == kSmaaDiagEndHorizontal) end = Vec2f(b + 1.0f, -b);
  if (e2 == kSmaaDiagEndVertical) end = Vec2f(b + 1.0f, -b - 1.0f);
  const float h1 = start.x() + start.y() - 0.5f, h2 = end.x() + end.y() - 0.5f;
  SmaaDiagonalLine line;
  line.points[0] = start;
  if (h1 * h2 < 0.0f) {  // Z: one straight line
    line.points[1] = end;
    line.count = 2;
  } else {  // L, U, or the base line itself
    const float xm = 0.5f * (start.x() + end.x());
    line.points[1] = Vec2f(xm, 0.5f - xm);
    line.points[2] = end;
    line.count = 3;
  }
  // The jitter (o, -o) is undone by moving the line by (-o, o); mirrored (down-right): (o, o).
  const Vec2f shift = direction == kSmaaDiagonalUpRight ? Vec2f(-offset, offset)
                                                        : Vec2f(offset, offset);
  for (int i = 0; i < line.count; ++i) line.points[i] += shift;
  return line;
}

Vec2f smaaDiagonalArea(int direction, int e1, int e2, int d1, int d2, float offset) {
  const SmaaDiagonalLine line = smaaDiagonalLine(direction, e1, e2, d1, d2, offset);
  // y of the polyline at x, its first and last segments extended beyond the ends.
  auto yAt = [&](float x) {
    int s = 0;
    while (s + 2 < line.count && x > line.points[s + 1].x()) ++s;
    const Vec2f& p = line.points[s];
    const Vec2f& q = line.points[s + 1];
    return p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x());
  };
  // Breakpoints of the column [0, 1]: the polyline's inner points.
  float cuts[4] = {0.0f, 1.0f, 0.0f, 0.0f};
  int n = 2;
  for (int i = 1; i + 1 < line.count; ++i) {
    const float x = line.points[i].x();
    if (x > 0.0f && x < 1.0f) cuts[n++] = x;
  }
  sortSmall(cuts, n);
  Vec2f area = Vec2f::Zero();
  // Below the edge (y > 0): the current pixel's part on the other side; above (y < 0): the
  // pixel above's part on the current side.
  for (int i = 0; i + 1 < n; ++i) {
    addClamped(cuts[i], cuts[i + 1], yAt(cuts[i]), yAt(cuts[i + 1]), area);
  }
  return area;
}

}  // namespace ira::render::shading
