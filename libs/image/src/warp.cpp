#include "ira/image/warp.h"

#include <cmath>
#include <vector>

#include "ira/core/parallel.h"

namespace ira::image {

WarpResult warpImage(const Image& source, const Image& displacement, const WarpParams& params) {
  IRA_CHECK(!source.empty(), "cannot warp an empty image");
  IRA_CHECK(displacement.channels() == 2, "a displacement field has 2 channels (dx, dy)");
  const int w = displacement.width(), h = displacement.height();
  WarpResult result{Image(w, h, source.channels()), Image(w, h, 1)};
  result.image.setChannelNames(source.channelNames());
  parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < w; ++x) {
        const float* d = displacement.pixel(x, y);
        const float sx = static_cast<float>(x) + 0.5f + d[0];
        const float sy = static_cast<float>(y) + 0.5f + d[1];
        sample(source, sx, sy, result.image.pixel(x, y), params.interpolation, params.border);
        const bool inside = std::isfinite(sx) && std::isfinite(sy) && insideImage(source, sx, sy);
        result.valid.at(x, y) = inside ? 1.0f : 0.0f;
      }
    }
  }, 4);
  return result;
}

Image composeDisplacements(const Image& first, const Image& second) {
  IRA_CHECK(!first.empty() && !second.empty(), "cannot compose empty displacement fields");
  IRA_CHECK(first.channels() == 2 && second.channels() == 2,
            "displacement fields have 2 channels (dx, dy)");
  Image out(second.width(), second.height(), 2);
  out.setChannelNames(second.channelNames());
  parallelForRange(0, static_cast<std::size_t>(second.height()), [&](std::size_t y0, std::size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < second.width(); ++x) {
        const float* d2 = second.pixel(x, y);
        float d1[2];
        sample(first, static_cast<float>(x) + 0.5f + d2[0], static_cast<float>(y) + 0.5f + d2[1], d1,
               Interpolation::kBilinear, BorderMode::kClamp);
        out.at(x, y, 0) = d2[0] + d1[0];
        out.at(x, y, 1) = d2[1] + d1[1];
      }
    }
  }, 4);
  return out;
}

}  // namespace ira::image
