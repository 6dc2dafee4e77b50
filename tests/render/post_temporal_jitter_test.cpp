// Temporal supersampling of jittered effects (notes 3850-3870, issue 7): while SMAA T2x is on,
// the SSS blur's per-pixel axis rotation alternates by frame parity (FrameData::temporal), so
// two consecutive frames blur along different axes and their average - what the T2x resolve
// shows - is closer to the exact blur than either frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ira/render/passes/shadow_pass.h"
#include "ira/render/passes/smaa_pass.h"
#include "ira/render/passes/sss_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "shadow_test_scene.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using PostTemporalJitterTest = test::VulkanTest;
constexpr std::uint32_t kSize = 64;
constexpr float kDistance = 60.0f;  // cm, camera to the quad

// A 60x60 cm quad at z = 0 facing +z (covers the whole view), UVs 0..1.
mesh::Mesh wideQuad() {
  mesh::Mesh m;
  m.positions = {{-30, -30, 0}, {30, -30, 0}, {30, 30, 0}, {-30, 30, 0}};
  m.normals = {Vec3f::UnitZ(), Vec3f::UnitZ(), Vec3f::UnitZ(), Vec3f::UnitZ()};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.addFace({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3});
  return m;
}

TEST_F(PostTemporalJitterTest, SssAxesAlternateByFrameParityAndTheirAverageIsCloser) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  // An albedo step along the image diagonal x + y = const: the direction of the T2x jitter
  // (+-(1/4, -1/4) px), so the unblurred image is the same in both frame parities and every
  // difference between the blurred frames comes from the SSS axes.
  // (512 texels: far finer than the pixels, so the mipmapped edge has no texel staircase.)
  image::Image step(512, 512, 3);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      for (int c = 0; c < 3; ++c) step.at(x, y, c) = x + y < 512 ? 0.2f : 0.8f;
  Material material;
  material.albedo = Vec3f::Ones();
  material.albedoMap = &step;
  material.specularScale = 0.0f;
  material.sssStrength = 1.0f;
  ASSERT_TRUE((*renderer)->addMesh(wideQuad(), material));
  FrameInput input;
  input.camera.position = {0, 0, kDistance};
  input.camera.target = {0, 0, 0};
  input.camera.nearCm = 20;
  input.camera.farCm = 200;
  input.ambient = {2.0f, 2.0f, 2.0f};
  auto& graph = (*renderer)->passes();
  auto& sss = *dynamic_cast<SssPass*>(graph.find("sss"));
  sss.params().profile.wideRadiusCm = {2.0f, 1.2f, 0.8f};
  sss.params().profile.narrowRadius = 0.3f;
  sss.params().profile.narrowStrength = {0.4f, 0.5f, 0.6f};
  sss.params().jitter = SssJitter::kJittered;  // every tap on the per-pixel rotated axes
  sss.params().texturing = SssTexturing::kPostScatter;  // the albedo step is blurred
  graph.setEnabled("smaa", true);
  dynamic_cast<SmaaPass*>(graph.find("smaa"))->params().mode = SmaaMode::kT2x;
  // HDR of frame parities 0 and 1, without and with SSS.
  image::Image off[2], on[2];
  for (int frame = 0; frame < 8; ++frame) {
    const bool blurred = frame >= 4;
    sss.params().enabled = blurred;
    ASSERT_TRUE((*renderer)->render(input));
    auto hdr = (*renderer)->readHdr();
    ASSERT_TRUE(hdr);
    (blurred ? on : off)[frame & 1] = *hdr;
  }
  // The exact blur of a straight edge: the 1D kernel (the profile's marginal) along the edge
  // normal (1, 1) / sqrt(2), on the unblurred image.
  const shading::SssKernel& kernel = sss.kernel();
  const float pixelsPerCm =
      0.5f * input.camera.projectionMatrix(1.0f)(0, 0) / kDistance * float(kSize);
  auto sample = [&](const image::Image& image, float u, float v, int c) {
    u = std::clamp(u, 0.0f, float(kSize - 1));
    v = std::clamp(v, 0.0f, float(kSize - 1));
    const int x0 = std::min(int(u), int(kSize) - 2), y0 = std::min(int(v), int(kSize) - 2);
    const float fx = u - float(x0), fy = v - float(y0);
    return (1 - fy) * ((1 - fx) * image.at(x0, y0, c) + fx * image.at(x0 + 1, y0, c)) +
           fy * ((1 - fx) * image.at(x0, y0 + 1, c) + fx * image.at(x0 + 1, y0 + 1, c));
  };
  double unblurredChange = 0.0, blurredChange = 0.0;
  double error[2] = {0.0, 0.0}, errorAverage = 0.0;
  int count = 0;
  for (int y = 14; y < int(kSize) - 14; ++y) {
    for (int x = 14; x < int(kSize) - 14; ++x) {  // away from the image border
      if (std::abs(x + y - int(kSize)) > 12) continue;  // near the edge
      for (int c = 0; c < 3; ++c) {
        unblurredChange =
            std::max(unblurredChange, double(std::abs(off[0].at(x, y, c) - off[1].at(x, y, c))));
        blurredChange =
            std::max(blurredChange, double(std::abs(on[0].at(x, y, c) - on[1].at(x, y, c))));
        float exact = 0.0f;
        for (const shading::SssKernelTap& tap : kernel.taps) {
          const float d = tap.offsetCm * pixelsPerCm * 0.70710678f;
          exact += tap.weight[c] * sample(off[0], float(x) + d, float(y) + d, c);
        }
        const double e0 = on[0].at(x, y, c) - exact, e1 = on[1].at(x, y, c) - exact;
        error[0] += e0 * e0;
        error[1] += e1 * e1;
        errorAverage += 0.25 * (e0 + e1) * (e0 + e1);
        ++count;
      }
    }
  }
  const double rms0 = std::sqrt(error[0] / count), rms1 = std::sqrt(error[1] / count);
  const double rmsAverage = std::sqrt(errorAverage / count);
  std::printf("diagonal edge, largest change between the parities: unblurred %.5f, blurred "
              "%.5f\nSSS on jittered axes vs the exact edge blur (RMS): even frame %.5f, odd "
              "frame %.5f, their average %.5f\n",
              unblurredChange, blurredChange, rms0, rms1, rmsAverage);
  // The jitter alone changes the unblurred edge little (along it); the blurred frames differ
  // far more: they blur along different axes.
  EXPECT_LT(unblurredChange, 0.1);
  EXPECT_GT(blurredChange, 2.0 * unblurredChange);
  EXPECT_LT(rmsAverage, 0.8 * std::min(rms0, rms1));
}

