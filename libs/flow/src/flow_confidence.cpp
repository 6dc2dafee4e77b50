#include "ira/flow/flow_confidence.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/flow/fast_blur.h"
#include "ira/image/warp.h"

namespace ira::flow {

image::Image nccConfidence(const image::Image& a, const image::Image& b, const image::Image& flow,
                           const ConfidenceParams& params) {
  IRA_CHECK(!a.empty() && !b.empty(), "nccConfidence: images must be non-empty");
  IRA_CHECK(flow.channels() == 2 && flow.width() == a.width() && flow.height() == a.height(),
            "nccConfidence: flow must be 2-channel with a's width and height");
  IRA_CHECK(b.channels() == a.channels(), "nccConfidence: a and b must have the same channels");
  const image::WarpResult warped = image::warpImage(b, flow);
  return nccConfidenceWarped(a, warped.image, warped.valid, params);
}

image::Image nccConfidenceWarped(const image::Image& a, const image::Image& warpedB, const image::Image& valid,
                                 const ConfidenceParams& params) {
  IRA_CHECK(!a.empty(), "nccConfidence: images must be non-empty");
  IRA_CHECK(warpedB.width() == a.width() && warpedB.height() == a.height() && warpedB.channels() == a.channels(),
            "nccConfidenceWarped: the warped image must have a's size and channels");
  IRA_CHECK(valid.width() == a.width() && valid.height() == a.height() && valid.channels() == 1,
            "nccConfidenceWarped: valid must be W x H x 1");
  IRA_CHECK(params.radius >= 1, "nccConfidence: radius must be >= 1");
  const int channels = a.channels();
  const std::size_t n = a.pixelCount();

  // Global per-channel means, subtracted first so the window moments E[x²] - E[x]² lose less
  // precision in float.
  std::vector<double> meanA(channels, 0.0), meanW(channels, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    for (int c = 0; c < channels; ++c) {
      meanA[c] += a.data()[p * channels + c];
      meanW[c] += warpedB.data()[p * channels + c];
    }
  }
  for (int c = 0; c < channels; ++c) {
    meanA[c] /= static_cast<double>(n);
    meanW[c] /= static_cast<double>(n);
  }
  // Per channel: a, w, a², w², a·w; box-filtered into window means.
  image::Image moments(a.width(), a.height(), 5 * channels);
  parallelForRange(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      float* m = moments.data() + p * 5 * channels;
      for (int c = 0; c < channels; ++c) {
        const float x = a.data()[p * channels + c] - static_cast<float>(meanA[c]);
        const float y = warpedB.data()[p * channels + c] - static_cast<float>(meanW[c]);
        m[5 * c + 0] = x;
        m[5 * c + 1] = y;
        m[5 * c + 2] = x * x;
        m[5 * c + 3] = y * y;
        m[5 * c + 4] = x * y;
      }
    }
  });
  const image::Image window = fastBoxBlur(moments, params.radius);
  image::Image confidence(a.width(), a.height(), 1, 0.0f);
  const double eps = static_cast<double>(params.epsilon) * channels;
  parallelForRange(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      if (valid.data()[p] < 0.5f) continue;  // outside b: 0
      const float* m = window.data() + p * 5 * channels;
      double cov = 0.0, varA = 0.0, varW = 0.0;
      for (int c = 0; c < channels; ++c) {
        const double ma = m[5 * c + 0], mw = m[5 * c + 1];
        varA += std::max(0.0, m[5 * c + 2] - ma * ma);
        varW += std::max(0.0, m[5 * c + 3] - mw * mw);
        cov += m[5 * c + 4] - ma * mw;
      }
      const double ncc = cov / std::sqrt((varA + eps) * (varW + eps));
      confidence.data()[p] = static_cast<float>(std::clamp(ncc, 0.0, 1.0));
    }
  });
  return fastGaussianBlur(confidence, params.sigma);
}

}  // namespace ira::flow
