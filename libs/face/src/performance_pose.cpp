#include "ira/face/performance_pose.h"

#include "ira/core/check.h"

namespace ira::face {

Vec3f headPivot(const FaceModel& model) {
  Vec3f sum = Vec3f::Zero();
  if (!model.rigidVertices.empty()) {
    for (std::uint32_t v : model.rigidVertices) sum += model.neutral.positions[v];
    return sum / float(model.rigidVertices.size());
  }
  for (const Vec3f& p : model.neutral.positions) sum += p;
  return model.neutral.positions.empty() ? sum : Vec3f(sum / float(model.neutral.positions.size()));
}

Affine3f headTransform(float yaw, float pitch, float roll, const Vec3f& pivot) {
  const Mat3f r = (Eigen::AngleAxisf(yaw, Vec3f::UnitY()) * Eigen::AngleAxisf(pitch, Vec3f::UnitX()) *
                   Eigen::AngleAxisf(roll, Vec3f::UnitZ())).toRotationMatrix();
  Affine3f t = Affine3f::Identity();
  t.linear() = r;
  t.translation() = pivot - r * pivot;
  return t;
}

void poseFromPerformance(const Performance& performance, const MappedPerformance& mapped, int f,
                         const Vec3f& pivot, RigPose& pose) {
  IRA_CHECK(f >= 0 && f < performance.frameCount() && mapped.weights.rows() == performance.frameCount(),
            "frame out of range or mapping of another performance");
  pose.expressionWeights.resize(static_cast<std::size_t>(mapped.weights.cols()));
  for (Eigen::Index k = 0; k < mapped.weights.cols(); ++k) pose.expressionWeights[k] = mapped.weights(f, k);
  pose.leftEyeYaw = performance.leftEye(f, 0);
  pose.leftEyePitch = performance.leftEye(f, 1);
  pose.rightEyeYaw = performance.rightEye(f, 0);
  pose.rightEyePitch = performance.rightEye(f, 1);
  pose.head = headTransform(performance.head(f, 0), performance.head(f, 1), performance.head(f, 2), pivot);
}

}  // namespace ira::face
