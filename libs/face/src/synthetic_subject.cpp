// makeSyntheticSubject: assembles the skin, the eyeballs, the parts table, the landmarks, the rigid
// vertices, the identities and the expressions. See synthetic_subject.h.

#include "ira/face/synthetic_subject.h"

#include <cmath>
#include <limits>
#include <string>

#include "ira/core/check.h"
#include "synthetic_subject_internal.h"

namespace ira::face {
namespace {

using synthetic::Anatomy;
using synthetic::SkinGrid;

// Nearest front skin vertex (z > 1) to (x, y) in the xy plane; `side` +1 keeps vertices above
// y = split, -1 below, 0 any.
std::uint32_t nearestFront(const std::vector<Vec3f>& skin, const Vec2f& target, int side, float split) {
  std::uint32_t best = 0;
  float bestD = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < skin.size(); ++i) {
    const Vec3f& p = skin[i];
    if (p.z() <= 1.0f) continue;
    if ((side > 0 && p.y() <= split) || (side < 0 && p.y() >= split)) continue;
    const float d = (Vec2f(p.x(), p.y()) - target).squaredNorm();
    if (d < bestD) bestD = d, best = static_cast<std::uint32_t>(i);
  }
  return best;
}

}  // namespace

namespace synthetic {

std::vector<Vec2f> landmarkTargets(const Anatomy& a) {
  std::vector<Vec2f> t;
  t.reserve(68);
  // 0-16 jaw line, from the subject's right (-x) ear over the chin to the left ear.
  for (int k = 0; k <= 16; ++k) {
    const float ang = static_cast<float>(kPi) * 0.5f * static_cast<float>(k - 8) / 8.0f;
    t.emplace_back(6.5f * std::sin(ang), 3.2f - 9.6f * std::cos(ang) * std::cos(ang));
  }
  // 17-21 right brow (outer to inner), 22-26 left brow (inner to outer).
  const float browX[5] = {-5.0f, -4.1f, -3.1f, -2.1f, -1.1f};
  for (float x : browX) t.emplace_back(x, 5.3f + 0.35f * std::exp(-(x + 3.2f) * (x + 3.2f)));
  for (int k = 4; k >= 0; --k) t.emplace_back(-browX[k], 5.3f + 0.35f * std::exp(-(browX[k] + 3.2f) * (browX[k] + 3.2f)));
  // 27-30 nose bridge to tip, 31-35 nostril base right to left.
  for (int k = 0; k < 4; ++k) t.emplace_back(0.0f, a.nasionY - 0.2f + (a.noseTipY - a.nasionY + 0.2f) * static_cast<float>(k) / 3.0f);
  const float nx[5] = {-1.1f, -0.55f, 0.0f, 0.55f, 1.1f};
  const float ny[5] = {-0.35f, -0.55f, -0.65f, -0.55f, -0.35f};
  for (int k = 0; k < 5; ++k) t.emplace_back(nx[k] * a.alaX / 1.3f, a.noseTipY + ny[k]);
  // 36-41 right eye (outer corner, upper lid x2, inner corner, lower lid x2), 42-47 left eye
  // (inner corner, upper x2, outer corner, lower x2): on the lid margins.
  auto lid = [&](int side, float u, bool upper) {
    const float x = side * a.eyeX + u * a.openingHalfWidth;
    const Opening op = eyeOpening(a, side, x);
    return Vec2f(x, upper ? op.upper + 0.05f : op.lower - 0.05f);
  };
  const float corner = a.openingHalfWidth * 0.92f;
  t.emplace_back(-a.eyeX - corner, a.eyeY);
  t.push_back(lid(-1, -0.35f, true));
  t.push_back(lid(-1, 0.35f, true));
  t.emplace_back(-a.eyeX + corner, a.eyeY);
  t.push_back(lid(-1, 0.35f, false));
  t.push_back(lid(-1, -0.35f, false));
  t.emplace_back(a.eyeX - corner, a.eyeY);
  t.push_back(lid(1, -0.35f, true));
  t.push_back(lid(1, 0.35f, true));
  t.emplace_back(a.eyeX + corner, a.eyeY);
  t.push_back(lid(1, 0.35f, false));
  t.push_back(lid(1, -0.35f, false));
  // 48-59 outer lip contour from the right corner over the upper lip; 60-67 inner contour.
  const float w = a.mouthHalfWidth, m = a.mouthY;
  const float ox[12] = {-1.0f, -0.68f, -0.28f, 0.0f, 0.28f, 0.68f, 1.0f, 0.68f, 0.28f, 0.0f, -0.28f, -0.68f};
  const float oy[12] = {0.0f, 0.5f, 0.75f, 0.65f, 0.75f, 0.5f, 0.0f, -0.5f, -0.8f, -0.85f, -0.8f, -0.5f};
  for (int k = 0; k < 12; ++k) t.emplace_back(ox[k] * w, m + oy[k]);
  const float ix[8] = {-0.88f, -0.32f, 0.0f, 0.32f, 0.88f, 0.32f, 0.0f, -0.32f};
  const float iy[8] = {0.0f, 0.08f, 0.08f, 0.08f, 0.0f, -0.08f, -0.08f, -0.08f};
  for (int k = 0; k < 8; ++k) t.emplace_back(ix[k] * w, m + iy[k]);
  return t;
}

}  // namespace synthetic

