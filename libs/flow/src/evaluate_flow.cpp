#include "ira/flow/evaluate_flow.h"

#include "ira/core/timer.h"

namespace ira::flow {

Expected<FlowEvaluation> evaluateFlow(const image::Image& a, const image::Image& b, const image::Image& truth,
                                      FlowMethod method) {
  if (truth.width() != a.width() || truth.height() != a.height() || truth.channels() != 2) {
    return Error::invalidInput("ground truth must be a " + std::to_string(a.width()) + " x " +
                               std::to_string(a.height()) + " x 2 flow");
  }
  ComputeFlowParams params;
  params.backend.method = method;
  FlowEvaluation result;
  Timer timer;
  IRA_TRY_ASSIGN(result.flow, computeFlow(a, b, params));
  result.seconds = timer.seconds();
  result.error = flowError(result.flow, truth);
  return result;
}

}  // namespace ira::flow
