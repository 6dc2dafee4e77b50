#pragma once
// Changing image resolution. Positions follow sampling.h: pixel centres at integer + 0.5, and a
// resized image covers the same continuous domain, so output pixel centre x' maps to source
// position x' * (srcWidth / dstWidth) (the corners stay aligned, not the corner pixel centres).

#include "ira/image/image.h"
#include "ira/image/sampling.h"

namespace ira::image {

// Resizes to width × height, each axis on its own (separable):
//   shrinking an axis: area averaging, each output pixel is the exact coverage-weighted mean of
//     the source pixels its footprint overlaps (no aliasing, preserves the mean);
//   enlarging an axis: interpolation (kBicubic = Keys a = -0.5, kBilinear, or kNearest) at the
//     output pixel centres, borders clamped;
//   same size: copied.
// Channel names are kept. Contract: source non-empty, width >= 1, height >= 1.
Image resize(const Image& image, int width, int height,
             Interpolation enlarge = Interpolation::kBicubic);

enum class Downsample2Filter {
  kBox,       // mean of each 2×2 block
  kBinomial,  // [1 3 3 1]/8 along each axis (a Gaussian-like prefilter, sigma ≈ 0.87 px,
              // centred on the 2×2 block like kBox; less aliasing, slightly softer)
};

// Halves the resolution: output is ceil(width/2) × ceil(height/2). Output pixel (x, y) is
// centred on source pixels 2x..2x+1 × 2y..2y+1; for odd sizes the missing last column / row
// is clamped (so the last output pixel of an odd axis averages only existing pixels for kBox).
// Contract: source non-empty.
Image downsample2(const Image& image, Downsample2Filter filter = Downsample2Filter::kBox);

}  // namespace ira::image
