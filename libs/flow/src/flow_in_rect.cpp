#include "ira/flow/flow_in_rect.h"

#include <algorithm>
#include <string>

#include "ira/flow/flow_field.h"

namespace ira::flow {

Expected<image::Image> computeFlowInRect(const image::Image& a, const image::Image& b, const ComputeFlowParams& params,
                                         const image::PixelRect& rect) {
  if (a.width() != b.width() || a.height() != b.height()) {
    return Error::invalidInput("computeFlowInRect: the images differ in size (" + std::to_string(a.width()) + "x" +
                               std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x" +
                               std::to_string(b.height()) + ")");
  }
  if (rect.empty()) {
    image::Image unknown = makeFlowField(a.width(), a.height());
    std::fill(unknown.values().begin(), unknown.values().end(), kUnknownFlowValue);
    return unknown;
  }
  if (rect.x < 0 || rect.y < 0 || rect.x + rect.width > a.width() || rect.y + rect.height > a.height()) {
    return Error::invalidInput("computeFlowInRect: rectangle " + std::to_string(rect.width) + "x" +
                               std::to_string(rect.height) + " at (" + std::to_string(rect.x) + ", " +
                               std::to_string(rect.y) + ") is not inside the " + std::to_string(a.width()) + "x" +
                               std::to_string(a.height()) + " images");
  }
  ComputeFlowParams inRect = params;
  image::Image initial;
  if (params.initialFlow != nullptr) {
    initial = image::crop(*params.initialFlow, rect);
    inRect.initialFlow = &initial;
  }
  IRA_TRY_ASSIGN(const image::Image part, computeFlow(image::crop(a, rect), image::crop(b, rect), inRect));
  return image::uncrop(part, rect, a.width(), a.height(), kUnknownFlowValue);
}

}  // namespace ira::flow
