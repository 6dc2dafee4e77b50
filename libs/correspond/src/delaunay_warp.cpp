#include "ira/correspond/delaunay_warp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "ira/core/check.h"
#include "ira/core/parallel.h"

namespace ira::correspond {
namespace {

double signedArea(const Vec2f& a, const Vec2f& b, const Vec2f& c) {
  return 0.5 * ((double(b.x()) - a.x()) * (double(c.y()) - a.y()) - (double(b.y()) - a.y()) * (double(c.x()) - a.x()));
}

// Least-squares source ~ A target + t (2 x 3 matrix [A t]); identity when ill-conditioned.
Eigen::Matrix<double, 2, 3> affineFit(const std::vector<Vec2f>& target, const std::vector<Vec2f>& source) {
  Eigen::MatrixXd m(target.size(), 3);
  Eigen::MatrixXd r(target.size(), 2);
  for (std::size_t i = 0; i < target.size(); ++i) {
    m.row(Eigen::Index(i)) << target[i].x(), target[i].y(), 1.0;
    r.row(Eigen::Index(i)) << source[i].x(), source[i].y();
  }
  Eigen::Matrix<double, 2, 3> out;
  out << 1, 0, 0, 0, 1, 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  if (s.size() == 3 && s(2) > 1e-9 * s(0)) out = svd.solve(r).transpose();
  return out;
}

}  // namespace

std::vector<std::array<int, 3>> delaunayTriangles(const std::vector<Vec2f>& points) {
  std::vector<std::array<int, 3>> out;
  if (points.size() < 3) return out;
  float minX = points[0].x(), maxX = minX, minY = points[0].y(), maxY = minY;
  for (const Vec2f& p : points) {
    IRA_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()), "delaunayTriangles: non-finite point");
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
    minY = std::min(minY, p.y());
    maxY = std::max(maxY, p.y());
  }
  const float margin = 1.0f + 0.01f * std::max(maxX - minX, maxY - minY);
  const cv::Rect2f rect(minX - margin, minY - margin, maxX - minX + 2 * margin, maxY - minY + 2 * margin);
  cv::Subdiv2D subdiv;
  subdiv.initDelaunay(rect);
  // Map each inserted point back to its index (Subdiv2D merges duplicates into one vertex).
  std::map<std::pair<float, float>, int> index;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto key = std::make_pair(points[i].x(), points[i].y());
    if (index.emplace(key, int(i)).second) subdiv.insert(cv::Point2f(points[i].x(), points[i].y()));
  }
  std::vector<cv::Vec6f> list;
  subdiv.getTriangleList(list);
  for (const cv::Vec6f& t : list) {
    std::array<int, 3> tri{};
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const auto it = index.find(std::make_pair(t[2 * k], t[2 * k + 1]));
      if (it == index.end()) ok = false;  // a vertex of Subdiv2D's outer bounding triangle
      else tri[std::size_t(k)] = it->second;
    }
    if (!ok) continue;
    const double area = signedArea(points[std::size_t(tri[0])], points[std::size_t(tri[1])], points[std::size_t(tri[2])]);
    if (std::abs(area) < 1e-12) continue;
    if (area < 0) std::swap(tri[1], tri[2]);
    out.push_back(tri);
  }
  return out;
}

