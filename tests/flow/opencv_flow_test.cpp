#include "ira/flow/opencv_flow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_images.h"
#include "ira/flow/flow_color.h"
#include "ira/flow/flow_field.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::flow {
namespace {

using testing::texturedImage;

// Mean endpoint error against the constant (u, v) over pixels at least `border` from the edge.
double interiorEpe(const image::Image& flow, float u, float v, int border) {
  double sum = 0.0;
  int n = 0;
  for (int y = border; y < flow.height() - border; ++y) {
    for (int x = border; x < flow.width() - border; ++x) {
      sum += std::hypot(flow.at(x, y, 0) - u, flow.at(x, y, 1) - v);
      ++n;
    }
  }
  return sum / n;
}

class OpenCvFlowTranslation : public ::testing::TestWithParam<FlowMethod> {};

TEST_P(OpenCvFlowTranslation, RecoversSubPixelShift) {
  const float u = 2.3f, v = -1.7f;
  const image::Image a = texturedImage(160, 120, 3, 0, 0);
  const image::Image b = texturedImage(160, 120, 3, u, v);
  const Expected<image::Image> flow = computeOpenCvFlow(a, b, {.method = GetParam()});
  ASSERT_TRUE(flow.ok()) << flow.error().message();
  ASSERT_EQ(flow->width(), 160);
  ASSERT_EQ(flow->height(), 120);
  ASSERT_EQ(flow->channels(), 2);
  const double epe = interiorEpe(*flow, u, v, 10);
  std::cout << flowMethodName(GetParam()) << ": interior mean EPE " << epe << " px\n";
  EXPECT_LT(epe, 0.1);
  // The sign convention: a(p) = b(p + f(p)), so the mean flow has the sign of the shift.
  EXPECT_GT(flow->at(80, 60, 0), 2.0f);
  EXPECT_LT(flow->at(80, 60, 1), -1.4f);
  (void)image::saveImage(test::outputDir("flow") /
                             (std::string("translation_") + flowMethodName(GetParam()) + ".png"),
                         flowToColor(*flow, {.maxFlow = 4.0f}));
}

INSTANTIATE_TEST_SUITE_P(Methods, OpenCvFlowTranslation,
                         ::testing::Values(FlowMethod::kDisVariational, FlowMethod::kDeepFlow),
                         [](const auto& param) {
                           std::string name = flowMethodName(param.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(OpenCvFlow, EveryOpenCvMethodRunsOnOneChannel) {
  const image::Image a = texturedImage(64, 48, 1, 0, 0);
  const image::Image b = texturedImage(64, 48, 1, 1.0, 0.5);
  for (FlowMethod m : {FlowMethod::kDisUltrafast, FlowMethod::kDisFast, FlowMethod::kDisMedium,
                       FlowMethod::kTvl1}) {
    const Expected<image::Image> flow = computeOpenCvFlow(a, b, {.method = m});
    ASSERT_TRUE(flow.ok()) << flowMethodName(m) << ": " << flow.error().message();
    EXPECT_LT(interiorEpe(*flow, 1.0f, 0.5f, 8), 0.5) << flowMethodName(m);
  }
}

TEST(OpenCvFlow, SizeMismatchAndIraAreErrors) {
  const image::Image a = texturedImage(32, 24, 3, 0, 0);
  const Expected<image::Image> r = computeOpenCvFlow(a, texturedImage(32, 25, 3, 0, 0));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(r.error().message().find("32x24x3"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("32x25x3"), std::string::npos) << r.error().message();
  EXPECT_FALSE(computeOpenCvFlow(a, image::Image()).ok());
  const Expected<image::Image> ira = computeOpenCvFlow(a, a, {.method = FlowMethod::kIra});
  ASSERT_FALSE(ira.ok());
  EXPECT_EQ(ira.error().code(), ErrorCode::kUnsupported);
}

TEST(OpenCvFlow, GreyConversion) {
  image::Image rgb(2, 1, 3, 0.0f);
  rgb.at(1, 0, 0) = rgb.at(1, 0, 1) = rgb.at(1, 0, 2) = 1.0f;
  image::Image g = toGrey8(rgb);
  EXPECT_EQ(g.channels(), 1);
  EXPECT_EQ(g.at(0, 0), 0.0f);
  EXPECT_EQ(g.at(1, 0), 255.0f);
  image::Image mid(1, 1, 1, 0.2140411f);  // sRGB-encodes to 0.5 -> 127.5, rounded to 127 or 128
  EXPECT_NEAR(toGrey8(mid).at(0, 0), 127.5f, 0.5f);
  image::Image green(1, 1, 4, 0.0f);  // RGBA: alpha ignored
  green.at(0, 0, 1) = 1.0f;
  green.at(0, 0, 3) = 1.0f;
  EXPECT_EQ(toGrey8(green).at(0, 0), std::round(0.7152f * 255.0f));
  image::Image hdr(1, 1, 1, 4.0f);  // stretched by lo/hi
  EXPECT_EQ(toGrey8(hdr, 0.0f, 8.0f).at(0, 0), toGrey8(image::Image(1, 1, 1, 0.5f)).at(0, 0));
}

}  // namespace
}  // namespace ira::flow
