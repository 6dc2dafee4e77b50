#include "ira/face/performance_pose.h"

#include <gtest/gtest.h>

#include "ira/core/check.h"

namespace ira::face {
namespace {

TEST(PerformancePose, HeadTransformTurnsAboutThePivot) {
  const Vec3f pivot(1, 2, 3);
  const Affine3f t = headTransform(0.3f, -0.2f, 0.1f, pivot);
  EXPECT_LT((t * pivot - pivot).norm(), 1e-6f) << "the pivot stays put";
  EXPECT_NEAR(t.linear().determinant(), 1.0f, 1e-5f);
  // Pure yaw turns +z towards +x (right-handed rotation about +y).
  const Affine3f yaw = headTransform(float(kPi) / 2, 0, 0, Vec3f::Zero());
  EXPECT_LT((yaw * Vec3f(0, 0, 1) - Vec3f(1, 0, 0)).norm(), 1e-6f);
  const Affine3f pitch = headTransform(0, float(kPi) / 2, 0, Vec3f::Zero());
  EXPECT_LT((pitch * Vec3f(0, 0, 1) - Vec3f(0, -1, 0)).norm(), 1e-6f);
}

TEST(PerformancePose, FrameWeightsAndAnglesReachThePose) {
  Performance perf;
  perf.weights = Eigen::MatrixXf::Zero(2, 1);
  perf.head = Eigen::MatrixXf::Zero(2, 3);
  perf.leftEye = Eigen::MatrixXf::Zero(2, 3);
  perf.rightEye = Eigen::MatrixXf::Zero(2, 3);
  perf.leftEye(1, 0) = 0.25f;
  perf.rightEye(1, 1) = -0.5f;
  MappedPerformance mapped;
  mapped.weights = Eigen::MatrixXf(2, 3);
  mapped.weights << 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f;
  RigPose pose;
  poseFromPerformance(perf, mapped, 1, Vec3f::Zero(), pose);
  ASSERT_EQ(pose.expressionWeights.size(), 3u);
  EXPECT_FLOAT_EQ(pose.expressionWeights[2], 0.6f);
  EXPECT_FLOAT_EQ(pose.leftEyeYaw, 0.25f);
  EXPECT_FLOAT_EQ(pose.rightEyePitch, -0.5f);
  EXPECT_THROW(poseFromPerformance(perf, mapped, 2, Vec3f::Zero(), pose), ContractViolation);
}

}  // namespace
}  // namespace ira::face
