// Velocity target (Z pre-pass) and the T2x jitter (issue 7, temporal_data.h).
#include <gtest/gtest.h>

#include <cmath>

#include "ira/render/passes/smaa_pass.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/renderer.h"
#include "ira/render/vk/transfer.h"
#include "post_test_scene.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using PostVelocityTest = test::VulkanTest;
constexpr std::uint32_t kSize = 64;

// Pixel position (x right, y down) of a world point.
Vec2f project(const Camera& camera, const Vec3f& p) {
  const Vec4f clip = camera.projectionMatrix(1.0f) * camera.viewMatrix() * p.homogeneous();
  const Vec2f ndc = clip.head<2>() / clip.w();
  return (ndc * 0.5f + Vec2f::Constant(0.5f)) * float(kSize);
}

TEST_F(PostVelocityTest, RigidInstanceMotionGivesItsScreenDisplacement) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  auto square = (*renderer)->addMesh(test::flatPolygon({{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}),
                                     test::diffuse({0.5f, 0.5f, 0.5f}));
  ASSERT_TRUE(square);
  FrameInput input = test::headOnFrame();
  ASSERT_TRUE((*renderer)->render(input));
  auto still = (*renderer)->readDepth();  // first frame: no previous transform, no motion
  ASSERT_TRUE(still);
  const Affine3f moved(Eigen::Translation3f(2.0f, -1.0f, 0.0f));
  (*renderer)->setTransform(*square, moved);
  ASSERT_TRUE((*renderer)->render(input));
  auto velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
  ASSERT_TRUE(velocity);
  ASSERT_EQ(velocity->channels(), 2);
  const Vec2f expected = project(input.camera, Vec3f(2, -1, 0)) - project(input.camera, Vec3f::Zero());
  // Centre of the moved square, and the background (no motion).
  const int cx = int(project(input.camera, Vec3f(2, -1, 0)).x());
  const int cy = int(project(input.camera, Vec3f(2, -1, 0)).y());
  EXPECT_NEAR(velocity->at(cx, cy, 0), expected.x(), 0.02f);
  EXPECT_NEAR(velocity->at(cx, cy, 1), expected.y(), 0.02f);
  EXPECT_GT(expected.x(), 1.0f);   // moved right
  EXPECT_GT(expected.y(), 0.5f);   // moved down in the image (world -y)
  EXPECT_EQ(velocity->at(1, 1, 0), 0.0f);
  EXPECT_EQ(velocity->at(1, 1, 1), 0.0f);
  // A third frame without motion: zero velocity on the square.
  ASSERT_TRUE((*renderer)->render(input));
  velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
  ASSERT_TRUE(velocity);
  EXPECT_NEAR(velocity->at(cx, cy, 0), 0.0f, 1e-3f);
  EXPECT_NEAR(velocity->at(cx, cy, 1), 0.0f, 1e-3f);
}

// A deforming mesh (what the GPU blendshape / skinning deformers do: the vertex stream is
// rewritten before the Z pre-pass): the velocity holds each surface point's own motion.
TEST_F(PostVelocityTest, DeformingMeshGivesItsPerVertexScreenMotion) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  const mesh::Mesh rest = test::flatPolygon({{-5, -5}, {5, -5}, {5, 5}, {-5, 5}});
  auto square = (*renderer)->addMesh(rest, test::diffuse({0.5f, 0.5f, 0.5f}));
  ASSERT_TRUE(square);
  // The deformation: x' = 1.2 x + 1, y' = y - 0.5 (affine, so exact inside the triangles too).
  auto deform = [](const Vec3f& p) { return Vec3f(1.2f * p.x() + 1.0f, p.y() - 0.5f, p.z()); };
  mesh::Mesh deformed = rest;
  for (Vec3f& p : deformed.positions) p = deform(p);
  const MeshVertices stream = buildMeshVertices(deformed);
  GpuMesh& gpuMesh = (*renderer)->gpuMesh(*square);
  bool write = false;
  (*renderer)->addComputeStep([&](VkCommandBuffer cmd) {
    if (!write) return;
    vkCmdUpdateBuffer(cmd, gpuMesh.vertices.buffer, 0, stream.interleaved.size() * sizeof(float),
                      stream.interleaved.data());
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_SHADER_READ_BIT |
                            VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                             VK_PIPELINE_STAGE_TRANSFER_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
  });
  const FrameInput input = test::headOnFrame();
  ASSERT_TRUE((*renderer)->render(input));
  write = true;  // frame 1: the mesh deforms
  ASSERT_TRUE((*renderer)->render(input));
  auto velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
  ASSERT_TRUE(velocity);
  (*renderer)->clearComputeSteps();
  // Two surface points: rest (0, 0) -> (1, -0.5) and rest (3, 3) -> (4.6, 2.5).
  int checked = 0;
  for (const Vec3f& restPoint : {Vec3f(0, 0, 0), Vec3f(3, 3, 0)}) {
    const Vec2f now = project(input.camera, deform(restPoint));
    const Vec2f expected = now - project(input.camera, restPoint);
    const int x = int(now.x()), y = int(now.y());
    // The pixel centre sees a slightly different surface point: the velocity field is affine
    // there, so compare at the pixel centre's own point.
    const Vec2f centre(float(x) + 0.5f, float(y) + 0.5f);
    const Vec2f slope(1.0f - 1.0f / 1.2f, 0.0f);  // d(velocity.x)/d(pixel x) of the stretch
    const Vec2f atCentre = expected + Vec2f(slope.x() * (centre.x() - now.x()), 0.0f);
    EXPECT_NEAR(velocity->at(x, y, 0), atCentre.x(), 0.02f);
    EXPECT_NEAR(velocity->at(x, y, 1), atCentre.y(), 0.02f);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // The two points move differently (not a rigid motion): x velocity 1.2 vs 1.8 cm of motion.
  const Vec2f a = project(input.camera, deform(Vec3f(3, 3, 0)));
  const Vec2f b = project(input.camera, deform(Vec3f(0, 0, 0)));
  EXPECT_GT(velocity->at(int(a.x()), int(a.y()), 0), velocity->at(int(b.x()), int(b.y()), 0) + 0.5f);
  // Frame 2: the stream stays deformed: no motion any more.
  ASSERT_TRUE((*renderer)->render(input));
  velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
  ASSERT_TRUE(velocity);
  EXPECT_NEAR(velocity->at(int(a.x()), int(a.y()), 0), 0.0f, 1e-3f);
  EXPECT_NEAR(velocity->at(int(a.x()), int(a.y()), 1), 0.0f, 1e-3f);
}

