#include "ira/flow/flow_color.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/flow/flow_field.h"
#include "ira/image/color.h"

namespace ira::flow {
namespace {

// Segment lengths of the wheel: red->yellow, yellow->green, green->cyan, cyan->blue,
// blue->magenta, magenta->red.
constexpr std::array<int, 6> kSegments = {15, 6, 4, 11, 13, 6};
constexpr int kWheelSize = 15 + 6 + 4 + 11 + 13 + 6;  // 55

using Rgb = std::array<float, 3>;

// Wheel colours in sRGB-encoded [0, 1].
std::array<Rgb, kWheelSize> makeWheel() {
  // Segment start and end colours.
  constexpr std::array<Rgb, 7> kStops = {{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 1},
                                          {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}};
  std::array<Rgb, kWheelSize> wheel{};
  int i = 0;
  for (std::size_t s = 0; s < kSegments.size(); ++s) {
    for (int k = 0; k < kSegments[s]; ++k, ++i) {
      const float t = static_cast<float>(k) / static_cast<float>(kSegments[s]);
      for (int c = 0; c < 3; ++c) {
        wheel[i][c] = kStops[s][c] + t * (kStops[s + 1][c] - kStops[s][c]);
      }
    }
  }
  return wheel;
}

}  // namespace

image::Image flowToColor(const image::Image& flow, const FlowColorParams& params) {
  IRA_CHECK(flow.channels() == 2, "flowToColor: flow must have 2 channels");
  static const std::array<Rgb, kWheelSize> wheel = makeWheel();
  float maxFlow = params.maxFlow;
  if (!(maxFlow > 0.0f)) {
    maxFlow = 0.0f;
    for (std::size_t p = 0; p < flow.pixelCount(); ++p) {
      const float u = flow.data()[2 * p], v = flow.data()[2 * p + 1];
      if (!isUnknownFlow(u, v)) maxFlow = std::max(maxFlow, std::hypot(u, v));
    }
    if (!(maxFlow > 0.0f)) maxFlow = 1.0f;
  }
  image::Image out(flow.width(), flow.height(), 3, 0.0f);
  parallelForRange(0, flow.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const float u = flow.data()[2 * p], v = flow.data()[2 * p + 1];
      float* rgb = out.data() + 3 * p;
      if (isUnknownFlow(u, v)) continue;  // black
      const float radius = std::hypot(u, v) / maxFlow;
      // Angle as in the reference code: a = atan2(-v, -u) / pi in [-1, 1].
      const float a = std::atan2(-v, -u) / std::numbers::pi_v<float>;
      const float fk = (a + 1.0f) * 0.5f * static_cast<float>(kWheelSize - 1);
      const int k0 = std::clamp(static_cast<int>(std::floor(fk)), 0, kWheelSize - 1);
      const int k1 = (k0 + 1) % kWheelSize;
      const float f = fk - static_cast<float>(k0);
      for (int c = 0; c < 3; ++c) {
        float col = (1.0f - f) * wheel[k0][c] + f * wheel[k1][c];
        if (radius <= 1.0f) {
          col = 1.0f - radius * (1.0f - col);  // towards white at small motion
        } else {
          col *= 0.75f;  // out of range
        }
        rgb[c] = image::srgbToLinear(col);
      }
    }
  });
  return out;
}

}  // namespace ira::flow
