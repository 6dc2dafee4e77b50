#pragma once
// sRGB transfer functions (IEC 61966-2-1:1999, the piecewise curve, not a 2.2 gamma) for single
// values and whole images. Ira keeps colour linear in memory (image.h); integer files are
// sRGB-encoded on disk (image_io.h).

#include "ira/image/image.h"

namespace ira::image {

// sRGB-encoded value -> linear: v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055)^2.4.
// Defined for all finite v: below 0 the linear segment continues (so negatives stay negative),
// above 1 the power segment continues (HDR values pass through). NaN stays NaN.
// Example: srgbToLinear(0.5f) = 0.2140411.
float srgbToLinear(float encoded);

// Linear value -> sRGB-encoded: v <= 0.0031308 ? 12.92 v : 1.055 v^(1/2.4) - 0.055, extended
// outside [0, 1] as srgbToLinear. Inverse of srgbToLinear to within float rounding (~1e-7).
float linearToSrgb(float linear);

// Index of the alpha channel, or -1: the channel whose name is "A" or "alpha" (any case, also
// as a suffix after '.', e.g. "diffuse.A"). Default names give alpha to 2- and 4-channel images.
int alphaChannel(const Image& image);

// Applies srgbToLinear / linearToSrgb to every value of every channel except the alpha channel
// (alphaChannel()), in place, in parallel.
void srgbToLinearInPlace(Image& image);
void linearToSrgbInPlace(Image& image);

// Copying variants of the above.
Image srgbToLinear(const Image& image);
Image linearToSrgb(const Image& image);

}  // namespace ira::image
