#pragma once
// Synthetic inputs for the flow tests: a smooth, textured, analytic image that can be sampled at
// any sub-pixel offset, so a translated copy has a known flow exactly.
#include <cmath>

#include "ira/image/image.h"

namespace ira::flow::testing {

// Value in [0.1, 0.9] of a sum of sinusoids (wavelengths ~7..45 px) at continuous (x, y).
inline float texture(double x, double y, int channel = 0) {
  const double c = channel * 0.7;
  double v = 0.0;
  v += std::sin(0.21 * x + 0.13 * y + c);
  v += std::sin(-0.11 * x + 0.31 * y + 1.3 + c);
  v += 0.8 * std::sin(0.47 * x - 0.29 * y + 2.1);
  v += 0.7 * std::sin(0.37 * x + 0.61 * y + 0.4 * c);
  v += 0.6 * std::cos(0.83 * x + 0.17 * y - c);
  v += 0.5 * std::cos(0.09 * x - 0.73 * y + 0.2);
  v += 0.8 * std::sin(0.05 * x * y / 40.0 + 0.15 * x);
  return static_cast<float>(0.5 + 0.4 * v / 4.9);
}

// width × height × channels image of texture(x - shiftX, y - shiftY) at pixel centres: with
// a = texturedImage(.., 0, 0) and b = texturedImage(.., du, dv), a(p) = b(p + (du, dv)), i.e.
// the flow a -> b is the constant (du, dv).
inline image::Image texturedImage(int width, int height, int channels, double shiftX,
                                  double shiftY) {
  image::Image im(width, height, channels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) {
        im.at(x, y, c) = texture(x + 0.5 - shiftX, y + 0.5 - shiftY, c);
      }
    }
  }
  return im;
}

inline image::Image constantFlow(int width, int height, float u, float v) {
  image::Image f(width, height, 2);
  f.setChannelNames({"u", "v"});
  for (std::size_t p = 0; p < f.pixelCount(); ++p) {
    f.data()[2 * p] = u;
    f.data()[2 * p + 1] = v;
  }
  return f;
}

}  // namespace ira::flow::testing
