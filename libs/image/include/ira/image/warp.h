#pragma once
// Backward warping by a dense displacement field, and composition of fields. A displacement
// field is a 2-channel Image of (dx, dy) in pixels of the source image; positions follow
// sampling.h (pixel centres at integer + 0.5).

#include "ira/image/image.h"
#include "ira/image/sampling.h"

namespace ira::image {

struct WarpParams {
  Interpolation interpolation = Interpolation::kBilinear;
  BorderMode border = BorderMode::kClamp;  // value used where a sample falls outside
};

struct WarpResult {
  Image image;  // field width × field height × source channels, source channel names
  Image valid;  // field width × field height × 1: 1 where the sample point lies inside the
                // source domain [0, W] × [0, H] (and is finite), 0 where it falls outside
};

// Backward warp: for every output pixel centre p = (x + 0.5, y + 0.5),
//   out(p) = src(p + d(p)),   d = displacement.pixel(x, y) = (dx, dy),
// sampled with params.interpolation / params.border. The output has the field's size, which
// need not equal the source's. Contract: source non-empty, displacement has 2 channels.
WarpResult warpImage(const Image& source, const Image& displacement, const WarpParams& params = {});

// The field that warps like "warp by first, then warp the result by second":
//   warp(warp(src, first), second)(p) = src(p + c(p)),  c(p) = second(p) + first(p + second(p)),
// with first sampled bilinearly (border clamped) at p + second(p). Output has second's size.
// Contract: both non-empty with 2 channels.
Image composeDisplacements(const Image& first, const Image& second);

}  // namespace ira::image
