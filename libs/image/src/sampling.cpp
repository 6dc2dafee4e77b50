#include "ira/image/sampling.h"

#include <cmath>

namespace ira::image {
namespace {

// Maps a possibly out-of-range index to a valid one, or -1 for "zero" under BorderMode::kZero.
inline int borderIndex(int i, int size, BorderMode border) {
  if (i >= 0 && i < size) return i;
  switch (border) {
    case BorderMode::kClamp: return i < 0 ? 0 : size - 1;
    case BorderMode::kZero: return -1;
    case BorderMode::kWrap: {
      const int m = i % size;
      return m < 0 ? m + size : m;
    }
  }
  return -1;
}

// out[c] = sum over taps of wx[i] * wy[j] * image(x0 + i, y0 + j, c), for N×N taps.
template <int N>
void accumulate(const Image& image, int x0, int y0, const float* wx, const float* wy, float* out,
                BorderMode border) {
  const int channels = image.channels();
  for (int c = 0; c < channels; ++c) out[c] = 0.0f;
  int xs[N];
  for (int i = 0; i < N; ++i) xs[i] = borderIndex(x0 + i, image.width(), border);
  for (int j = 0; j < N; ++j) {
    const int y = borderIndex(y0 + j, image.height(), border);
    if (y < 0 || wy[j] == 0.0f) continue;
    for (int i = 0; i < N; ++i) {
      if (xs[i] < 0 || wx[i] == 0.0f) continue;
      const float w = wx[i] * wy[j];
      const float* px = image.pixel(xs[i], y);
      for (int c = 0; c < channels; ++c) out[c] += w * px[c];
    }
  }
}

void cubicWeights(float t, float* w) {
  // Taps at offsets -1, 0, 1, 2 from the pixel left of the sample; t in [0, 1).
  w[0] = cubicWeight(t + 1.0f);
  w[1] = cubicWeight(t);
  w[2] = cubicWeight(1.0f - t);
  w[3] = cubicWeight(2.0f - t);
}

}  // namespace

float cubicWeight(float t) {
  constexpr float a = -0.5f;
  const float s = std::fabs(t);
  if (s < 1.0f) return ((a + 2.0f) * s - (a + 3.0f)) * s * s + 1.0f;
  if (s < 2.0f) return ((a * s - 5.0f * a) * s + 8.0f * a) * s - 4.0f * a;
  return 0.0f;
}

bool insideImage(const Image& image, float x, float y) {
  return x >= 0.0f && y >= 0.0f && x <= static_cast<float>(image.width()) &&
         y <= static_cast<float>(image.height());
}

void sample(const Image& image, float x, float y, float* out, Interpolation interpolation,
            BorderMode border) {
  IRA_CHECK(!image.empty(), "cannot sample an empty image");
  IRA_CHECK(out != nullptr, "sample needs an output buffer");
  if (!std::isfinite(x) || !std::isfinite(y)) {
    for (int c = 0; c < image.channels(); ++c) out[c] = 0.0f;
    return;
  }
  // Continuous index space: pixel centres at integers.
  const float u = x - 0.5f;
  const float v = y - 0.5f;
  const float fu = std::floor(u);
  const float fv = std::floor(v);
  // Keep indices in int range for absurd coordinates; the border mode decides the value.
  constexpr float kLimit = 1.0e9f;
  const int iu = static_cast<int>(std::fmax(-kLimit, std::fmin(kLimit, fu)));
  const int iv = static_cast<int>(std::fmax(-kLimit, std::fmin(kLimit, fv)));
  const float tu = u - fu;
  const float tv = v - fv;
  switch (interpolation) {
    case Interpolation::kNearest: {
      const float one = 1.0f;
      const int nx = tu < 0.5f ? iu : iu + 1;  // nearest centre = containing pixel
      const int ny = tv < 0.5f ? iv : iv + 1;
      accumulate<1>(image, nx, ny, &one, &one, out, border);
      return;
    }
    case Interpolation::kBilinear: {
      const float wx[2] = {1.0f - tu, tu};
      const float wy[2] = {1.0f - tv, tv};
      accumulate<2>(image, iu, iv, wx, wy, out, border);
      return;
    }
    case Interpolation::kBicubic: {
      float wx[4], wy[4];
      cubicWeights(tu, wx);
      cubicWeights(tv, wy);
      accumulate<4>(image, iu - 1, iv - 1, wx, wy, out, border);
      return;
    }
  }
}

float sampleChannel(const Image& image, float x, float y, int c, Interpolation interpolation,
                    BorderMode border) {
  IRA_CHECK(c >= 0 && c < image.channels(), "channel index out of range");
  constexpr int kStack = 16;
  if (image.channels() <= kStack) {
    float values[kStack];
    sample(image, x, y, values, interpolation, border);
    return values[c];
  }
  std::vector<float> values(image.channels());
  sample(image, x, y, values.data(), interpolation, border);
  return values[c];
}

}  // namespace ira::image
