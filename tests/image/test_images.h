#pragma once
// Synthetic images shared by the ira::image tests.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "ira/image/image.h"

namespace ira::image::testing {

// Uniform random values in [lo, hi).
inline Image randomImage(int w, int h, int c, float lo = 0.0f, float hi = 1.0f,
                         std::uint32_t seed = 1) {
  Image img(w, h, c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  for (float& v : img.values()) v = dist(rng);
  return img;
}

// Fills every channel c with f(x_centre, y_centre, c), centres at integer + 0.5.
template <class F>
Image functionImage(int w, int h, int c, F f) {
  Image img(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k) {
        img.at(x, y, k) = static_cast<float>(f(x + 0.5, y + 0.5, k));
      }
    }
  }
  return img;
}

// A colourful smooth test picture in [0, 1] with a few sharp edges, for images people look at.
inline Image testPicture(int w, int h) {
  return functionImage(w, h, 3, [&](double x, double y, int c) {
    const double u = x / w, v = y / h;
    const double rings = 0.5 + 0.5 * std::cos(40.0 * std::hypot(u - 0.5, v - 0.5) + c);
    const bool square = std::fabs(u - 0.3) < 0.12 && std::fabs(v - 0.7) < 0.12;
    const double base = c == 0 ? u : (c == 1 ? v : 1.0 - u);
    return square ? 1.0 - c * 0.4 : 0.6 * base + 0.4 * rings;
  });
}

inline float maxAbsDiff(const Image& a, const Image& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.valueCount(); ++i) m = std::max(m, std::fabs(a.values()[i] - b.values()[i]));
  return m;
}

inline double meanValue(const Image& img) {
  double sum = 0.0;
  for (float v : img.values()) sum += v;
  return img.valueCount() ? sum / static_cast<double>(img.valueCount()) : 0.0;
}

}  // namespace ira::image::testing
