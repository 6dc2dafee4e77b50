#include "ira/flow/compute_flow.h"

#include "ira/flow/opencv_flow.h"

namespace ira::flow {

Expected<image::Image> computeFlow(const image::Image& a, const image::Image& b, const ComputeFlowParams& params) {
  if (params.backend.method != FlowMethod::kIra) return computeOpenCvFlow(a, b, params.backend);
  IRA_TRY_ASSIGN(RefineFlowResult result, refineFlow(a, b, params.initialFlow, params.refine));
  return std::move(result.flow);
}

}  // namespace ira::flow