image::Image piecewiseAffineDisplacement(const LandmarkPairs& pairs, int width, int height,
                                         const PiecewiseAffineParams& params) {
  IRA_CHECK(width >= 1 && height >= 1, "piecewiseAffineDisplacement: width and height must be >= 1");
  IRA_CHECK(pairs.source.size() == pairs.target.size() && pairs.source.size() >= 3,
            "piecewiseAffineDisplacement: need >= 3 pairs with as many source as target points");
  for (std::size_t i = 0; i < pairs.source.size(); ++i) {
    IRA_CHECK(pairs.source[i].allFinite() && pairs.target[i].allFinite(),
              "piecewiseAffineDisplacement: non-finite landmark");
  }
  Eigen::Matrix<double, 2, 3> corner;
  corner << 1, 0, 0, 0, 1, 0;
  if (params.corners == CornerMode::kAffineFit) corner = affineFit(pairs.target, pairs.source);
  auto cornerMap = [&corner](double x, double y) {
    return Vec2d(corner(0, 0) * x + corner(0, 1) * y + corner(0, 2), corner(1, 0) * x + corner(1, 1) * y + corner(1, 2));
  };

  std::vector<Vec2f> tgt = pairs.target;
  std::vector<Vec2f> src = pairs.source;
  const float w = float(width), h = float(height);
  std::vector<Vec2f> frame = {Vec2f(0, 0), Vec2f(w, 0), Vec2f(0, h), Vec2f(w, h)};
  const int k = std::max(0, params.borderPointsPerEdge);
  for (int i = 1; i <= k; ++i) {
    const float t = float(i) / float(k + 1);
    frame.insert(frame.end(), {Vec2f(t * w, 0), Vec2f(t * w, h), Vec2f(0, t * h), Vec2f(w, t * h)});
  }
  for (const Vec2f& c : frame) {
    // A landmark exactly on a corner (or border point) wins over it.
    if (std::find(tgt.begin(), tgt.end(), c) != tgt.end()) continue;
    tgt.push_back(c);
    src.push_back(cornerMap(c.x(), c.y()).cast<float>());
  }
  const std::vector<std::array<int, 3>> tris = delaunayTriangles(tgt);

  image::Image out(width, height, 2);
  out.setChannelNames({"u", "v"});
  // Every pixel starts with the corner map, then each triangle writes the pixels it covers.
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const Vec2d s = cornerMap(px, py);
      out.at(x, y, 0) = float(s.x() - px);
      out.at(x, y, 1) = float(s.y() - py);
    }
  }
  // Triangles may share edge pixels (both give the same value there: the map is continuous).
  // Each parallel task owns a band of rows and visits every triangle, so writes never race.
  const int bandRows = 16;
  const int bands = (height + bandRows - 1) / bandRows;
  parallelFor(0, std::size_t(bands), [&](std::size_t band) {
    const int y0 = int(band) * bandRows, y1 = std::min(height, y0 + bandRows);
    for (const auto& t : tris) {
      const Vec2d a = tgt[std::size_t(t[0])].cast<double>(), b = tgt[std::size_t(t[1])].cast<double>(),
                  c = tgt[std::size_t(t[2])].cast<double>();
      const Vec2d sa = src[std::size_t(t[0])].cast<double>(), sb = src[std::size_t(t[1])].cast<double>(),
                  sc = src[std::size_t(t[2])].cast<double>();
      const double minY = std::min({a.y(), b.y(), c.y()}), maxY = std::max({a.y(), b.y(), c.y()});
      const int ty0 = std::max(y0, int(std::floor(minY - 0.5))), ty1 = std::min(y1, int(std::ceil(maxY - 0.5)) + 1);
      if (ty0 >= ty1) continue;
      const double minX = std::min({a.x(), b.x(), c.x()}), maxX = std::max({a.x(), b.x(), c.x()});
      const int tx0 = std::max(0, int(std::floor(minX - 0.5))), tx1 = std::min(width, int(std::ceil(maxX - 0.5)) + 1);
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      const double eps = -1e-9;
      for (int y = ty0; y < ty1; ++y) {
        for (int x = tx0; x < tx1; ++x) {
          const Vec2d p(x + 0.5, y + 0.5);
          const double l1 = ((p.x() - a.x()) * (c.y() - a.y()) - (p.y() - a.y()) * (c.x() - a.x())) / det;
          const double l2 = ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x())) / det;
          const double l0 = 1.0 - l1 - l2;
          if (l0 < eps || l1 < eps || l2 < eps) continue;
          const Vec2d s = l0 * sa + l1 * sb + l2 * sc;
          out.at(x, y, 0) = float(s.x() - p.x());
          out.at(x, y, 1) = float(s.y() - p.y());
        }
      }
    }
  });
  return out;
}

}  // namespace ira::correspond
