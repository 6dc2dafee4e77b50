// Middlebury evaluation of every OpenCV backend (label: data). Prints a table of mean endpoint
// error, mean angular error and time per pair, records them as test properties, and saves the
// flows' colour codings to test-output/flow/.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "ira/flow/flow_field.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_color.h"
#include "ira/flow/flow_metrics.h"
#include "ira/flow/opencv_flow.h"
#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::flow {
namespace {

struct Bound {
  FlowMethod method;
  double maxEpe[2];  // RubberWhale, Hydrangea: generous ceilings, well above the measured values
  double maxAe[2];   // degrees
};

// Measured on the development machine (mean EPE px): dis-variational 0.114 / 0.175,
// deepflow 0.121 / 0.169; the bounds leave room for OpenCV version differences.
constexpr Bound kBounds[] = {
    {FlowMethod::kDisUltrafast, {1.0, 1.2}, {25.0, 15.0}},
    {FlowMethod::kDisFast, {0.8, 1.0}, {20.0, 12.0}},
    {FlowMethod::kDisMedium, {0.5, 0.6}, {15.0, 8.0}},
    {FlowMethod::kDisVariational, {0.3, 0.35}, {9.0, 4.0}},
    {FlowMethod::kDeepFlow, {0.3, 0.35}, {9.0, 4.0}},
    {FlowMethod::kTvl1, {0.5, 0.6}, {15.0, 8.0}},
};

TEST(OpenCvFlowMiddlebury, EveryBackendWithinBounds) {
  const char* sequences[] = {"RubberWhale", "Hydrangea"};
  std::cout << std::left << std::setw(14) << "sequence" << std::setw(17) << "method"
            << std::right << std::setw(9) << "EPE px" << std::setw(9) << "AE deg" << std::setw(9)
            << "p99 px" << std::setw(10) << "ms" << "\n";
  for (int s = 0; s < 2; ++s) {
    const std::string seq = sequences[s];
    const auto dir = "middlebury/" + seq + "/";
    const Expected<image::Image> a = image::loadImage(test::dataPath(dir + "frame10.png"));
    const Expected<image::Image> b = image::loadImage(test::dataPath(dir + "frame11.png"));
    const Expected<image::Image> truth = readFlo(test::dataPath(dir + "flow10.flo"));
    ASSERT_TRUE(a.ok()) << a.error().message();
    ASSERT_TRUE(b.ok()) << b.error().message();
    ASSERT_TRUE(truth.ok()) << truth.error().message();
    ASSERT_EQ(truth->width(), a->width());
    ASSERT_EQ(truth->height(), a->height());
    // Colour coding scaled to the truth's largest motion, shared by every method of a sequence.
    float maxFlow = 0.0f;
    {
      const FlowError zero = flowError(image::Image(a->width(), a->height(), 2), *truth);
      EXPECT_GT(zero.pixels, 0u);
    }
    for (std::size_t p = 0; p < truth->pixelCount(); ++p) {
      const float u = truth->data()[2 * p], v = truth->data()[2 * p + 1];
      if (!isUnknownFlow(u, v)) maxFlow = std::max(maxFlow, std::hypot(u, v));
    }
    (void)image::saveImage(test::outputDir("flow") / (seq + "_truth.png"),
                           flowToColor(*truth, {.maxFlow = maxFlow}));
    for (const Bound& bound : kBounds) {
      const auto start = std::chrono::steady_clock::now();
      const Expected<image::Image> flow = computeOpenCvFlow(*a, *b, {.method = bound.method});
      const double ms = std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - start)
                            .count();
      ASSERT_TRUE(flow.ok()) << flow.error().message();
      const FlowError e = flowError(*flow, *truth);
      const std::string name = flowMethodName(bound.method);
      std::cout << std::left << std::setw(14) << seq << std::setw(17) << name << std::right
                << std::fixed << std::setprecision(3) << std::setw(9) << e.meanEpe
                << std::setw(9) << e.meanAngularDeg << std::setw(9) << e.p99Epe
                << std::setprecision(0) << std::setw(10) << ms << "\n"
                << std::defaultfloat;
      const std::string key = seq + "." + name;
      RecordProperty(key + ".epe", std::to_string(e.meanEpe));
      RecordProperty(key + ".ae_deg", std::to_string(e.meanAngularDeg));
      RecordProperty(key + ".ms", std::to_string(ms));
      EXPECT_LT(e.meanEpe, bound.maxEpe[s]) << key;
      EXPECT_LT(e.meanAngularDeg, bound.maxAe[s]) << key;
      EXPECT_TRUE(image::saveImage(test::outputDir("flow") / (seq + "_" + name + ".png"),
                                   flowToColor(*flow, {.maxFlow = maxFlow}))
                      .ok());
    }
  }
}

}  // namespace
}  // namespace ira::flow
