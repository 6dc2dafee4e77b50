#include "ira/face/scan_distortion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ira/core/check.h"

namespace ira::face {
namespace {

TEST(ScanDistortion, IdentityIsExact) {
  const ScanDistortion id = ScanDistortion::identity();
  EXPECT_TRUE(id.isIdentity());
  EXPECT_EQ(id.lipschitzBound(), 0.0);
  for (float u : {0.0f, 0.123456789f, 0.5f, 0.999999f, 1.0f, -0.25f, 1.75f}) {
    for (float v : {0.0f, 0.3333333f, 1.0f, 2.5f}) {
      const Vec2f x(u, v);
      EXPECT_EQ(id.apply(x), x);
      EXPECT_EQ(id.invert(x), x);
      EXPECT_EQ(id.jacobianDeterminant(x), 1.0);
    }
  }
  // Zero amplitude gives the identity too.
  EXPECT_TRUE(ScanDistortion::random(7, 0.0f, 3).isIdentity());
}

TEST(ScanDistortion, InvertUndoesApplyOnAGrid) {
  for (std::uint32_t seed : {1u, 2u, 3u, 42u, 1234u}) {
    for (float amplitude : {0.01f, 0.02f, 0.03f}) {
      for (int maxFrequency : {1, 2, 3, 4}) {
        const ScanDistortion d = ScanDistortion::random(seed, amplitude, maxFrequency);
        ASSERT_FALSE(d.isIdentity());
        float worst = 0.0f, worstForward = 0.0f;
        for (int j = 0; j <= 64; ++j) {
          for (int i = 0; i <= 64; ++i) {
            const Vec2f x(i / 64.0f, j / 64.0f);
            worst = std::max(worst, (d.invert(d.apply(x)) - x).cwiseAbs().maxCoeff());
            worstForward = std::max(worstForward, (d.apply(d.invert(x)) - x).cwiseAbs().maxCoeff());
          }
        }
        EXPECT_LE(worst, 1e-6f) << "seed " << seed << " amplitude " << amplitude << " f " << maxFrequency;
        EXPECT_LE(worstForward, 1e-6f) << "seed " << seed << " amplitude " << amplitude << " f " << maxFrequency;
      }
    }
  }
}

TEST(ScanDistortion, JacobianDeterminantPositiveAndBounded) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const ScanDistortion d = ScanDistortion::random(seed, 0.03f, 4);
    const double lipschitz = d.lipschitzBound();
    EXPECT_LE(lipschitz, ScanDistortion::kMaxLipschitz);
    double minDet = 1e9;
    for (int j = 0; j <= 200; ++j) {
      for (int i = 0; i <= 200; ++i) minDet = std::min(minDet, d.jacobianDeterminant(Vec2f(i / 200.0f, j / 200.0f)));
    }
    EXPECT_GT(minDet, 0.0) << "seed " << seed;
    // Proven bound (header): det(I + J) >= (1 - |J|)^2 >= 0.25.
    EXPECT_GE(minDet, (1.0 - lipschitz) * (1.0 - lipschitz) - 1e-12) << "seed " << seed;
  }
}

TEST(ScanDistortion, AnalyticJacobianMatchesFiniteDifferences) {
  const ScanDistortion d = ScanDistortion::random(5, 0.02f, 3);
  const double h = 1e-6;
  for (const Vec2d& c : {Vec2d(0.3, 0.7), Vec2d(0.01, 0.5), Vec2d(0.9, 0.11), Vec2d(0.5, 0.5)}) {
    const Eigen::Matrix2d j = d.displacementJacobian(c);
    for (int k = 0; k < 2; ++k) {
      const Vec2d e = Vec2d::Unit(k) * h;
      const Vec2d fd = (d.displacement(c + e) - d.displacement(c - e)) / (2 * h);
      EXPECT_NEAR(j(0, k), fd[0], 1e-7);
      EXPECT_NEAR(j(1, k), fd[1], 1e-7);
    }
  }
}

TEST(ScanDistortion, DisplacementWithinAmplitudeAndSquareEdgesFixed) {
  const float amplitude = 0.025f;
  const ScanDistortion d = ScanDistortion::random(9, amplitude, 3);
  double largest = 0.0;
  for (int j = 0; j <= 100; ++j) {
    for (int i = 0; i <= 100; ++i) {
      largest = std::max(largest, d.displacement(Vec2d(i / 100.0, j / 100.0)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(largest, amplitude * (1 + 1e-6));
  EXPECT_GE(largest, amplitude * 0.2);  // it really distorts
  for (int i = 0; i <= 100; ++i) {
    const float t = i / 100.0f;
    EXPECT_NEAR(d.apply(Vec2f(0.0f, t)).x(), 0.0f, 1e-7f);
    EXPECT_NEAR(d.apply(Vec2f(1.0f, t)).x(), 1.0f, 1e-7f);
    EXPECT_NEAR(d.apply(Vec2f(t, 0.0f)).y(), 0.0f, 1e-7f);
    EXPECT_NEAR(d.apply(Vec2f(t, 1.0f)).y(), 1.0f, 1e-7f);
  }
}

TEST(ScanDistortion, DeterministicPerSeed) {
  const ScanDistortion a = ScanDistortion::random(11, 0.02f, 3), b = ScanDistortion::random(11, 0.02f, 3);
  const ScanDistortion c = ScanDistortion::random(12, 0.02f, 3);
  ASSERT_EQ(a.components.size(), 6u);
  EXPECT_EQ(a.toJson(), b.toJson());
  EXPECT_NE(a.toJson(), c.toJson());
  for (const DistortionComponent& k : a.components) {
    EXPECT_GE(k.along, 1);
    EXPECT_LE(k.along, 6);
    EXPECT_GE(k.across, 0);
    EXPECT_LE(k.across, 6);
  }
}

TEST(ScanDistortion, StrongRequestsAreCappedToStayBijective) {
  const ScanDistortion d = ScanDistortion::random(3, 0.2f, 4);
  EXPECT_NEAR(d.lipschitzBound(), ScanDistortion::kMaxLipschitz, 1e-9);
  float worst = 0.0f;
  for (int j = 0; j <= 50; ++j) {
    for (int i = 0; i <= 50; ++i) {
      const Vec2f x(i / 50.0f, j / 50.0f);
      worst = std::max(worst, (d.invert(d.apply(x)) - x).cwiseAbs().maxCoeff());
      EXPECT_GT(d.jacobianDeterminant(x), 0.0);
    }
  }
  EXPECT_LE(worst, 1e-6f);
}

TEST(ScanDistortion, ValidateRejectsNonBijectiveComponents) {
  ScanDistortion d;
  d.components.push_back({.axis = 0, .amplitude = 0.1, .along = 4, .across = 0, .phase = 0.0});
  EXPECT_THROW(d.validate(), ContractViolation);  // 0.1 * pi * 4 = 1.26 > 0.5
  d.components[0].amplitude = 0.01;
  EXPECT_NO_THROW(d.validate());
  d.components[0].along = 0;
  EXPECT_THROW(d.validate(), ContractViolation);
  EXPECT_THROW(ScanDistortion::random(1, -0.1f, 3), ContractViolation);
  EXPECT_THROW(ScanDistortion::random(1, 0.02f, 0), ContractViolation);
}

}  // namespace
}  // namespace ira::face
