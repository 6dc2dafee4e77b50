// Ambient SSS from SH (notes 3135-3163) on the GPU: the forward pass reads the baked per-vertex
// SH4 transmittance (bake::vertexShTransmittance) through mesh_forward_skin.vert and adds
// probeScale * albedo / pi * colour * strength * sum L_i c_i. Checked against the CPU
// bake::ambientShTransmittance at sampled pixels of a thin, ear-like ellipsoid lit by a probe
// from behind; off, or a mesh without SH data, is bit-identical to the plain render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "ira/bake/sh_transmittance.h"
#include "ira/mesh/triangulate.h"
#include "ira/render/environment_probe.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/cube_map.h"
#include "test_meshes.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using SkinAmbientSssTest = test::VulkanTest;

constexpr std::uint32_t kSize = 96;
constexpr float kRadiusCm = 3.0f;     // in x and y
constexpr float kHalfThickCm = 0.15f; // in z: 0.3 cm through the middle, thinner to the rim
const Vec3f kAlbedo(0.8f, 0.6f, 0.5f);
const Vec3f kColor(1.0f, 0.3f, 0.1f);
constexpr float kStrength = 0.75f;

// A flattened UV sphere (an ellipsoid, "ear-like": thin in z) with its exact normals.
mesh::Mesh thinEllipsoid() {
  mesh::Mesh m = test::uvSphere(1.0f, 48, 24);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3f p = m.positions[i];
    m.positions[i] = Vec3f(kRadiusCm * p.x(), kRadiusCm * p.y(), kHalfThickCm * p.z());
    m.normals[i] = Vec3f(p.x() / kRadiusCm, p.y() / kRadiusCm, p.z() / kHalfThickCm).normalized();
  }
  return m;
}

// Radiance mostly from behind the ellipsoid (-z; the camera is at +z), warm, with a side term.
shading::CubeMap backLitSky() {
  constexpr int kFace = 16;
  shading::CubeMap sky = shading::makeCubeMap(kFace, 3);
  for (int f = 0; f < 6; ++f) {
    for (int y = 0; y < kFace; ++y) {
      for (int x = 0; x < kFace; ++x) {
        const Vec3f d = shading::cubeDirection(f, (x + 0.5f) / kFace, (y + 0.5f) / kFace);
        const float back = std::max(-d.z(), 0.0f);
        sky.faces[f].at(x, y, 0) = 0.05f + 4.0f * back * back + 0.5f * std::max(d.x(), 0.0f);
        sky.faces[f].at(x, y, 1) = 0.05f + 3.0f * back * back;
        sky.faces[f].at(x, y, 2) = 0.05f + 2.0f * back * back;
      }
    }
  }
  return sky;
}

EnvironmentProbeParams smallProbe() {
  EnvironmentProbeParams params;
  params.faceSize = 16;
  params.mipCount = 5;
  params.sampleCount = 16;
  params.lutSize = 16;
  params.lutSamples = 16;
  params.intensity = 2.0f;
  return params;
}

FrameInput frameInput() {
  FrameInput input;
  input.camera.position = {0, 0, 16};
  input.camera.target = {0, 0, 0};
  input.camera.nearCm = 4;
  input.camera.farCm = 40;
  return input;
}

Affine3f modelTransform() {
  Affine3f t = Affine3f::Identity();
  t.rotate(Eigen::AngleAxisf(0.45f, Vec3f::UnitY()));
  t.rotate(Eigen::AngleAxisf(-0.2f, Vec3f::UnitX()));
  return t;
}

