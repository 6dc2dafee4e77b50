#include "ira/capture/graph_plot.h"

#include <algorithm>
#include <cmath>

#include "ira/face/face_regions.h"

namespace ira::capture {

namespace {

constexpr int kPanelHeight = 110;
constexpr int kGap = 12;
constexpr int kMargin = 16;
constexpr int kPixelsPerFrame = 3;

void blend(image::Image& img, int x, int y, const Vec3f& c, float alpha = 1.0f) {
  if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) return;
  for (int k = 0; k < 3; ++k) img.at(x, y, k) = (1 - alpha) * img.at(x, y, k) + alpha * c[k];
}

void line(image::Image& img, float x0, float y0, float x1, float y1, const Vec3f& c, float alpha = 1.0f) {
  const int steps = std::max(1, int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  for (int i = 0; i <= steps; ++i) {
    const float t = float(i) / steps;
    blend(img, int(std::lround(x0 + t * (x1 - x0))), int(std::lround(y0 + t * (y1 - y0))), c, alpha);
  }
}

}  // namespace

image::Image plotFlowGraph(const FlowGraph& graph, const std::vector<std::vector<float>>& activation) {
  const int poses = graph.curves.poses;
  const int frames = std::max(1, graph.frameCount);
  const int plotWidth = std::max(640 - 2 * kMargin, frames * kPixelsPerFrame);
  const float dx = float(plotWidth) / float(std::max(1, frames - 1));
  const int width = plotWidth + 2 * kMargin;
  const int height = kMargin * 2 + poses * kPanelHeight + std::max(0, poses - 1) * kGap;
  image::Image img(width, height, 3, 1.0f);
  const auto& palette = face::faceRegionPalette();
  // What the vote ran on, scaled so that its largest value is near the top.
  const ConfidenceCurves values = votingValues(graph.curves, graph.voting.floor);
  float top = 0.0f;
  for (float v : values.values) {
    if (!std::isnan(v)) top = std::max(top, v);
  }
  const float range = graph.voting.floor == VoteFloor::kNone || !(top > 0) ? 1.0f : 1.1f * top;
  const Vec3f black = Vec3f::Zero(), grid = Vec3f::Constant(0.85f), area = Vec3f::Constant(0.88f);
  for (int s = 0; s < poses; ++s) {
    const int panelTop = kMargin + s * (kPanelHeight + kGap);
    const int bottom = panelTop + kPanelHeight - 1;
    auto yOf = [&](float c) { return float(bottom) - std::clamp(c / range, 0.0f, 1.0f) * float(kPanelHeight - 1); };
    auto yOfActivation = [&](float a) { return float(bottom) - std::clamp(a, 0.0f, 1.0f) * float(kPanelHeight - 1); };
    auto xOf = [&](int f) { return float(kMargin) + float(f) * dx; };
    // Truth activation.
    if (std::size_t(s) < activation.size()) {
      const auto& a = activation[std::size_t(s)];
      for (int f = 0; f < std::min<int>(frames, int(a.size())); ++f) {
        const int x = int(std::lround(xOf(f)));
        for (int xx = x; xx < x + std::max(1, int(dx)); ++xx) {
          for (int y = int(yOfActivation(a[std::size_t(f)])); y <= bottom; ++y) blend(img, xx, y, area);
        }
      }
    }
    // Grid: every second, and half the value range.
    const int second = std::max(1, int(std::lround(graph.fps)));
    for (int f = 0; f < frames; f += second) line(img, xOf(f), float(panelTop), xOf(f), float(bottom), grid);
    line(img, xOf(0), yOf(0.5f * range), xOf(frames - 1), yOf(0.5f * range), grid);
    // Threshold, dashed.
    for (int x = kMargin; x < kMargin + plotWidth; x += 6) {
      line(img, float(x), yOf(graph.threshold), float(x + 2), yOf(graph.threshold), Vec3f::Constant(0.45f));
    }
    // Curves.
    for (int r = 0; r < face::kFaceRegionCount; ++r) {
      int previous = -1;
      for (int f = 0; f < graph.frameCount; ++f) {
        const float c = values.at(s, r, f);
        if (std::isnan(c)) continue;
        if (previous >= 0) {
          line(img, xOf(previous), yOf(values.at(s, r, previous)), xOf(f), yOf(c), palette[std::size_t(r)], 0.9f);
        }
        previous = f;
      }
    }
    // Edges.
    for (const StaticEdge& e : graph.staticEdges) {
      if (e.pose != s) continue;
      const float c = e.region >= 0 && e.region < face::kFaceRegionCount && e.pose < values.poses &&
                              e.frame < values.frames && !std::isnan(values.at(e.pose, e.region, e.frame))
                          ? values.at(e.pose, e.region, e.frame)
                          : e.score;
      const float x = xOf(e.frame);
      line(img, x, float(bottom), x, yOf(c), palette[std::size_t(e.region)]);
      line(img, x - 1, yOf(c), x + 1, yOf(c), black);
      line(img, x - 1, yOf(c) - 1, x + 1, yOf(c) - 1, black);
    }
    // Frame.
    line(img, float(kMargin), float(panelTop), float(kMargin + plotWidth), float(panelTop), black);
    line(img, float(kMargin), float(bottom), float(kMargin + plotWidth), float(bottom), black);
    line(img, float(kMargin), float(panelTop), float(kMargin), float(bottom), black);
    line(img, float(kMargin + plotWidth), float(panelTop), float(kMargin + plotWidth), float(bottom), black);
  }
  return img;
}

}  // namespace ira::capture
