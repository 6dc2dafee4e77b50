// Run-time stress-driven detail (docs/stress.md): a flat patch deformed on the GPU, compressed in
// x on its left third and stretched on its right third. GpuStressDeformer measures the
// edge-length stress of the deformed positions every frame and scatters it to the render
// vertices; the forward pass blends the rest / compression / stretch map sets by it. With solid
// red / green / blue albedo sets the albedo target shows the blend weights directly, which must
// match the CPU reference (shading::stressBlendWeights of the CPU edge-length stress).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "ira/mesh/adjacency.h"
#include "ira/mesh/triangulate.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/deform/gpu_stress_deformer.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/stress_blend.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "stress_data.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using StressRenderTest = test::VulkanTest;

constexpr std::uint32_t kWidth = 128, kHeight = 64;
constexpr int kQuadsX = 24, kQuadsY = 8;  // 0.25 cm quads over [-3, 3] x [-1, 1]
constexpr float kCompress = 0.8f, kStretch = 1.25f;

// Flat patch in z = 0 facing +z, u along +x, v along +y.
mesh::Mesh patch() {
  mesh::Mesh m;
  for (int j = 0; j <= kQuadsY; ++j) {
    for (int i = 0; i <= kQuadsX; ++i) {
      const float x = -3.0f + 6.0f * float(i) / kQuadsX, y = -1.0f + 2.0f * float(j) / kQuadsY;
      m.positions.emplace_back(x, y, 0.0f);
      m.normals.push_back(Vec3f::UnitZ());
      m.uvs.emplace_back((x + 3.0f) / 6.0f, (y + 1.0f) / 2.0f);
    }
  }
  auto at = [](int i, int j) { return std::uint32_t(j * (kQuadsX + 1) + i); };
  for (int j = 0; j < kQuadsY; ++j) {
    for (int i = 0; i < kQuadsX; ++i) {
      const std::vector<std::uint32_t> f = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      m.addFace(f, f, f);
    }
  }
  return m;
}

// x < -1 compressed by kCompress, x > 1 stretched by kStretch, identity between.
float deformX(float x) {
  if (x < -1.0f) return -1.0f + (x + 1.0f) * kCompress;
  if (x > 1.0f) return 1.0f + (x - 1.0f) * kStretch;
  return x;
}

std::vector<Vec3f> deformed(const mesh::Mesh& m) {
  std::vector<Vec3f> out = m.positions;
  for (Vec3f& p : out) p.x() = deformX(p.x());
  return out;
}

// CPU edge-length stress ln(mean |p_u - p_v| / mean |r_u - r_v|) over the one-ring.
std::vector<float> cpuStress(const mesh::Mesh& m, const std::vector<Vec3f>& posed) {
  const mesh::Adjacency adj = mesh::computeAdjacency(m);
  std::vector<float> out(m.vertexCount(), 0.0f);
  for (std::uint32_t v = 0; v < m.vertexCount(); ++v) {
    double rest = 0.0, now = 0.0;
    for (std::uint32_t k = adj.neighbourStart[v]; k < adj.neighbourStart[v + 1]; ++k) {
      const std::uint32_t u = adj.neighbours[k];
      rest += (m.positions[u] - m.positions[v]).norm();
      now += (posed[u] - posed[v]).norm();
    }
    out[v] = static_cast<float>(std::log(now / rest));
  }
  return out;
}

image::Image solid(const Vec3f& value) {
  image::Image img(4, 4, 3);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = value[c];
    }
  }
  return img;
}

struct StressScene {
  mesh::Mesh mesh = patch();
  image::Image flat = solid({0.5f, 0.5f, 1.0f});
  image::Image red = solid({1, 0, 0}), green = solid({0, 1, 0}), blue = solid({0, 0, 1});
  image::Image ramp, zero, raised;  // the parallax test's albedo (r = u) and displacement sets
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<GpuMeshDeformer> deformer;
  std::unique_ptr<GpuStressDeformer> stress;
  Buffer positions;
  FrameInput input;
};

