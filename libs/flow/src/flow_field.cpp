#include "ira/flow/flow_field.h"

#include <cmath>

namespace ira::flow {

image::Image makeFlowField(int width, int height) {
  image::Image flow(width, height, 2, 0.0f);
  flow.setChannelNames({"u", "v"});
  return flow;
}

bool isUnknownFlow(float u, float v) {
  return !std::isfinite(u) || !std::isfinite(v) || std::fabs(u) > kUnknownFlowThreshold ||
         std::fabs(v) > kUnknownFlowThreshold;
}

bool isFlowField(const image::Image& image) { return !image.empty() && image.channels() == 2; }

}  // namespace ira::flow
