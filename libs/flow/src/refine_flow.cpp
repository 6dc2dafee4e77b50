// Multichannel coarse-to-fine variational flow (see refine_flow.h for the method and citations).
//
// At each level and warp the energy of the increment (du, dv) around the current flow w is
//   E = sum_p sum_c w_c [ psi((It + Ix du + Iy dv)²)
//                       + gamma psi((Ixt + Ixx du + Ixy dv)² + (Iyt + Ixy du + Iyy dv)²) ]
//     + alpha sum_p psi(|grad(u + du)|² + |grad(v + dv)|²),          psi(s²) = sqrt(s² + eps²),
// minimised by lagged nonlinearity (the psi' weights frozen, IRLS) and red-black SOR on the
// resulting linear Euler-Lagrange equations (Brox et al. 2004, equations 8-11).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "ira/core/cancel.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/flow/refine_flow.h"
#include "ira/image/filter.h"
#include "ira/image/resize.h"
#include "ira/image/warp.h"

namespace ira::flow {
namespace {

using image::Image;

// Sun et al. 2010: [1 -8 0 8 -1] / 12 as a centred kernel (separableFilter convention
// out(x) = sum_k k[k] in(x + k - 2)), i.e. the 5-point central derivative d/dx.
constexpr std::array<float, 5> kDerivative = {1.0f / 12, -8.0f / 12, 0.0f, 8.0f / 12, -1.0f / 12};
constexpr std::array<float, 1> kIdentity = {1.0f};

Image derivativeX(const Image& img) { return image::separableFilter(img, kDerivative, kIdentity); }
Image derivativeY(const Image& img) { return image::separableFilter(img, kIdentity, kDerivative); }

// out = s * (x + y) elementwise (same shapes).
Image blend(const Image& x, const Image& y, float s) {
  Image out(x.width(), x.height(), x.channels());
  const float* px = x.data();
  const float* py = y.data();
  float* po = out.data();
  for (std::size_t i = 0; i < x.valueCount(); ++i) po[i] = s * (px[i] + py[i]);
  return out;
}

// out = x - y elementwise.
Image difference(const Image& x, const Image& y) {
  Image out(x.width(), x.height(), x.channels());
  const float* px = x.data();
  const float* py = y.data();
  float* po = out.data();
  for (std::size_t i = 0; i < x.valueCount(); ++i) po[i] = px[i] - py[i];
  return out;
}

// Level sizes: round(W s^k) × round(H s^k), stopping as RefineFlowParams documents.
std::vector<std::pair<int, int>> levelSizes(int width, int height, const RefineFlowParams& p) {
  std::vector<std::pair<int, int>> sizes = {{width, height}};
  for (int k = 1;; ++k) {
    if (p.levels > 0 && k >= p.levels) break;
    const double s = std::pow(static_cast<double>(p.pyramidScale), k);
    const int w = std::max(1, static_cast<int>(std::lround(width * s)));
    const int h = std::max(1, static_cast<int>(std::lround(height * s)));
    if (p.levels == 0 && std::min(w, h) < p.minLevelSize) break;
    if (w == sizes.back().first && h == sizes.back().second) break;  // cannot shrink further
    sizes.emplace_back(w, h);
  }
  return sizes;
}

// Gaussian pyramid at the given sizes: each level is the previous one blurred (sigma chosen for
// the size ratio) and area-resized.
std::vector<Image> buildPyramid(const Image& img, const std::vector<std::pair<int, int>>& sizes) {
  std::vector<Image> levels = {img};
  for (std::size_t k = 1; k < sizes.size(); ++k) {
    const Image& prev = levels.back();
    const double ratio = static_cast<double>(sizes[k].first) / prev.width();
    const float sigma = static_cast<float>(0.5 * std::sqrt(std::max(0.0, 1.0 / (ratio * ratio) - 1.0)));
    levels.push_back(image::resize(image::gaussianBlur(prev, sigma), sizes[k].first, sizes[k].second,
                                   image::Interpolation::kBilinear));
  }
  return levels;
}

// Resamples a flow field to width × height and rescales its vectors to the new pixel units.
Image resizeFlow(const Image& flow, int width, int height) {
  Image out = image::resize(flow, width, height, image::Interpolation::kBilinear);
  const float sx = static_cast<float>(width) / flow.width();
  const float sy = static_cast<float>(height) / flow.height();
  for (std::size_t i = 0; i < out.pixelCount(); ++i) {
    out.data()[2 * i] *= sx;
    out.data()[2 * i + 1] *= sy;
  }
  return out;
}

// 5×5 median of each flow component (window clipped at the border).
Image medianFilter5(const Image& flow) {
  const int w = flow.width();
  const int h = flow.height();
  Image out(w, h, 2);
  parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
    std::array<float, 25> window{};
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 2; ++c) {
          int n = 0;
          for (int yy = std::max(0, y - 2); yy <= std::min(h - 1, y + 2); ++yy) {
            for (int xx = std::max(0, x - 2); xx <= std::min(w - 1, x + 2); ++xx) {
              window[static_cast<std::size_t>(n++)] = flow.at(xx, yy, c);
            }
          }
          auto mid = window.begin() + n / 2;
          std::nth_element(window.begin(), mid, window.begin() + n);
          out.at(x, y, c) = *mid;
        }
      }
    }
  }, 8);
  return out;
}