// The patch with red / green / blue albedo sets; `range` log units give the full sets.
void makeScene(VulkanContext& ctx, StressScene& s, float range,
               const std::function<void(StressScene&, Material&)>& tweak = {}) {
  Material material;
  material.albedo = Vec3f::Ones();
  material.specularScale = 0.0f;
  material.stress.normal = {&s.flat, &s.flat, &s.flat};
  material.stress.albedo = {&s.red, &s.green, &s.blue};
  material.stress.compressionRange = range;
  material.stress.stretchRange = range;
  if (tweak) tweak(s, material);
  auto renderer = Renderer::create(ctx, {kWidth, kHeight});
  ASSERT_TRUE(renderer) << renderer.error().message();
  s.renderer = std::move(*renderer);
  auto instance = s.renderer->addMesh(s.mesh, material);
  ASSERT_TRUE(instance) << instance.error().message();
  auto deformer = GpuMeshDeformer::create(ctx, s.mesh, s.renderer->gpuMesh(*instance));
  ASSERT_TRUE(deformer);
  s.deformer = std::move(*deformer);
  auto stress = GpuStressDeformer::create(ctx, s.mesh, s.renderer->stressBuffer(*instance));
  ASSERT_TRUE(stress) << stress.error().message();
  s.stress = std::move(*stress);
  const std::vector<Vec3f> posed = deformed(s.mesh);
  std::vector<float> flat;
  for (const Vec3f& p : posed) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  auto buffer = createBuffer(ctx, flat.size() * sizeof(float),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUsage::kGpuOnly);
  ASSERT_TRUE(buffer);
  s.positions = *buffer;
  ASSERT_TRUE(uploadBuffer(ctx, s.positions, std::as_bytes(std::span(flat))));
  s.renderer->addComputeStep([&s](VkCommandBuffer cmd) {
    s.deformer->record(cmd, s.positions);
    s.stress->record(cmd, s.positions);
  });
  s.input.camera.position = {0.45f, 0.0f, 20.0f};
  s.input.camera.target = {0.45f, 0.0f, 0.0f};
  s.input.camera.verticalFovDegrees = 20.0f;
  s.input.camera.nearCm = 5.0f;
  s.input.camera.farCm = 50.0f;
  s.input.ambient = Vec3f::Ones();
}

void destroyScene(VulkanContext& ctx, StressScene& s) {
  ctx.waitIdle();
  s.renderer->clearComputeSteps();
  s.stress.reset();
  s.deformer.reset();
  destroyBuffer(ctx, s.positions);
  s.renderer.reset();
}

// The mean albedo-target colour over 3x3 pixels around the world point (x, y, 0).
Vec3f albedoAt(const StressScene& s, const image::Image& albedo, float x, float y) {
  const Mat4f vp = s.input.camera.projectionMatrix(float(kWidth) / float(kHeight)) * s.input.camera.viewMatrix();
  const Vec4f clip = vp * Vec4f(x, y, 0.0f, 1.0f);
  const int px = static_cast<int>((clip.x() / clip.w() * 0.5f + 0.5f) * kWidth);
  const int py = static_cast<int>((clip.y() / clip.w() * 0.5f + 0.5f) * kHeight);
  Vec3f sum = Vec3f::Zero();
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int c = 0; c < 3; ++c) sum[c] += albedo.at(px + dx, py + dy, c);
    }
  }
  return sum / 9.0f;
}

// The centres of the compressed, rest and stretched thirds (rest x -2, 0, 2), deformed, and the
// CPU stress of the vertex there (its one-ring lies inside the third).
struct Probe {
  float x;
  std::uint32_t vertex;
};
std::vector<Probe> probes() {
  const std::uint32_t row = (kQuadsY / 2) * (kQuadsX + 1);
  return {{deformX(-2.0f), row + 4}, {0.0f, row + 12}, {deformX(2.0f), row + 20}};
}

