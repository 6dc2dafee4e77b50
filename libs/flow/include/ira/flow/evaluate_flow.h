#pragma once
// One flow method run on a pair with ground truth: the field, its errors and its wall time. Used
// by `ira flow eval`, the demo and the benchmarks, so every table is measured the same way.

#include "ira/core/error.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_metrics.h"

namespace ira::flow {

struct FlowEvaluation {
  image::Image flow;   // W x H x 2
  FlowError error;     // against the truth (unknown truth pixels skipped)
  double seconds = 0;  // wall time of computeFlow alone
};

// computeFlow(a, b, {method}) scored against truth (W x H x 2). Errors: those of computeFlow;
// a truth of another size.
Expected<FlowEvaluation> evaluateFlow(const image::Image& a, const image::Image& b, const image::Image& truth,
                                      FlowMethod method);

}  // namespace ira::flow
