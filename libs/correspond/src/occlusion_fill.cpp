#include "ira/correspond/occlusion_fill.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ira/core/check.h"

namespace ira::correspond {

image::Image occlusionRegions(const LandmarkPairs& pairs, int width, int height, const OcclusionFillParams& params) {
  image::Image out(width, height, 1, 0.0f);
  if (pairs.ids.size() != pairs.target.size()) return out;
  cv::Mat mask(height, width, CV_8U, cv::Scalar(0));
  for (const std::vector<int>& group : params.groups) {
    std::vector<cv::Point2f> points;
    for (std::size_t i = 0; i < pairs.ids.size(); ++i) {
      if (std::find(group.begin(), group.end(), pairs.ids[i]) != group.end()) {
        points.emplace_back(pairs.target[i].x() - 0.5f, pairs.target[i].y() - 0.5f);  // to pixel indices
      }
    }
    if (points.size() < 3) continue;
    std::vector<cv::Point2f> hull;
    cv::convexHull(points, hull);
    std::vector<cv::Point> ihull;
    for (const cv::Point2f& p : hull) ihull.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::fillConvexPoly(mask, ihull, cv::Scalar(255));
  }
  const int r = int(std::lround(params.dilation * float(std::max(width, height)) / 1024.0f));
  if (r > 0) cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x) out.at(x, y) = row[x] ? 1.0f : 0.0f;
  }
  return out;
}

void membraneFill(image::Image& field, const image::Image& region) {
  IRA_CHECK(field.width() == region.width() && field.height() == region.height() && region.channels() == 1,
            "membraneFill: region must be W x H x 1 of the field's size");
  const int w = field.width(), h = field.height(), c = field.channels();
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (region.at(x, y) <= 0.5f) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return;
  // Start from the mean of the region's outside neighbours (a flat guess) so that the flow's
  // values inside do not bias the result.
  const int iterations = 4 * std::max(x1 - x0 + 1, y1 - y0 + 1) + 50;
  const float omega = 1.9f;
  for (int ch = 0; ch < c; ++ch) {
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = std::max(0, y0 - 1); y <= std::min(h - 1, y1 + 1); ++y) {
      for (int x = std::max(0, x0 - 1); x <= std::min(w - 1, x1 + 1); ++x) {
        if (region.at(x, y) > 0.5f) continue;
        sum += field.at(x, y, ch);
        ++n;
      }
    }
    const float guess = n ? float(sum / double(n)) : 0.0f;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (region.at(x, y) > 0.5f) field.at(x, y, ch) = guess;
      }
    }
    for (int it = 0; it < iterations; ++it) {
      float largest = 0.0f;
      for (int colour = 0; colour < 2; ++colour) {
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0 + ((x0 + y + colour) & 1); x <= x1; x += 2) {
            if (region.at(x, y) <= 0.5f) continue;
            // Neighbours clamped at the image border (a Neumann border there).
            const float l = field.at(std::max(0, x - 1), y, ch), r = field.at(std::min(w - 1, x + 1), y, ch);
            const float u = field.at(x, std::max(0, y - 1), ch), d = field.at(x, std::min(h - 1, y + 1), ch);
            float& v = field.at(x, y, ch);
            const float update = omega * (0.25f * (l + r + u + d) - v);
            v += update;
            largest = std::max(largest, std::abs(update));
          }
        }
      }
      if (largest < 1e-4f) break;
    }
  }
}

}  // namespace ira::correspond
