#pragma once
// Adjusting an image so that bilinear sampling at given points returns given values.
//
// A map rasterised from a triangle mesh (positions, normals) is piecewise linear in image space:
// exact at every texel centre, but at a mesh vertex — a kink between triangles — a bilinear
// lookup mixes the linear functions of up to four triangles and misses the vertex's value by up
// to h/4 * |jump of the gradient| (h = 1 texel). Where a UV layout packs much surface into few
// texels (nostrils, lid rims, lip corners) that is several tenths of a millimetre. Code that reads
// vertex values back from the map (blendshape export, ground-truth checks) needs the lookup at
// the vertex to be right, so pinBilinearSamples changes the texels under each point's 2x2
// footprint by the least amount that makes the lookups match:
//
//   minimise  sum_t |T_t - R_t|^2 + w sum_j |bilinear(T, p_j) - v_j|^2
//
// over the texels T touched by some footprint (R = the image as given, w = params.weight), i.e.
// (I + w B^T B) T = R + w B^T v with B the bilinear sampling matrix (sampling.h weights, border
// clamped), solved by sparse Cholesky, every channel with the same factorisation. With a large w
// the constraints hold to ~1/w of the change wherever they do not conflict; where more points than
// texels share a footprint (two points closer than a texel with different values) the result is
// their least-squares compromise, reported in the returned statistics.
//
// Cost: one sparse factorisation of size #touched texels (<= 4 #points); ~10 ms for 10k points.

#include <cstddef>
#include <span>

#include "ira/core/math.h"
#include "ira/image/image.h"

namespace ira::image {

struct PinParams {
  double weight = 1e6;  // w above: relative weight of a constraint against one texel's change
};

struct PinReport {
  std::size_t points = 0;         // constraints applied
  std::size_t texels = 0;         // texels that were free to change
  double maxResidualBefore = 0;   // max over points and channels of |bilinear - value| before
  double maxResidualAfter = 0;    // ... and after
  double maxTexelChange = 0;      // largest |T - R| over texels and channels
};

// points: positions in sampling.h coordinates (pixel centres at integer + 0.5); values:
// points.size() * image.channels() floats, point-major. Points outside [0, W] x [0, H] or not
// finite are skipped. Contract: image non-empty, values.size() == points.size() * channels,
// params.weight > 0.
PinReport pinBilinearSamples(Image& image, std::span<const Vec2f> points, std::span<const float> values,
                             const PinParams& params = {});

}  // namespace ira::image
