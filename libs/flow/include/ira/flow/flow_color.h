#pragma once
// Colour coding of flow fields for previews, after the Middlebury colour wheel (Baker et al.
// 2011, figure 4 / flow-code colorcode.cpp): hue encodes direction, saturation encodes
// magnitude (white = no motion, full colour at maxFlow). Directions with y down: right = red,
// down = yellow-orange, left = cyan-blue, up = violet. The wheel is 55 colours interpolated
// linearly: red->yellow (15), yellow->green (6), green->cyan (4), cyan->blue (11),
// blue->magenta (13), magenta->red (6), as in the reference code.
#include "ira/image/image.h"

namespace ira::flow {

struct FlowColorParams {
  // Magnitude (pixels) that gets full saturation; larger flows are drawn at 75% brightness
  // (saturated). <= 0: the largest known magnitude of the field (1 when the field is zero).
  float maxFlow = 0.0f;
};

// width × height × 3 RGB image, LINEAR values in [0, 1] (Ira's in-memory convention), chosen so
// that image_io.h saveImage to PNG (which sRGB-encodes) writes the reference wheel's 8-bit
// colours. Unknown pixels (isUnknownFlow) are black. Contract: flow has 2 channels.
image::Image flowToColor(const image::Image& flow, const FlowColorParams& params = {});

}  // namespace ira::flow