// The front-most hit of the ray through pixel (x, y) with the render triangles of `tris`
// (object space, transformed by `model`): the SH4 interpolated there, rotated to world.
struct Hit {
  bake::Sh4 c;
};
std::optional<Hit> shAtPixel(const mesh::IndexedTriangles& tris, const std::vector<bake::Sh4>& sh,
                             const Affine3f& model, const Camera& camera, int x, int y) {
  const Mat4f inverse = (camera.projectionMatrix(1.0f) * camera.viewMatrix()).inverse();
  const float ndcX = (float(x) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const float ndcY = (float(y) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const Vec4f nearPoint = inverse * Vec4f(ndcX, ndcY, 0.0f, 1.0f);
  const Vec4f farPoint = inverse * Vec4f(ndcX, ndcY, 1.0f, 1.0f);
  const Affine3f toObject = model.inverse();
  const Vec3d origin = (toObject * Vec3f(nearPoint.head<3>() / nearPoint.w())).cast<double>();
  const Vec3d dir =
      ((toObject * Vec3f(farPoint.head<3>() / farPoint.w())).cast<double>() - origin).normalized();
  double best = 1e30;
  std::optional<Hit> hit;
  for (std::size_t t = 0; t < tris.triangleCount(); ++t) {
    const std::uint32_t i0 = tris.indices[3 * t], i1 = tris.indices[3 * t + 1],
                        i2 = tris.indices[3 * t + 2];
    const Vec3d a = tris.positions[i0].cast<double>(), b = tris.positions[i1].cast<double>(),
                c = tris.positions[i2].cast<double>();
    const Vec3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Vec3d s = origin - a;
    const double u = s.dot(p) / det;
    const Vec3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    const double dist = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= best) continue;
    best = dist;
    Hit h;
    for (int k = 0; k < 4; ++k) {
      h.c[k] = float((1 - u - v) * sh[tris.sourceVertex[i0]][k] + u * sh[tris.sourceVertex[i1]][k] +
                     v * sh[tris.sourceVertex[i2]][k]);
    }
    hit = h;
  }
  if (!hit) return hit;
  // Band 1 (y, z, x) is a vector: rotate it as the model does.
  const Vec3f band1 = model.linear() * Vec3f(hit->c[3], hit->c[1], hit->c[2]);
  hit->c = {hit->c[0], band1.y(), band1.z(), band1.x()};
  return hit;
}

struct Renders {
  image::Image plain, off, sh1, sh4;
};

TEST_F(SkinAmbientSssTest, AmbientSssMatchesTheCpuShProductAndOffIsBitIdentical) {
  const mesh::Mesh ear = thinEllipsoid();
  bake::ShTransmittanceParams bakeParams;
  bakeParams.directionCount = 256;
  bakeParams.scalePerCm = 3.0f;  // the artistic scale of the ear images (docs/shadows.md)
  const std::vector<bake::Sh4> sh = bake::vertexShTransmittance(ear, bakeParams).coefficients;
  ASSERT_EQ(sh.size(), ear.vertexCount());
  const EnvironmentProbe probe = makeEnvironmentProbe(backLitSky(), smallProbe());

  Material material;
  material.albedo = kAlbedo;
  material.specularScale = 0.0f;
  material.transmittanceColor = kColor;
  Material withSh = material;
  withSh.shTransmittance = sh;
  withSh.ambientSssStrength = kStrength;

  auto render = [&](const Material& m, const SkinSettings& skin) -> image::Image {
    auto renderer = Renderer::create(ctx(), {kSize, kSize});
    EXPECT_TRUE(renderer) << renderer.error().message();
    EXPECT_TRUE((*renderer)->addMesh(ear, m, modelTransform()));
    EXPECT_TRUE((*renderer)->setEnvironment(probe));
    FrameInput input = frameInput();
    input.skin = skin;
    EXPECT_TRUE((*renderer)->render(input));
    auto hdr = (*renderer)->readHdr();
    EXPECT_TRUE(hdr);
    // Every pixel the Z pre-pass covered is shaded by the forward pass (its vertex stage is
    // mesh_forward_skin.vert, the pre-pass's mesh_forward.vert: same depth).
    auto depth = (*renderer)->readDepth();
    EXPECT_TRUE(depth);
    int uncovered = 0;
    for (int y = 0; y < int(kSize); ++y) {
      for (int x = 0; x < int(kSize); ++x) {
        if (depth->at(x, y, 0) < 1.0f && !(hdr->at(x, y, 3) > 0.0f)) ++uncovered;
      }
    }
    EXPECT_EQ(uncovered, 0);
    return *hdr;
  };
  SkinSettings on;
  SkinSettings off = on;
  off.ambientSss = false;
  SkinSettings sh1 = on;
  sh1.ambientSssBands = 1;
  Renders r;
  r.plain = render(material, on);  // no SH data: nothing to add
  r.off = render(withSh, off);
  r.sh4 = render(withSh, on);
  r.sh1 = render(withSh, sh1);

  // Off (and a mesh without data) = the plain render, bit for bit.
  ASSERT_EQ(r.plain.values().size(), r.off.values().size());
  EXPECT_TRUE(std::equal(r.plain.values().begin(), r.plain.values().end(), r.off.values().begin()));

  const mesh::IndexedTriangles tris = mesh::toIndexedTriangles(ear);
  const Camera camera = frameInput().camera;
  const Affine3f model = modelTransform();
  const std::vector<Vec3f> radiance(probe.sh.begin(), probe.sh.end());
  int sampled = 0;
  double maxRel[2] = {0, 0};
  double meanAdded[2] = {0, 0};
  for (int y = 8; y < int(kSize); y += 8) {
    for (int x = 8; x < int(kSize); x += 8) {
      // Interior pixels only (the 4 neighbours hit too): no silhouette coverage effects.
      const auto hit = shAtPixel(tris, sh, model, camera, x, y);
      if (!hit || !shAtPixel(tris, sh, model, camera, x - 1, y) ||
          !shAtPixel(tris, sh, model, camera, x + 1, y) ||
          !shAtPixel(tris, sh, model, camera, x, y - 1) ||
          !shAtPixel(tris, sh, model, camera, x, y + 1)) {
        continue;
      }
      ++sampled;
      for (int b = 0; b < 2; ++b) {
        const Vec3f transmitted =
            bake::ambientShTransmittance(hit->c, radiance, b + 1).cwiseMax(Vec3f::Zero());
        const image::Image& img = b == 0 ? r.sh1 : r.sh4;
        for (int ch = 0; ch < 3; ++ch) {
          const double expected = probe.intensity * kAlbedo[ch] / kPi * kColor[ch] * kStrength *
                                  transmitted[ch];
          const double added = double(img.at(x, y, ch)) - double(r.off.at(x, y, ch));
          EXPECT_NEAR(added, expected, 0.01 * std::abs(expected) + 2e-3)
              << "bands " << b + 1 << " pixel " << x << "," << y << " channel " << ch;
          if (ch == 0) meanAdded[b] += added;
          if (std::abs(expected) > 0.05) {
            maxRel[b] = std::max(maxRel[b], std::abs(added - expected) / std::abs(expected));
          }
        }
      }
    }
  }
  std::printf("ambient SSS: %d sampled pixels; mean added red SH1 %.4f SH4 %.4f cd/m^2; max rel "
              "error SH1 %.2e SH4 %.2e\n",
              sampled, meanAdded[0] / std::max(sampled, 1), meanAdded[1] / std::max(sampled, 1),
              maxRel[0], maxRel[1]);
  EXPECT_GE(sampled, 20);
  // Lit from behind, the transmitted light is substantial, and SH4 (directional) differs from SH1.
  EXPECT_GT(meanAdded[1] / sampled, 0.05);
  EXPECT_GT(std::abs(meanAdded[1] - meanAdded[0]) / sampled, 0.005);
}

TEST_F(SkinAmbientSssTest, WrongTableSizeIsAnError) {
  auto renderer = Renderer::create(ctx(), {16, 16});
  ASSERT_TRUE(renderer);
  const mesh::Mesh ear = thinEllipsoid();
  std::vector<bake::Sh4> tooShort(ear.vertexCount() - 1);
  Material material;
  material.shTransmittance = tooShort;
  auto added = (*renderer)->addMesh(ear, material);
  ASSERT_FALSE(added);
  EXPECT_NE(added.error().message().find("shTransmittance"), std::string::npos);
}

}  // namespace
}  // namespace ira::render
