#pragma once
// Robust estimate of an image's pixel noise: what the correspondence's over-sharpening and local
// contrast normalisation must not amplify (correspond_scans.h, noise-adaptive flow inputs).
//
// Method: the Laplacian-of-Laplacian mask of Immerkaer (1996, "Fast noise variance estimation")
//   [ 1 -2  1 ]
//   [-2  4 -2 ]
//   [ 1 -2  1 ]
// annihilates locally linear (and most smooth) image content and has L2 norm 6, so for i.i.d.
// noise of standard deviation s its response has standard deviation 6 s. Instead of Immerkaer's
// mean absolute response, the median absolute response (MAD, x 1.4826 for a Gaussian) is used so
// that edges and real fine texture, which occupy a minority of the pixels, do not count
// (Donoho & Johnstone 1994's finest-scale MAD rule).

#include "ira/image/image.h"

namespace ira::flow {

// Noise standard deviation in the image's value units, the mean over the channels of each
// channel's estimate 1.4826 * median(|mask response|) / 6 over the pixels whose 3 x 3
// neighbourhood lies inside the image and, when `valid` is given, has valid >= 0.5 everywhere.
// Returns 0 for images smaller than 3 x 3 or with no such pixel. Contract (checked): `valid`
// empty or W x H x 1 of the image's size. Time: O(W H C) (a strided subsample of at most ~1e6
// pixel positions is used for larger images).
float estimateNoiseSigma(const image::Image& image, const image::Image& valid = {});

}  // namespace ira::flow
