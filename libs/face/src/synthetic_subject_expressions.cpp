// The expressions of the synthetic subject: smooth, compactly supported displacement fields on
// the skin (the jaw rotating about its hinge, mouth corners, brows) and re-sculpted lids (blink,
// squint). Each is stored as a SparseDelta, so it is exactly zero away from its region.

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "synthetic_subject_internal.h"

namespace ira::face::synthetic {
namespace {

constexpr float kDeltaThreshold = 1e-5f;  // cm

struct Builder {
  const Anatomy& a;
  const SkinGrid& grid;
  FaceModel& model;

  std::size_t skinCount() const { return grid.base.size(); }

  void addShape(const std::string& name, const std::vector<Vec3f>& skinShape) {
    const std::vector<Vec3f>& neutral = model.neutral.positions;
    std::vector<Vec3f> shape = neutral;
    std::copy(skinShape.begin(), skinShape.end(), shape.begin());
    model.expressionNames.push_back(name);
    model.expressions.push_back(makeSparseDelta(neutral, shape, kDeltaThreshold));
  }

  // neutral skin + field(p) for every skin vertex p.
  void addField(const std::string& name, const std::function<Vec3f(const Vec3f&)>& field) {
    std::vector<Vec3f> shape(model.neutral.positions.begin(),
                             model.neutral.positions.begin() + static_cast<std::ptrdiff_t>(skinCount()));
    for (Vec3f& p : shape) p += field(p);
    addShape(name, shape);
  }
};

float frontWeight(const Vec3f& p) { return smoothstep(2.0f, 5.0f, p.z()); }

}  // namespace

void addExpressions(const Anatomy& a, const SkinGrid& grid, FaceModel& model) {
  Builder b{a, grid, model};
  const std::vector<Vec3f>& neutral = model.neutral.positions;

  // The jaw: vertices below the line from the hinge through the closed mouth, in front of the
  // hinge and above the lower neck. Along the lips the split is sharp (the mouth seam opens);
  // elsewhere it is spread over ~+-4 degrees so the cheeks stretch.
  const Vec3f hinge(0.0f, 1.6f, 0.5f);
  float lipZ = 0.0f;
  for (std::size_t i = 0; i < grid.base.size(); ++i)
    if (std::abs(neutral[i].x()) < 0.3f && std::abs(neutral[i].y() - a.mouthY) < 0.3f) lipZ = std::max(lipZ, neutral[i].z());
  const float mouthAngle = std::atan2(a.mouthY - hinge.y(), lipZ - hinge.z());
  auto jawWeight = [&](const Vec3f& p) {
    const float angle = std::atan2(p.y() - hinge.y(), p.z() - hinge.z());
    const float byAngle = smoothstep(mouthAngle + 0.07f, mouthAngle - 0.07f, angle);
    const float byMouth = smoothstep(a.mouthY + 0.02f, a.mouthY - 0.06f, p.y());
    const float mouth = smoothstep(a.mouthHalfWidth + 0.8f, a.mouthHalfWidth - 0.2f, std::abs(p.x())) *
                        smoothstep(6.0f, 8.0f, p.z());
    const float w = byAngle + mouth * (byMouth - byAngle);
    return w * smoothstep(-0.5f, 2.5f, p.z()) * smoothstep(-10.0f, -7.0f, p.y());
  };
  constexpr float kJawOpenAngle = 0.32f;  // radians at weight 1
  b.addField("jawOpen", [&](const Vec3f& p) {
    const float w = jawWeight(p);
    Vec3f d = Vec3f::Zero();
    if (w > 0.0f) {
      const Eigen::AngleAxisf rot(kJawOpenAngle * w, Vec3f::UnitX());
      d = hinge + rot * (p - hinge) - p;
    }
    // The lips roll in a little along the opening seam.
    d.z() -= 0.5f * bump(p.x() / (a.mouthHalfWidth + 0.1f), (p.y() - a.mouthY) / 0.25f) * frontWeight(p);
    return d;
  });
  for (const int side : {1, -1})
    b.addField(side > 0 ? "jawLeft" : "jawRight", [&](const Vec3f& p) { return Vec3f(side * 0.7f * jawWeight(p), 0.0f, 0.0f); });

  for (const int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_L" : "_R";
    b.addField("mouthSmile" + suffix, [&](const Vec3f& p) {
      const float f = frontWeight(p);
      const float corner = bump((p.x() - side * a.mouthHalfWidth) / 1.7f, (p.y() - a.mouthY) / 1.7f);
      const float cheek = bump((p.x() - side * 3.2f) / 1.8f, p.y() / 1.5f);
      return Vec3f(f * (corner * Vec3f(side * 0.35f, 0.55f, -0.35f) + cheek * Vec3f(0.0f, 0.25f, 0.15f)));
    });
  }
  b.addField("mouthPucker", [&](const Vec3f& p) {
    const float w = bump(p.x() / (a.mouthHalfWidth + 0.4f), (p.y() - a.mouthY) / 1.8f) * frontWeight(p);
    return Vec3f(-0.25f * p.x() * w, 0.0f, 0.9f * w);
  });
  for (const int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_L" : "_R";
    b.addField("browInnerUp" + suffix, [&](const Vec3f& p) {
      return Vec3f(Vec3f(0.0f, 0.7f, 0.05f) * bump((p.x() - side * 1.3f) / 1.6f, (p.y() - 6.0f) / 2.0f) * frontWeight(p));
    });
    b.addField("browOuterUp" + suffix, [&](const Vec3f& p) {
      return Vec3f(Vec3f(0.0f, 0.8f, 0.0f) * bump((p.x() - side * 4.6f) / 2.0f, (p.y() - 6.0f) / 2.0f) * frontWeight(p));
    });
  }

  // Lids: the skin re-sculpted with the lid margins moved; the upper lid slides down over the
  // eyeball (blink), the lower lid and the cheek rise (squint).
  for (const int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_L" : "_R";
    FaceState blink;
    (side > 0 ? blink.left : blink.right).closeUpper = 0.95f;
    b.addShape("eyeBlink" + suffix, sculptSkin(a, grid, blink));
    FaceState squint;
    (side > 0 ? squint.left : squint.right) = {0.12f, 0.35f};
    std::vector<Vec3f> shape = sculptSkin(a, grid, squint);
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const Vec3f& p = neutral[i];
      shape[i] += Vec3f(0.0f, 0.2f, 0.1f) * bump((p.x() - side * a.eyeX) / 2.0f, (p.y() - (a.eyeY - 1.6f)) / 1.2f) * frontWeight(p);
    }
    b.addShape("eyeSquint" + suffix, shape);
  }
}

}  // namespace ira::face::synthetic
