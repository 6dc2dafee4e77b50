#include "ira/face/blendshape_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ira/core/check.h"

namespace ira::face {
namespace {

std::vector<Vec3f> spherePoints(const Vec3f& centre, float radius, int rings, int segments) {
  std::vector<Vec3f> pts;
  for (int i = 1; i < rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * kPi * j / segments;
      pts.push_back(centre + radius * Vec3f(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                            static_cast<float>(std::cos(theta)),
                                            static_cast<float>(std::sin(theta) * std::sin(phi))));
    }
  }
  return pts;
}

// 4 "skin" vertices, then a left eyeball of 7x8 - 8 = 48 vertices on a sphere around (3, 3, 9).
FaceModel tinyModel() {
  FaceModel m;
  m.neutral.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto eye = spherePoints(Vec3f(3, 3, 9), 1.2f, 7, 8);
  m.neutral.positions.insert(m.neutral.positions.end(), eye.begin(), eye.end());
  const auto nv = static_cast<std::uint32_t>(m.neutral.positions.size());
  m.parts.push_back({"Face", 0, 4, 0, 0});
  m.parts.push_back({std::string(kPartEyeballLeft), 4, nv, 0, 0});
  m.expressionNames = {"a", "b", "c"};
  m.expressions = {
      {{0, 2}, {Vec3f(1, 0, 0), Vec3f(0, 2, 0)}},
      {{2, 3}, {Vec3f(0, 0, 1), Vec3f(1, 1, 1)}},
      {{}, {}},
  };
  m.identityNames = {"identity000"};
  m.identities = {{{1}, {Vec3f(0, 0.5f, 0)}}};
  return m;
}

TEST(BlendshapeRig, EvaluateEqualsHandComputation) {
  const FaceModel m = tinyModel();
  const BlendshapeRig rig(m);
  EXPECT_EQ(rig.vertexCount(), m.neutral.positions.size());
  EXPECT_EQ(rig.shapeNames().size(), 3u);

  RigPose pose;
  std::vector<Vec3f> out;
  rig.evaluate(pose, out);
  ASSERT_EQ(out.size(), m.neutral.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) EXPECT_EQ(out[v], m.neutral.positions[v]);

  pose.expressionWeights = {0.5f, -2.0f, 1.0f};
  pose.identityWeights = {2.0f};
  rig.evaluate(pose, out);
  EXPECT_TRUE(out[0].isApprox(Vec3f(0.5f, 0, 0)));
  EXPECT_TRUE(out[1].isApprox(Vec3f(1, 1, 0)));             // identity 2 * 0.5 in y
  EXPECT_TRUE(out[2].isApprox(Vec3f(0, 1 + 1, -2)));        // 0.5*2 in y, -2*1 in z
  EXPECT_TRUE(out[3].isApprox(Vec3f(-2, -2, 1 - 2)));
  EXPECT_EQ(out[10], m.neutral.positions[10]);

  // Cached identity gives the same result as the per-call identity.
  BlendshapeRig cached(m);
  cached.setIdentityWeights({2.0f});
  std::vector<Vec3f> out2;
  RigPose pose2 = pose;
  pose2.identityWeights.clear();
  cached.evaluate(pose2, out2);
  for (std::size_t v = 0; v < out.size(); ++v) EXPECT_TRUE(out2[v].isApprox(out[v])) << v;
  // And a per-call identity that differs from the cache is applied relative to it.
  pose2.identityWeights = {0.0f};
  cached.evaluate(pose2, out2);
  EXPECT_TRUE(out2[1].isApprox(Vec3f(1, 0, 0)));

  // Head affine applied last.
  pose.head = Eigen::Translation3f(0, 0, 5) * Eigen::AngleAxisf(static_cast<float>(kPi / 2), Vec3f::UnitZ());
  std::vector<Vec3f> moved;
  rig.evaluate(pose, moved);
  for (std::size_t v = 0; v < out.size(); ++v) EXPECT_TRUE(moved[v].isApprox(pose.head * out[v], 1e-5f)) << v;
}

TEST(BlendshapeRig, ContractViolations) {
  const FaceModel m = tinyModel();
  const BlendshapeRig rig(m);
  RigPose pose;
  pose.expressionWeights = {1.0f};
  std::vector<Vec3f> out;
  EXPECT_THROW(rig.evaluate(pose, out), ContractViolation);
  pose.expressionWeights.clear();
  pose.identityWeights = {1.0f, 2.0f};
  EXPECT_THROW(rig.evaluate(pose, out), ContractViolation);
  FaceModel bad = m;
  bad.expressions[0].vertices = {2, 0};  // not ascending
  EXPECT_THROW(BlendshapeRig{bad}, ContractViolation);
  bad.expressions[0].vertices = {0, 1000};  // out of range
  EXPECT_THROW(BlendshapeRig{bad}, ContractViolation);
}

TEST(BlendshapeRig, SphereFitRecoversKnownCentre) {
  const Vec3f centre(-3.28f, 3.6f, 8.2f);
  auto pts = spherePoints(centre, 1.25f, 12, 16);
  const Sphere s = fitSphere(pts);
  EXPECT_LT((s.centre - centre).norm(), 1e-4f);
  EXPECT_NEAR(s.radius, 1.25f, 1e-4f);
  // Only a cap of the sphere (the visible part of an eyeball), with noise.
  std::vector<Vec3f> cap;
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 1e-3f);
  for (const Vec3f& p : pts)
    if (p.z() - centre.z() > 0.2f) cap.push_back(p + Vec3f(noise(rng), noise(rng), noise(rng)));
  ASSERT_GT(cap.size(), 20u);
  const Sphere c = fitSphere(cap);
  EXPECT_LT((c.centre - centre).norm(), 0.02f);
  EXPECT_THROW(fitSphere(std::vector<Vec3f>(3, centre)), ContractViolation);
}