TEST_F(StressRenderTest, BlendWeightsMatchTheCpuReference) {
  constexpr float kRange = 0.2f;  // partial weights: ~0.53 compression, ~0.59 stretch
  StressScene s;
  makeScene(ctx(), s, kRange);
  ASSERT_TRUE(s.renderer->render(s.input));
  auto albedo = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(albedo);
  const std::vector<float> stress = cpuStress(s.mesh, deformed(s.mesh));
  const char* names[] = {"compressed", "rest", "stretched"};
  int i = 0;
  for (const Probe& p : probes()) {
    const Vec3f expected = shading::stressBlendWeights(stress[p.vertex], 1.0f / kRange, 1.0f / kRange);
    const Vec3f got = albedoAt(s, *albedo, p.x, 0.0f);
    std::printf("%-10s stress %+.4f  CPU weights (%.3f %.3f %.3f)  GPU (%.3f %.3f %.3f)\n", names[i++],
                stress[p.vertex], expected.x(), expected.y(), expected.z(), got.x(), got.y(), got.z());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2.5f / 255.0f) << names[i - 1] << " channel " << c;
  }
  // The weights are partial, so the remap (range) is what the GPU applied.
  EXPECT_GT(shading::stressBlendWeights(stress[probes()[0].vertex], 1 / kRange, 1 / kRange).y(), 0.3f);
  EXPECT_LT(shading::stressBlendWeights(stress[probes()[0].vertex], 1 / kRange, 1 / kRange).y(), 0.8f);
  destroyScene(ctx(), s);
}

// The rest dead zone: the GPU shrinks the vertex stress by it and the gains become 1 / (range -
// dead zone), as the CPU reference does; weights drop from ~0.53 / ~0.59 to ~0.37 / ~0.46.
TEST_F(StressRenderTest, DeadZoneShrinksTheStressBeforeTheBlend) {
  constexpr float kRange = 0.2f, kDeadZone = 0.05f;
  StressScene s;
  makeScene(ctx(), s, kRange, [](StressScene&, Material& m) { m.stress.deadZone = kDeadZone; });
  ASSERT_TRUE(s.renderer->render(s.input));
  auto albedo = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(albedo);
  const std::vector<float> stress = cpuStress(s.mesh, deformed(s.mesh));
  const float gain = 1.0f / (kRange - kDeadZone);
  for (const Probe& p : probes()) {
    const Vec3f expected = shading::stressBlendWeights(stress[p.vertex], gain, gain, kDeadZone);
    const Vec3f plain = shading::stressBlendWeights(stress[p.vertex], 1.0f / kRange, 1.0f / kRange);
    const Vec3f got = albedoAt(s, *albedo, p.x, 0.0f);
    std::printf("stress %+.4f  dead-zone weights (%.3f %.3f %.3f)  GPU (%.3f %.3f %.3f)  without (%.3f %.3f %.3f)\n",
                stress[p.vertex], expected.x(), expected.y(), expected.z(), got.x(), got.y(), got.z(), plain.x(),
                plain.y(), plain.z());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2.5f / 255.0f) << "channel " << c;
    if (std::abs(stress[p.vertex]) > kDeadZone) {
      EXPECT_GT((plain - expected).norm(), 0.1f);
    }
  }
  destroyScene(ctx(), s);
}

TEST_F(StressRenderTest, CompressedShowsTheCompressionSetAndStretchedTheStretchSet) {
  StressScene s;
  makeScene(ctx(), s, 0.05f);  // saturated: |stress| > 0.1 everywhere off the rest third
  ASSERT_TRUE(s.renderer->render(s.input));
  auto albedo = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(albedo);
  const std::vector<Probe> p = probes();
  const Vec3f compressed = albedoAt(s, *albedo, p[0].x, 0.0f), rest = albedoAt(s, *albedo, p[1].x, 0.0f),
              stretched = albedoAt(s, *albedo, p[2].x, 0.0f);
  EXPECT_TRUE(compressed.isApprox(Vec3f(0, 1, 0), 1e-2f)) << compressed.transpose();
  EXPECT_TRUE(rest.isApprox(Vec3f(1, 0, 0), 1e-2f)) << rest.transpose();
  EXPECT_TRUE(stretched.isApprox(Vec3f(0, 0, 1), 1e-2f)) << stretched.transpose();
  // Blend off: the rest set everywhere.
  ASSERT_TRUE(s.renderer->setStressEnabled(0, false));
  ASSERT_TRUE(s.renderer->render(s.input));
  auto off = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(off);
  for (const Probe& q : p) EXPECT_TRUE(albedoAt(s, *off, q.x, 0.0f).isApprox(Vec3f(1, 0, 0), 1e-2f));
  destroyScene(ctx(), s);
}

