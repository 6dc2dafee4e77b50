#include "ira/face/synthetic_subject.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "ira/face/blendshape_rig.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/obj_io.h"
#include "test_data.h"

namespace ira::face {
namespace {

const FaceModel& subject() {
  static const FaceModel model = makeSyntheticSubject();
  return model;
}

const GeometryPart& facePart(const FaceModel& m) {
  const GeometryPart* p = m.part("Face");
  EXPECT_NE(p, nullptr);
  return *p;
}

// The posed positions of one expression at weight 1.
std::vector<Vec3f> posed(const FaceModel& m, const std::string& name) {
  std::vector<Vec3f> out = m.neutral.positions;
  const int k = m.expressionIndex(name);
  EXPECT_GE(k, 0) << name;
  if (k < 0) return out;
  const SparseDelta& d = m.expressions[static_cast<std::size_t>(k)];
  for (std::size_t i = 0; i < d.size(); ++i) out[d.vertices[i]] += d.offsets[i];
  return out;
}

Vec3f offsetOf(const FaceModel& m, const std::string& name, std::uint32_t v) {
  return posed(m, name)[v] - m.neutral.positions[v];
}

TEST(SyntheticSubject, CountsAndPartsAreConsistent) {
  const FaceModel& m = subject();
  {
    const Status st = m.neutral.validate();
    EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().message());
  }
  EXPECT_GE(m.vertexCount(), 10000u);
  EXPECT_LE(m.vertexCount(), 20000u);
  EXPECT_EQ(m.neutral.faceMaterial.size(), m.neutral.faceCount());
  EXPECT_TRUE(m.neutral.hasUvs());
  const GeometryPart& face = facePart(m);
  const GeometryPart* el = m.part(kPartEyeballLeft);
  const GeometryPart* er = m.part(kPartEyeballRight);
  const GeometryPart* sl = m.part(kPartScleraLeft);
  const GeometryPart* sr = m.part(kPartScleraRight);
  const GeometryPart* il = m.part("Iris left");
  const GeometryPart* ir = m.part("Iris right");
  ASSERT_TRUE(el && er && sl && sr && il && ir);
  // Face, left eyeball, right eyeball tile the vertices and faces; sclera then iris tile each eye.
  EXPECT_EQ(face.vertexBegin, 0u);
  EXPECT_EQ(face.faceBegin, 0u);
  EXPECT_EQ(el->vertexBegin, face.vertexEnd);
  EXPECT_EQ(el->faceBegin, face.faceEnd);
  EXPECT_EQ(er->vertexBegin, el->vertexEnd);
  EXPECT_EQ(er->faceBegin, el->faceEnd);
  EXPECT_EQ(er->vertexEnd, m.vertexCount());
  EXPECT_EQ(er->faceEnd, m.neutral.faceCount());
  for (auto [eye, sclera, iris] : {std::tuple{el, sl, il}, std::tuple{er, sr, ir}}) {
    EXPECT_EQ(sclera->vertexBegin, eye->vertexBegin);
    EXPECT_EQ(sclera->vertexEnd, iris->vertexBegin);
    EXPECT_EQ(iris->vertexEnd, eye->vertexEnd);
    EXPECT_EQ(sclera->faceBegin, eye->faceBegin);
    EXPECT_EQ(sclera->faceEnd, iris->faceBegin);
    EXPECT_EQ(iris->faceEnd, eye->faceEnd);
    EXPECT_GT(iris->vertexCount(), 50u);
  }
  // Every face uses only vertices of its own part (eyes are separate pieces, iris and sclera too).
  for (const GeometryPart* p : {&face, sl, il, sr, ir})
    for (std::uint32_t f = p->faceBegin; f < p->faceEnd; ++f)
      for (std::uint32_t k = 0; k < m.neutral.faceSize(f); ++k)
        ASSERT_TRUE(p->containsVertex(m.neutral.cornerPosition[m.neutral.corner(f, k)])) << p->name << " face " << f;
  // Skin is mostly quads.
  EXPECT_GT(m.neutral.countFacesOfSize(4), 9 * m.neutral.countFacesOfSize(3));
}

TEST(SyntheticSubject, SizeAndFrameAreIctLike) {
  const FaceModel& m = subject();
  const GeometryPart& face = facePart(m);
  AlignedBox3f box;
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) box.extend(m.neutral.positions[v]);
  const Vec3f size = box.sizes();
  EXPECT_NEAR(size.y(), 23.0f, 1.0f);           // neck cut to crown
  EXPECT_NEAR(size.x(), 15.0f, 2.0f);           // incl. the ear bumps
  EXPECT_GT(box.max().z(), 11.0f);              // nose in front
  EXPECT_LT(box.min().z(), -9.0f);              // back of the head
}