TEST(BlendshapeRig, EyeRotationKeepsDistanceToCentreAndTurnsGaze) {
  const FaceModel m = tinyModel();
  const BlendshapeRig rig(m);
  EXPECT_LT((rig.leftEye().centre - Vec3f(3, 3, 9)).norm(), 1e-4f);
  RigPose pose;
  pose.leftEyeYaw = 0.3f;
  pose.leftEyePitch = -0.2f;
  pose.rightEyeYaw = 1.0f;  // the model has no right eyeball: ignored
  std::vector<Vec3f> out;
  rig.evaluate(pose, out);
  const Vec3f c = rig.leftEye().centre;
  bool moved = false;
  for (std::size_t v = 4; v < out.size(); ++v) {
    EXPECT_NEAR((out[v] - c).norm(), (m.neutral.positions[v] - c).norm(), 1e-5f) << v;
    moved = moved || (out[v] - m.neutral.positions[v]).norm() > 1e-3f;
  }
  EXPECT_TRUE(moved);
  for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(out[v], m.neutral.positions[v]);

  // Convention: positive yaw turns the front (+z) towards +x; positive pitch turns it down (-y).
  FaceModel front = m;
  front.neutral.positions[4] = Vec3f(3, 3, 9) + Vec3f(0, 0, 1.2f);  // perturb a point to the front
  // (re-use the fitted centre of the sphere; one point off does not move it much)
  const BlendshapeRig rig2(front);
  RigPose yaw;
  yaw.leftEyeYaw = 0.5f;
  rig2.evaluate(yaw, out);
  EXPECT_GT(out[4].x(), front.neutral.positions[4].x() + 0.3f);
  RigPose pitch;
  pitch.leftEyePitch = 0.5f;
  rig2.evaluate(pitch, out);
  EXPECT_LT(out[4].y(), front.neutral.positions[4].y() - 0.3f);
}

}  // namespace
}  // namespace ira::face
