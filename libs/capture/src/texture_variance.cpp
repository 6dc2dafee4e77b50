#include "ira/capture/texture_variance.h"

#include <algorithm>
#include <cmath>

#include "ira/capture/surface_raster.h"
#include "ira/core/check.h"
#include "ira/image/filter.h"
#include "ira/image/sampling.h"
#include "ira/mesh/uv_raster.h"

namespace ira::capture {

image::Image contrastNormalize(const image::Image& texture, const image::Image& mask, const TextureVarianceParams& params) {
  IRA_CHECK(texture.width() == mask.width() && texture.height() == mask.height(), "contrastNormalize: sizes differ");
  const int w = texture.width(), h = texture.height();
  image::Image tm(w, h, 1, 0.0f), m(w, h, 1, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool in = mask.at(x, y) > 0.5f;
      m.at(x, y) = in ? 1.0f : 0.0f;
      tm.at(x, y) = in ? texture.at(x, y) : 0.0f;
    }
  }
  const float sigma = params.contrastSigmaTexels;
  const image::Image gm = image::gaussianBlur(m, sigma);
  const image::Image gtm = image::gaussianBlur(tm, sigma);
  image::Image residual(w, h, 1, 0.0f), r2(w, h, 1, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (m.at(x, y) == 0.0f || gm.at(x, y) <= 1e-6f) continue;
      const float r = texture.at(x, y) - gtm.at(x, y) / gm.at(x, y);
      residual.at(x, y) = r;
      r2.at(x, y) = r * r;
    }
  }
  const image::Image gr2 = image::gaussianBlur(r2, sigma);
  image::Image out(w, h, 1, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (m.at(x, y) == 0.0f || gm.at(x, y) <= 1e-6f) continue;
      const float s = std::sqrt(std::max(0.0f, gr2.at(x, y) / gm.at(x, y)));
      out.at(x, y) = residual.at(x, y) / (s + params.contrastEpsilon);
    }
  }
  return out;
}

TemporalTextureVariance::TemporalTextureVariance(int width, int height, const TextureVarianceParams& params)
    : width_(width), height_(height), params_(params) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  count_.assign(n, 0.0);
  mean_.assign(n, 0.0);
  m2_.assign(n, 0.0);
}

void TemporalTextureVariance::add(const image::Image& texture, const image::Image& mask) {
  IRA_CHECK(texture.width() == width_ && texture.height() == height_ && mask.width() == width_ &&
                mask.height() == height_,
            "TemporalTextureVariance::add: size differs");
  const image::Image n = contrastNormalize(texture, mask, params_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (mask.at(x, y) <= 0.5f) continue;
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      const double v = n.at(x, y);
      count_[i] += 1;
      const double d = v - mean_[i];
      mean_[i] += d / count_[i];
      m2_[i] += d * (v - mean_[i]);
    }
  }
  ++frames_;
}

TextureVarianceResult TemporalTextureVariance::result() const {
  TextureVarianceResult r;
  r.frames = frames_;
  r.variance = image::Image(width_, height_, 1, 0.0f);
  r.counted = image::Image(width_, height_, 1, 0.0f);
  const double need = std::max(2.0, std::ceil(double(params_.minCoverage) * double(frames_) - 1e-9));
  double sum = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      if (count_[i] < need) continue;
      const double var = m2_[i] / count_[i];
      r.variance.at(x, y) = float(var);
      r.counted.at(x, y) = 1.0f;
      sum += var;
      ++r.texels;
    }
  }
  r.meanVariance = r.texels > 0 ? sum / double(r.texels) : 0.0;
  return r;
}

UvProjection projectFrameToUv(const mesh::Mesh& mesh, const std::vector<Vec3f>& worldPositions,
                              const CaptureCamera& camera, const image::Image& frame, int size,
                              float occlusionToleranceCm, float minCosine) {
  IRA_CHECK(mesh.hasUvs(), "projectFrameToUv: the mesh has no UVs");
  IRA_CHECK(worldPositions.size() == mesh.positions.size(), "projectFrameToUv: one position per vertex");
  mesh::UvRasterParams uvParams;
  uvParams.padding = 0;
  const mesh::UvRaster uv = mesh::rasterizeUvLayout(mesh, size, size, uvParams);
  const SurfaceRaster depth = rasterizeSurface(mesh, worldPositions, camera);
  UvProjection out;
  out.texture = image::Image(size, size, 1, 0.0f);
  out.mask = image::Image(size, size, 1, 0.0f);
  const Vec3d centre = camera.centre();
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if (!uv.covered(x, y)) continue;
      const std::size_t i = uv.index(x, y);
      const auto& c = uv.corners[i];
      const Vec3f& b = uv.barycentric[i];
      const Vec3f& a0 = worldPositions[mesh.cornerPosition[c[0]]];
      const Vec3f& a1 = worldPositions[mesh.cornerPosition[c[1]]];
      const Vec3f& a2 = worldPositions[mesh.cornerPosition[c[2]]];
      const Vec3d p = (b[0] * a0 + b[1] * a1 + b[2] * a2).cast<double>();
      const Vec3d n = (a1 - a0).cross(a2 - a0).cast<double>().normalized();
      const double cosine = std::abs(n.dot((centre - p).normalized()));
      if (!(cosine >= minCosine)) continue;
      const Vec2d px = camera.project(p);
      if (!std::isfinite(px.x()) || !std::isfinite(px.y())) continue;
      const int ix = int(std::lround(px.x())), iy = int(std::lround(px.y()));
      if (ix < 0 || iy < 0 || ix >= depth.width || iy >= depth.height) continue;
      if (camera.toCamera(p).z() > double(depth.depth[std::size_t(iy) * depth.width + ix]) + occlusionToleranceCm) continue;
      const float fx = float(px.x() + 0.5), fy = float(px.y() + 0.5);
      if (!image::insideImage(frame, fx, fy)) continue;
      float lum = 0;
      const int channels = std::min(3, frame.channels());
      for (int k = 0; k < channels; ++k) lum += image::sampleChannel(frame, fx, fy, k);
      out.texture.at(x, y) = lum / float(channels);
      out.mask.at(x, y) = 1.0f;
    }
  }
  return out;
}

}  // namespace ira::capture
