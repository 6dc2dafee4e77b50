#include "ira/face/blendshape_rig.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"
#include "ira/core/parallel.h"

namespace ira::face {
namespace {

// Vertex chunk size of evaluate(); each chunk finds its slice of every active delta by binary
// search, so chunks never write the same vertex.
constexpr std::size_t kChunk = 2048;

// base += weight * delta for all delta vertices in [begin, end).
void addDelta(const SparseDelta& delta, float weight, std::uint32_t begin, std::uint32_t end,
              Vec3f* out) {
  const auto first = std::lower_bound(delta.vertices.begin(), delta.vertices.end(), begin);
  const std::size_t k0 = static_cast<std::size_t>(first - delta.vertices.begin());
  const std::uint32_t* vertices = delta.vertices.data();
  const Vec3f* offsets = delta.offsets.data();
  for (std::size_t k = k0; k < delta.vertices.size() && vertices[k] < end; ++k)
    out[vertices[k]] += weight * offsets[k];
}

Mat3f gazeRotation(float yaw, float pitch) {
  return (Eigen::AngleAxisf(yaw, Vec3f::UnitY()) * Eigen::AngleAxisf(pitch, Vec3f::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Sphere fitSphere(std::span<const Vec3f> points) {
  IRA_CHECK(points.size() >= 4, "fitSphere: needs at least 4 points");
  // Centre the points first for conditioning.
  Vec3d mean = Vec3d::Zero();
  for (const Vec3f& p : points) mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Vector4d atb = Eigen::Vector4d::Zero();
  for (const Vec3f& pf : points) {
    const Vec3d p = pf.cast<double>() - mean;
    const Eigen::Vector4d row(2.0 * p.x(), 2.0 * p.y(), 2.0 * p.z(), 1.0);
    ata += row * row.transpose();
    atb += row * p.squaredNorm();
  }
  const Eigen::Vector4d x = ata.ldlt().solve(atb);
  IRA_CHECK(x.allFinite(), "fitSphere: points are degenerate (coplanar or repeated)");
  const Vec3d c = x.head<3>();
  Sphere s;
  s.centre = (c + mean).cast<float>();
  s.radius = static_cast<float>(std::sqrt(std::max(0.0, x[3] + c.squaredNorm())));
  return s;
}

BlendshapeRig::BlendshapeRig(const FaceModel& model) : model_(&model) {
  IRA_CHECK(model.expressions.size() == model.expressionNames.size(),
            "BlendshapeRig: expressions and expressionNames differ in size");
  const std::size_t nv = model.vertexCount();
  auto checkDelta = [nv](const SparseDelta& d) {
    IRA_CHECK(d.vertices.size() == d.offsets.size(), "BlendshapeRig: delta vertices and offsets differ in size");
    for (std::size_t k = 0; k < d.vertices.size(); ++k)
      IRA_CHECK(d.vertices[k] < nv && (k == 0 || d.vertices[k - 1] < d.vertices[k]),
                "BlendshapeRig: delta vertices must be ascending and below the vertex count");
  };
  for (const SparseDelta& d : model.expressions) checkDelta(d);
  for (const SparseDelta& d : model.identities) checkDelta(d);
  leftEyePart_ = model.part(kPartEyeballLeft);
  rightEyePart_ = model.part(kPartEyeballRight);
  for (const GeometryPart* p : {leftEyePart_, rightEyePart_})
    IRA_CHECK(p == nullptr || (p->vertexBegin < p->vertexEnd && p->vertexEnd <= model.vertexCount()),
              "BlendshapeRig: eyeball part out of the vertex range");
  setIdentityWeights({});
}

void BlendshapeRig::fitEyes(const std::vector<Vec3f>& positions, Sphere& left, Sphere& right) const {
  auto fit = [&](const GeometryPart* eyeball, std::string_view scleraName) {
    if (eyeball == nullptr) return Sphere{};
    const GeometryPart* sclera = model_->part(scleraName);
    const GeometryPart* p = sclera != nullptr && sclera->vertexEnd <= positions.size() && sclera->vertexCount() >= 4
                                ? sclera
                                : eyeball;
    return fitSphere(std::span<const Vec3f>(positions.data() + p->vertexBegin, p->vertexCount()));
  };
  left = fit(leftEyePart_, kPartScleraLeft);
  right = fit(rightEyePart_, kPartScleraRight);
}

void BlendshapeRig::setIdentityWeights(const std::vector<float>& weights) {
  IRA_CHECK(weights.empty() || weights.size() == model_->identities.size(),
            "setIdentityWeights: size must be 0 or the identity count");
  identityWeights_ = weights;
  base_ = model_->neutral.positions;
  for (std::size_t k = 0; k < weights.size(); ++k)
    if (weights[k] != 0.0f)
      addDelta(model_->identities[k], weights[k], 0, static_cast<std::uint32_t>(base_.size()), base_.data());
  fitEyes(base_, leftEye_, rightEye_);
}

void BlendshapeRig::evaluate(const RigPose& pose, std::vector<Vec3f>& out) const {
  const std::size_t nv = base_.size();
  IRA_CHECK(pose.expressionWeights.empty() || pose.expressionWeights.size() == model_->expressions.size(),
            "BlendshapeRig::evaluate: expressionWeights must be empty or one per expression");
  IRA_CHECK(pose.identityWeights.empty() || pose.identityWeights.size() == model_->identities.size(),
            "BlendshapeRig::evaluate: identityWeights must be empty or one per identity");

  // Active deltas: expressions, plus identity differences from the cached identity if asked.
  struct Term {
    const SparseDelta* delta;
    float weight;
  };
  std::vector<Term> terms;
  terms.reserve(pose.expressionWeights.size() + pose.identityWeights.size());
  bool identityChanged = false;
  if (!pose.identityWeights.empty() && pose.identityWeights != identityWeights_) {
    identityChanged = true;
    for (std::size_t k = 0; k < pose.identityWeights.size(); ++k) {
      const float cached = identityWeights_.empty() ? 0.0f : identityWeights_[k];
      const float w = pose.identityWeights[k] - cached;
      if (w != 0.0f) terms.push_back({&model_->identities[k], w});
    }
  }
  for (std::size_t j = 0; j < pose.expressionWeights.size(); ++j)
    if (pose.expressionWeights[j] != 0.0f && !model_->expressions[j].empty())
      terms.push_back({&model_->expressions[j], pose.expressionWeights[j]});

  Sphere leftEye = leftEye_;
  Sphere rightEye = rightEye_;
  if (identityChanged) {
    // Refit the centres on neutral + this identity (eyeball parts only; cheap).
    std::vector<Vec3f> shaped = base_;
    for (const Term& t : terms)
      if (t.delta >= model_->identities.data() && t.delta < model_->identities.data() + model_->identities.size())
        addDelta(*t.delta, t.weight, 0, static_cast<std::uint32_t>(nv), shaped.data());
    fitEyes(shaped, leftEye, rightEye);
  }

  const bool head = !pose.head.matrix().isIdentity(0.0f);
  const Mat3f headLinear = pose.head.linear();
  const Vec3f headTranslation = pose.head.translation();
  struct Eye {
    const GeometryPart* part;
    Mat3f rotation;
    Vec3f centre;
    bool active;
  };
  const Eye eyes[2] = {
      {leftEyePart_, gazeRotation(pose.leftEyeYaw, pose.leftEyePitch), leftEye.centre,
       leftEyePart_ != nullptr && (pose.leftEyeYaw != 0.0f || pose.leftEyePitch != 0.0f)},
      {rightEyePart_, gazeRotation(pose.rightEyeYaw, pose.rightEyePitch), rightEye.centre,
       rightEyePart_ != nullptr && (pose.rightEyeYaw != 0.0f || pose.rightEyePitch != 0.0f)},
  };

  out.resize(nv);
  Vec3f* dst = out.data();
  parallelForRange(0, nv, [&](std::size_t b, std::size_t e) {
    std::copy(base_.begin() + static_cast<std::ptrdiff_t>(b), base_.begin() + static_cast<std::ptrdiff_t>(e), dst + b);
    const auto b32 = static_cast<std::uint32_t>(b);
    const auto e32 = static_cast<std::uint32_t>(e);
    for (const Term& t : terms) addDelta(*t.delta, t.weight, b32, e32, dst);
    for (const Eye& eye : eyes) {
      if (!eye.active) continue;
      const std::uint32_t lo = std::max(b32, eye.part->vertexBegin);
      const std::uint32_t hi = std::min(e32, eye.part->vertexEnd);
      for (std::uint32_t v = lo; v < hi; ++v) dst[v] = eye.rotation * (dst[v] - eye.centre) + eye.centre;
    }
    if (head)
      for (std::size_t v = b; v < e; ++v) dst[v] = headLinear * dst[v] + headTranslation;
  }, kChunk);
}

}  // namespace ira::face
