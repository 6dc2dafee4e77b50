// Twelve facial regions on a synthetic, mirror-symmetric grid "face" whose 68 fake landmarks take
// the (x, y) layout of ICT-FaceKit's Multi-PIE landmarks, so each answer is known by construction.
#include "ira/face/face_regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "ira/core/check.h"
#include "ira/mesh/adjacency.h"

namespace ira::face {
namespace {

// (x, y) in cm of the 68 landmarks of the ICT neutral (symmetric in x; -x = subject's right).
constexpr float kLandmarkXy[68][2] = {
    {-7.36f, 3.68f},  {-7.28f, 1.49f},  {-6.94f, -0.46f}, {-6.56f, -2.36f}, {-5.72f, -4.49f},
    {-4.30f, -6.21f}, {-3.05f, -6.91f}, {-1.54f, -7.26f}, {0.00f, -7.57f},  {1.54f, -7.26f},
    {3.05f, -6.91f},  {4.30f, -6.21f},  {5.72f, -4.49f},  {6.56f, -2.36f},  {6.94f, -0.46f},
    {7.28f, 1.49f},   {7.36f, 3.68f},   {-5.82f, 5.20f},  {-4.93f, 5.98f},  {-3.79f, 6.26f},
    {-2.41f, 6.19f},  {-1.17f, 5.91f},  {1.17f, 5.91f},   {2.41f, 6.19f},   {3.79f, 6.26f},
    {4.93f, 5.98f},   {5.82f, 5.20f},   {0.00f, 3.74f},   {0.00f, 2.63f},   {0.00f, 1.61f},
    {0.00f, 0.41f},   {-1.25f, -1.14f}, {-0.60f, -1.14f}, {0.00f, -1.20f},  {0.60f, -1.14f},
    {1.25f, -1.14f},  {-4.46f, 3.43f},  {-3.87f, 3.87f},  {-2.78f, 3.94f},  {-1.84f, 3.25f},
    {-2.73f, 3.08f},  {-3.86f, 3.07f},  {1.84f, 3.25f},   {2.78f, 3.94f},   {3.87f, 3.87f},
    {4.46f, 3.43f},   {3.86f, 3.07f},   {2.73f, 3.08f},   {-2.53f, -3.52f}, {-1.70f, -2.78f},
    {-0.73f, -2.42f}, {0.00f, -2.48f},  {0.73f, -2.42f},  {1.70f, -2.78f},  {2.53f, -3.52f},
    {1.80f, -4.06f},  {1.03f, -4.30f},  {0.00f, -4.38f},  {-1.03f, -4.30f}, {-1.80f, -4.06f},
    {-2.21f, -3.49f}, {-1.00f, -3.30f}, {0.00f, -3.32f},  {1.00f, -3.30f},  {2.21f, -3.49f},
    {1.07f, -3.38f},  {0.00f, -3.40f},  {-1.07f, -3.38f}};

constexpr int kNx = 61;   // x in [-7.5, 7.5]
constexpr int kNy = 81;   // y in [-10, 10]
constexpr float kStep = 0.25f;
constexpr std::uint32_t kGrid = kNx * kNy;

float gridZ(float x, float y) { return 10.0f - 0.04f * x * x - 0.01f * y * y; }  // a gentle dome

struct Fixture {
  mesh::Mesh mesh;
  std::vector<std::uint32_t> landmarks;
  GeometryPart face;  // the grid plus a 4-vertex island floating in front of the nose
};

Fixture makeFixture() {
  Fixture f;
  for (int j = 0; j < kNy; ++j) {
    for (int i = 0; i < kNx; ++i) {
      const float x = -7.5f + kStep * static_cast<float>(i);
      const float y = -10.0f + kStep * static_cast<float>(j);
      f.mesh.positions.emplace_back(x, y, gridZ(x, y));
    }
  }
  for (int j = 0; j + 1 < kNy; ++j) {
    for (int i = 0; i + 1 < kNx; ++i) {
      const auto v = static_cast<std::uint32_t>(j * kNx + i);
      f.mesh.addFace({v, v + 1, v + 1 + kNx, v + kNx});
    }
  }
  const std::uint32_t faceFaces = static_cast<std::uint32_t>(f.mesh.faceCount());
  // Island (inside the face part, no edge to the grid) and a patch outside the face part.
  for (float z0 : {15.0f, 0.0f}) {
    const auto b = static_cast<std::uint32_t>(f.mesh.positions.size());
    const float x0 = z0 > 0.0f ? 0.0f : 20.0f;
    f.mesh.positions.emplace_back(x0, 0.4f, z0);
    f.mesh.positions.emplace_back(x0 + 0.2f, 0.4f, z0);
    f.mesh.positions.emplace_back(x0 + 0.2f, 0.6f, z0);
    f.mesh.positions.emplace_back(x0, 0.6f, z0);
    f.mesh.addFace({b, b + 1, b + 2, b + 3});
  }
  f.face = {"Face", 0, kGrid + 4, 0, faceFaces + 1};
  for (const auto& xy : kLandmarkXy) {
    const int i = static_cast<int>(std::lround((xy[0] + 7.5f) / kStep));
    const int j = static_cast<int>(std::lround((xy[1] + 10.0f) / kStep));
    f.landmarks.push_back(static_cast<std::uint32_t>(j * kNx + i));
  }
  return f;
}

const Fixture& fixture() {
  static const Fixture f = makeFixture();
  return f;
}

const FaceRegions& regions() {
  static const FaceRegions r = computeFaceRegions(fixture().mesh, fixture().landmarks, fixture().face);
  return r;
}

TEST(FaceRegions, NamesAndMirrorTable) {
  const auto& names = faceRegionNames();
  EXPECT_STREQ(names[kRegionForehead], "forehead");
  EXPECT_STREQ(names[kRegionBrowL], "brow_L");
  EXPECT_STREQ(names[kRegionJawR], "jaw_R");
  std::set<std::string> unique(names.begin(), names.end());
  EXPECT_EQ(unique.size(), 12u);
  for (int r = 0; r < kFaceRegionCount; ++r) {
    EXPECT_EQ(mirroredFaceRegion(mirroredFaceRegion(r)), r);
    const std::string name = names[static_cast<std::size_t>(r)];
    const std::string mirror = names[static_cast<std::size_t>(mirroredFaceRegion(r))];
    if (name.ends_with("_L")) {
      EXPECT_EQ(mirror, name.substr(0, name.size() - 2) + "_R");
    } else if (!name.ends_with("_R")) {
      EXPECT_EQ(mirror, name);
    }
  }
}

TEST(FaceRegions, PartitionOfUnityInsideZeroOutside) {
  const FaceRegions& r = regions();
  const auto n = static_cast<Eigen::Index>(fixture().mesh.vertexCount());
  ASSERT_EQ(r.weights.rows(), n);
  ASSERT_EQ(r.weights.cols(), kFaceRegionCount);
  ASSERT_EQ(r.dominant.size(), static_cast<std::size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v) {
    if (fixture().face.containsVertex(static_cast<std::uint32_t>(v))) {
      EXPECT_NEAR(r.weights.row(v).sum(), 1.0f, 1e-5f) << v;
      EXPECT_GE(r.weights.row(v).minCoeff(), 0.0f) << v;
      Eigen::Index best = 0;
      r.weights.row(v).maxCoeff(&best);
      EXPECT_EQ(r.dominant[static_cast<std::size_t>(v)], static_cast<int>(best));
    } else {
      EXPECT_EQ(r.weights.row(v).cwiseAbs().maxCoeff(), 0.0f) << v;
      EXPECT_EQ(r.dominant[static_cast<std::size_t>(v)], -1) << v;
    }
  }
}

TEST(FaceRegions, EveryRegionHoldsVertices) {
  for (int k = 0; k < kFaceRegionCount; ++k) {
    EXPECT_GT(regions().dominantCount(k), 40u) << faceRegionNames()[static_cast<std::size_t>(k)];
  }
}

// Softness 1 cm over 0.25 cm edges: the softmin's slope is at most ~1/(2 softness) per cm of
// distance difference, and d_r - d_s changes by at most 2 edge lengths across an edge.
TEST(FaceRegions, WeightsOfAdjacentVerticesDifferLittle) {
  const FaceRegions& r = regions();
  const mesh::Adjacency adjacency = mesh::computeAdjacency(fixture().mesh);
  float worst = 0.0f;
  for (const mesh::MeshEdge& e : adjacency.edges) {
    if (e.v1 >= kGrid) continue;
    worst = std::max(worst, (r.weights.row(e.v0) - r.weights.row(e.v1)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.15f);
  EXPECT_GT(worst, 0.01f);  // not one blurred blob either

  // A sharper blend really is sharper.
  RegionParams sharp;
  sharp.softness = 0.1f;
  sharp.smoothingIterations = 0;
  const FaceRegions s = computeFaceRegions(fixture().mesh, fixture().landmarks, fixture().face, sharp);
  float worstSharp = 0.0f;
  for (const mesh::MeshEdge& e : adjacency.edges) {
    if (e.v1 >= kGrid) continue;
    worstSharp = std::max(worstSharp, (s.weights.row(e.v0) - s.weights.row(e.v1)).cwiseAbs().maxCoeff());
  }
  std::printf("max adjacent weight difference: %.3f (softness 1 cm), %.3f (0.1 cm, no smoothing)\n", worst,
              worstSharp);
  EXPECT_GT(worstSharp, 2.0f * worst);
}

TEST(FaceRegions, LandmarksFallInTheirRegions) {
  const FaceRegions& r = regions();
  auto at = [&](int landmark) { return r.dominant[fixture().landmarks[static_cast<std::size_t>(landmark)]]; };
  EXPECT_EQ(at(30), kRegionNose);
  EXPECT_EQ(at(8), kRegionChin);
  EXPECT_EQ(at(19), kRegionBrowR);  // Multi-PIE 17-21: subject's right, -x
  EXPECT_EQ(at(24), kRegionBrowL);
  EXPECT_EQ(at(37), kRegionEyeR);
  EXPECT_EQ(at(44), kRegionEyeL);
  EXPECT_EQ(at(62), kRegionMouth);
  EXPECT_EQ(at(3), kRegionJawR);
  EXPECT_EQ(at(13), kRegionJawL);
  // A vertex high on the forehead and ones between eye and mouth corner.
  EXPECT_EQ(r.dominant[static_cast<std::size_t>((70 * kNx) + 30)], kRegionForehead);  // (0, 7.5)
  EXPECT_EQ(r.dominant[static_cast<std::size_t>((40 * kNx) + 14)], kRegionCheekR);    // (-4, 0)
  EXPECT_EQ(r.dominant[static_cast<std::size_t>((40 * kNx) + 46)], kRegionCheekL);    // (4, 0)
  // The island in front of the nose is reached by no seed: nearest region by distance.
  EXPECT_EQ(r.dominant[kGrid], kRegionNose);
}

TEST(FaceRegions, SymmetricInputGivesMirroredRegions) {
  const FaceRegions& r = regions();
  std::size_t agree = 0;
  for (int j = 0; j < kNy; ++j) {
    for (int i = 0; i < kNx; ++i) {
      const int a = r.dominant[static_cast<std::size_t>(j * kNx + i)];
      const int b = r.dominant[static_cast<std::size_t>(j * kNx + (kNx - 1 - i))];
      agree += (b == mirroredFaceRegion(a)) ? 1 : 0;
    }
  }
  // Not exactly 1: vertices equidistant from two regions break the tie by region index.
  EXPECT_GT(static_cast<double>(agree) / kGrid, 0.97);
}

TEST(FaceRegions, ColorsBlendThePaletteAndGreyOutside) {
  const FaceRegions& r = regions();
  const std::vector<Vec3f> colors = regionColors(r);
  ASSERT_EQ(colors.size(), fixture().mesh.vertexCount());
  EXPECT_TRUE(colors[kGrid + 5].isApprox(Vec3f::Constant(0.5f)));
  const auto& palette = faceRegionPalette();
  for (std::size_t a = 0; a < palette.size(); ++a) {
    for (std::size_t b = a + 1; b < palette.size(); ++b) EXPECT_GT((palette[a] - palette[b]).norm(), 0.2f);
  }
  const std::uint32_t tip = fixture().landmarks[30];
  Vec3f expected = Vec3f::Zero();
  for (int k = 0; k < kFaceRegionCount; ++k) expected += r.weights(tip, k) * palette[static_cast<std::size_t>(k)];
  EXPECT_TRUE(colors[tip].isApprox(expected, 1e-5f));
}

TEST(FaceRegions, ContractViolationsThrow) {
  const Fixture& f = fixture();
  std::vector<std::uint32_t> few(f.landmarks.begin(), f.landmarks.end() - 1);
  EXPECT_THROW(computeFaceRegions(f.mesh, few, f.face), ContractViolation);
  std::vector<std::uint32_t> bad = f.landmarks;
  bad[5] = 1u << 30;
  EXPECT_THROW(computeFaceRegions(f.mesh, bad, f.face), ContractViolation);
  RegionParams zero;
  zero.softness = 0.0f;
  EXPECT_THROW(computeFaceRegions(f.mesh, f.landmarks, f.face, zero), ContractViolation);
  GeometryPart empty{"Face", 3, 3, 0, 0};
  EXPECT_THROW(computeFaceRegions(f.mesh, f.landmarks, empty), ContractViolation);
}

}  // namespace
}  // namespace ira::face