// The transmittance's Poisson set (forward_shadows.glsl transmittanceRotation): with T2x on,
// fixed per pixel and turned by half a turn on odd frames. Two slabs of different thickness
// side by side; the 4-sample blur across their boundary is noisy per pixel; the reference is
// the 16-sample blur without T2x averaged over 8 frames (per-frame rotations).
TEST_F(PostTemporalJitterTest, TransmittanceRotationAlternatesAndTheAverageIsCloser) {
  constexpr std::uint32_t kShadowSize = 64;
  auto renderer = test::shadowTestRenderer(ctx(), kShadowSize);
  ASSERT_TRUE(renderer);
  Material m;
  m.albedo = Vec3f::Ones();
  m.specularScale = 0.0f;
  m.transmittanceColor = {1.0f, 0.5f, 0.25f};
  ASSERT_TRUE(renderer->addMesh(test::boxMesh({-10, -10, -0.08f}, {0, 10, 0}), m));
  ASSERT_TRUE(renderer->addMesh(test::boxMesh({0, -10, -0.25f}, {10, 10, 0}), m));
  auto& shadows = *dynamic_cast<ShadowPass*>(renderer->passes().find("shadows"));
  ShadowParams p;
  p.mapSize = 256;
  p.transmittance.mode = shading::TransmittanceMode::kMulti;
  p.transmittance.scalePerCm = 8.3f;
  p.transmittance.minThicknessCm = 0.05f;
  p.transmittanceBlurCm = 1.0f;
  FrameInput input;
  input.camera.position = {0, 0, 40};
  input.camera.target = {0, 0, 0};
  input.camera.nearCm = 10;
  input.camera.farCm = 100;
  gpu::GpuLight light = shading::makeDirectionalLight(Vec3f::UnitZ(), Vec3f::Ones(), 1000.0f);
  light.spotShadow.z = 0.0f;
  input.lights = {light};
  auto render = [&]() {
    EXPECT_TRUE(renderer->render(input));
    auto hdr = renderer->readHdr();
    EXPECT_TRUE(hdr);
    return hdr ? *hdr : image::Image();
  };
  // Reference: 16 samples, no T2x, mean of 8 frames.
  p.transmittance.sampleCount = 16;
  shadows.params() = p;
  image::Image reference = render();
  for (int f = 1; f < 8; ++f) {
    const image::Image frame = render();
    for (int y = 0; y < reference.height(); ++y)
      for (int x = 0; x < reference.width(); ++x)
        for (int c = 0; c < 3; ++c) reference.at(x, y, c) += frame.at(x, y, c);
  }
  // T2x, 4 samples: an even and the following odd frame.
  p.transmittance.sampleCount = 4;
  shadows.params() = p;
  auto& graph = renderer->passes();
  graph.setEnabled("smaa", true);
  dynamic_cast<SmaaPass*>(graph.find("smaa"))->params().mode = SmaaMode::kT2x;
  image::Image frames[2];
  for (int f = 0; f < 4; ++f) {
    image::Image frame = render();
    if (f >= 2) frames[f & 1] = frame;
  }
  // Compare columns near the slabs' boundary (x = 0 at the image centre), middle rows (the
  // T2x jitter moves the image by 1/4 px; the rows are uniform, the columns vary slowly).
  double error[2] = {0.0, 0.0}, errorAverage = 0.0, change = 0.0;
  int count = 0;
  for (int y = 16; y < 48; ++y) {
    for (int x = 24; x < 40; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double r = reference.at(x, y, c) / 8.0;
        const double e0 = frames[0].at(x, y, c) - r, e1 = frames[1].at(x, y, c) - r;
        error[0] += e0 * e0;
        error[1] += e1 * e1;
        errorAverage += 0.25 * (e0 + e1) * (e0 + e1);
        change = std::max(change, std::abs(e0 - e1));
        ++count;
      }
    }
  }
  const double rms0 = std::sqrt(error[0] / count), rms1 = std::sqrt(error[1] / count);
  const double rmsAverage = std::sqrt(errorAverage / count);
  std::printf("transmittance, 4 Poisson samples with T2x vs 16 samples (RMS cd/m^2): even %.4f, "
              "odd %.4f, their average %.4f; largest change between the frames %.3f\n",
              rms0, rms1, rmsAverage, change);
  EXPECT_GT(change, 0.5);  // different sample sets
  EXPECT_LT(rmsAverage, 0.85 * std::min(rms0, rms1));
}

}  // namespace
}  // namespace ira::render
