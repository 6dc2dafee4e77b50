#pragma once
// Gaussian blur and box mean through OpenCV's vectorised, multithreaded filters, for the flow and
// correspondence inputs where image/filter.h's generic loops dominated the time (measured:
// docs/correspondence.md, bench/correspond). Same definition as image::gaussianBlur /
// image::boxBlur (kernel radius ceil(3 sigma), weights exp(-k^2 / 2 sigma^2) normalised; borders
// clamped = OpenCV BORDER_REPLICATE), equal to them up to float rounding (tested).

#include "ira/image/image.h"

namespace ira::flow {

// image::gaussianBlur(image, sigma) computed by cv::GaussianBlur; sigma <= 0 returns a copy. Any
// channel count (filtered per channel plane when above 4). Channel names kept.
image::Image fastGaussianBlur(const image::Image& image, float sigma);

// image::boxBlur(image, radius): mean over the (2 radius + 1)^2 square, clamped borders, via
// cv::blur; radius <= 0 returns a copy. Any channel count. Channel names kept.
image::Image fastBoxBlur(const image::Image& image, int radius);

}  // namespace ira::flow
