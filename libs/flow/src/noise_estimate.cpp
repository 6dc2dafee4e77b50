#include "ira/flow/noise_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ira/core/check.h"

namespace ira::flow {

float estimateNoiseSigma(const image::Image& image, const image::Image& valid) {
  IRA_CHECK(valid.empty() || (valid.width() == image.width() && valid.height() == image.height() && valid.channels() == 1),
            "estimateNoiseSigma: valid must be W x H x 1 of the image's size");
  const int w = image.width(), h = image.height(), channels = image.channels();
  if (w < 3 || h < 3 || channels < 1) return 0.0f;
  // Subsample interior positions on a stride so that at most ~1e6 are used.
  const double interior = double(w - 2) * double(h - 2);
  const int stride = std::max(1, int(std::floor(std::sqrt(interior / 1.0e6))));
  const auto ok = [&](int x, int y) {
    if (valid.empty()) return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (valid.at(x + dx, y + dy) < 0.5f) return false;
      }
    }
    return true;
  };
  std::vector<int> xs, ys;
  for (int y = 1; y < h - 1; y += stride) {
    for (int x = 1; x < w - 1; x += stride) {
      if (ok(x, y)) {
        xs.push_back(x);
        ys.push_back(y);
      }
    }
  }
  if (xs.empty()) return 0.0f;
  double sum = 0.0;
  std::vector<float> r(xs.size());
  for (int c = 0; c < channels; ++c) {
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const int x = xs[k], y = ys[k];
      const auto v = [&](int dx, int dy) { return image.at(x + dx, y + dy, c); };
      const float resp = (v(-1, -1) + v(1, -1) + v(-1, 1) + v(1, 1)) - 2.0f * (v(0, -1) + v(-1, 0) + v(1, 0) + v(0, 1)) +
                         4.0f * v(0, 0);
      r[k] = std::abs(resp);
    }
    const auto mid = r.begin() + std::ptrdiff_t(r.size() / 2);
    std::nth_element(r.begin(), mid, r.end());
    sum += 1.4826 * double(*mid) / 6.0;
  }
  return float(sum / double(channels));
}

}  // namespace ira::flow
