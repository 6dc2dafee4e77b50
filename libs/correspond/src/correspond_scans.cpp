#include "ira/correspond/correspond_scans.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/correspond/fill_unknown.h"
#include "ira/flow/fast_blur.h"
#include "ira/flow/flow_consistency.h"
#include "ira/flow/noise_estimate.h"
#include "ira/image/resize.h"
#include "ira/image/warp.h"

namespace ira::correspond {
namespace {

// fn(i) for i in [0, n), in parallel chunks.
template <class Fn>
void forEachValue(std::size_t n, Fn&& fn) {
  parallelForRange(0, n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) fn(i);
  });
}

// img *= [mask >= 0.5] per pixel (mask same size, 1 channel).
void paintBlack(image::Image& img, const image::Image& mask) {
  parallelForRange(0, img.pixelCount(), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (mask.data()[i] >= 0.5f) continue;
      for (int c = 0; c < img.channels(); ++c) img.data()[i * std::size_t(img.channels()) + std::size_t(c)] = 0.0f;
    }
  });
}

// Black disc of radius r (pixel centres within r of centre).
void drawDot(image::Image& img, const Vec2f& centre, int r) {
  const int x0 = std::max(0, int(std::floor(centre.x() - r))), x1 = std::min(img.width() - 1, int(std::ceil(centre.x() + r)));
  const int y0 = std::max(0, int(std::floor(centre.y() - r))), y1 = std::min(img.height() - 1, int(std::ceil(centre.y() + r)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const float dx = x + 0.5f - centre.x(), dy = y + 0.5f - centre.y();
      if (dx * dx + dy * dy > float(r * r) + 0.25f) continue;
      for (int c = 0; c < img.channels(); ++c) img.at(x, y, c) = 0.0f;
    }
  }
}

void checkMap(const image::Image& map, const image::Image& albedo, const char* what) {
  IRA_CHECK(map.empty() || (map.width() == albedo.width() && map.height() == albedo.height()),
            std::string("correspondScans: ") + what + " must have the albedo's size");
}

void checkScan(const ScanMaps& s, const char* which) {
  IRA_CHECK(!s.albedo.empty(), std::string("correspondScans: empty ") + which + " albedo");
  checkMap(s.specular, s.albedo, "specular");
  checkMap(s.normal, s.albedo, "normal");
  checkMap(s.position, s.albedo, "position");
  checkMap(s.mask, s.albedo, "mask");
  IRA_CHECK(s.mask.empty() || s.mask.channels() == 1, "correspondScans: masks must have 1 channel");
}

