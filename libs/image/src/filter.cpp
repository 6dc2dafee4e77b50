#include "ira/image/filter.h"

#include <algorithm>
#include <cmath>

#include "ira/core/parallel.h"

namespace ira::image {
namespace {

void checkKernel(std::span<const float> kernel) {
  IRA_CHECK(!kernel.empty() && kernel.size() % 2 == 1, "filter kernels must have odd length");
}

// Filters along x (horizontal) when horizontal, else along y, with clamped borders.
Image filterAxis(const Image& in, std::span<const float> kernel, bool horizontal) {
  Image out(in.width(), in.height(), in.channels());
  out.setChannelNames(in.channelNames());
  const int w = in.width(), h = in.height(), channels = in.channels();
  const int r = static_cast<int>(kernel.size() / 2);
  const int size = horizontal ? w : h;
  parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
    std::vector<float> acc(channels);
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < w; ++x) {
        std::fill(acc.begin(), acc.end(), 0.0f);
        const int centre = horizontal ? x : y;
        for (int k = -r; k <= r; ++k) {
          const int i = std::clamp(centre + k, 0, size - 1);
          const float* px = horizontal ? in.pixel(i, y) : in.pixel(x, i);
          const float weight = kernel[k + r];
          for (int c = 0; c < channels; ++c) acc[c] += weight * px[c];
        }
        float* o = out.pixel(x, y);
        for (int c = 0; c < channels; ++c) o[c] = acc[c];
      }
    }
  }, 8);
  return out;
}

}  // namespace

Image separableFilter(const Image& image, std::span<const float> kernelX,
                      std::span<const float> kernelY) {
  checkKernel(kernelX);
  checkKernel(kernelY);
  if (image.empty()) return image;
  return filterAxis(filterAxis(image, kernelX, true), kernelY, false);
}

Image separableFilter(const Image& image, std::span<const float> kernel) {
  return separableFilter(image, kernel, kernel);
}

std::vector<float> gaussianKernel(float sigma) {
  if (!(sigma > 0.0f)) return {1.0f};
  const int r = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<double> weights(2 * r + 1);
  double sum = 0.0;
  for (int k = -r; k <= r; ++k) {
    weights[k + r] = std::exp(-static_cast<double>(k) * k / (2.0 * sigma * sigma));
    sum += weights[k + r];
  }
  std::vector<float> kernel(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) kernel[i] = static_cast<float>(weights[i] / sum);
  return kernel;
}

Image gaussianBlur(const Image& image, float sigma) {
  if (!(sigma > 0.0f)) return image;
  return separableFilter(image, gaussianKernel(sigma));
}

Image boxBlur(const Image& image, int radius) {
  if (radius <= 0) return image;
  const std::vector<float> kernel(2 * radius + 1, 1.0f / static_cast<float>(2 * radius + 1));
  return separableFilter(image, kernel);
}

Image sharpen(const Image& image, const SharpenParams& params) {
  if (params.amount == 0.0f || !(params.sigma > 0.0f)) return image;
  Image out = gaussianBlur(image, params.sigma);
  const float* in = image.data();
  float* o = out.data();
  const float amount = params.amount;
  parallelForRange(0, image.valueCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) o[i] = in[i] + amount * (in[i] - o[i]);
  });
  return out;
}

}  // namespace ira::image