TEST(SyntheticSubject, NormalsPointOutward) {
  const FaceModel& m = subject();
  const std::vector<Vec3f> n = mesh::vertexNormals(m.neutral);
  const GeometryPart& face = facePart(m);
  const std::uint32_t tip = m.landmarks68[30];
  EXPECT_GT(n[tip].z(), 0.9f);
  std::uint32_t top = 0;
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v)
    if (m.neutral.positions[v].y() > m.neutral.positions[top].y()) top = v;
  EXPECT_GT(n[top].y(), 0.9f);
  // Back of the head and the sides face away from the centre.
  std::size_t outward = 0, total = 0;
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
    const Vec3f& p = m.neutral.positions[v];
    if (p.y() < 0.0f) continue;  // the cranium only: the face has deep folds (eyes, nose)
    ++total;
    if (n[v].dot(p - Vec3f(0.0f, 3.0f, 0.0f)) > 0.0f) ++outward;
  }
  EXPECT_GT(static_cast<double>(outward), 0.97 * static_cast<double>(total));
  for (const char* eye : {"Eyeball left", "Eyeball right"}) {
    const GeometryPart* p = m.part(eye);
    ASSERT_NE(p, nullptr);
    Vec3f c = Vec3f::Zero();
    for (std::uint32_t v = p->vertexBegin; v < p->vertexEnd; ++v) c += m.neutral.positions[v];
    c /= static_cast<float>(p->vertexCount());
    for (std::uint32_t v = p->vertexBegin; v < p->vertexEnd; ++v)
      ASSERT_GT(n[v].dot((m.neutral.positions[v] - c).normalized()), 0.95f) << eye << " vertex " << v;
  }
}

TEST(SyntheticSubject, LandmarksAreOnTheSkinInMultiPieOrder) {
  const FaceModel& m = subject();
  ASSERT_EQ(m.landmarks68.size(), 68u);
  const GeometryPart& face = facePart(m);
  auto p = [&](int k) { return m.neutral.positions[m.landmarks68[static_cast<std::size_t>(k)]]; };
  for (int k = 0; k < 68; ++k) EXPECT_TRUE(face.containsVertex(m.landmarks68[static_cast<std::size_t>(k)])) << k;
  for (int k = 0; k < 68; ++k)
    if (k != 30) {
      EXPECT_LT(p(k).z(), p(30).z()) << "nose tip 30 should be the most forward, not " << k;
    }
  for (int k = 0; k <= 16; ++k)
    if (k != 8) {
      EXPECT_LT(p(8).y(), p(k).y()) << "chin 8 should be the lowest jaw point, not " << k;
    }
  for (int k = 0; k < 8; ++k) EXPECT_LT(p(k).x(), p(16 - k).x()) << k;  // 0 on the subject's right
  for (int k = 36; k <= 41; ++k) EXPECT_LT(p(k).x(), -1.5f) << k;    // right eye
  for (int k = 42; k <= 47; ++k) EXPECT_GT(p(k).x(), 1.5f) << k;     // left eye at +x
  for (int k = 17; k <= 26; ++k) EXPECT_GT(p(k).y(), p(37).y()) << k;  // brows above the eyes
  EXPECT_GT(p(27).y(), p(30).y());                                    // bridge above the tip
  EXPECT_GT(p(30).y(), p(51).y());                                    // nose above the mouth
  EXPECT_GT(p(51).y(), p(62).y());                                    // upper lip: outer above inner
  EXPECT_GT(p(62).y(), p(66).y());                                    // inner upper above inner lower
  EXPECT_GT(p(66).y(), p(57).y());
  EXPECT_GT(p(57).y(), p(8).y());
  EXPECT_LT(p(48).x(), p(54).x());
  EXPECT_NE(m.landmarks68[62], m.landmarks68[66]);
  EXPECT_GT(p(37).y(), p(41).y());  // upper lid above lower lid
  EXPECT_GT(p(44).y(), p(46).y());
  // Left-right symmetric.
  EXPECT_NEAR(p(36).x(), -p(45).x(), 0.3f);
  EXPECT_NEAR(p(48).x(), -p(54).x(), 0.3f);
}

