#pragma once
// A flow computed over one rectangle of a pair of images only: both images cropped to the
// rectangle (image/crop.h), the flow computed between the crops (compute_flow.h), and put back
// into a full-size field that is unknown (flow_field.h kUnknownFlowValue) outside the rectangle.
// A flow vector is a displacement, so the crop's flow is the full image's flow wherever the
// points a pixel goes to stay inside the rectangle; callers grow the rectangle by the largest
// motion they expect (capture/head_region.h). Cost and memory of the flow scale with the
// rectangle's area instead of the image's.
#include "ira/core/error.h"
#include "ira/flow/compute_flow.h"
#include "ira/image/crop.h"

namespace ira::flow {

// W x H x 2 flow from a to b over `rect` (unknown elsewhere, everywhere if rect is empty).
// params.initialFlow, when set, is a full-size flow and is cropped the same way.
// Errors: as computeFlow, and a rect not inside the images.
Expected<image::Image> computeFlowInRect(const image::Image& a, const image::Image& b, const ComputeFlowParams& params,
                                         const image::PixelRect& rect);

}  // namespace ira::flow
