// Screen-space reflections of the eyes pass (notes 3405-3500): a quad beside an eye sphere shows
// in the sphere's reflection with SSR on, not with it off; a black quad occludes the probe's
// reflection where it is hit; pixels whose mirror ray misses the quad keep the probe's. The
// expected hit pixels come from a CPU ray trace of the same sphere and quad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "ira/image/image_io.h"
#include "ira/render/passes/eye_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/cube_map.h"
#include "ira/render/vk/transfer.h"
#include "test_data.h"
#include "test_meshes.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using EyeSsrTest = test::VulkanTest;

constexpr std::uint32_t kSize = 128;
constexpr float kRadius = 1.2f;   // cm, the eye sphere at the origin
constexpr float kQuadX = 1.9f;    // the quad's plane, facing -x
constexpr float kQuadZ0 = -0.6f, kQuadZ1 = 2.6f, kQuadY = 0.9f;

// A quad in the plane x = kQuadX, z in [kQuadZ0, kQuadZ1], |y| <= kQuadY, facing -x.
mesh::Mesh sideQuad() {
  mesh::Mesh m;
  m.positions = {{kQuadX, -kQuadY, kQuadZ0}, {kQuadX, -kQuadY, kQuadZ1},
                 {kQuadX, kQuadY, kQuadZ1},  {kQuadX, kQuadY, kQuadZ0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.normals = {{-1, 0, 0}};
  m.addFace({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 0, 0, 0});
  return m;
}

Camera camera() {
  Camera c;
  c.position = {-4.0f, 0.5f, 11.0f};
  c.target = {0.4f, 0.0f, 0.0f};
  c.verticalFovDegrees = 26.0f;
  c.nearCm = 2.0f;
  c.farCm = 40.0f;
  return c;
}

struct Ray {
  Vec3f origin, dir;
};

Ray pixelRay(const Camera& cam, int x, int y) {
  const Mat4f inverse = (cam.projectionMatrix(1.0f) * cam.viewMatrix()).inverse();
  const float ndcX = (float(x) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const float ndcY = (float(y) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const Vec4f nearPoint = inverse * Vec4f(ndcX, ndcY, 0.0f, 1.0f);
  const Vec4f farPoint = inverse * Vec4f(ndcX, ndcY, 1.0f, 1.0f);
  const Vec3f origin = nearPoint.head<3>() / nearPoint.w();
  return {origin, (farPoint.head<3>() / farPoint.w() - origin).normalized()};
}

std::optional<float> hitSphere(const Ray& ray) {
  const float b = ray.origin.dot(ray.dir);
  const float disc = b * b - (ray.origin.squaredNorm() - kRadius * kRadius);
  if (disc < 0.0f) return std::nullopt;
  const float t = -b - std::sqrt(disc);
  return t > 1e-4f ? std::optional<float>(t) : std::nullopt;
}

// Where a ray meets the quad's plane, and how far inside the quad it is (cm; < 0 outside).
std::optional<float> quadMargin(const Ray& ray, Vec3f* point) {
  if (ray.dir.x() <= 1e-4f) return std::nullopt;
  const float t = (kQuadX - ray.origin.x()) / ray.dir.x();
  const Vec3f p = ray.origin + t * ray.dir;
  if (point) *point = p;
  return std::min({p.z() - kQuadZ0, kQuadZ1 - p.z(), kQuadY - std::abs(p.y())});
}

enum class Expect { kUnsure, kHit, kMiss };

// CPU trace of one pixel: on the sphere, does its mirror ray reach a part of the quad that the
// camera sees (on screen, not behind the sphere)? Margins keep clear of the quad's edges.
Expect expected(const Camera& cam, int x, int y) {
  const Ray ray = pixelRay(cam, x, y);
  const auto t = hitSphere(ray);
  if (!t) return Expect::kUnsure;
  const Vec3f p = ray.origin + *t * ray.dir;
  const Vec3f n = p.normalized();
  if (n.dot(-ray.dir) < 0.25f) return Expect::kUnsure;  // the faceted silhouette
  const Ray mirror{p, ray.dir - 2.0f * ray.dir.dot(n) * n};
  Vec3f q = Vec3f::Zero();
  const auto margin = quadMargin(mirror, &q);
  if (!margin || *margin < -0.4f) return Expect::kMiss;
  if (*margin < 0.2f || (q - p).norm() > 2.0f) return Expect::kUnsure;  // edges, distance fade
  // Seen by the camera: in front of the sphere and well inside the screen.
  const Ray back{cam.position, (q - cam.position).normalized()};
  if (const auto s = hitSphere(back); s && *s < (q - cam.position).norm()) return Expect::kUnsure;
  const Mat4f viewProjection = cam.projectionMatrix(1.0f) * cam.viewMatrix();
  const Vec4f clip = viewProjection * Vec4f(q.x(), q.y(), q.z(), 1.0f);
  const Vec2f ndc = clip.head<2>() / clip.w();
  if (ndc.cwiseAbs().maxCoeff() > 0.8f) return Expect::kUnsure;
  return Expect::kHit;
}

struct Frame {
  image::Image specular;  // the specular MRT (cd/m^2)
  image::Image output;    // tone-mapped, for the saved strip
};

Frame renderEye(VulkanContext& ctx, bool ssr, float quadAlbedo) {
  auto renderer = Renderer::create(ctx, {kSize, kSize});
  EXPECT_TRUE(renderer);
  Renderer& r = **renderer;
  Material eyeMaterial;
  eyeMaterial.eye = 0;
  EXPECT_TRUE(r.addMesh(test::uvSphere(kRadius, 96, 48), eyeMaterial));
  Material quadMaterial;
  quadMaterial.albedo = Vec3f::Constant(quadAlbedo);
  quadMaterial.specularScale = 0.0f;
  EXPECT_TRUE(r.addMesh(sideQuad(), quadMaterial));
  EnvironmentProbeParams probe;
  probe.faceSize = 16;
  probe.mipCount = 5;
  probe.sampleCount = 16;
  probe.lutSize = 16;
  probe.lutSamples = 32;
  probe.intensity = 100.0f;  // uniform 100 cd/m^2
  EXPECT_TRUE(r.setEnvironment(makeEnvironmentProbe(shading::makeCubeMap(16, 3, 1.0f), probe)));
  auto* eyes = dynamic_cast<EyePass*>(r.passes().find("eyes"));
  EXPECT_NE(eyes, nullptr);
  EyeParams& eye = eyes->eye(0);
  eye.enabled = true;
  eye.centre = Vec3f::Zero();
  eye.front = Vec3f::UnitZ();
  eye.tearStrength = 0.0f;  // a mirror sclera
  eye.wetness = 0.0f;
  eye.caustics = false;
  EyeSsrParams& params = eyes->ssr();
  params.enabled = ssr;
  params.maxDistance = 5.0f;
  params.fadeStart = 0.6f;  // full weight up to 3 cm
  params.steps = 48;
  FrameInput input;
  input.camera = camera();
  input.ambient = Vec3f::Constant(2000.0f);  // the quad's luminance: 2000 * albedo
  input.exposure = 1.0f / 400.0f;
  EXPECT_TRUE(r.render(input));
  auto specular = readbackToImage(ctx, r.targets().specular);
  auto output = r.readOutput();
  EXPECT_TRUE(specular && output);
  return {*specular, *output};
}

TEST_F(EyeSsrTest, ABrightQuadShowsInTheReflectionAndADarkOneOccludesTheProbe) {
  const Frame frames[] = {renderEye(ctx(), false, 1.0f), renderEye(ctx(), true, 1.0f),
                          renderEye(ctx(), true, 0.0f)};
  const image::Image& off = frames[0].specular;
  const image::Image& bright = frames[1].specular;
  const image::Image& dark = frames[2].specular;
  // Saved: off | bright quad | black quad (output), then the three specular images x 1/20 and
  // the CPU's expected hits (white) and misses (grey).
  image::Image strip(int(kSize) * 4, int(kSize) * 2, 3);
  const Camera cam = camera();
  for (int y = 0; y < int(kSize); ++y) {
    for (int x = 0; x < int(kSize); ++x) {
      const Expect e = expected(cam, x, y);
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) {
          strip.at(k * int(kSize) + x, y, c) = frames[k].output.at(x, y, c);
          strip.at(k * int(kSize) + x, int(kSize) + y, c) =
              std::min(frames[k].specular.at(x, y, c) / 20.0f, 1.0f);
        }
        strip.at(3 * int(kSize) + x, y, c) =
            e == Expect::kHit ? 1.0f : (e == Expect::kMiss ? 0.3f : 0.0f);
      }
    }
  }
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("render") / "eye_ssr.png", strip));
  int hits = 0, misses = 0, brightHits = 0, darkHits = 0, missesKept = 0;
  double offHit = 0.0, brightHit = 0.0, darkHit = 0.0;
  for (int y = 0; y < int(kSize); ++y) {
    for (int x = 0; x < int(kSize); ++x) {
      const Expect e = expected(cam, x, y);
      const float o = off.at(x, y, 1), b = bright.at(x, y, 1), d = dark.at(x, y, 1);
      if (e == Expect::kHit) {
        ++hits;
        offHit += o;
        brightHit += b;
        darkHit += d;
        if (b > 5.0f * o) ++brightHits;   // the quad (2000 cd/m^2 x Fresnel) outshines the probe
        if (d < 0.25f * o) ++darkHits;    // the probe (100 cd/m^2 x Fresnel) occluded
      } else if (e == Expect::kMiss) {
        ++misses;
        if (std::abs(b - o) <= 0.05f * o + 1e-3f && std::abs(d - o) <= 0.05f * o + 1e-3f) {
          ++missesKept;
        }
      }
    }
  }
  std::printf("SSR: %d hit pixels (specular mean off %.3f, bright quad %.3f, black quad %.3f; "
              "%d brighter x5, %d occluded to < 1/4), %d miss pixels (%d unchanged)\n",
              hits, offHit / std::max(hits, 1), brightHit / std::max(hits, 1),
              darkHit / std::max(hits, 1), brightHits, darkHits, misses, missesKept);
  ASSERT_GT(hits, 30);
  ASSERT_GT(misses, 500);
  EXPECT_GE(brightHits, int(0.9 * hits));
  EXPECT_GE(darkHits, int(0.9 * hits));
  EXPECT_GE(missesKept, int(0.97 * misses));
}

}  // namespace
}  // namespace ira::render
