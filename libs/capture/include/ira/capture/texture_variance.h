#pragma once
// The temporal texture variance metric of the paper's Fig. 15 / 16 (course notes lines 747-752:
// "projected the video frames onto each frame's geometry to produce a per-frame UV texture map.
// To measure the quality of texture alignment over the entire sequence, we computed the temporal
// variance of each pixel in the texture map ..., using contrast normalization to disregard
// low-frequency shading variation"). Lower = the tracked mesh keeps the skin texture in place.
//
// Contrast normalisation (the notes do not give its form; this is local normalisation): with the
// masked Gaussian mean m = G_s(t M) / G_s(M) and standard deviation s = sqrt(G_s((t - m)^2 M) /
// G_s(M)) over sigma = contrastSigmaTexels, n = (t - m) / (s + contrastEpsilon), inside the mask.
// The temporal variance of a texel is the population variance of n over the frames where the
// texel was seen; texels seen in fewer than minCoverage x frames are not counted.
#include <cstddef>
#include <vector>

#include "ira/capture/capture_camera.h"
#include "ira/core/math.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"

namespace ira::capture {

struct TextureVarianceParams {
  float contrastSigmaTexels = 4.0f;  // scale of the local mean / contrast (texels)
  float contrastEpsilon = 0.02f;     // added to the local standard deviation (display units)
  float minCoverage = 1.0f;          // fraction of the frames a texel must be seen in to count
};

// n of a 1-channel texture where mask (1 channel) > 0.5; 0 elsewhere. Contract: equal sizes.
image::Image contrastNormalize(const image::Image& texture, const image::Image& mask,
                               const TextureVarianceParams& params = {});

struct TextureVarianceResult {
  image::Image variance;   // 1 channel, per texel (0 where not counted)
  image::Image counted;    // 1 channel, 1 where the texel counts
  double meanVariance = 0; // over the counted texels
  std::size_t texels = 0;  // counted texels
  int frames = 0;
};

// Accumulates contrast-normalised textures frame by frame (Welford), then reports the variance.
class TemporalTextureVariance {
 public:
  TemporalTextureVariance(int width, int height, const TextureVarianceParams& params = {});
  // Contract: texture and mask are width x height, 1 channel.
  void add(const image::Image& texture, const image::Image& mask);
  TextureVarianceResult result() const;

 private:
  int width_, height_;
  TextureVarianceParams params_;
  int frames_ = 0;
  std::vector<double> count_, mean_, m2_;
};

// The video frame projected onto the mesh's UV layout (size x size texels, mesh::rasterizeUvLayout
// texel centres, no gutter): per covered texel the surface point at `worldPositions` (#V, cm) is
// projected into `camera` and the frame's luminance (mean of the first three channels, or the
// only one) sampled bilinearly. mask = 1 where the point is in the image, faces the camera
// (cosine >= minCosine) and is not hidden (z-buffer of the mesh, occlusionToleranceCm).
// Contract: mesh has UVs, worldPositions.size() == #V.
struct UvProjection {
  image::Image texture;
  image::Image mask;
};
UvProjection projectFrameToUv(const mesh::Mesh& mesh, const std::vector<Vec3f>& worldPositions,
                              const CaptureCamera& camera, const image::Image& frame, int size,
                              float occlusionToleranceCm = 0.3f, float minCosine = 0.3f);

}  // namespace ira::capture
