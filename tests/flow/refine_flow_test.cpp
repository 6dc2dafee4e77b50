#include "ira/flow/refine_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ira/image/image.h"
#include "ira/image/warp.h"

namespace ira::flow {
namespace {

using image::Image;

// A smooth random texture: a sum of 24 random plane waves per channel (wavelengths 6-30 px),
// values about in [0, 1]. Defined everywhere, so shifted copies are exact (no resampling).
class Texture {
 public:
  Texture(int channels, std::uint32_t seed) : channels_(channels) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), freq(2.0 * std::numbers::pi / 30.0, 2.0 * std::numbers::pi / 6.0);
    for (int c = 0; c < channels; ++c) {
      for (int k = 0; k < 24; ++k) {
        const double a = angle(rng), f = freq(rng);
        waves_.push_back({c, f * std::cos(a), f * std::sin(a), angle(rng)});
      }
    }
  }
  double operator()(double x, double y, int c) const {
    double s = 0;
    for (const Wave& w : waves_) {
      if (w.c == c) s += std::sin(w.kx * x + w.ky * y + w.phase);
    }
    return 0.5 + 0.08 * s;
  }
  int channels() const { return channels_; }

 private:
  struct Wave {
    int c;
    double kx, ky, phase;
  };
  int channels_;
  std::vector<Wave> waves_;
};

using Field = std::function<std::pair<double, double>(double, double)>;

// a(p) = tex(p + d(p)) and b = tex, so the flow from a to b is d (warpImage(b, d) = a).
struct Case {
  Image a, b, truth;
};

Case makeCase(const Texture& tex, int w, int h, const Field& d) {
  Case k{Image(w, h, tex.channels()), Image(w, h, tex.channels()), Image(w, h, 2)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const auto [dx, dy] = d(px, py);
      k.truth.at(x, y, 0) = static_cast<float>(dx);
      k.truth.at(x, y, 1) = static_cast<float>(dy);
      for (int c = 0; c < tex.channels(); ++c) {
        k.a.at(x, y, c) = static_cast<float>(tex(px + dx, py + dy, c));
        k.b.at(x, y, c) = static_cast<float>(tex(px, py, c));
      }
    }
  }
  return k;
}

// Mean endpoint error over pixels at least `margin` from the border.
double meanEpe(const Image& flow, const Image& truth, int margin) {
  double sum = 0;
  int count = 0;
  for (int y = margin; y < flow.height() - margin; ++y) {
    for (int x = margin; x < flow.width() - margin; ++x) {
      sum += std::hypot(flow.at(x, y, 0) - truth.at(x, y, 0), flow.at(x, y, 1) - truth.at(x, y, 1));
      ++count;
    }
  }
  return sum / count;
}

Image channel(const Image& img, int c) {
  Image out(img.width(), img.height(), 1);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) out.at(x, y) = img.at(x, y, c);
  return out;
}

TEST(RefineFlow, RecoversSubPixelTranslation) {
  const Case k = makeCase(Texture(3, 7), 96, 80, [](double, double) { return std::pair{1.6, -0.8}; });
  auto r = refineFlow(k.a, k.b, nullptr);
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_EQ(r->flow.width(), 96);
  EXPECT_EQ(r->flow.height(), 80);
  EXPECT_EQ(r->flow.channels(), 2);
  EXPECT_GE(r->levels, 2);
  const double epe = meanEpe(r->flow, k.truth, 8);
  std::printf("translation (1.6, -0.8): mean EPE %.4f px, %d levels, %.3f s\n", epe, r->levels, r->seconds);
  EXPECT_LT(epe, 0.05);
  // The recovered flow explains the images: warp(b, flow) ≈ a in the interior.
  const image::WarpResult back = image::warpImage(k.b, r->flow, {.interpolation = image::Interpolation::kBicubic});
  double diff = 0;
  for (int y = 8; y < 72; ++y)
    for (int x = 8; x < 88; ++x) diff = std::max(diff, static_cast<double>(std::fabs(back.image.at(x, y, 1) - k.a.at(x, y, 1))));
  EXPECT_LT(diff, 0.02);
}

TEST(RefineFlow, RecoversSmoothNonRigidWarp) {
  const Case k = makeCase(Texture(3, 11), 112, 96, [](double x, double y) {
    return std::pair{3.0 * std::sin(2.0 * std::numbers::pi * y / 96.0), 3.0 * std::cos(2.0 * std::numbers::pi * x / 112.0)};
  });
  auto r = refineFlow(k.a, k.b, nullptr);
  ASSERT_TRUE(r) << r.error().message();
  const double epe = meanEpe(r->flow, k.truth, 8);
  std::printf("sinusoidal warp, amplitude 3 px: mean EPE %.4f px, %.3f s\n", epe, r->seconds);
  EXPECT_LT(epe, 0.15);
}