TEST_F(PostVelocityTest, CameraMotionGivesVelocityOfStaticGeometry) {
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  ASSERT_TRUE((*renderer)->addMesh(test::flatPolygon({{-15, -15}, {15, -15}, {15, 15}, {-15, 15}}),
                                   test::diffuse({0.5f, 0.5f, 0.5f})));
  FrameInput input = test::headOnFrame();
  ASSERT_TRUE((*renderer)->render(input));
  FrameInput next = input;
  next.camera.position.x() += 1.5f;
  next.camera.target.x() += 1.5f;
  ASSERT_TRUE((*renderer)->render(next));
  auto velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
  ASSERT_TRUE(velocity);
  const Vec3f point(3.0f, 2.0f, 0.0f);
  const Vec2f now = project(next.camera, point);
  const Vec2f before = project(input.camera, point);
  EXPECT_LT(now.x() - before.x(), -1.0f);  // the camera moved right: the scene moves left
  EXPECT_NEAR(velocity->at(int(now.x()), int(now.y()), 0), now.x() - before.x(), 0.02f);
  EXPECT_NEAR(velocity->at(int(now.x()), int(now.y()), 1), now.y() - before.y(), 0.02f);
}

TEST_F(PostVelocityTest, T2xJittersTheProjectionByAlternatingSubpixelOffsets) {
  EXPECT_EQ(t2xJitter(0), Vec2f(0.25f, -0.25f));
  EXPECT_EQ(t2xJitter(1), Vec2f(-0.25f, 0.25f));
  EXPECT_EQ(t2xJitter(2), t2xJitter(0));
  auto renderer = Renderer::create(ctx(), {kSize, kSize});
  ASSERT_TRUE(renderer) << renderer.error().message();
  // A vertical edge of a half-plane 0.04 px right of a pixel centre: the +-1/4 px offsets show
  // up as a changed coverage of the edge pixels; the velocity stays 0 (jitter is not motion).
  ASSERT_TRUE((*renderer)->addMesh(test::flatPolygon({{-40, -40}, {0.45f, -40}, {0.45f, 40}, {-40, 40}}),
                                   test::diffuse({0.8f, 0.8f, 0.8f})));
  FrameInput input = test::headOnFrame();
  auto* smaa = dynamic_cast<SmaaPass*>((*renderer)->passes().find("smaa"));
  ASSERT_NE(smaa, nullptr);
  EXPECT_FALSE(wantsTemporalJitter((*renderer)->passes()));
  smaa->params().mode = SmaaMode::kT2x;
  (*renderer)->passes().setEnabled("smaa", true);
  EXPECT_TRUE(wantsTemporalJitter((*renderer)->passes()));
  double sum[2] = {0, 0};
  for (int frame = 0; frame < 2; ++frame) {
    ASSERT_TRUE((*renderer)->render(input));
    auto hdr = (*renderer)->readHdr();
    ASSERT_TRUE(hdr);
    for (int y = 0; y < int(kSize); ++y) {
      for (int x = 0; x < int(kSize); ++x) sum[frame] += hdr->at(x, y, 3) > 0.0f ? 1.0 : 0.0;
    }
    auto velocity = readbackToImage(ctx(), (*renderer)->targets().velocity);
    ASSERT_TRUE(velocity);
    EXPECT_NEAR(velocity->at(20, 32, 0), 0.0f, 1e-3f);
  }
  // Jitter +x moves the edge right by 1/4 px in frame 0 and left in frame 1: half a column of
  // pixel centres switches (one whole column, 64 pixels, for the 0.5 px apart samples).
  EXPECT_NEAR(sum[0] - sum[1], double(kSize), 1.0);
}

}  // namespace
}  // namespace ira::render
