#include "ira/flow/flow_color.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flow_test_images.h"
#include "ira/flow/flow_field.h"
#include "ira/image/color.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::flow {
namespace {

using testing::constantFlow;

// The sRGB-encoded colour of a single flow vector, maxFlow 1.
std::array<float, 3> encodedColor(float u, float v, float maxFlow = 1.0f) {
  const image::Image c = flowToColor(constantFlow(1, 1, u, v), {.maxFlow = maxFlow});
  return {image::linearToSrgb(c.at(0, 0, 0)), image::linearToSrgb(c.at(0, 0, 1)),
          image::linearToSrgb(c.at(0, 0, 2))};
}

void expectColor(std::array<float, 3> got, std::array<float, 3> want) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-4) << "channel " << c;
}

TEST(FlowColor, ZeroIsWhiteUnknownIsBlack) {
  expectColor(encodedColor(0, 0), {1, 1, 1});
  expectColor(encodedColor(kUnknownFlowValue, 0), {0, 0, 0});
}

TEST(FlowColor, WheelDirectionsAtFullSaturation) {
  expectColor(encodedColor(1, 0), {1, 0, 0});  // right: red (wheel start)
  // left: a = 0 -> wheel position 27 = cyan->blue segment (starts at 25), 2/11 of the way
  expectColor(encodedColor(-1, 0), {0, 1.0f - 2.0f / 11.0f, 1});
  // down (y down): a = -1/2 -> position 13.5 on red->yellow: (1, 13.5/15, 0)
  expectColor(encodedColor(0, 1), {1, 13.5f / 15.0f, 0});
}

TEST(FlowColor, MagnitudeDesaturatesTowardsWhiteAndDarkensBeyondMax) {
  // Half the maximum: halfway between white and the hue.
  expectColor(encodedColor(0.5f, 0), {1, 0.5f, 0.5f});
  // Beyond the maximum: the hue at 75%.
  expectColor(encodedColor(3, 0), {0.75f, 0, 0});
  // Saturation grows monotonically with magnitude along one direction.
  float previous = 2.0f;
  for (float m = 0.0f; m <= 1.0f; m += 0.125f) {
    const auto c = encodedColor(-0.6f * m, 0.8f * m);
    const float lowest = std::min({c[0], c[1], c[2]});
    EXPECT_LT(lowest, previous);
    previous = lowest;
  }
}

TEST(FlowColor, AutomaticMaxSaturatesTheLargestVector) {
  image::Image flow = makeFlowField(3, 1);
  flow.at(0, 0, 0) = 4.0f;  // largest: full red
  flow.at(1, 0, 0) = 2.0f;  // half
  flow.at(2, 0, 0) = kUnknownFlowValue;  // ignored by the maximum, black
  const image::Image c = flowToColor(flow);
  EXPECT_NEAR(image::linearToSrgb(c.at(0, 0, 1)), 0.0f, 1e-5);
  EXPECT_NEAR(image::linearToSrgb(c.at(1, 0, 1)), 0.5f, 1e-5);
  EXPECT_EQ(c.at(2, 0, 0), 0.0f);
  EXPECT_EQ(c.channels(), 3);
}

TEST(FlowColor, SavesAPreviewOfTheWheel) {
  const int n = 121;
  image::Image flow = makeFlowField(n, n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      flow.at(x, y, 0) = static_cast<float>(x - n / 2);
      flow.at(x, y, 1) = static_cast<float>(y - n / 2);
    }
  }
  const image::Image c = flowToColor(flow, {.maxFlow = n / 2.0f});
  for (float v : c.values()) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_TRUE(image::saveImage(test::outputDir("flow") / "color_wheel.png", c).ok());
}

}  // namespace
}  // namespace ira::flow
