#include "ira/flow/flow_in_rect.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_images.h"
#include "ira/flow/flow_field.h"

namespace ira::flow {
namespace {

// Mean endpoint error against the constant (u, v) over the rectangle shrunk by `inset` pixels.
double epeInside(const image::Image& flow, const image::PixelRect& r, int inset, float u, float v) {
  double sum = 0;
  int n = 0;
  for (int y = r.y + inset; y < r.y + r.height - inset; ++y) {
    for (int x = r.x + inset; x < r.x + r.width - inset; ++x) {
      sum += std::hypot(flow.at(x, y, 0) - u, flow.at(x, y, 1) - v);
      ++n;
    }
  }
  return sum / n;
}

TEST(FlowInRect, FlowInsideTheRectangleAndUnknownOutside) {
  const image::Image a = testing::texturedImage(160, 120, 3, 0, 0);
  const image::Image b = testing::texturedImage(160, 120, 3, 1.5, -0.8);
  const image::PixelRect rect{40, 30, 72, 56};
  for (FlowMethod method : {FlowMethod::kDisVariational, FlowMethod::kIra}) {
    ComputeFlowParams params;
    params.backend.method = method;
    Expected<image::Image> flow = computeFlowInRect(a, b, params, rect);
    ASSERT_TRUE(flow) << flow.error().message();
    ASSERT_EQ(flow->width(), 160);
    ASSERT_EQ(flow->height(), 120);
    EXPECT_TRUE(isFlowField(*flow));
    EXPECT_LT(epeInside(*flow, rect, 6, 1.5f, -0.8f), 0.1) << flowMethodName(method);
    int unknownOutside = 0, outside = 0;
    for (int y = 0; y < 120; ++y) {
      for (int x = 0; x < 160; ++x) {
        if (rect.contains(x, y)) {
          EXPECT_FALSE(isUnknownFlow(flow->at(x, y, 0), flow->at(x, y, 1)));
        } else {
          ++outside;
          unknownOutside += isUnknownFlow(flow->at(x, y, 0), flow->at(x, y, 1)) ? 1 : 0;
        }
      }
    }
    EXPECT_EQ(unknownOutside, outside) << flowMethodName(method);
  }
}

TEST(FlowInRect, IsTheFlowOfTheCroppedImages) {
  const image::Image a = testing::texturedImage(128, 96, 1, 0, 0);
  const image::Image b = testing::texturedImage(128, 96, 1, -2.0, 1.0);
  const image::PixelRect rect{16, 8, 80, 64};
  const ComputeFlowParams params;
  Expected<image::Image> inRect = computeFlowInRect(a, b, params, rect);
  Expected<image::Image> ofCrops = computeFlow(image::crop(a, rect), image::crop(b, rect), params);
  ASSERT_TRUE(inRect && ofCrops);
  for (int y = 0; y < rect.height; ++y) {
    for (int x = 0; x < rect.width; ++x) {
      ASSERT_EQ(inRect->at(rect.x + x, rect.y + y, 0), ofCrops->at(x, y, 0));
      ASSERT_EQ(inRect->at(rect.x + x, rect.y + y, 1), ofCrops->at(x, y, 1));
    }
  }
}

TEST(FlowInRect, InitialFlowIsCroppedWithTheImages) {
  // Ira's refinement started from the exact flow stays there; a start flow taken from the wrong
  // place (the full field's top-left corner) would be a different constant here, so the check
  // also shows which part is used.
  const image::Image a = testing::texturedImage(120, 100, 2, 0, 0);
  const image::Image b = testing::texturedImage(120, 100, 2, 6.0, 4.0);
  image::Image start = testing::constantFlow(120, 100, 0.0f, 0.0f);
  for (int y = 20; y < 84; ++y) {
    for (int x = 30; x < 94; ++x) {
      start.at(x, y, 0) = 6.0f;
      start.at(x, y, 1) = 4.0f;
    }
  }
  ComputeFlowParams params;
  params.backend.method = FlowMethod::kIra;
  params.refine.levels = 1;  // no pyramid: the start flow must carry the 6 px
  params.initialFlow = &start;
  const image::PixelRect rect{30, 20, 64, 64};
  Expected<image::Image> flow = computeFlowInRect(a, b, params, rect);
  ASSERT_TRUE(flow) << flow.error().message();
  EXPECT_LT(epeInside(*flow, rect, 8, 6.0f, 4.0f), 0.1);
}

TEST(FlowInRect, EmptyRectangleGivesAnUnknownFieldAndABadOneAnError) {
  const image::Image a = testing::texturedImage(40, 30, 1, 0, 0);
  Expected<image::Image> none = computeFlowInRect(a, a, {}, image::PixelRect{});
  ASSERT_TRUE(none);
  EXPECT_TRUE(isFlowField(*none));
  EXPECT_TRUE(isUnknownFlow(none->at(0, 0, 0), none->at(0, 0, 1)));
  EXPECT_TRUE(isUnknownFlow(none->at(39, 29, 0), none->at(39, 29, 1)));
  Expected<image::Image> bad = computeFlowInRect(a, a, {}, image::PixelRect{30, 0, 20, 10});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("not inside the 40x30 images"), std::string::npos) << bad.error().message();
  Expected<image::Image> sizes = computeFlowInRect(a, testing::texturedImage(40, 31, 1, 0, 0), {}, image::PixelRect{0, 0, 4, 4});
  ASSERT_FALSE(sizes);
  EXPECT_NE(sizes.error().message().find("differ in size"), std::string::npos);
}

}  // namespace
}  // namespace ira::flow
