#include <gtest/gtest.h>

#include "data_meshes.h"
#include "ira/mesh/normals.h"

namespace ira::mesh {
namespace {

using namespace ira::mesh::test;

// The vertex of material `material` that is extreme along `axis`.
std::uint32_t extremeVertex(const Mesh& m, std::uint32_t material, const Vec3f& axis) {
  std::uint32_t best = kNoIndex;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (material != kNoIndex && m.faceMaterial[f] != material) continue;
    for (std::uint32_t c = m.faceStart[f]; c < m.faceStart[f + 1]; ++c) {
      const std::uint32_t v = m.cornerPosition[c];
      if (best == kNoIndex || m.positions[v].dot(axis) > m.positions[best].dot(axis)) best = v;
    }
  }
  return best;
}

TEST(VertexNormalsData, IctHeadNormalsPointOutward) {
  const Mesh& m = ictNeutral();
  ASSERT_EQ(m.vertexCount(), 26719u);
  const std::vector<Vec3f> n = vertexNormals(m);
  for (const Vec3f& v : n) ASSERT_NEAR(v.norm(), 1.0f, 1e-5f);
  // The ICT head looks along +z with +y up (checked: the nose tip is the largest z, 13.09 cm).
  const std::uint32_t face = materialIndex(m, "M_Face");
  const std::uint32_t back = materialIndex(m, "M_BackHead");
  const std::uint32_t noseTip = extremeVertex(m, face, Vec3f::UnitZ());
  EXPECT_GT(n[noseTip].z(), 0.95f) << "nose tip";
  const std::uint32_t crown = extremeVertex(m, kNoIndex, Vec3f::UnitY());
  EXPECT_GT(n[crown].y(), 0.9f) << "top of the head";
  const std::uint32_t occiput = extremeVertex(m, back, -Vec3f::UnitZ());
  EXPECT_LT(n[occiput].z(), -0.8f) << "back of the head";
  // Most skin corners face away from the head's centre; M_Face also holds the mouth bag and the
  // eye sockets, which face inwards, so the measured share is 69% (flipped normals give 31%).
  Vec3f centre = Vec3f::Zero();
  for (const Vec3f& p : m.positions) centre += p;
  centre /= static_cast<float>(m.vertexCount());
  std::size_t away = 0, skin = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.faceMaterial[f] != face && m.faceMaterial[f] != back) continue;
    for (std::uint32_t c = m.faceStart[f]; c < m.faceStart[f + 1]; ++c) {
      const std::uint32_t v = m.cornerPosition[c];
      ++skin;
      away += n[v].dot(m.positions[v] - centre) > 0.0f ? 1 : 0;
    }
  }
  const double awayFraction = static_cast<double>(away) / static_cast<double>(skin);
  std::printf("ICT skin corners facing away from the centre: %.1f%%\n", 100.0 * awayFraction);
  EXPECT_GT(awayFraction, 0.6);
  // Forehead band: normals lean towards the viewer.
  int forward = 0, total = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.faceMaterial[f] != face) continue;
    for (std::uint32_t c = m.faceStart[f]; c < m.faceStart[f + 1]; ++c) {
      const Vec3f& p = m.positions[m.cornerPosition[c]];
      if (p.y() > 7.0f && p.y() < 10.0f && std::abs(p.x()) < 3.0f && p.z() > 8.0f) {
        ++total;
        forward += n[m.cornerPosition[c]].z() > 0.5f ? 1 : 0;
      }
    }
  }
  ASSERT_GT(total, 50);
  EXPECT_EQ(forward, total);
}

TEST(VertexNormalsData, LeePerrySmithMatchesTheScansOwnNormals) {
  // The scan ships smooth per-vertex normals (one per position): ours should agree closely.
  const Mesh& m = leePerrySmith();
  ASSERT_EQ(m.vertexCount(), 8844u);
  ASSERT_TRUE(m.hasNormals());
  const std::vector<Vec3f> n = vertexNormals(m);
  double sum = 0.0;
  std::size_t agree = 0;
  for (std::size_t c = 0; c < m.cornerCount(); ++c) {
    const float d = n[m.cornerPosition[c]].dot(m.normals[m.cornerNormal[c]].normalized());
    sum += d;
    agree += d > 0.9f ? 1 : 0;
  }
  const double mean = sum / static_cast<double>(m.cornerCount());
  std::printf("Lee Perry-Smith: mean cos(ours, file) = %.5f, %.2f%% of corners within 25.8 deg\n", mean,
              100.0 * static_cast<double>(agree) / static_cast<double>(m.cornerCount()));
  EXPECT_GT(mean, 0.98);
  EXPECT_GT(static_cast<double>(agree), 0.97 * static_cast<double>(m.cornerCount()));
}

}  // namespace
}  // namespace ira::mesh