TEST(RefineFlow, MultichannelRecoversWhatATexturelessChannelCannot) {
  // Channel 0 constant (e.g. a flat specular map), channel 1 textured.
  const Texture tex(2, 5);
  Case k = makeCase(tex, 96, 80, [](double, double) { return std::pair{1.6, -0.8}; });
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      k.a.at(x, y, 0) = 0.4f;
      k.b.at(x, y, 0) = 0.4f;
    }
  }
  auto both = refineFlow(k.a, k.b, nullptr);
  ASSERT_TRUE(both) << both.error().message();
  auto flat = refineFlow(channel(k.a, 0), channel(k.b, 0), nullptr);
  ASSERT_TRUE(flat) << flat.error().message();
  const double epeBoth = meanEpe(both->flow, k.truth, 8);
  const double epeFlat = meanEpe(flat->flow, k.truth, 8);
  std::printf("textureless channel: both channels EPE %.4f, flat channel alone EPE %.4f\n", epeBoth, epeFlat);
  EXPECT_LT(epeBoth, 0.05);
  EXPECT_GT(epeFlat, 1.5);  // no evidence: stays at zero flow, |truth| = 1.79

  // Weighting the textured channel out leaves only the flat one: fails the same way.
  RefineFlowParams p;
  p.channelWeights = {1.0f, 0.0f};
  auto weighted = refineFlow(k.a, k.b, nullptr, p);
  ASSERT_TRUE(weighted);
  EXPECT_GT(meanEpe(weighted->flow, k.truth, 8), 1.5);
}

TEST(RefineFlow, InitialFlowAtTheTruthStaysThere) {
  const Case k = makeCase(Texture(3, 3), 96, 80, [](double x, double y) {
    return std::pair{2.0 + std::sin(x / 15.0), -1.0 + 0.5 * std::cos(y / 12.0)};
  });
  auto r = refineFlow(k.a, k.b, &k.truth);
  ASSERT_TRUE(r) << r.error().message();
  const double epe = meanEpe(r->flow, k.truth, 8);
  std::printf("initialised at the truth: mean EPE %.4f px\n", epe);
  EXPECT_LT(epe, 0.05);
}

TEST(RefineFlow, LargeTranslationNeedsThePyramidOrAnInitialFlow) {
  const Case k = makeCase(Texture(3, 9), 128, 96, [](double, double) { return std::pair{9.3, 4.2}; });
  RefineFlowParams single;
  single.levels = 1;
  auto flat = refineFlow(k.a, k.b, nullptr, single);
  ASSERT_TRUE(flat);
  EXPECT_GT(meanEpe(flat->flow, k.truth, 16), 2.0);
  auto pyramid = refineFlow(k.a, k.b, nullptr);
  ASSERT_TRUE(pyramid);
  EXPECT_LT(meanEpe(pyramid->flow, k.truth, 16), 0.1);
  // A rough pre-warp (as from landmarks) also lets a single level converge.
  const Image rough(128, 96, 2, 0.0f);
  Image init = rough;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) {
      init.at(x, y, 0) = 8.8f;
      init.at(x, y, 1) = 4.6f;
    }
  auto refined = refineFlow(k.a, k.b, &init, single);
  ASSERT_TRUE(refined);
  EXPECT_LT(meanEpe(refined->flow, k.truth, 16), 0.1);
}

TEST(RefineFlow, RejectsBadInput) {
  const Image a(20, 16, 3, 0.5f);
  EXPECT_EQ(refineFlow(Image(), a, nullptr).error().code(), ErrorCode::kInvalidInput);
  EXPECT_EQ(refineFlow(a, Image(), nullptr).error().code(), ErrorCode::kInvalidInput);
  EXPECT_EQ(refineFlow(a, Image(21, 16, 3), nullptr).error().code(), ErrorCode::kInvalidInput);
  EXPECT_EQ(refineFlow(a, Image(20, 16, 2), nullptr).error().code(), ErrorCode::kInvalidInput);
  const Image wrongFlow(20, 16, 3);
  EXPECT_EQ(refineFlow(a, a, &wrongFlow).error().code(), ErrorCode::kInvalidInput);
  Image nanFlow(20, 16, 2);
  nanFlow.at(3, 3, 0) = NAN;
  EXPECT_EQ(refineFlow(a, a, &nanFlow).error().code(), ErrorCode::kInvalidInput);
  RefineFlowParams p;
  p.channelWeights = {1.0f, 1.0f};
  auto r = refineFlow(a, a, nullptr, p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().field(), "channelWeights");
  p = {};
  p.smoothness = 0.0f;
  EXPECT_FALSE(refineFlow(a, a, nullptr, p));
  p = {};
  p.warpsPerLevel = 0;
  EXPECT_FALSE(refineFlow(a, a, nullptr, p));
}

TEST(RefineFlow, IdenticalImagesGiveZeroFlow) {
  const Case k = makeCase(Texture(1, 2), 64, 48, [](double, double) { return std::pair{0.0, 0.0}; });
  auto r = refineFlow(k.a, k.a, nullptr);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->flow.channelNames(), (std::vector<std::string>{"u", "v"}));
  EXPECT_LT(meanEpe(r->flow, k.truth, 0), 1e-4);
}

}  // namespace
}  // namespace ira::flow
