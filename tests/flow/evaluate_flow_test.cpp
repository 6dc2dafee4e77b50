#include "ira/flow/evaluate_flow.h"

#include <gtest/gtest.h>

namespace ira::flow {
namespace {

TEST(EvaluateFlow, IdenticalImagesScoreAgainstAZeroTruth) {
  image::Image a(48, 40, 1);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 48; ++x) a.at(x, y) = 0.5f + 0.3f * float((x * 7 + y * 13) % 17) / 17.0f;
  }
  image::Image zero(48, 40, 2);
  Expected<FlowEvaluation> e = evaluateFlow(a, a, zero, FlowMethod::kDisMedium);
  ASSERT_TRUE(e) << e.error().message();
  EXPECT_LT(e->error.meanEpe, 0.05);
  EXPECT_EQ(e->error.pixels, 48u * 40u);
  EXPECT_GE(e->seconds, 0.0);
}

TEST(EvaluateFlow, TruthOfAnotherSizeIsAnError) {
  image::Image a(16, 16, 1, 0.5f), truth(8, 8, 2);
  EXPECT_FALSE(evaluateFlow(a, a, truth, FlowMethod::kDisMedium));
}

}  // namespace
}  // namespace ira::flow
