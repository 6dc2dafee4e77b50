#pragma once
// Evaluating a FaceModel as a linear blendshape rig with eyes and a rigid head transform.
//
//   p = H * E_part( neutral + sum_k a_k I_k + sum_j w_j D_j )
//
// I_k identity deltas with weights a_k, D_j expression deltas with weights w_j (sparse), E_part
// the gaze rotation of each eyeball part about its fitted centre (applied only to the vertices of
// "Eyeball left" / "Eyeball right", i.e. sclera and iris; lacrimal fluid, eye blend and occlusion
// meshes follow the lids through the expressions and do not rotate), H the head affine.
//
// Precompute/solve split (libigl arap.h): the constructor or setIdentityWeights() folds the
// identity into a cached base mesh and refits the eyeball centres; evaluate() then costs only the
// active expression deltas, the eyes and the head transform (~0.4-0.5 ms on 2 cores for 13-17
// active ICT shapes).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "ira/core/math.h"
#include "ira/face/face_model.h"

namespace ira::face {

// One frame of animation.
struct RigPose {
  // Expression weights, one per FaceModel::expressions in order (usually in [0,1], not clamped),
  // or empty = all zero.
  std::vector<float> expressionWeights;
  // Identity weights, one per FaceModel::identities, or empty = the rig's cached identity
  // (setIdentityWeights). When non-empty and different from the cached weights, evaluate() applies
  // them for this call only (slower: all identity deltas are added).
  std::vector<float> identityWeights;
  // Gaze, radians, per eye, in the head's frame (+y up, face looks along +z, subject's left +x):
  // the eye is rotated by R = Ry(yaw) * Rx(pitch) about its centre (right-hand rule).
  //   yaw   about +y: positive yaw turns the gaze towards +x, the subject's LEFT.
  //   pitch about +x: positive pitch turns the gaze towards -y, i.e. DOWN.
  // ARKit/Live Link Face eye yaw/pitch may need a sign flip for this convention; the mapping
  // table of the performance reader owns that.
  float leftEyeYaw = 0.0f;
  float leftEyePitch = 0.0f;
  float rightEyeYaw = 0.0f;
  float rightEyePitch = 0.0f;
  // Rigid (or any affine) head transform applied last to every vertex, cm.
  Affine3f head = Affine3f::Identity();
};

// A sphere, cm.
struct Sphere {
  Vec3f centre = Vec3f::Zero();
  float radius = 0.0f;
};

// Least-squares sphere through points (algebraic fit: |p|^2 = 2 c.p + (r^2 - |c|^2), solved in
// double). Exact for points on a sphere. Contract: at least 4 points not all on one plane.
Sphere fitSphere(std::span<const Vec3f> points);

class BlendshapeRig {
 public:
  // Contract (checked): every delta's vertices ascending and < #V, offsets of the same size.
  // Keeps a reference to `model`, which must outlive the rig. Fits the eyeball centres on the
  // sclera ("Sclera left/right", else the whole "Eyeball left/right" part) of the neutral; a model
  // without eyeball parts gets no eye rotation.
  explicit BlendshapeRig(const FaceModel& model);

  std::size_t vertexCount() const { return base_.size(); }
  std::size_t expressionCount() const { return model_->expressions.size(); }
  std::size_t identityCount() const { return model_->identities.size(); }
  // The expression names, in the order of RigPose::expressionWeights.
  const std::vector<std::string>& shapeNames() const { return model_->expressionNames; }

  // Sets the cached identity (size identityCount(), or empty = neutral): rebuilds the base mesh and
  // refits the eye centres. O(sum of identity delta sizes).
  void setIdentityWeights(const std::vector<float>& weights);
  const std::vector<float>& identityWeights() const { return identityWeights_; }

  // Neutral + identity (#V), cm.
  const std::vector<Vec3f>& basePositions() const { return base_; }
  // Eyeball centres on the base mesh (before head transform), cm.
  const Sphere& leftEye() const { return leftEye_; }
  const Sphere& rightEye() const { return rightEye_; }

  // Writes the posed positions (#V, cm) to `out` (resized). Contract: expressionWeights empty or of
  // size expressionCount(); identityWeights empty or of size identityCount(). Thread-safe (const).
  void evaluate(const RigPose& pose, std::vector<Vec3f>& out) const;

 private:
  void fitEyes(const std::vector<Vec3f>& positions, Sphere& left, Sphere& right) const;

  const FaceModel* model_;
  std::vector<float> identityWeights_;
  std::vector<Vec3f> base_;
  const GeometryPart* leftEyePart_ = nullptr;
  const GeometryPart* rightEyePart_ = nullptr;
  Sphere leftEye_;
  Sphere rightEye_;
};

}  // namespace ira::face