TEST_F(StressRenderTest, EveryRenderVertexGetsItsSourceVertexStress) {
  StressScene s;
  makeScene(ctx(), s, 0.1f);
  ASSERT_TRUE(s.renderer->render(s.input));
  auto bytes = readbackBuffer(ctx(), s.renderer->stressBuffer(0));
  ASSERT_TRUE(bytes);
  std::vector<float> values(bytes->size() / sizeof(float));
  std::memcpy(values.data(), bytes->data(), values.size() * sizeof(float));
  const std::vector<float> expected = cpuStress(s.mesh, deformed(s.mesh));
  const mesh::IndexedTriangles tris = mesh::toIndexedTriangles(s.mesh);
  ASSERT_GE(values.size(), gpu::kStressHeaderFloats + tris.vertexCount());
  EXPECT_FLOAT_EQ(values[0], 10.0f);  // header: gains 1 / 0.1, has maps, parallax off (no maps)
  EXPECT_FLOAT_EQ(values[2], 1.0f);
  EXPECT_FLOAT_EQ(values[3], 0.0f);
  float maxDiff = 0.0f;
  for (std::size_t w = 0; w < tris.vertexCount(); ++w) {
    maxDiff = std::max(maxDiff, std::abs(values[gpu::kStressHeaderFloats + w] - expected[tris.sourceVertex[w]]));
  }
  EXPECT_LT(maxDiff, 1e-5f);
  destroyScene(ctx(), s);
}

// Parallax offset mapping by the displacement sets: the stretch set is raised by kRaise cm, the
// albedo is the ramp r = u in every set. Seen obliquely, the stretched third shows the texel
// shifted towards the viewer by grad(u) . h (V - N (N.V)); the rest third is not shifted.
TEST_F(StressRenderTest, ParallaxShiftsTheStretchedLookupTowardsTheViewer) {
  constexpr float kRaise = 2.5f;
  constexpr int kRampWidth = 256;
  StressScene s;
  makeScene(ctx(), s, 0.05f, [&](StressScene& scene, Material& m) {
    scene.ramp = image::Image(kRampWidth, 4, 3, 0.0f);
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < kRampWidth; ++x) scene.ramp.at(x, y, 0) = (float(x) + 0.5f) / kRampWidth;
    }
    scene.zero = image::Image(4, 4, 1, 0.0f);
    scene.raised = image::Image(4, 4, 1, kRaise);
    m.stress.albedo = {&scene.ramp, &scene.ramp, &scene.ramp};
    m.stress.displacement = {&scene.zero, &scene.zero, &scene.raised};
  });
  s.input.camera.position = {10.0f, 0.0f, 20.0f};
  ASSERT_TRUE(s.renderer->render(s.input));
  auto albedo = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(albedo);
  auto restU = [](float x) {  // u of the deformed point (x, 0, 0)
    const float xr = x < -1.0f ? -1.0f + (x + 1.0f) / kCompress : x > 1.0f ? 1.0f + (x - 1.0f) / kStretch : x;
    return (xr + 3.0f) / 6.0f;
  };
  // Rest third: no shift.
  const float xRest = 0.0f;
  EXPECT_NEAR(albedoAt(s, *albedo, xRest, 0.0f).x(), restU(xRest), 0.01f);
  // Stretched third: V - N (N.V) = (V.x, V.y, 0); du/dx = 1 / (6 kStretch) there.
  const float xs = deformX(2.0f);
  const Vec3f v = (s.input.camera.position - Vec3f(xs, 0.0f, 0.0f)).normalized();
  const float shift = kRaise * v.x() / (6.0f * kStretch);
  const float got = albedoAt(s, *albedo, xs, 0.0f).x();
  std::printf("parallax: u %.4f, expected shifted %.4f (shift %.4f), rendered %.4f\n", restU(xs), restU(xs) + shift,
              shift, got);
  EXPECT_GT(shift, 0.1f);
  EXPECT_NEAR(got, restU(xs) + shift, 0.015f);
  // Blend off: no displacement difference, no shift.
  ASSERT_TRUE(s.renderer->setStressEnabled(0, false));
  ASSERT_TRUE(s.renderer->render(s.input));
  auto off = readbackToImage(ctx(), s.renderer->targets().albedo);
  ASSERT_TRUE(off);
  EXPECT_NEAR(albedoAt(s, *off, xs, 0.0f).x(), restU(xs), 0.01f);
  destroyScene(ctx(), s);
}

