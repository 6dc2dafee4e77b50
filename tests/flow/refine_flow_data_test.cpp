// refineFlow on Middlebury (Baker et al. 2011) pairs with public ground truth: RubberWhale and
// Hydrangea, frame10 -> frame11, colour images at their raw PNG values scaled to [0, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <string>

#include "ira/flow/flo_io.h"
#include "ira/flow/refine_flow.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::flow {
namespace {

struct Scores {
  double epe = 0, angularDeg = 0;
  std::size_t pixels = 0;
};

// Mean endpoint and angular error (Barron et al.: angle between (u, v, 1) vectors, degrees);
// ground-truth components above 1e9 mark unknown flow and are skipped.
Scores score(const image::Image& f, const image::Image& t) {
  Scores s;
  for (int y = 0; y < t.height(); ++y) {
    for (int x = 0; x < t.width(); ++x) {
      const double tu = t.at(x, y, 0), tv = t.at(x, y, 1);
      if (!(std::fabs(tu) < 1e9 && std::fabs(tv) < 1e9)) continue;
      const double u = f.at(x, y, 0), v = f.at(x, y, 1);
      s.epe += std::hypot(u - tu, v - tv);
      const double c = (u * tu + v * tv + 1.0) / std::sqrt((u * u + v * v + 1.0) * (tu * tu + tv * tv + 1.0));
      s.angularDeg += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
      ++s.pixels;
    }
  }
  s.epe /= static_cast<double>(s.pixels);
  s.angularDeg /= static_cast<double>(s.pixels);
  return s;
}

Scores runPair(const std::string& name) {
  const auto dir = "middlebury/" + name + "/";
  auto a = image::loadImage(ira::test::dataPath(dir + "frame10.png"), {image::ColorSpace::kLinear});
  auto b = image::loadImage(ira::test::dataPath(dir + "frame11.png"), {image::ColorSpace::kLinear});
  auto truth = readFlo(ira::test::dataPath(dir + "flow10.flo"));
  EXPECT_TRUE(a) << (a ? "" : a.error().message());
  EXPECT_TRUE(b) << (b ? "" : b.error().message());
  EXPECT_TRUE(truth) << (truth ? "" : truth.error().message());
  if (!a || !b || !truth) return {1e9, 1e9, 0};
  auto r = refineFlow(*a, *b, nullptr);
  EXPECT_TRUE(r) << (r ? "" : r.error().message());
  if (!r) return {1e9, 1e9, 0};
  EXPECT_EQ(r->flow.width(), truth->width());
  EXPECT_EQ(r->flow.height(), truth->height());
  const Scores s = score(r->flow, *truth);
  std::printf("Middlebury %s (%dx%dx%d): mean EPE %.3f px, mean AE %.2f deg over %zu px, %d levels, %.2f s\n",
              name.c_str(), a->width(), a->height(), a->channels(), s.epe, s.angularDeg, s.pixels, r->levels,
              r->seconds);
  return s;
}

TEST(RefineFlowData, MiddleburyRubberWhale) {
  const Scores s = runPair("RubberWhale");
  EXPECT_GT(s.pixels, 100000u);
  EXPECT_LT(s.epe, 0.15);  // measured 0.090 (brief: < 0.35; OpenCV DIS+VR 0.114)
}

TEST(RefineFlowData, MiddleburyHydrangea) {
  const Scores s = runPair("Hydrangea");
  EXPECT_GT(s.pixels, 100000u);
  EXPECT_LT(s.epe, 0.25);  // measured 0.174 (OpenCV DIS+VR 0.175)
}

}  // namespace
}  // namespace ira::flow
