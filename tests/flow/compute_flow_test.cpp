#include "ira/flow/compute_flow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ira/flow/flow_metrics.h"
#include "ira/image/warp.h"

namespace ira::flow {
namespace {

// A smooth 3-channel texture and its copy moved by a known translation: b(p) = a(p - t), so the
// flow from a to b is +t everywhere.
std::pair<image::Image, image::Image> shiftedPair(float tx, float ty) {
  const int w = 96, h = 80;
  auto pattern = [](float x, float y, int c) {
    return 0.5f + 0.2f * std::sin(0.31f * x + 0.7f * c) * std::cos(0.23f * y) + 0.15f * std::sin(0.11f * (x + y) + c);
  };
  image::Image a(w, h, 3), b(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = pattern(x + 0.5f, y + 0.5f, c);
        b.at(x, y, c) = pattern(x + 0.5f - tx, y + 0.5f - ty, c);
      }
    }
  }
  return {a, b};
}

double interiorEpe(const image::Image& flow, float tx, float ty) {
  image::Image truth(flow.width(), flow.height(), 2);
  image::Image mask(flow.width(), flow.height(), 1, 0.0f);
  for (int y = 0; y < flow.height(); ++y) {
    for (int x = 0; x < flow.width(); ++x) {
      truth.at(x, y, 0) = tx;
      truth.at(x, y, 1) = ty;
      const bool inside = x >= 8 && y >= 8 && x < flow.width() - 8 && y < flow.height() - 8;
      mask.at(x, y) = inside ? 1.0f : 0.0f;
    }
  }
  return flowError(flow, truth, &mask).meanEpe;
}

TEST(ComputeFlow, DispatchesToOpenCvAndToIra) {
  const auto [a, b] = shiftedPair(1.4f, -0.9f);
  for (FlowMethod method : {FlowMethod::kDisVariational, FlowMethod::kIra}) {
    ComputeFlowParams params;
    params.backend.method = method;
    Expected<image::Image> flow = computeFlow(a, b, params);
    ASSERT_TRUE(flow) << flowMethodName(method) << ": " << flow.error().message();
    EXPECT_LT(interiorEpe(*flow, 1.4f, -0.9f), 0.1) << flowMethodName(method);
  }
}

TEST(ComputeFlow, IraStartsFromTheGivenFlow) {
  const auto [a, b] = shiftedPair(2.0f, 1.0f);
  image::Image start(a.width(), a.height(), 2);
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      start.at(x, y, 0) = 2.0f;
      start.at(x, y, 1) = 1.0f;
    }
  }
  ComputeFlowParams params;
  params.backend.method = FlowMethod::kIra;
  params.initialFlow = &start;
  params.refine.levels = 1;
  Expected<image::Image> flow = computeFlow(a, b, params);
  ASSERT_TRUE(flow) << flow.error().message();
  EXPECT_LT(interiorEpe(*flow, 2.0f, 1.0f), 0.05);
}

TEST(ComputeFlow, MismatchedSizesAreAnError) {
  image::Image a(16, 16, 1), b(17, 16, 1);
  for (FlowMethod method : {FlowMethod::kDisMedium, FlowMethod::kIra}) {
    ComputeFlowParams params;
    params.backend.method = method;
    EXPECT_FALSE(computeFlow(a, b, params)) << flowMethodName(method);
  }
}

}  // namespace
}  // namespace ira::flow
