#pragma once
// Dense optical flow through OpenCV's implementations (DIS, DeepFlow, Dual TV-L1). OpenCV stays
// out of this header; the backends live in opencv_flow.cpp.
#include "ira/core/error.h"
#include "ira/flow/flow_method.h"
#include "ira/image/image.h"

namespace ira::flow {

// 8-bit grey image as the OpenCV backends see it, returned as a 1-channel float image of the
// integer values 0..255 (exposed for tests and previews). Per pixel: the non-alpha channels
// (image/color.h alphaChannel) are taken as linear values, optionally stretched by
// (v - lo) / (hi - lo) (FlowParams::normalizeIntensity, lo/hi passed by the caller), clamped to
// [0, 1], sRGB-encoded (color.h linearToSrgb), then combined: 1 such channel -> itself; >= 3 ->
// Rec. 709 luma 0.2126 R' + 0.7152 G' + 0.0722 B' of the first three; 2 (no alpha) or other
// counts -> the mean of the channels. Scaled by 255 and rounded.
image::Image toGrey8(const image::Image& image, float lo = 0.0f, float hi = 1.0f);

// Flow from a to b (flow_field.h convention: a(p) matches b(p + f(p))), width × height × 2,
// channels "u", "v", pixels. a and b may have any channel count (converted by toGrey8; see
// FlowParams::normalizeIntensity). Runs params.method with OpenCV's defaults except where
// FlowParams says otherwise. Errors: kInvalidInput when a or b is empty or their widths/heights
// differ (the message gives both sizes); kUnsupported for FlowMethod::kIra (use refine_flow.h);
// kInternal when OpenCV throws (its message is kept).
Expected<image::Image> computeOpenCvFlow(const image::Image& a, const image::Image& b,
                                         const FlowParams& params = {});

}  // namespace ira::flow