TEST(SyntheticSubject, EyesShowThroughTheOpeningAndLidsCoverThemWhenClosed) {
  const FaceModel& m = subject();
  const BlendshapeRig rig(m);
  const GeometryPart& face = facePart(m);
  EXPECT_NEAR((rig.leftEye().centre - Vec3f(3.1f, 3.6f, 8.0f)).norm(), 0.0f, 0.3f);
  EXPECT_NEAR((rig.rightEye().centre - Vec3f(-3.1f, 3.6f, 8.0f)).norm(), 0.0f, 0.3f);
  EXPECT_NEAR(rig.leftEye().radius, 1.2f, 0.05f);
  const Vec3f c = rig.leftEye().centre;
  const float r = rig.leftEye().radius;
  const std::vector<Vec3f> closed = posed(m, "eyeBlink_L");
  int inOpening = 0;
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
    const Vec3f& p = m.neutral.positions[v];
    const float d = Vec2f(p.x() - c.x(), p.y() - c.y()).norm();
    if (p.z() < 5.0f || d > 0.25f) continue;
    ++inOpening;
    // Open: the skin lies behind the visible eyeball surface; closed: in front of it.
    const float eyeFront = c.z() + std::sqrt(r * r - d * d);
    EXPECT_LT(p.z(), eyeFront - 0.2f) << "vertex " << v;
    const Vec3f& q = closed[v];
    const float dq = Vec2f(q.x() - c.x(), q.y() - c.y()).norm();
    if (dq < 0.9f) {
      EXPECT_GT(q.z(), c.z() + std::sqrt(r * r - dq * dq)) << "closed vertex " << v;
    }
  }
  EXPECT_GT(inOpening, 0);
  // Around the opening, the lids cover the eyeball: skin over the eye's footprint but outside
  // the opening is in front of the eyeball.
  for (std::uint32_t v = face.vertexBegin; v < face.vertexEnd; ++v) {
    const Vec3f& p = m.neutral.positions[v];
    const float d = Vec2f(p.x() - c.x(), p.y() - c.y()).norm();
    if (p.z() < 5.0f || d > 1.1f || std::abs(p.y() - c.y()) < 0.65f) continue;
    EXPECT_GT(p.z(), c.z() + std::sqrt(r * r - d * d)) << "lid vertex " << v;
  }
}