FaceModel makeSyntheticSubject(const SyntheticSubjectParams& params) {
  IRA_CHECK(params.resolution >= 16 && params.resolution % 2 == 0,
            "makeSyntheticSubject: resolution must be even and at least 16");
  const Anatomy a = synthetic::makeAnatomy(params.seed);
  const SkinGrid grid = synthetic::makeSkinGrid(a, params.resolution);

  FaceModel model;
  mesh::Mesh& m = model.neutral;
  m.materials = {"skin", "eyeball"};
  m.positions = synthetic::sculptSkin(a, grid, {});
  synthetic::addSkinTopology(grid, m);
  const auto skinVertices = static_cast<std::uint32_t>(m.positions.size());
  const auto skinFaces = static_cast<std::uint32_t>(m.faceCount());
  const int eyeSegments = std::max(16, params.resolution / 3);
  const synthetic::EyeParts left = synthetic::addEyeball(a, 1, eyeSegments, 1, m);
  const synthetic::EyeParts right = synthetic::addEyeball(a, -1, eyeSegments, 1, m);
  model.parts = {{"Face", 0, skinVertices, 0, skinFaces}, left.eyeball, right.eyeball, left.sclera,
                 left.iris, right.sclera, right.iris};

  // Landmarks: nearest front skin vertices; the inner lip points keep to their side of the seam.
  const std::vector<Vec3f> skin(m.positions.begin(), m.positions.begin() + skinVertices);
  const std::vector<Vec2f> targets = synthetic::landmarkTargets(a);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const int side = (k >= 61 && k <= 63) ? 1 : (k >= 65 && k <= 67) ? -1 : 0;
    model.landmarks68.push_back(nearestFront(skin, targets[k], side, a.mouthY));
  }

  // Rigid: the crown and the back of the head above the nape, away from the face and the ears.
  for (std::uint32_t i = 0; i < skinVertices; ++i) {
    const Vec3f& p = skin[i];
    if (p.y() > 8.5f || (p.z() < -3.0f && p.y() > 0.0f)) model.rigidVertices.push_back(i);
  }

  // Identities: the subject with one proportion changed, minus the subject.
  const std::vector<Vec3f> neutralSkin = skin;
  auto identity = [&](const Anatomy& changed) {
    std::vector<Vec3f> shape = m.positions;
    const std::vector<Vec3f> changedSkin = synthetic::sculptSkin(changed, synthetic::makeSkinGrid(changed, params.resolution), {});
    std::copy(changedSkin.begin(), changedSkin.end(), shape.begin());
    return makeSparseDelta(m.positions, shape, 1e-5f);
  };
  Anatomy wide = a, nose = a, lips = a, chin = a;
  wide.halfWidth *= 1.05f;
  nose.noseProtrusion *= 1.2f;
  nose.alaX *= 1.1f;
  lips.lipFullness *= 1.3f;
  chin.chinProminence *= 1.4f;
  int k = 0;
  for (const Anatomy* changed : {&wide, &nose, &lips, &chin}) {
    model.identityNames.push_back("identity00" + std::to_string(k++));
    model.identities.push_back(identity(*changed));
  }

  synthetic::addExpressions(a, grid, model);
  return model;
}

}  // namespace ira::face