// Linear Rec. 709 luma of the first three channels.
image::Image luma(const image::Image& img) {
  image::Image out(img.width(), img.height(), 1);
  const std::size_t c = std::size_t(img.channels());
  forEachValue(out.pixelCount(), [&](std::size_t i) {
    const float* p = img.data() + i * c;
    out.data()[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
  });
  return out;
}

image::Image warpMap(const image::Image& map, const image::Image& d) {
  if (map.empty()) return {};
  return image::warpImage(map, d).image;
}

// Flow input of step 2: masks painted black, pinned landmarks as black dots at `pins`, then
// over-sharpened and (optionally) locally contrast-normalised, both adapted to the input's own
// noise (measured first, over the valid pixels).
image::Image prepareFlowInput(image::Image img, const image::Image& mask, const std::vector<Vec2f>& pins,
                              const LandmarkPairs& pairs, const CorrespondParams& params) {
  const bool adaptive = params.noiseCoring > 0.0f || params.noiseFloor > 0.0f;
  const float noise = adaptive ? flow::estimateNoiseSigma(img, mask) : 0.0f;
  if (params.paintMasks && !mask.empty()) paintBlack(img, mask);
  if (params.rasterisePins) {
    for (std::size_t i = 0; i < pins.size() && i < pairs.pinned.size(); ++i) {
      if (pairs.pinned[i]) drawDot(img, pins[i], params.pinRadius);
    }
  }
  const float scale = params.scaleSigmasWithSize ? float(std::max(img.width(), img.height())) / 1024.0f : 1.0f;
  if (params.sharpenAmount > 0.0f) {
    // image::sharpen's unsharp mask, in + amount (in - G * in), with the OpenCV-backed blur; the
    // detail soft-thresholded by the noise (coring) first.
    const image::Image blurred = flow::fastGaussianBlur(img, params.sharpenSigma * scale);
    const float amount = params.sharpenAmount;
    const float t = std::max(0.0f, params.noiseCoring) * noise;
    forEachValue(img.valueCount(), [&](std::size_t i) {
      const float d = img.data()[i] - blurred.data()[i];
      const float cored = t > 0.0f ? std::copysign(std::max(std::abs(d) - t, 0.0f), d) : d;
      img.data()[i] += amount * cored;
    });
  }
  const float floorSigma = std::max(0.0f, params.noiseFloor) * (1.0f + std::max(0.0f, params.sharpenAmount)) * noise;
  const float energyFloor = 1e-4f + floorSigma * floorSigma;
  if (params.localNormalizeSigma > 0.0f) {
    const float sigma = params.localNormalizeSigma * scale;
    const image::Image mean = flow::fastGaussianBlur(img, sigma);
    image::Image detail = img;
    image::Image energy(img.width(), img.height(), img.channels());
    forEachValue(detail.valueCount(), [&](std::size_t i) {
      detail.data()[i] -= mean.data()[i];
      energy.data()[i] = detail.data()[i] * detail.data()[i];
    });
    energy = flow::fastGaussianBlur(energy, sigma);
    forEachValue(img.valueCount(), [&](std::size_t i) {
      img.data()[i] = 0.5f + 0.15f * detail.data()[i] / std::sqrt(energy.data()[i] + energyFloor);
    });
  }
  return img;
}

// The size flows are computed at (flowMaxSize) and the factor from full-size pixels to it.
struct FlowGrid {
  int w = 0, h = 0;
  float scale = 1.0f;
  bool reduced() const { return scale != 1.0f; }
};

FlowGrid flowGrid(int w, int h, const CorrespondParams& params) {
  FlowGrid g{w, h, 1.0f};
  const int m = std::max(w, h);
  if (params.flowMaxSize > 0 && m > params.flowMaxSize) {
    g.scale = float(params.flowMaxSize) / float(m);
    g.w = std::max(1, int(std::lround(float(w) * g.scale)));
    g.h = std::max(1, int(std::lround(float(h) * g.scale)));
  }
  return g;
}

std::vector<Vec2f> scaled(const std::vector<Vec2f>& points, float s) {
  std::vector<Vec2f> out = points;
  for (Vec2f& p : out) p *= s;
  return out;
}

image::Image shrink(const image::Image& img, const FlowGrid& g) {
  return g.reduced() && !img.empty() ? image::resize(img, g.w, g.h) : img;
}

// mask x (1 - occlusion regions of the target landmarks) at the mask's size; the mask unchanged
// when the fill is off. An empty mask counts as all valid.
image::Image withOcclusions(const image::Image& mask, int w, int h, const LandmarkPairs& pairs, float scale,
                            const CorrespondParams& params) {
  if (!params.occlusionFill.enabled || pairs.ids.empty()) return mask;
  LandmarkPairs scaledPairs = pairs;
  for (Vec2f& p : scaledPairs.target) p *= scale;
  const image::Image region = occlusionRegions(scaledPairs, w, h, params.occlusionFill);
  image::Image out = mask.empty() ? image::Image(w, h, 1, 1.0f) : mask;
  for (std::size_t i = 0; i < out.pixelCount(); ++i) {
    if (region.data()[i] > 0.5f) out.data()[i] = 0.0f;
  }
  return out;
}

// W x H x 1 (full size): 1 where the target albedo (at the flow size, with its mask) has texture
// above its noise: the local energy G_s * (A - G_s * A)^2 (mean over channels, s =
// localNormalizeSigma) is at least (textureFill x noise sigma)^2; texels outside the target mask
// count as known (the flow's result is kept there). Empty when the fill is off.
image::Image texturedPixels(const ScanMaps& target, const FlowGrid& g, int w, int h, const CorrespondParams& params) {
  if (params.textureFill <= 0.0f || params.localNormalizeSigma <= 0.0f) return {};
  const image::Image albedo = shrink(target.albedo, g);
  const image::Image mask = shrink(target.mask, g);
  const float noise = flow::estimateNoiseSigma(albedo, mask);
  const float scale = params.scaleSigmasWithSize ? float(std::max(albedo.width(), albedo.height())) / 1024.0f : 1.0f;
  const float sigma = params.localNormalizeSigma * scale;
  const image::Image mean = flow::fastGaussianBlur(albedo, sigma);
  image::Image sq(albedo.width(), albedo.height(), albedo.channels());
  forEachValue(sq.valueCount(), [&](std::size_t i) {
    const float d = albedo.data()[i] - mean.data()[i];
    sq.data()[i] = d * d;
  });
  sq = flow::fastGaussianBlur(sq, sigma);
  const float threshold = params.textureFill * noise;
  const float t2 = threshold * threshold;
  const std::size_t c = std::size_t(albedo.channels());
  image::Image small(albedo.width(), albedo.height(), 1);
  forEachValue(small.pixelCount(), [&](std::size_t i) {
    float v = 0.0f;
    for (std::size_t k = 0; k < c; ++k) v += sq.data()[i * c + k];
    const bool outside = !mask.empty() && mask.data()[i] < 0.5f;
    small.data()[i] = outside || v / float(c) >= t2 ? 1.0f : 0.0f;
  });
  return small.width() == w && small.height() == h ? small : image::resize(small, w, h, image::Interpolation::kNearest);
}

// In place: D's texture-less pixels (known < 0.5) filled per component from the known ones; with
// kIdentity corners the normal component is 0 on the image edges (u on the left and right
// columns, v on the top and bottom rows) and the tangential one is free there.
void fillTextureless(image::Image& d, const image::Image& known, const CorrespondParams& params) {
  const int w = d.width(), h = d.height();
  const bool edges = params.prewarp.corners == CornerMode::kIdentity;
  for (int k = 0; k < 2; ++k) {
    image::Image component(w, h, 1), knownK = known;
    forEachValue(component.pixelCount(), [&](std::size_t i) { component.data()[i] = d.data()[2 * i + std::size_t(k)]; });
    if (edges && k == 0) {
      for (int y = 0; y < h; ++y) {
        component.at(0, y) = component.at(w - 1, y) = 0.0f;
        knownK.at(0, y) = knownK.at(w - 1, y) = 1.0f;
      }
    } else if (edges) {
      for (int x = 0; x < w; ++x) {
        component.at(x, 0) = component.at(x, h - 1) = 0.0f;
        knownK.at(x, 0) = knownK.at(x, h - 1) = 1.0f;
      }
    }
    fillUnknown(component, knownK);
    forEachValue(component.pixelCount(), [&](std::size_t i) { d.data()[2 * i + std::size_t(k)] = component.data()[i]; });
  }
}

}  // namespace