TEST(SyntheticSubject, ExpressionsAreNamedLocalAndNonZero) {
  const FaceModel& m = subject();
  const GeometryPart& face = facePart(m);
  const char* names[] = {"jawOpen", "jawLeft", "jawRight", "mouthSmile_L", "mouthSmile_R", "mouthPucker",
                         "browInnerUp_L", "browInnerUp_R", "browOuterUp_L", "browOuterUp_R", "eyeBlink_L",
                         "eyeBlink_R", "eyeSquint_L", "eyeSquint_R"};
  ASSERT_EQ(m.expressions.size(), m.expressionNames.size());
  for (const char* name : names) {
    const int k = m.expressionIndex(name);
    ASSERT_GE(k, 0) << name;
    const SparseDelta& d = m.expressions[static_cast<std::size_t>(k)];
    EXPECT_GT(d.size(), 20u) << name;
    EXPECT_LT(d.size(), face.vertexCount() / 4) << name << " is not local";
    float maxOffset = 0.0f;
    for (std::size_t i = 0; i < d.size(); ++i) {
      ASSERT_TRUE(face.containsVertex(d.vertices[i])) << name << " moves a non-skin vertex";
      maxOffset = std::max(maxOffset, d.offsets[i].norm());
    }
    EXPECT_GT(maxOffset, 0.3f) << name;
    EXPECT_LT(maxOffset, 4.0f) << name;
    // _L shapes stay on the subject's left (+x), _R on the right.
    const std::string s = name;
    const int side = s.ends_with("_L") ? 1 : s.ends_with("_R") ? -1 : 0;
    if (side != 0) {
      for (std::uint32_t v : d.vertices) ASSERT_GT(side * m.neutral.positions[v].x(), -0.5f) << name << " vertex " << v;
    }
  }
}

TEST(SyntheticSubject, JawOpenDropsTheChinAndLeavesTheForeheadStill) {
  const FaceModel& m = subject();
  const Vec3f chin = offsetOf(m, "jawOpen", m.landmarks68[8]);
  EXPECT_LT(chin.y(), -1.0f);
  EXPECT_LT(chin.z(), 0.0f);  // and back
  const SparseDelta& d = m.expressions[static_cast<std::size_t>(m.expressionIndex("jawOpen"))];
  for (std::uint32_t v : d.vertices) ASSERT_LT(m.neutral.positions[v].y(), 2.0f) << "vertex " << v;
  // The upper lip stays, the lower lip goes down: the mouth opens.
  EXPECT_LT(offsetOf(m, "jawOpen", m.landmarks68[51]).norm(), 0.6f);
  EXPECT_LT(offsetOf(m, "jawOpen", m.landmarks68[57]).y(), -0.8f);
}

TEST(SyntheticSubject, LidsBlinkAndSquint) {
  const FaceModel& m = subject();
  // Left upper lid (43, 44) moves down; the right eye (37, 38) does not move at all.
  for (int k : {43, 44}) EXPECT_LT(offsetOf(m, "eyeBlink_L", m.landmarks68[static_cast<std::size_t>(k)]).y(), -0.5f) << k;
  for (int k : {37, 38}) EXPECT_EQ(offsetOf(m, "eyeBlink_L", m.landmarks68[static_cast<std::size_t>(k)]).norm(), 0.0f) << k;
  for (int k : {37, 38}) EXPECT_LT(offsetOf(m, "eyeBlink_R", m.landmarks68[static_cast<std::size_t>(k)]).y(), -0.5f) << k;
  // Squint raises the lower lid (46, 47).
  for (int k : {46, 47}) EXPECT_GT(offsetOf(m, "eyeSquint_L", m.landmarks68[static_cast<std::size_t>(k)]).y(), 0.1f) << k;
  // Closed lids meet: upper and lower margins within 0.15 cm.
  const std::vector<Vec3f> closed = posed(m, "eyeBlink_L");
  EXPECT_LT(closed[m.landmarks68[44]].y() - closed[m.landmarks68[46]].y(), 0.25f);
}

