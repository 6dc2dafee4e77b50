// The tear film's wetness blendshape (deform/tear_film_blend.h): one film instance blended on the
// GPU between a dry state touching the surface (the soft particle fades it out) and a wet state
// above it (the film covers and blurs what lies behind); half wet lies in between.
#include "ira/render/deform/tear_film_blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ira/render/passes/transparency_pass.h"
#include "ira/render/renderer.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using EyeWetnessTest = test::VulkanTest;

constexpr std::uint32_t kSize = 96;

// A quad in the plane z = `z`, x in [x0, x1], y in [-4, 4], facing +z.
mesh::Mesh quad(float x0, float x1, float z) {
  mesh::Mesh m;
  m.positions = {{x0, -4, z}, {x1, -4, z}, {x1, 4, z}, {x0, 4, z}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.normals = {{0, 0, 1}};
  m.addFace({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 0, 0, 0});
  return m;
}

image::Image stripes() {
  image::Image map(64, 64, 3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      for (int c = 0; c < 3; ++c) map.at(x, y, c) = (x / 2) % 2 == 0 ? 0.2f : 0.8f;
    }
  }
  return map;
}

// Standard deviation of the luminance over the right third, middle rows (under the film).
double contrast(const image::Image& hdr) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = int(kSize) / 2 - 10; y < int(kSize) / 2 + 10; ++y) {
    for (int x = 2 * int(kSize) / 3; x < int(kSize) - 8; ++x) {
      const double v = hdr.at(x, y, 1);
      sum += v;
      sum2 += v * v;
      ++n;
    }
  }
  const double mean = sum / n;
  return std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
}

TEST_F(EyeWetnessTest, OneFilmInstanceBlendsBetweenDryAndWet) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer);
  Renderer& r = **renderer;
  const image::Image map = stripes();
  Material background;
  background.albedoMap = &map;
  background.specularScale = 0.0f;
  ASSERT_TRUE(r.addMesh(quad(-4, 4, 0), background));
  const mesh::Mesh wet = quad(0, 4, 1.0f);                   // 1 cm above the stripes
  const std::vector<Vec3f> dry = quad(0, 4, 0.01f).positions;  // touching them
  Material film;
  film.tearFilm = true;
  auto index = r.addMesh(wet, film);
  ASSERT_TRUE(index);
  auto blend = TearFilmBlend::create(ctx(), wet, dry, r.gpuMesh(*index));
  ASSERT_TRUE(blend) << blend.error().message();
  TearFilmBlend* b = blend->get();
  r.addComputeStep([b](VkCommandBuffer cmd) { b->record(cmd); });
  auto* pass = dynamic_cast<TransparencyPass*>(r.passes().find("transparency"));
  ASSERT_NE(pass, nullptr);
  pass->params().softness = 1.0f;  // cm: the half-wet film (0.505 cm up) has coverage ~0.5
  pass->params().opacity = 1.0f;
  pass->params().blurRadius = 4.0f;
  FrameInput input;
  input.camera.position = {0, 0, 20};
  input.camera.target = {0, 0, 0};
  input.camera.verticalFovDegrees = 22.0f;
  input.camera.nearCm = 1.0f;
  input.camera.farCm = 100.0f;
  input.ambient = Vec3f::Ones();
  double c[3];
  const float wetness[3] = {0.0f, 0.5f, 1.0f};
  for (int i = 0; i < 3; ++i) {
    b->setWetness(wetness[i]);
    ASSERT_TRUE(r.render(input));
    c[i] = contrast(*r.readHdr());
  }
  r.clearComputeSteps();
  // Without the film at all: the plain stripes' contrast.
  r.setVisible(*index, false);
  ASSERT_TRUE(r.render(input));
  const double plain = contrast(*r.readHdr());
  std::printf("stripe contrast under one blended film: plain %.3f, dry %.3f, half %.3f, wet %.3f\n",
              plain, c[0], c[1], c[2]);
  ASSERT_GT(plain, 0.1);
  EXPECT_NEAR(c[0], plain, 0.1 * plain);  // dry: drained onto the surface, faded out
  EXPECT_LT(c[2], 0.5 * plain);           // wet: covers and blurs
  EXPECT_LT(c[1], c[0] - 0.05 * plain);   // half wet lies in between
  EXPECT_GT(c[1], c[2] + 0.05 * plain);
  EXPECT_FLOAT_EQ(b->wetness(), 1.0f);
  b->setWetness(3.0f);
  EXPECT_FLOAT_EQ(b->wetness(), 1.0f);  // clamped
}

TEST_F(EyeWetnessTest, DryingDeltaHoldsOnlyTheMovingVertices) {
  const std::vector<Vec3f> wet = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  const std::vector<Vec3f> dry = {{0, 0, 0}, {1, 0, 1}, {2, 0, 0.5f}};
  const face::SparseDelta delta = TearFilmBlend::dryingDelta(wet, dry);
  ASSERT_EQ(delta.vertices.size(), 2u);
  EXPECT_EQ(delta.vertices[0], 0u);
  EXPECT_EQ(delta.vertices[1], 2u);
  EXPECT_FLOAT_EQ(delta.offsets[1].z(), -0.5f);
  mesh::Mesh m = quad(0, 1, 0);
  auto renderer = Renderer::create(ctx(), {16, 16});
  ASSERT_TRUE(renderer);
  auto index = (*renderer)->addMesh(m);
  ASSERT_TRUE(index);
  const std::vector<Vec3f> wrong(3, Vec3f::Zero());
  EXPECT_FALSE(TearFilmBlend::create(ctx(), m, wrong, (*renderer)->gpuMesh(*index)));
}

}  // namespace
}  // namespace ira::render