image::Image prepareTargetFlowInput(const ScanMaps& target, const LandmarkPairs& pairs, const CorrespondParams& params) {
  const FlowGrid g = flowGrid(target.albedo.width(), target.albedo.height(), params);
  const image::Image mask = withOcclusions(shrink(target.mask, g), g.w, g.h, pairs, g.scale, params);
  return prepareFlowInput(shrink(target.albedo, g), mask, scaled(pairs.target, g.scale), pairs, params);
}

Expected<CorrespondResult> correspondScans(const ScanMaps& source, const ScanMaps& target, const LandmarkPairs& pairs,
                                           const CorrespondParams& params) {
  checkScan(target, "target");
  const Timer timer;
  const image::Image targetInput = params.useFlow ? prepareTargetFlowInput(target, pairs, params) : image::Image();
  const double prepare = timer.seconds();
  IRA_TRY_ASSIGN(CorrespondResult result, correspondScans(source, target, pairs, params, targetInput));
  result.timings.flowInputs += prepare;
  result.seconds += prepare;
  return result;
}

Expected<CorrespondResult> correspondScans(const ScanMaps& source, const ScanMaps& target, const LandmarkPairs& pairs,
                                           const CorrespondParams& params, const image::Image& targetInput) {
  const Timer timer;
  checkScan(source, "source");
  checkScan(target, "target");
  IRA_CHECK(source.albedo.channels() == target.albedo.channels(),
            "correspondScans: source and target albedo need the same channel count");
  const int w = target.albedo.width(), h = target.albedo.height();
  const FlowGrid grid = flowGrid(w, h, params);
  IRA_CHECK(!params.useFlow || (targetInput.width() == grid.w && targetInput.height() == grid.h),
            "correspondScans: the prepared target flow input must have the flow size (prepareTargetFlowInput)");

  CorrespondResult result;
  Timer step;
  // Step 1 (notes: "Delaunay triangulation ... affine triangles ... pre-warp").
  if (params.usePrewarp) {
    result.prewarp = piecewiseAffineDisplacement(pairs, w, h, params.prewarp);
  } else {
    result.prewarp = image::Image(w, h, 2);
    result.prewarp.setChannelNames({"u", "v"});
  }
  result.timings.prewarp = step.seconds();

  // Step 2 (notes: flow between the pre-warped source diffuse and the target diffuse, with black
  // masks around occlusions and pinned points as small black dots, on over-sharpened textures).
  IRA_CHECK(params.flowPasses >= 1, "correspondScans: flowPasses must be >= 1");
  result.displacement = result.prewarp;
  result.flow = image::Image(w, h, 2);
  step.restart();
  const image::Image known = params.useFlow ? texturedPixels(target, grid, w, h, params) : image::Image();
  result.timings.flowInputs += step.seconds();
  for (int pass = 0; params.useFlow && pass < params.flowPasses; ++pass) {
    step.restart();
    // The source seen through the displacement so far; the pre-warp maps target landmark t_i onto
    // source landmark s_i (a triangulation vertex), so pinned points lie at t_i as well.
    image::Image pre = image::warpImage(source.albedo, result.displacement).image;
    const image::Image preMask = source.mask.empty() ? image::Image() : image::warpImage(source.mask, result.displacement).image;
    const std::vector<Vec2f>& pins = params.usePrewarp || pass > 0 ? pairs.target : pairs.source;
    const image::Image flowMask = withOcclusions(shrink(preMask, grid), grid.w, grid.h, pairs, grid.scale, params);
    pre = prepareFlowInput(shrink(pre, grid), flowMask, scaled(pins, grid.scale), pairs, params);
    result.timings.flowInputs += step.seconds();
    step.restart();
    // f on target pixels: target p matches the warped source at p + f(p).
    IRA_TRY_ASSIGN(image::Image f, flow::computeFlow(targetInput, pre, params.flow));
    image::Image passKnown = known;
    if (params.consistencyFill && pass + 1 == params.flowPasses) {
      // Forward-backward check of the last pass's flow (flow size): inconsistent pixels join the
      // texture-less ones in the fill; texels outside the target mask keep the flow.
      IRA_TRY_ASSIGN(const image::Image back, flow::computeFlow(pre, targetInput, params.flow));
      const flow::ConsistencyResult c = flow::forwardBackwardConsistency(f, back);
      image::Image consistent = c.mask;
      const image::Image targetMask = shrink(target.mask, grid);
      if (!targetMask.empty()) {
        forEachValue(consistent.pixelCount(), [&](std::size_t i) {
          if (targetMask.data()[i] < 0.5f) consistent.data()[i] = 1.0f;
        });
      }
      if (grid.reduced()) consistent = image::resize(consistent, w, h, image::Interpolation::kNearest);
      if (passKnown.empty()) passKnown = image::Image(w, h, 1, 1.0f);
      forEachValue(passKnown.pixelCount(), [&](std::size_t i) {
        passKnown.data()[i] = std::min(passKnown.data()[i], consistent.data()[i]);
      });
    }
    if (grid.reduced()) {  // back to full-size pixels: bilinear upsampling, vectors / scale
      f = image::resize(f, w, h, image::Interpolation::kBilinear);
      const float inv = 1.0f / grid.scale;
      forEachValue(f.valueCount(), [&](std::size_t i) { f.data()[i] *= inv; });
    }
    result.timings.flow += step.seconds();
    result.displacement = image::composeDisplacements(result.displacement, f);
    if (!passKnown.empty()) {
      step.restart();
      fillTextureless(result.displacement, passKnown, params);
      result.timings.flow += step.seconds();
    }
    if (pass == 0) result.flow = std::move(f);
  }
  if (params.useFlow && params.occlusionFill.enabled && params.occlusionFill.fill && !pairs.ids.empty()) {
    // Inside the occlusion regions the flow saw black in both inputs: the residual over the
    // pre-warp there is interpolated from the region's border (occlusion_fill.h).
    const image::Image region = occlusionRegions(pairs, w, h, params.occlusionFill);
    image::Image residual = result.displacement;
    forEachValue(residual.valueCount(), [&](std::size_t i) { residual.data()[i] -= result.prewarp.data()[i]; });
    membraneFill(residual, region);
    forEachValue(residual.valueCount(), [&](std::size_t i) {
      result.displacement.data()[i] = result.prewarp.data()[i] + residual.data()[i];
    });
  }
  result.flow.setChannelNames({"u", "v"});
  result.displacement.setChannelNames({"u", "v"});

  step.restart();
  const image::Image& dd = result.displacement;
  const image::WarpResult albedo = image::warpImage(source.albedo, dd);
  result.warped.albedo = albedo.image;
  if (params.warpAllMaps) {
    result.warped.specular = warpMap(source.specular, dd);
    result.warped.position = warpMap(source.position, dd);
    result.warped.normal = warpMap(source.normal, dd);
  }
  if (!result.warped.normal.empty() && result.warped.normal.channels() >= 3) {
    image::Image& n = result.warped.normal;
    const std::size_t nc = std::size_t(n.channels());
    forEachValue(n.pixelCount(), [&](std::size_t i) {
      float* v = n.data() + i * nc;
      const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (len > 1e-8f) for (int c = 0; c < 3; ++c) v[c] /= len;
    });
  }
  {
    const image::WarpResult m = source.mask.empty() ? image::warpImage(image::Image(source.albedo.width(),
                                                                                    source.albedo.height(), 1, 1.0f), dd)
                                                    : image::warpImage(source.mask, dd);
    result.warped.mask = image::Image(w, h, 1);
    forEachValue(result.warped.mask.pixelCount(), [&](std::size_t i) {
      result.warped.mask.data()[i] = (m.image.data()[i] >= 0.5f && m.valid.data()[i] > 0.5f) ? 1.0f : 0.0f;
    });
  }

  const int channels = target.albedo.channels();
  result.difference = image::Image(w, h, channels);
  result.difference.setChannelNames(target.albedo.channelNames());
  forEachValue(result.difference.valueCount(), [&](std::size_t i) {
    result.difference.data()[i] = std::abs(result.warped.albedo.data()[i] - target.albedo.data()[i]);
  });
  result.timings.warp = step.seconds();
  step.restart();
  if (params.computeConfidence && params.greyConfidence && channels >= 3) {
    const image::Image ta = luma(target.albedo), wa = luma(albedo.image);
    result.confidence = flow::nccConfidenceWarped(ta, wa, albedo.valid, params.confidence);
  } else if (params.computeConfidence) {
    result.confidence = flow::nccConfidenceWarped(target.albedo, albedo.image, albedo.valid, params.confidence);
  }
  result.timings.confidence = step.seconds();
  result.seconds = timer.seconds();
  return result;
}