// Linearised data terms of one warp, per channel, interleaved per pixel:
// Ix, Iy, It and (gradient constancy) Ixx, Ixy, Iyy, Ixt, Iyt.
struct DataTerms {
  Image ix, iy, it, ixx, ixy, iyy, ixt, iyt, valid;
};

DataTerms linearise(const Image& a, const Image& b, const Image& flow, bool gradient) {
  image::WarpResult warped =
      image::warpImage(b, flow, {.interpolation = image::Interpolation::kBicubic,
                                 .border = image::BorderMode::kClamp});
  DataTerms t;
  const Image mean = blend(a, warped.image, 0.5f);
  t.ix = derivativeX(mean);
  t.iy = derivativeY(mean);
  t.it = difference(warped.image, a);
  if (gradient) {
    const Image ax = derivativeX(a);
    const Image ay = derivativeY(a);
    const Image bx = derivativeX(warped.image);
    const Image by = derivativeY(warped.image);
    const Image gx = blend(ax, bx, 0.5f);
    const Image gy = blend(ay, by, 0.5f);
    t.ixx = derivativeX(gx);
    t.ixy = derivativeY(gx);
    t.iyy = derivativeY(gy);
    t.ixt = difference(bx, ax);
    t.iyt = difference(by, ay);
  }
  t.valid = std::move(warped.valid);
  return t;
}

