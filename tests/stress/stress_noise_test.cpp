#include "ira/stress/stress_noise.h"

#include <gtest/gtest.h>

#include "ira/core/check.h"

namespace ira::stress {
namespace {

StressSequence sequence(std::vector<float> values, std::size_t vertices) {
  StressSequence s;
  s.measure = StressMeasure::kEdgeLengthRatio;
  s.vertexCount = vertices;
  s.value = std::move(values);
  return s;
}

TEST(StressNoise, IsTheRmsOfTheDifference) {
  // 2 frames x 2 vertices; differences 0, 0.3, -0.4, 0 -> sqrt(0.25 / 4) = 0.25.
  const StressSequence rig = sequence({0.0f, 0.3f, -0.4f, 0.1f}, 2);
  const StressSequence ref = sequence({0.0f, 0.0f, 0.0f, 0.1f}, 2);
  EXPECT_NEAR(stressNoiseRms(rig, ref), 0.25f, 1e-6f);
  EXPECT_FLOAT_EQ(stressNoiseRms(ref, ref), 0.0f);
}

TEST(StressNoise, RejectsMismatchedSequences) {
  const StressSequence a = sequence({0.0f, 0.1f}, 2);
  const StressSequence b = sequence({0.0f, 0.1f, 0.2f, 0.3f}, 2);
  EXPECT_THROW((void)stressNoiseRms(a, b), ContractViolation);
  StressSequence c = a;
  c.measure = StressMeasure::kAreaRatio;
  EXPECT_THROW((void)stressNoiseRms(a, c), ContractViolation);
}

}  // namespace
}  // namespace ira::stress