TEST(StressBlend, WeightsSplitByTheSignOfTheStressAndSumToOne) {
  EXPECT_TRUE(shading::stressBlendWeights(0.0f, 10.0f, 10.0f).isApprox(Vec3f(1, 0, 0)));
  EXPECT_TRUE(shading::stressBlendWeights(-0.05f, 10.0f, 5.0f).isApprox(Vec3f(0.5f, 0.5f, 0)));
  EXPECT_TRUE(shading::stressBlendWeights(0.05f, 10.0f, 5.0f).isApprox(Vec3f(0.75f, 0, 0.25f)));
  EXPECT_TRUE(shading::stressBlendWeights(-3.0f, 10.0f, 5.0f).isApprox(Vec3f(0, 1, 0)));  // clamped
  EXPECT_TRUE(shading::stressBlendWeights(3.0f, 10.0f, 5.0f).isApprox(Vec3f(0, 0, 1)));
  EXPECT_TRUE(shading::stressBlendWeights(0.3f, 0.0f, 0.0f).isApprox(Vec3f(1, 0, 0)));  // blend off
  const image::Image n = solid({0.5f, 0.5f, 1.0f});
  StressMaterial m;
  EXPECT_FLOAT_EQ(shading::stressHeader(m).params.z, 0.0f);  // no maps
  m.normal = {&n, &n, &n};
  m.compressionRange = 0.1f;
  m.stretchRange = 0.25f;
  gpu::StressHeader h = shading::stressHeader(m);
  EXPECT_FLOAT_EQ(h.params.x, 10.0f);
  EXPECT_FLOAT_EQ(h.params.y, 4.0f);
  EXPECT_FLOAT_EQ(h.params.z, 1.0f);
  EXPECT_FLOAT_EQ(h.params.w, 0.0f);  // parallax needs displacement maps
  m.displacement = {&n, &n, &n};
  m.enabled = false;
  h = shading::stressHeader(m);
  EXPECT_FLOAT_EQ(h.params.x, 0.0f);
  EXPECT_FLOAT_EQ(h.params.y, 0.0f);
  EXPECT_FLOAT_EQ(h.params.w, 1.0f);
  m.deadZone = 0.05f;
  m.enabled = true;
  h = shading::stressHeader(m);
  EXPECT_FLOAT_EQ(h.params.x, 20.0f);  // 1 / (0.1 - 0.05)
  EXPECT_FLOAT_EQ(h.params.y, 5.0f);   // 1 / (0.25 - 0.05)
  EXPECT_FLOAT_EQ(h.deadZone.x, 0.05f);
  EXPECT_FLOAT_EQ(h.deadZone.y, 0.05f);
  // Within the dead zone: rest; beyond it the weight rises from 0.
  EXPECT_TRUE(shading::stressBlendWeights(-0.04f, 20.0f, 5.0f, 0.05f).isApprox(Vec3f(1, 0, 0)));
  EXPECT_TRUE(shading::stressBlendWeights(-0.075f, 20.0f, 5.0f, 0.05f).isApprox(Vec3f(0.5f, 0.5f, 0)));
  EXPECT_TRUE(shading::stressBlendWeights(0.15f, 20.0f, 5.0f, 0.05f).isApprox(Vec3f(0.5f, 0, 0.5f)));
  m.deadZone = 0.1f;  // not below the compression range
  EXPECT_THROW((void)shading::stressHeader(m), ContractViolation);
  m.deadZone = 0.0f;
  m.stretchRange = 0.0f;
  EXPECT_THROW((void)shading::stressHeader(m), ContractViolation);
}

TEST_F(StressRenderTest, MeshesWithoutStressMapsHaveNoStressBuffer) {
  auto renderer = Renderer::create(ctx(), {32, 32});
  ASSERT_TRUE(renderer);
  ASSERT_TRUE((*renderer)->addMesh(patch()));
  EXPECT_THROW((void)(*renderer)->stressBuffer(0), ContractViolation);
  Material mismatched;
  const image::Image a = solid({0.5f, 0.5f, 1.0f}), b(8, 8, 3, 0.5f);
  mismatched.stress.normal = {&a, &a, &b};
  EXPECT_FALSE((*renderer)->addMesh(patch(), mismatched));
  Material partial;
  partial.stress.normal = {&a, &a, &a};
  partial.stress.albedo = {&a, nullptr, nullptr};
  EXPECT_FALSE((*renderer)->addMesh(patch(), partial));
}

}  // namespace
}  // namespace ira::render
