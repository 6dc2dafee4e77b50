#pragma once
// Linear filters: separable convolution, Gaussian and box blur, unsharp-mask sharpening. Every
// filter here treats the border by clamping (pixels outside repeat the nearest edge pixel), keeps
// the image size and channel names, filters every channel (alpha included), and runs in
// parallel over rows.

#include <span>
#include <vector>

#include "ira/image/image.h"

namespace ira::image {

// Convolves rows with kernelX, then columns with kernelY. Each kernel has odd length 2r+1 and is
// centred: out(x) = sum_k kernel[k] * in(x + k - r). Kernels are used as given (not normalised).
// Contract: both kernels non-empty with odd length.
Image separableFilter(const Image& image, std::span<const float> kernelX,
                      std::span<const float> kernelY);

// Same kernel along both axes.
Image separableFilter(const Image& image, std::span<const float> kernel);

// Sampled Gaussian exp(-k²/(2 sigma²)) for k in [-r, r], r = ceil(3 sigma), normalised to sum 1.
// sigma in pixels; sigma <= 0 gives the identity kernel {1}. Size 2r+1.
std::vector<float> gaussianKernel(float sigma);

// Gaussian blur with standard deviation sigma pixels (gaussianKernel along x and y).
// sigma <= 0 returns a copy.
Image gaussianBlur(const Image& image, float sigma);

// Mean over the (2 radius + 1)² square around each pixel. radius <= 0 returns a copy.
Image boxBlur(const Image& image, int radius);

struct SharpenParams {
  float amount = 1.0f;  // 0 = unchanged; 1 adds back the full detail once
  float sigma = 1.0f;   // pixels; scale of the detail that is boosted
};

// Unsharp mask: out = in + amount * (in - gaussianBlur(in, sigma)). Equivalent to adding a
// (Gaussian-smoothed, negated) Laplacian; constant and linear regions are unchanged, edges gain
// overshoot. Values are not clamped.
Image sharpen(const Image& image, const SharpenParams& params = {});

}  // namespace ira::image
