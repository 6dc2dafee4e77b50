#pragma once
// The one entry point for dense flow between two images of any channel count: an OpenCV backend
// (grey) or Ira's multichannel coarse-to-fine refinement (refine_flow.h), chosen by
// FlowParams::method. Flow convention: flow_field.h (f at p in a points to p + f(p) in b).

#include "ira/core/error.h"
#include "ira/flow/flow_method.h"
#include "ira/flow/refine_flow.h"
#include "ira/image/image.h"

namespace ira::flow {

struct ComputeFlowParams {
  FlowParams backend;       // method and OpenCV settings
  RefineFlowParams refine;  // settings of FlowMethod::kIra
  // kIra only: start from this flow (full resolution, e.g. a landmark pre-warp or a DIS flow);
  // null = zero flow, coarse to fine from the top of the pyramid.
  const image::Image* initialFlow = nullptr;
};

// W x H x 2 flow from a to b. Errors: empty or differently sized images, channel counts that the
// method cannot use (kIra needs equal counts), backend failures.
Expected<image::Image> computeFlow(const image::Image& a, const image::Image& b, const ComputeFlowParams& params = {});

}  // namespace ira::flow