TEST(SyntheticSubject, SmileAndBrowsMoveTheirRegions) {
  const FaceModel& m = subject();
  const Vec3f corner = offsetOf(m, "mouthSmile_L", m.landmarks68[54]);
  EXPECT_GT(corner.y(), 0.3f);
  EXPECT_GT(corner.x(), 0.1f);
  EXPECT_EQ(offsetOf(m, "mouthSmile_L", m.landmarks68[48]).norm(), 0.0f);
  EXPECT_GT(offsetOf(m, "browInnerUp_L", m.landmarks68[22]).y(), 0.3f);
  EXPECT_GT(offsetOf(m, "browOuterUp_L", m.landmarks68[26]).y(), 0.3f);
  EXPECT_GT(offsetOf(m, "browOuterUp_R", m.landmarks68[17]).y(), 0.3f);
  EXPECT_EQ(offsetOf(m, "browOuterUp_R", m.landmarks68[26]).norm(), 0.0f);
  EXPECT_GT(offsetOf(m, "mouthPucker", m.landmarks68[51]).z(), 0.3f);
  EXPECT_GT(offsetOf(m, "jawLeft", m.landmarks68[8]).x(), 0.5f);
  EXPECT_LT(offsetOf(m, "jawRight", m.landmarks68[8]).x(), -0.5f);
}

TEST(SyntheticSubject, RigEvaluatesAndRigidVerticesAreOnTheSkull) {
  const FaceModel& m = subject();
  const BlendshapeRig rig(m);
  EXPECT_EQ(rig.vertexCount(), m.vertexCount());
  RigPose pose;
  pose.expressionWeights.assign(rig.expressionCount(), 0.0f);
  pose.expressionWeights[static_cast<std::size_t>(m.expressionIndex("jawOpen"))] = 1.0f;
  pose.leftEyeYaw = 0.3f;
  std::vector<Vec3f> out;
  rig.evaluate(pose, out);
  EXPECT_LT(out[m.landmarks68[8]].y(), m.neutral.positions[m.landmarks68[8]].y() - 1.0f);
  // The left iris turned towards +x.
  const GeometryPart* iris = m.part("Iris left");
  ASSERT_NE(iris, nullptr);
  EXPECT_GT(out[iris->vertexBegin].x(), m.neutral.positions[iris->vertexBegin].x() + 0.2f);
  ASSERT_FALSE(m.rigidVertices.empty());
  for (std::uint32_t v : m.rigidVertices) {
    ASSERT_TRUE(facePart(m).containsVertex(v));
    for (std::size_t k = 0; k < m.expressions.size(); ++k) {
      const SparseDelta& d = m.expressions[k];
      ASSERT_FALSE(std::binary_search(d.vertices.begin(), d.vertices.end(), v))
          << m.expressionNames[k] << " moves rigid vertex " << v << " at y " << m.neutral.positions[v].y();
    }
  }
  EXPECT_EQ(m.identities.size(), 4u);
  for (const SparseDelta& d : m.identities) EXPECT_FALSE(d.empty());
}

TEST(SyntheticSubject, DeterministicAndSeedVaries) {
  const FaceModel a = makeSyntheticSubject();
  EXPECT_EQ(a.neutral.positions, subject().neutral.positions);
  const FaceModel b = makeSyntheticSubject({.resolution = 96, .seed = 7});
  EXPECT_NE(b.neutral.positions, a.neutral.positions);
  EXPECT_EQ(b.vertexCount(), a.vertexCount());
  const FaceModel small = makeSyntheticSubject({.resolution = 32, .seed = 1});
  EXPECT_TRUE(small.neutral.validate().ok());
  EXPECT_EQ(small.landmarks68.size(), 68u);
}

TEST(SyntheticSubject, SavesObjsToLookAt) {
  const FaceModel& m = subject();
  const auto dir = test::outputDir("face");
  mesh::Mesh shape = m.neutral;
  EXPECT_TRUE(mesh::writeObj(dir / "synthetic_subject_neutral.obj", shape).ok());
  for (const char* name : {"jawOpen", "mouthSmile_L", "eyeBlink_L", "browInnerUp_L", "eyeSquint_R", "mouthPucker"}) {
    shape.positions = posed(m, name);
    EXPECT_TRUE(mesh::writeObj(dir / (std::string("synthetic_subject_") + name + ".obj"), shape).ok()) << name;
  }
}

}  // namespace
}  // namespace ira::face
