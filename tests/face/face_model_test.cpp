#include "ira/face/face_model.h"

#include <gtest/gtest.h>

namespace ira::face {
namespace {

TEST(FaceModel, SparseDeltaKeepsOnlyMovedVertices) {
  const std::vector<Vec3f> neutral = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Vec3f> shape = neutral;
  shape[1].y() += 0.5f;
  shape[2].z() += 1e-7f;  // below the default threshold
  shape[3].x() -= 2.0f;
  const SparseDelta d = makeSparseDelta(neutral, shape);
  ASSERT_EQ(d.vertices, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_FLOAT_EQ(d.offsets[0].y(), 0.5f);
  EXPECT_FLOAT_EQ(d.offsets[1].x(), -2.0f);
  EXPECT_TRUE(makeSparseDelta(neutral, neutral).empty());
  EXPECT_EQ(makeSparseDelta(neutral, shape, 0.0f).size(), 3u);
}

TEST(FaceModel, IctPartTableMatchesReadmeCounts) {
  const std::vector<GeometryPart> parts = ictGeometryParts();
  ASSERT_EQ(parts.size(), 22u);
  // The 17 top-level parts tile [0, 26719) x [0, 26384) in order.
  std::uint32_t v = 0, f = 0;
  for (std::size_t i = 0; i < 17; ++i) {
    EXPECT_EQ(parts[i].vertexBegin, v) << parts[i].name;
    EXPECT_EQ(parts[i].faceBegin, f) << parts[i].name;
    v = parts[i].vertexEnd;
    f = parts[i].faceEnd;
  }
  EXPECT_EQ(v, 26719u);
  EXPECT_EQ(f, 26384u);
  FaceModel model;
  model.parts = parts;
  ASSERT_NE(model.part("Eyeball left"), nullptr);
  EXPECT_EQ(model.part("Eyeball left")->vertexCount(), 1570u);
  EXPECT_EQ(model.part("Eyelashes right")->faceCount(), 540u);
  EXPECT_EQ(model.part("Sclera left")->vertexCount(), 770u);
  EXPECT_EQ(model.part("Iris right")->vertexCount(), 800u);
  EXPECT_EQ(model.part("Iris right")->vertexEnd, model.part("Eyeball right")->vertexEnd);
  EXPECT_EQ(model.part("Nose"), nullptr);
}

TEST(FaceModel, LandmarksAndLookup) {
  const auto lm = ictLandmarks68();
  ASSERT_EQ(lm.size(), 68u);
  EXPECT_EQ(lm[0], 1225u);
  EXPECT_EQ(lm[51], 0u);
  EXPECT_EQ(lm[67], 5966u);
  FaceModel model;
  model.expressionNames = {"jawOpen", "browInnerUp_L"};
  model.identityNames = {"identity000"};
  EXPECT_EQ(model.expressionIndex("browInnerUp_L"), 1);
  EXPECT_EQ(model.expressionIndex("browInnerUp"), -1);
  EXPECT_EQ(model.identityIndex("identity000"), 0);
  EXPECT_EQ(model.identityIndex("identity001"), -1);
}

}  // namespace
}  // namespace ira::face
