#pragma once
// Sampling an image at continuous coordinates.
//
// Coordinate convention (used by every ira::image function that takes positions): x and y are
// in pixel units, x to the right, y down, with the image covering [0, width] × [0, height].
// Pixel (i, j) is the unit square [i, i+1) × [j, j+1) and its CENTRE is at (i + 0.5, j + 0.5);
// sampling exactly at a centre returns that pixel's stored value (both interpolators).

#include "ira/image/image.h"

namespace ira::image {

// What a sample sees outside the image: the nearest edge pixel, zero, or the image tiled.
enum class BorderMode { kClamp, kZero, kWrap };

enum class Interpolation {
  kNearest,   // the pixel containing (x, y)
  kBilinear,  // 2×2 taps, continuous, reproduces linear functions
  kBicubic,   // 4×4 taps, Keys cubic convolution with a = -0.5 (= Catmull-Rom spline):
              // interpolating, C1, reproduces polynomials up to degree 2; may over/undershoot
};

// Writes image.channels() floats, the interpolated value of every channel at (x, y), to out.
// Non-finite x or y give all zeros. Contract: image non-empty, out holds image.channels() floats.
void sample(const Image& image, float x, float y, float* out,
            Interpolation interpolation = Interpolation::kBilinear,
            BorderMode border = BorderMode::kClamp);

// One channel c of the above. Contract: 0 <= c < image.channels().
float sampleChannel(const Image& image, float x, float y, int c,
                    Interpolation interpolation = Interpolation::kBilinear,
                    BorderMode border = BorderMode::kClamp);

// The Keys cubic convolution kernel (a = -0.5) at offset t in pixels; zero for |t| >= 2.
float cubicWeight(float t);

// True when (x, y) lies in the image's domain [0, width] × [0, height].
bool insideImage(const Image& image, float x, float y);

}  // namespace ira::image
