#include "ira/correspond/delaunay_warp.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::correspond {
namespace {

// A scattered set of target landmarks inside a 128 x 96 image.
std::vector<Vec2f> scattered() {
  std::vector<Vec2f> pts;
  for (int i = 0; i < 30; ++i) {
    const float a = 0.5f + 0.45f * std::sin(1.7f * i + 0.3f), b = 0.5f + 0.45f * std::cos(2.3f * i * i + 1.1f);
    pts.emplace_back(128.0f * a, 96.0f * b);
  }
  return pts;
}

bool insideHull(const std::vector<Vec2f>& pts, const std::vector<std::array<int, 3>>& tris, const Vec2f& p) {
  for (const auto& t : tris) {
    const Vec2f a = pts[std::size_t(t[0])], b = pts[std::size_t(t[1])], c = pts[std::size_t(t[2])];
    auto cross = [](Vec2f u, Vec2f v, Vec2f q) { return (v.x() - u.x()) * (q.y() - u.y()) - (v.y() - u.y()) * (q.x() - u.x()); };
    if (cross(a, b, p) > 0.01f && cross(b, c, p) > 0.01f && cross(c, a, p) > 0.01f) return true;
  }
  return false;
}

TEST(DelaunayTriangles, CoversASquareWithTwoTrianglesAndOrientsThem) {
  const std::vector<Vec2f> pts = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};
  const auto tris = delaunayTriangles(pts);
  ASSERT_EQ(tris.size(), 2u);
  double area = 0;
  for (const auto& t : tris) {
    for (int k : t) EXPECT_LT(k, 4);  // the duplicate (index 4) is merged into index 0
    const Vec2f a = pts[std::size_t(t[0])], b = pts[std::size_t(t[1])], c = pts[std::size_t(t[2])];
    const double s = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
    EXPECT_GT(s, 0.0);
    area += s;
  }
  EXPECT_NEAR(area, 100.0, 1e-6);
}

TEST(DelaunayTriangles, IsEmptyForFewerThanThreePoints) {
  EXPECT_TRUE(delaunayTriangles({{1, 1}, {2, 2}}).empty());
}

TEST(PiecewiseAffineDisplacement, IdentityLandmarksGiveZeroDisplacement) {
  LandmarkPairs pairs;
  pairs.target = scattered();
  pairs.source = pairs.target;
  pairs.pinned.assign(pairs.target.size(), false);
  const image::Image d = piecewiseAffineDisplacement(pairs, 128, 96);
  ASSERT_EQ(d.width(), 128);
  ASSERT_EQ(d.height(), 96);
  ASSERT_EQ(d.channels(), 2);
  for (float v : d.values()) ASSERT_NEAR(v, 0.0f, 1e-4f);
}

// source = A * target + t: inside the landmarks' hull every triangle's affine map is A, t exactly.
TEST(PiecewiseAffineDisplacement, IsExactForAnAffineMapInsideTheHull) {
  Eigen::Matrix2f a;
  a << 1.05f, 0.08f, -0.06f, 0.95f;
  const Vec2f t(3.5f, -2.25f);
  LandmarkPairs pairs;
  pairs.target = scattered();
  for (const Vec2f& p : pairs.target) pairs.source.push_back(a * p + t);
  pairs.pinned.assign(pairs.target.size(), false);
  // The warp triangulates the landmarks together with the 4 image corners; with identity corners
  // the map is affine exactly on the triangles whose 3 vertices are landmarks.
  std::vector<Vec2f> withCorners = pairs.target;
  for (const Vec2f& c : {Vec2f(0, 0), Vec2f(128, 0), Vec2f(0, 96), Vec2f(128, 96)}) withCorners.push_back(c);
  std::vector<std::array<int, 3>> tris;
  for (const auto& tri : delaunayTriangles(withCorners)) {
    if (tri[0] < 30 && tri[1] < 30 && tri[2] < 30) tris.push_back(tri);
  }
  for (CornerMode mode : {CornerMode::kIdentity, CornerMode::kAffineFit}) {
    const image::Image d = piecewiseAffineDisplacement(pairs, 128, 96, {mode});
    int checked = 0;
    float maxErr = 0.0f;
    for (int y = 0; y < 96; ++y) {
      for (int x = 0; x < 128; ++x) {
        const Vec2f p(x + 0.5f, y + 0.5f);
        // kAffineFit maps the corners by the exact affine too, so the whole image is exact.
        if (mode == CornerMode::kIdentity && !insideHull(pairs.target, tris, p)) continue;
        const Vec2f expect = a * p + t - p;
        maxErr = std::max(maxErr, (Vec2f(d.at(x, y, 0), d.at(x, y, 1)) - expect).norm());
        ++checked;
      }
    }
    EXPECT_GT(checked, 128 * 96 / 4);
    EXPECT_LT(maxErr, 2e-3f) << "corner mode " << int(mode);
  }
}