// Refines (u, v) (interleaved in `flow`, level pixels) at one pyramid level.
void refineLevel(const Image& a, const Image& b, Image& flow, const RefineFlowParams& p,
                 const std::vector<float>& channelWeights) {
  const int w = a.width();
  const int h = a.height();
  const int channels = a.channels();
  const std::size_t n = a.pixelCount();
  const float eps2 = p.robustEpsilon * p.robustEpsilon;
  const float seps2 = p.smoothnessEpsilon * p.smoothnessEpsilon;
  const bool gradient = p.useGradientConstancy && p.gradientWeight > 0.0f;
  const float gamma = p.gradientWeight;

  std::vector<float> du(n), dv(n);
  std::vector<float> a11(n), a12(n), a22(n), b1(n), b2(n);
  std::vector<float> psiS(n), edgeX(n), edgeY(n);  // edgeX[p]: p—p+x, edgeY[p]: p—p+w

  for (int warp = 0; warp < p.warpsPerLevel; ++warp) {
    const DataTerms t = linearise(a, b, flow, gradient);
    std::fill(du.begin(), du.end(), 0.0f);
    std::fill(dv.begin(), dv.end(), 0.0f);
    const float* fl = flow.data();

    for (int fp = 0; fp < p.fixedPointIterations; ++fp) {
      // Data term weights psi'(residual²) and the normal-equation coefficients.
      parallelForRange(0, n, [&](std::size_t i0, std::size_t i1) {
        for (std::size_t i = i0; i < i1; ++i) {
          const float d1 = du[i], d2 = dv[i];
          float s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
          const float outside = t.valid.data()[i] > 0.5f ? 1.0f : p.outsideWeight;
          for (int c = 0; c < channels; ++c) {
            const float wc = channelWeights[static_cast<std::size_t>(c)] * outside;
            if (wc <= 0.0f) continue;
            const std::size_t k = i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
            const float ix = t.ix.data()[k], iy = t.iy.data()[k], it = t.it.data()[k];
            const float r = it + ix * d1 + iy * d2;
            const float psi = wc / std::sqrt(r * r + eps2);
            s11 += psi * ix * ix;
            s12 += psi * ix * iy;
            s22 += psi * iy * iy;
            r1 -= psi * ix * it;
            r2 -= psi * iy * it;
            if (gradient) {
              const float ixx = t.ixx.data()[k], ixy = t.ixy.data()[k], iyy = t.iyy.data()[k];
              const float ixt = t.ixt.data()[k], iyt = t.iyt.data()[k];
              const float rx = ixt + ixx * d1 + ixy * d2;
              const float ry = iyt + ixy * d1 + iyy * d2;
              const float psig = gamma * wc / std::sqrt(rx * rx + ry * ry + eps2);
              s11 += psig * (ixx * ixx + ixy * ixy);
              s12 += psig * (ixx * ixy + ixy * iyy);
              s22 += psig * (ixy * ixy + iyy * iyy);
              r1 -= psig * (ixx * ixt + ixy * iyt);
              r2 -= psig * (ixy * ixt + iyy * iyt);
            }
          }
          a11[i] = s11;
          a12[i] = s12;
          a22[i] = s22;
          b1[i] = r1;
          b2[i] = r2;
        }
      });
      // Smoothness diffusivity psi'(|grad(w + dw)|²) with forward differences (zero across the
      // far border: Neumann), then edge weights alpha * mean of the two pixels.
      parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
        for (std::size_t y = y0; y < y1; ++y) {
          for (int x = 0; x < w; ++x) {
            const std::size_t i = y * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
            const float uu = fl[2 * i] + du[i], vv = fl[2 * i + 1] + dv[i];
            float ux = 0, vx = 0, uy = 0, vy = 0;
            if (x + 1 < w) {
              ux = fl[2 * (i + 1)] + du[i + 1] - uu;
              vx = fl[2 * (i + 1) + 1] + dv[i + 1] - vv;
            }
            if (static_cast<int>(y) + 1 < h) {
              const std::size_t j = i + static_cast<std::size_t>(w);
              uy = fl[2 * j] + du[j] - uu;
              vy = fl[2 * j + 1] + dv[j] - vv;
            }
            psiS[i] = 1.0f / std::sqrt(ux * ux + uy * uy + vx * vx + vy * vy + seps2);
          }
        }
      }, 8);
      const float halfAlpha = 0.5f * p.smoothness;
      parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
        for (std::size_t y = y0; y < y1; ++y) {
          for (int x = 0; x < w; ++x) {
            const std::size_t i = y * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
            edgeX[i] = x + 1 < w ? halfAlpha * (psiS[i] + psiS[i + 1]) : 0.0f;
            edgeY[i] = static_cast<int>(y) + 1 < h
                           ? halfAlpha * (psiS[i] + psiS[i + static_cast<std::size_t>(w)])
                           : 0.0f;
          }
        }
      }, 8);

      // Red-black SOR: a pixel's equation couples only its 4 neighbours (other colour) and its
      // own (du, dv), so each colour's rows update in parallel.
      const float omega = p.sorOmega;
      for (int sweep = 0; sweep < p.solverIterations; ++sweep) {
        for (int colour = 0; colour < 2; ++colour) {
          parallelForRange(0, static_cast<std::size_t>(h), [&](std::size_t y0, std::size_t y1) {
            for (std::size_t yy = y0; yy < y1; ++yy) {
              const int y = static_cast<int>(yy);
              for (int x = (y + colour) & 1; x < w; x += 2) {
                const std::size_t i = yy * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
                const float u0 = fl[2 * i], v0 = fl[2 * i + 1];
                float sw = 0, su = 0, sv = 0;
                const auto add = [&](std::size_t j, float e) {
                  sw += e;
                  su += e * (fl[2 * j] + du[j] - u0);
                  sv += e * (fl[2 * j + 1] + dv[j] - v0);
                };
                if (x > 0) add(i - 1, edgeX[i - 1]);
                if (x + 1 < w) add(i + 1, edgeX[i]);
                if (y > 0) add(i - static_cast<std::size_t>(w), edgeY[i - static_cast<std::size_t>(w)]);
                if (y + 1 < h) add(i + static_cast<std::size_t>(w), edgeY[i]);
                const float den1 = a11[i] + sw;
                const float den2 = a22[i] + sw;
                if (den1 > 0.0f) {
                  du[i] = (1.0f - omega) * du[i] + omega * (b1[i] + su - a12[i] * dv[i]) / den1;
                }
                if (den2 > 0.0f) {
                  dv[i] = (1.0f - omega) * dv[i] + omega * (b2[i] + sv - a12[i] * du[i]) / den2;
                }
              }
            }
          }, 4);
        }
      }
    }

    float* out = flow.data();
    for (std::size_t i = 0; i < n; ++i) {
      out[2 * i] += du[i];
      out[2 * i + 1] += dv[i];
    }
    if (p.medianFilter && w >= 5 && h >= 5) flow = medianFilter5(flow);
  }
}