WarpError warpErrorAgainstTruth(const image::Image& displacement, const image::Image& targetCanonicalUv,
                                const face::ScanDistortion& sourceDistortion, const image::Image& targetMask) {
  IRA_CHECK(displacement.channels() == 2, "warpErrorAgainstTruth: displacement needs 2 channels");
  const int w = displacement.width(), h = displacement.height();
  IRA_CHECK(targetCanonicalUv.width() == w && targetCanonicalUv.height() == h && targetCanonicalUv.channels() == 2,
            "warpErrorAgainstTruth: canonical UV must be W x H x 2 of the displacement's size");
  IRA_CHECK(targetMask.empty() || (targetMask.width() == w && targetMask.height() == h && targetMask.channels() == 1),
            "warpErrorAgainstTruth: mask must be W x H x 1 of the displacement's size");
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(h));
  parallelFor(0, std::size_t(h), [&](std::size_t yy) {
    const int y = int(yy);
    for (int x = 0; x < w; ++x) {
      if (!targetMask.empty() && targetMask.at(x, y) < 0.5f) continue;
      const Vec2f c(targetCanonicalUv.at(x, y, 0), targetCanonicalUv.at(x, y, 1));
      const Vec2f s = sourceDistortion.apply(c);
      const double tx = double(s.x()) * w, ty = (1.0 - double(s.y())) * h;
      const double px = x + 0.5 + displacement.at(x, y, 0), py = y + 0.5 + displacement.at(x, y, 1);
      rows[yy].push_back(std::hypot(px - tx, py - ty));
    }
  });
  std::vector<double> all;
  for (const auto& r : rows) all.insert(all.end(), r.begin(), r.end());
  WarpError e;
  e.pixels = all.size();
  if (all.empty()) return e;
  double sum = 0.0;
  for (double v : all) sum += v;
  e.mean = sum / double(all.size());
  const std::size_t k = std::min(all.size() - 1, std::size_t(std::ceil(0.99 * double(all.size()))) - 1);
  std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(k), all.end());
  e.p99 = all[k];
  return e;
}

}  // namespace ira::correspond