TEST(PiecewiseAffineDisplacement, IsContinuousAndMatchesLandmarksExactly) {
  LandmarkPairs pairs;
  pairs.target = {{20.5f, 20.5f}, {100.5f, 30.5f}, {60.5f, 80.5f}, {40.5f, 50.5f}};
  pairs.source = {{22.5f, 19.5f}, {98.5f, 33.5f}, {61.5f, 77.5f}, {43.5f, 52.5f}};
  pairs.pinned.assign(4, false);
  const image::Image d = piecewiseAffineDisplacement(pairs, 128, 96);
  for (std::size_t i = 0; i < 4; ++i) {  // landmarks sit on pixel centres
    const int x = int(pairs.target[i].x()), y = int(pairs.target[i].y());
    EXPECT_NEAR(d.at(x, y, 0), pairs.source[i].x() - pairs.target[i].x(), 1e-4f);
    EXPECT_NEAR(d.at(x, y, 1), pairs.source[i].y() - pairs.target[i].y(), 1e-4f);
  }
  // Corners map to themselves (identity corners): displacement tends to zero there.
  EXPECT_LT(std::abs(d.at(0, 0, 0)) + std::abs(d.at(0, 0, 1)), 0.2f);
  // Neighbouring pixels differ by at most the largest triangle gradient (here < 0.2 px / px).
  for (int y = 0; y < 96; ++y) {
    for (int x = 1; x < 128; ++x) {
      ASSERT_LT(std::abs(d.at(x, y, 0) - d.at(x - 1, y, 0)), 0.2f);
    }
  }
}

}  // namespace
}  // namespace ira::correspond

namespace ira::correspond {
namespace {

// Border points are mapped like the corners: with kAffineFit an affine landmark map stays exact
// on the whole image; with kIdentity they hold the edges near zero displacement.
TEST(PiecewiseAffineDisplacement, BorderPointsAreMappedLikeTheCorners) {
  Eigen::Matrix2f a;
  a << 1.02f, 0.05f, -0.04f, 0.98f;
  const Vec2f t(2.5f, -1.5f);
  LandmarkPairs pairs;
  for (const Vec2f& p : scattered()) {
    pairs.target.push_back(Vec2f(32.0f, 24.0f) + 0.5f * p);  // a hull well inside the image
    pairs.source.push_back(a * pairs.target.back() + t);
  }
  pairs.pinned.assign(pairs.target.size(), false);
  PiecewiseAffineParams params;
  params.corners = CornerMode::kAffineFit;
  params.borderPointsPerEdge = 3;
  const image::Image exact = piecewiseAffineDisplacement(pairs, 128, 96, params);
  float maxErr = 0.0f;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 128; ++x) {
      const Vec2f p(x + 0.5f, y + 0.5f);
      maxErr = std::max(maxErr, (Vec2f(exact.at(x, y, 0), exact.at(x, y, 1)) - (a * p + t - p)).norm());
    }
  }
  EXPECT_LT(maxErr, 2e-3f);

  // kIdentity: no pixel centre lies on an edge, so compare the outermost pixels with and without
  // the border points.
  params.corners = CornerMode::kIdentity;
  const image::Image with = piecewiseAffineDisplacement(pairs, 128, 96, params);
  params.borderPointsPerEdge = 0;
  const image::Image without = piecewiseAffineDisplacement(pairs, 128, 96, params);
  const float bound = (a * Vec2f(128, 96) + t - Vec2f(128, 96)).norm() + 1.0f;
  double edgeWith = 0.0, edgeWithout = 0.0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 128; ++x) {
      const float m = Vec2f(with.at(x, y, 0), with.at(x, y, 1)).norm();
      EXPECT_LE(m, bound);
      if (x == 0 || y == 0 || x == 127 || y == 95) {
        edgeWith += m;
        edgeWithout += Vec2f(without.at(x, y, 0), without.at(x, y, 1)).norm();
      }
    }
  }
  // Pinned every 32 / 24 px along the edges, the outermost pixels move less than with the corners
  // alone (which leave the edges between them to the landmark fan).
  EXPECT_LT(edgeWith, edgeWithout);
}

}  // namespace
}  // namespace ira::correspond
