// The rig on the real ICT-FaceKit: every expression OBJ is reproduced at weight 1.
#include "ira/face/blendshape_rig.h"

#include <gtest/gtest.h>

#include "ira/face/ict_facekit.h"
#include "ira/mesh/obj_io.h"
#include "ict_kit.h"
#include "test_data.h"

namespace ira::face {
namespace {

float maxAbsDifference(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b) {
  float m = 0.0f;
  for (std::size_t v = 0; v < a.size(); ++v) m = std::max(m, (a[v] - b[v]).cwiseAbs().maxCoeff());
  return m;
}

TEST(BlendshapeRigData, EveryExpressionObjReproducedAtWeightOne) {
  const FaceModel& m = ictKit();
  const BlendshapeRig rig(m);
  ASSERT_EQ(rig.vertexCount(), 26719u);
  std::vector<Vec3f> out;
  for (std::size_t j = 0; j < m.expressions.size(); ++j) {
    RigPose pose;
    pose.expressionWeights.assign(m.expressions.size(), 0.0f);
    pose.expressionWeights[j] = 1.0f;
    rig.evaluate(pose, out);
    const auto obj = mesh::readObj(test::dataPath("ict-facekit/FaceXModel/" + m.expressionNames[j] + ".obj"));
    ASSERT_TRUE(obj.ok()) << obj.error().message();
    EXPECT_LE(maxAbsDifference(out, obj->positions), 1e-4f) << m.expressionNames[j];
  }
  for (std::size_t k = 0; k < m.identities.size(); ++k) {
    RigPose pose;
    pose.identityWeights.assign(m.identities.size(), 0.0f);
    pose.identityWeights[k] = 1.0f;
    rig.evaluate(pose, out);
    const auto obj = mesh::readObj(test::dataPath("ict-facekit/FaceXModel/" + m.identityNames[k] + ".obj"));
    ASSERT_TRUE(obj.ok()) << obj.error().message();
    EXPECT_LE(maxAbsDifference(out, obj->positions), 1e-4f) << m.identityNames[k];
  }
}

TEST(BlendshapeRigData, EyeCentresAndGaze) {
  const FaceModel& m = ictKit();
  BlendshapeRig rig(m);
  // Mirror-symmetric eyes about 3.3 cm either side of the midline, radius about 1.2 cm.
  EXPECT_GT(rig.leftEye().centre.x(), 2.5f);
  EXPECT_NEAR(rig.leftEye().centre.x(), -rig.rightEye().centre.x(), 1e-3f);
  EXPECT_NEAR(rig.leftEye().radius, rig.rightEye().radius, 1e-3f);
  EXPECT_GT(rig.leftEye().radius, 0.9f);
  EXPECT_LT(rig.leftEye().radius, 1.6f);

  RigPose pose;
  pose.leftEyeYaw = 0.35f;
  pose.rightEyeYaw = 0.35f;
  pose.leftEyePitch = -0.2f;
  std::vector<Vec3f> out;
  rig.evaluate(pose, out);
  const GeometryPart* iris = m.part("Iris left");
  const GeometryPart* eyeball = m.part("Eyeball left");
  Vec3f before = Vec3f::Zero(), after = Vec3f::Zero();
  for (std::uint32_t v = iris->vertexBegin; v < iris->vertexEnd; ++v) {
    before += m.neutral.positions[v];
    after += out[v];
  }
  EXPECT_GT(after.x(), before.x());  // looks to the subject's left (+x)
  EXPECT_GT(after.y(), before.y());  // negative pitch looks up
  for (std::uint32_t v = eyeball->vertexBegin; v < eyeball->vertexEnd; ++v)
    EXPECT_NEAR((out[v] - rig.leftEye().centre).norm(),
                (m.neutral.positions[v] - rig.leftEye().centre).norm(), 1e-4f);
  // Nothing outside the eyeballs moves.
  for (std::uint32_t v = 0; v < eyeball->vertexBegin; ++v) ASSERT_EQ(out[v], m.neutral.positions[v]) << v;

  // Cached identity equals per-call identity.
  std::vector<float> id(m.identities.size(), 0.0f);
  id[0] = 0.7f;
  id[3] = -1.2f;
  pose.identityWeights = id;
  std::vector<Vec3f> perCall, cached;
  rig.evaluate(pose, perCall);
  rig.setIdentityWeights(id);
  rig.evaluate(pose, cached);
  EXPECT_LE(maxAbsDifference(perCall, cached), 1e-5f);
}

}  // namespace
}  // namespace ira::face
