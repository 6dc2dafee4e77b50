#include "ira/flow/flow_consistency.h"

#include <cmath>
#include <limits>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/flow/flow_field.h"
#include "ira/image/warp.h"

namespace ira::flow {

ConsistencyResult forwardBackwardConsistency(const image::Image& flowAb, const image::Image& flowBa,
                                             const ConsistencyParams& params) {
  IRA_CHECK(isFlowField(flowAb) && isFlowField(flowBa),
            "forwardBackwardConsistency: flows must be non-empty 2-channel images");
  // back(p) = f_ba(p + f_ab(p)), bilinear; valid marks p + f_ab(p) inside B.
  const image::WarpResult back = image::warpImage(flowBa, flowAb);
  const int w = flowAb.width(), h = flowAb.height();
  ConsistencyResult result{image::Image(w, h, 1), image::Image(w, h, 1), image::Image(w, h, 1)};
  parallelForRange(0, flowAb.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const float u = flowAb.data()[2 * p], v = flowAb.data()[2 * p + 1];
      const float ub = back.image.data()[2 * p], vb = back.image.data()[2 * p + 1];
      if (back.valid.data()[p] < 0.5f || isUnknownFlow(u, v) || isUnknownFlow(ub, vb)) {
        result.error.data()[p] = std::numeric_limits<float>::infinity();
        continue;  // mask and soft stay 0
      }
      const float du = u + ub, dv = v + vb;
      const float errSq = du * du + dv * dv;
      const float threshold =
          params.relative * (u * u + v * v + ub * ub + vb * vb) + params.absolute;
      result.error.data()[p] = std::sqrt(errSq);
      result.mask.data()[p] = errSq < threshold ? 1.0f : 0.0f;
      // threshold <= 0 (both constants 0): only exact agreement counts.
      result.soft.data()[p] =
          threshold > 0.0f ? std::exp(-errSq / threshold) : (errSq == 0.0f ? 1.0f : 0.0f);
    }
  });
  return result;
}

}  // namespace ira::flow