Status validate(const Image& a, const Image& b, const Image* initialFlow, const RefineFlowParams& p) {
  if (a.empty() || b.empty()) return Error::invalidInput("refineFlow: empty image").atField(a.empty() ? "a" : "b");
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels()) {
    return Error::invalidInput("refineFlow: a is " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                               "x" + std::to_string(a.channels()) + " but b is " + std::to_string(b.width()) +
                               "x" + std::to_string(b.height()) + "x" + std::to_string(b.channels()) +
                               "; expected the same size and channel count")
        .atField("b");
  }
  if (initialFlow != nullptr) {
    if (initialFlow->width() != a.width() || initialFlow->height() != a.height() || initialFlow->channels() != 2) {
      return Error::invalidInput("refineFlow: initial flow must be a's size (" + std::to_string(a.width()) + "x" +
                                 std::to_string(a.height()) + ") with 2 channels")
          .atField("initialFlow");
    }
    for (float value : initialFlow->values()) {
      if (!std::isfinite(value)) return Error::invalidInput("refineFlow: non-finite initial flow").atField("initialFlow");
    }
  }
  const auto bad = [](const char* field, const std::string& what) {
    return Error::invalidInput("refineFlow: " + what).atField(field);
  };
  if (p.levels < 0) return bad("levels", "expected >= 0");
  if (p.minLevelSize < 1) return bad("minLevelSize", "expected >= 1");
  if (!(p.pyramidScale >= 0.25f && p.pyramidScale <= 0.95f)) return bad("pyramidScale", "expected in [0.25, 0.95]");
  if (p.warpsPerLevel < 1) return bad("warpsPerLevel", "expected >= 1");
  if (p.fixedPointIterations < 1) return bad("fixedPointIterations", "expected >= 1");
  if (p.solverIterations < 1) return bad("solverIterations", "expected >= 1");
  if (!(p.sorOmega > 0.0f && p.sorOmega < 2.0f)) return bad("sorOmega", "expected in (0, 2)");
  if (!(p.smoothness > 0.0f)) return bad("smoothness", "expected > 0");
  if (!(p.robustEpsilon > 0.0f)) return bad("robustEpsilon", "expected > 0");
  if (!(p.smoothnessEpsilon > 0.0f)) return bad("smoothnessEpsilon", "expected > 0");
  if (!(p.gradientWeight >= 0.0f)) return bad("gradientWeight", "expected >= 0");
  if (!(p.outsideWeight >= 0.0f && p.outsideWeight <= 1.0f)) return bad("outsideWeight", "expected in [0, 1]");
  if (!p.channelWeights.empty()) {
    if (p.channelWeights.size() != static_cast<std::size_t>(a.channels())) {
      return bad("channelWeights", "expected " + std::to_string(a.channels()) + " weights (one per channel), got " +
                                       std::to_string(p.channelWeights.size()));
    }
    double sum = 0;
    for (float value : p.channelWeights) {
      if (!(value >= 0.0f) || !std::isfinite(value)) return bad("channelWeights", "expected finite weights >= 0");
      sum += value;
    }
    if (!(sum > 0.0)) return bad("channelWeights", "expected a positive sum");
  }
  return {};
}

}  // namespace

Expected<RefineFlowResult> refineFlow(const Image& a, const Image& b, const Image* initialFlow,
                                      const RefineFlowParams& params) {
  const Timer timer;
  IRA_TRY(validate(a, b, initialFlow, params));
  const std::vector<float> weights =
      params.channelWeights.empty() ? std::vector<float>(static_cast<std::size_t>(a.channels()), 1.0f)
                                    : params.channelWeights;

  const auto sizes = levelSizes(a.width(), a.height(), params);
  const std::vector<Image> pyrA = buildPyramid(a, sizes);
  const std::vector<Image> pyrB = buildPyramid(b, sizes);
  const int coarsest = static_cast<int>(sizes.size()) - 1;

  Image flow;
  if (initialFlow != nullptr) {
    flow = resizeFlow(*initialFlow, sizes.back().first, sizes.back().second);
  } else {
    flow = Image(sizes.back().first, sizes.back().second, 2, 0.0f);
  }
  for (int k = coarsest; k >= 0; --k) {
    if (cancelRequested()) return Error::cancelled("refineFlow: interrupted");
    const auto level = static_cast<std::size_t>(k);
    if (flow.width() != sizes[level].first || flow.height() != sizes[level].second) {
      flow = resizeFlow(flow, sizes[level].first, sizes[level].second);
    }
    refineLevel(pyrA[level], pyrB[level], flow, params, weights);
  }
  flow.setChannelNames({"u", "v"});
  RefineFlowResult result;
  result.flow = std::move(flow);
  result.levels = static_cast<int>(sizes.size());
  result.seconds = timer.seconds();
  return result;
}

}  // namespace ira::flow
