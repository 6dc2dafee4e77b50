#include "ira/flow/flow_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flow_test_images.h"
#include "ira/flow/flow_field.h"

namespace ira::flow {
namespace {

using testing::constantFlow;

constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(FlowMetrics, ZeroAgainstConstantThreeFour) {
  const FlowError e = flowError(makeFlowField(10, 6), constantFlow(10, 6, 3.0f, 4.0f));
  EXPECT_EQ(e.pixels, 60u);
  EXPECT_NEAR(e.meanEpe, 5.0, 1e-12);
  EXPECT_NEAR(e.rms, 5.0, 1e-12);
  EXPECT_NEAR(e.p99Epe, 5.0, 1e-12);
  // (0,0,1) vs (3,4,1): cos = 1 / sqrt(26).
  EXPECT_NEAR(e.meanAngularDeg, std::acos(1.0 / std::sqrt(26.0)) * kDeg, 1e-9);
}

TEST(FlowMetrics, IdenticalFlowsHaveNoError) {
  const image::Image f = testing::texturedImage(9, 9, 2, 0, 0);
  const FlowError e = flowError(f, f);
  EXPECT_EQ(e.meanEpe, 0.0);
  EXPECT_NEAR(e.meanAngularDeg, 0.0, 1e-4);  // acos near 1 is ill-conditioned in float input
  EXPECT_EQ(e.pixels, 81u);
}

TEST(FlowMetrics, AngularErrorOfKnownVectors) {
  // (1,0,1) vs (0,1,1): cos = 1/2 -> 60 degrees. (1,0,1) vs (-1,0,1): cos = 0 -> 90 degrees.
  EXPECT_NEAR(flowError(constantFlow(1, 1, 1, 0), constantFlow(1, 1, 0, 1)).meanAngularDeg, 60.0,
              1e-9);
  EXPECT_NEAR(flowError(constantFlow(1, 1, 1, 0), constantFlow(1, 1, -1, 0)).meanAngularDeg, 90.0,
              1e-9);
  EXPECT_NEAR(flowError(constantFlow(1, 1, 1, 0), constantFlow(1, 1, -1, 0)).meanEpe, 2.0, 1e-12);
}

TEST(FlowMetrics, SkipsUnknownTruthAndMaskedPixels) {
  image::Image truth = constantFlow(4, 1, 1, 0);
  truth.at(0, 0, 0) = kUnknownFlowValue;  // skipped
  image::Image estimate = makeFlowField(4, 1);
  estimate.at(3, 0, 0) = 11.0f;  // error 10 at x = 3
  FlowError e = flowError(estimate, truth);
  EXPECT_EQ(e.pixels, 3u);
  EXPECT_NEAR(e.meanEpe, 12.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.rms, std::sqrt(102.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.p99Epe, 10.0, 1e-12);
  image::Image mask(4, 1, 1, 1.0f);
  mask.at(3, 0) = 0.0f;
  e = flowError(estimate, truth, &mask);
  EXPECT_EQ(e.pixels, 2u);
  EXPECT_NEAR(e.meanEpe, 1.0, 1e-12);
  mask = image::Image(4, 1, 1, 0.0f);
  e = flowError(estimate, truth, &mask);
  EXPECT_EQ(e.pixels, 0u);
  EXPECT_EQ(e.meanEpe, 0.0);
}

TEST(FlowMetrics, P99IsTheNearestRank) {
  image::Image estimate = makeFlowField(200, 1);
  for (int x = 0; x < 200; ++x) estimate.at(x, 0, 0) = static_cast<float>(x + 1);  // EPE 1..200
  EXPECT_NEAR(flowError(estimate, makeFlowField(200, 1)).p99Epe, 198.0, 1e-12);
}

TEST(FlowMetrics, SizeMismatchIsAContractViolation) {
  EXPECT_THROW((void)flowError(makeFlowField(3, 3), makeFlowField(3, 4)), ContractViolation);
  EXPECT_THROW((void)flowError(image::Image(3, 3, 3), makeFlowField(3, 3)), ContractViolation);
}

}  // namespace
}  // namespace ira::flow
