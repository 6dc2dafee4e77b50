#include "ira/image/resize.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "ira/core/parallel.h"

namespace ira::image {
namespace {

// Sparse weights: output index i reads source indices taps[i][k].first with weight .second.
using Taps = std::vector<std::vector<std::pair<int, float>>>;

Taps areaTaps(int src, int dst) {
  Taps taps(dst);
  const double scale = static_cast<double>(src) / dst;  // > 1: source pixels per output pixel
  for (int i = 0; i < dst; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    const int first = static_cast<int>(std::floor(a));
    const int last = std::min(src - 1, static_cast<int>(std::ceil(b)) - 1);
    double total = 0.0;
    for (int s = first; s <= last; ++s) {
      const double overlap = std::min<double>(b, s + 1) - std::max<double>(a, s);
      if (overlap > 0.0) {
        taps[i].push_back({s, static_cast<float>(overlap)});
        total += overlap;
      }
    }
    for (auto& tap : taps[i]) tap.second = static_cast<float>(tap.second / total);
  }
  return taps;
}

Taps interpolationTaps(int src, int dst, Interpolation interpolation) {
  Taps taps(dst);
  const double scale = static_cast<double>(src) / dst;
  for (int i = 0; i < dst; ++i) {
    const double u = (i + 0.5) * scale - 0.5;  // continuous source index
    const int base = static_cast<int>(std::floor(u));
    const float t = static_cast<float>(u - base);
    auto add = [&](int s, float w) {
      if (w != 0.0f) taps[i].push_back({std::clamp(s, 0, src - 1), w});
    };
    switch (interpolation) {
      case Interpolation::kNearest: add(t < 0.5f ? base : base + 1, 1.0f); break;
      case Interpolation::kBilinear: add(base, 1.0f - t); add(base + 1, t); break;
      case Interpolation::kBicubic:
        for (int k = -1; k <= 2; ++k) add(base + k, cubicWeight(t - static_cast<float>(k)));
        break;
    }
  }
  return taps;
}

Taps tapsFor(int src, int dst, Interpolation enlarge) {
  if (dst < src) return areaTaps(src, dst);
  return interpolationTaps(src, dst, enlarge);
}

// Applies taps along x (horizontal) or y.
Image applyTaps(const Image& in, const Taps& taps, bool horizontal) {
  const int w = horizontal ? static_cast<int>(taps.size()) : in.width();
  const int h = horizontal ? in.height() : static_cast<int>(taps.size());
  const int channels = in.channels();
  Image out(w, h, channels);
  out.setChannelNames(in.channelNames());
  parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < w; ++x) {
        float* o = out.pixel(x, y);
        for (const auto& [s, weight] : taps[horizontal ? x : y]) {
          const float* px = horizontal ? in.pixel(s, y) : in.pixel(x, s);
          for (int c = 0; c < channels; ++c) o[c] += weight * px[c];
        }
      }
    }
  }, 8);
  return out;
}

Taps downsampleTaps(int src, Downsample2Filter filter) {
  const int dst = (src + 1) / 2;
  Taps taps(dst);
  for (int i = 0; i < dst; ++i) {
    auto at = [&](int s) { return std::clamp(s, 0, src - 1); };
    if (filter == Downsample2Filter::kBox) {
      taps[i] = {{at(2 * i), 0.5f}, {at(2 * i + 1), 0.5f}};
    } else {
      taps[i] = {{at(2 * i - 1), 0.125f}, {at(2 * i), 0.375f}, {at(2 * i + 1), 0.375f},
                 {at(2 * i + 2), 0.125f}};
    }
  }
  return taps;
}

}  // namespace

Image resize(const Image& image, int width, int height, Interpolation enlarge) {
  IRA_CHECK(!image.empty(), "cannot resize an empty image");
  IRA_CHECK(width >= 1 && height >= 1, "resize target must be at least 1×1");
  Image out = image;
  if (width != image.width()) out = applyTaps(out, tapsFor(image.width(), width, enlarge), true);
  if (height != image.height()) out = applyTaps(out, tapsFor(image.height(), height, enlarge), false);
  return out;
}

Image downsample2(const Image& image, Downsample2Filter filter) {
  IRA_CHECK(!image.empty(), "cannot downsample an empty image");
  const Image rows = applyTaps(image, downsampleTaps(image.width(), filter), true);
  return applyTaps(rows, downsampleTaps(image.height(), filter), false);
}

}  // namespace ira::image
