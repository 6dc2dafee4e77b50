#include "ira/render/passes/eye_pass.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "eye_data.h"
#include "frame_data.h"
#include "ira/core/check.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/descriptors.h"
#include "ira/render/vk/pipeline.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "pass_helpers.h"

namespace ira::render {

struct EyePass::Impl {
  std::array<EyeParams, kMaxEyes> eyes;
  EyeSsrParams ssr;
  detail::FullscreenPipeline copy;  // hdr -> hdrScratch for the screen-space reflections
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer eyeBuffer;
  GpuImage iris, sclera, causticAtlas, causticAmbient;
  std::array<GpuImage, kMaxEyes> reflectionOcclusion;
  std::array<bool, kMaxEyes> haveReflectionOcclusion{};
  int causticSlices = 0;
  float causticMaxInclination = 1.5707964f;
  bool haveCaustics = false;
};

namespace {

gpu::vec4 vec4Of(const Vec3f& v, float w) { return {v.x(), v.y(), v.z(), w}; }

// RGBA16F texture from an Image (1-4 channels; missing: 0, alpha 1), full mip chain.
Expected<GpuImage> uploadFloatTexture(VulkanContext& ctx, const image::Image& source,
                                      bool mips) {
  if (source.empty()) return Error::invalidInput("eye pass: empty texture");
  ImageDesc desc;
  desc.width = std::uint32_t(source.width());
  desc.height = std::uint32_t(source.height());
  desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
               VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  desc.mipLevels = mips ? 0 : 1;
  IRA_TRY_ASSIGN(GpuImage image, createImage(ctx, desc));
  std::vector<std::uint16_t> halves;
  halves.reserve(source.pixelCount() * 4);
  for (int y = 0; y < source.height(); ++y) {
    for (int x = 0; x < source.width(); ++x) {
      for (int c = 0; c < 4; ++c) {
        const float value = c < source.channels() ? source.at(x, y, c) : (c == 3 ? 1.0f : 0.0f);
        halves.push_back(floatToHalf(value));
      }
    }
  }
  Status status = uploadImage(
      ctx, image, std::as_bytes(std::span(halves)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  if (!status) {
    destroyImage(ctx, image);
    return status.error();
  }
  return image;
}

image::Image solid(float r, float g, float b) {
  image::Image image(1, 1, 3);
  image.at(0, 0, 0) = r;
  image.at(0, 0, 1) = g;
  image.at(0, 0, 2) = b;
  return image;
}

// What toGpu needs of the pass's caustics state.
struct CausticsState {
  bool present;
  float maxInclination;
  int slices;
};

gpu::GpuEye toGpu(const EyeParams& p, const CausticsState& caustics, bool haveOcclusion) {
  gpu::GpuEye eye;
  const Vec3f front = p.front.normalized();
  const Vec3f up = (p.up - p.up.dot(front) * front).normalized();
  eye.centre = vec4Of(p.centre, p.limbusRadius);
  eye.front = vec4Of(front, p.irisPlane);
  eye.up = vec4Of(up, p.limbusWidth);
  eye.params = {float(int(p.refraction)), p.parallaxScale, std::clamp(p.wetness, 0.0f, 1.0f),
                p.pupilScale};
  eye.redness = {p.scleraRedness, p.veinRedness, p.scleraBlue, p.wrap};
  eye.scleraTint = vec4Of(p.scleraTint, 0.0f);
  eye.veinTint = vec4Of(p.veinTint, p.irisPupilFraction);
  eye.tear = {p.tearStrength, p.tearFrequency, p.gloss,
              p.caustics && caustics.present ? 1.0f : 0.0f};
  eye.maps = {p.eyeRadius, caustics.maxInclination, float(std::max(caustics.slices, 1)),
              p.enabled ? 1.0f : 0.0f};
  eye.occlusion = {haveOcclusion ? std::clamp(p.reflectionOcclusion, 0.0f, 1.0f) : 0.0f,
                   p.reflectionOcclusionParallax, p.reflectionOcclusionNormalOffset, 0.0f};
  return eye;
}

}  // namespace

EyePass::EyePass() : Pass(true), impl_(std::make_unique<Impl>()) {}
EyePass::~EyePass() = default;

PassResources EyePass::resources() const {
  return {{"depth", "hdr", "specular", "albedo"}, {"hdr", "specular", "albedo"}};
}

EyeSsrParams& EyePass::ssr() { return impl_->ssr; }

EyeParams& EyePass::eye(int index) {
  IRA_CHECK(index >= 0 && index < kMaxEyes, "EyePass::eye: index " + std::to_string(index));
  return impl_->eyes[std::size_t(index)];
}

Status EyePass::prepare(VulkanContext& ctx, const FrameTargets&) {
  Impl& m = *impl_;
  if (m.pipeline) return {};
  const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | fragment;
  m.setLayout = DescriptorLayoutBuilder()
                    .add(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both)
                    .add(1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fragment)
                    .add(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(gpu::kBindingShadowMap0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(gpu::kBindingShadowMap1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(10, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(11, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(12, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(13, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .add(24, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment)
                    .build(ctx);
  m.copy = detail::createFullscreenPipeline(ctx, "tear_copy.frag", kHdrFormat);
  m.layout = createPipelineLayout(ctx, {m.setLayout}, {{both, 0, sizeof(gpu::DrawConstants)}});
  m.pipeline = createGraphicsPipeline(
      ctx, detail::meshPipelineDesc("mesh_eye.frag", {kHdrFormat, kSpecularFormat, kAlbedoFormat},
                                    VK_COMPARE_OP_EQUAL, VK_CULL_MODE_BACK_BIT, m.layout));
  IRA_TRY_ASSIGN(m.eyeBuffer, createBuffer(ctx, sizeof(gpu::EyeFrameData),
                                           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                           MemoryUsage::kUpload));
  if (!m.iris.valid()) {
    IRA_TRY(setMaps(ctx, solid(0.25f, 0.18f, 0.10f), solid(0.8f, 0.76f, 0.72f)));
  }
  if (!m.causticAtlas.valid()) {
    IRA_TRY_ASSIGN(m.causticAtlas, uploadFloatTexture(ctx, solid(0.0f, 0.0f, 0.0f), false));
    IRA_TRY_ASSIGN(m.causticAmbient, uploadFloatTexture(ctx, solid(3.14159f, 0.0f, 0.0f), false));
  }
  for (GpuImage& map : m.reflectionOcclusion) {
    if (!map.valid()) {
      IRA_TRY_ASSIGN(map, uploadFloatTexture(ctx, solid(1.0f, 1.0f, 1.0f), false));
    }
  }
  return {};
}

Status EyePass::setMaps(VulkanContext& ctx, const image::Image& iris, const image::Image& sclera) {
  IRA_TRY_ASSIGN(GpuImage irisImage, uploadFloatTexture(ctx, iris, true));
  auto scleraImage = uploadFloatTexture(ctx, sclera, true);
  if (!scleraImage) {
    destroyImage(ctx, irisImage);
    return scleraImage.error();
  }
  ctx.waitIdle();
  destroyImage(ctx, impl_->iris);
  destroyImage(ctx, impl_->sclera);
  impl_->iris = irisImage;
  impl_->sclera = *scleraImage;
  return {};
}

Status EyePass::setCaustics(VulkanContext& ctx, std::span<const image::Image> slices,
                            const image::Image& ambient, float maxInclination) {
  if (slices.size() < 2) return Error::invalidInput("EyePass::setCaustics: need >= 2 slices");
  const int size = slices[0].width();
  for (const image::Image& slice : slices) {
    if (slice.width() != size || slice.height() != size) {
      return Error::invalidInput("EyePass::setCaustics: slices must all be square and of one size");
    }
  }
  if (ambient.width() != size || ambient.height() != size) {
    return Error::invalidInput("EyePass::setCaustics: the ambient map must match the slices");
  }
  image::Image atlas(size, size * int(slices.size()), 1);
  for (std::size_t k = 0; k < slices.size(); ++k) {
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) atlas.at(x, int(k) * size + y, 0) = slices[k].at(x, y, 0);
    }
  }
  IRA_TRY_ASSIGN(GpuImage atlasImage, uploadFloatTexture(ctx, atlas, false));
  auto ambientImage = uploadFloatTexture(ctx, ambient, false);
  if (!ambientImage) {
    destroyImage(ctx, atlasImage);
    return ambientImage.error();
  }
  ctx.waitIdle();
  destroyImage(ctx, impl_->causticAtlas);
  destroyImage(ctx, impl_->causticAmbient);
  impl_->causticAtlas = atlasImage;
  impl_->causticAmbient = *ambientImage;
  impl_->causticSlices = int(slices.size());
  impl_->causticMaxInclination = maxInclination;
  impl_->haveCaustics = true;
  return {};
}

Status EyePass::setReflectionOcclusion(VulkanContext& ctx, int index, const image::Image& map) {
  IRA_CHECK(index >= 0 && index < kMaxEyes,
            "EyePass::setReflectionOcclusion: index " + std::to_string(index));
  IRA_TRY_ASSIGN(GpuImage image, uploadFloatTexture(ctx, map, true));
  ctx.waitIdle();
  destroyImage(ctx, impl_->reflectionOcclusion[std::size_t(index)]);
  impl_->reflectionOcclusion[std::size_t(index)] = image;
  impl_->haveReflectionOcclusion[std::size_t(index)] = true;
  return {};
}

void EyePass::record(FrameContext& frame) {
  Impl& m = *impl_;
  std::vector<const DrawItem*> eyes;
  for (const DrawItem& item : frame.draws) {
    const int index = item.material->eye;
    if (index >= 0 && index < kMaxEyes && m.eyes[std::size_t(index)].enabled) eyes.push_back(&item);
  }
  if (eyes.empty()) return;
  gpu::EyeFrameData data;
  const CausticsState caustics{m.haveCaustics, m.causticMaxInclination, m.causticSlices};
  for (int i = 0; i < kMaxEyes; ++i) {
    data.eyes[i] = toGpu(m.eyes[std::size_t(i)], caustics,
                         m.haveReflectionOcclusion[std::size_t(i)]);
  }
  const EyeSsrParams& ssr = m.ssr;
  const bool ssrOn = ssr.enabled && ssr.strength > 0.0f && ssr.maxDistance > 0.0f;
  data.ssr = {ssrOn ? std::clamp(ssr.strength, 0.0f, 1.0f) : 0.0f, std::max(ssr.maxDistance, 1e-3f),
              std::max(ssr.thickness, 1e-3f), float(std::clamp(ssr.steps, 1, 128))};
  data.ssrFade = {std::max(ssr.edgeFade, 1e-4f), std::clamp(ssr.fadeStart, 0.0f, 0.999f),
                  float(std::clamp(ssr.refineSteps, 0, 8)), 0.0f};
  std::memcpy(m.eyeBuffer.mapped, &data, sizeof(data));  // the previous frame has finished

  // The scene the reflections see: the forward pass's hdr, copied (the eyes draw into hdr).
  const GpuImage* ssrScene = frame.brdfLut;  // a never-read stand-in while SSR is off
  if (ssrOn) {
    detail::drawFullscreen(frame, m.copy, frame.targets.hdr, frame.targets.hdrScratch);
    transitionImage(frame.cmd, frame.targets.hdrScratch, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    ssrScene = &frame.targets.hdrScratch;
  }

  GpuImage* targets[] = {&frame.targets.hdr, &frame.targets.specular, &frame.targets.albedo};
  detail::beginMeshRendering(frame, targets, false);
  vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.pipeline);
  const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  // The shadow maps of this frame, or the BRDF table as a never-read stand-in (pass_helpers.cpp).
  const GpuImage* shadow0 = frame.shadowMaps[0] ? frame.shadowMaps[0] : frame.brdfLut;
  const GpuImage* shadow1 = frame.shadowMaps[1] ? frame.shadowMaps[1] : frame.brdfLut;
  for (const DrawItem* item : eyes) {
    PushDescriptorWriter()
        .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.frameBuffer)
        .buffer(1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, m.eyeBuffer)
        .image(2, sampled, m.iris.view, frame.clampSampler, read)
        .image(3, sampled, m.sclera.view, frame.clampSampler, read)
        .image(4, sampled, frame.probe->view, frame.clampSampler, read)
        .image(5, sampled, frame.brdfLut->view, frame.clampSampler, read)
        .image(gpu::kBindingShadowMap0, sampled, shadow0->view, frame.pointSampler, read)
        .image(gpu::kBindingShadowMap1, sampled, shadow1->view, frame.pointSampler, read)
        .image(10, sampled, m.causticAtlas.view, frame.clampSampler, read)
        .image(11, sampled, m.causticAmbient.view, frame.clampSampler, read)
        .image(12, sampled, m.reflectionOcclusion[0].view, frame.clampSampler, read)
        .image(13, sampled, m.reflectionOcclusion[1].view, frame.clampSampler, read)
        .image(24, sampled, ssrScene->view, frame.pointSampler, read)
        .push(frame.ctx, frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.layout);
    gpu::DrawConstants constants;
    constants.model = item->model;
    constants.albedoFactor = item->material->albedoFactor;
    constants.material = item->material->material;
    constants.skin = {float(item->material->eye), 0.0f, 0.0f, 0.0f};
    constants.translucency = {0.0f, 0.0f, 0.0f, 0.0f};  // no SSS, no transmittance on eyes
    vkCmdPushConstants(frame.cmd, m.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                       0, sizeof(constants), &constants);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(frame.cmd, 0, 1, &item->mesh->vertices.buffer, &offset);
    vkCmdBindIndexBuffer(frame.cmd, item->mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(frame.cmd, item->mesh->indexCount, 1, 0, 0, 0);
  }
  vkCmdEndRendering(frame.cmd);
}

void EyePass::release(VulkanContext& ctx) {
  Impl& m = *impl_;
  if (m.pipeline) vkDestroyPipeline(ctx.device(), m.pipeline, nullptr);
  if (m.layout) vkDestroyPipelineLayout(ctx.device(), m.layout, nullptr);
  if (m.setLayout) vkDestroyDescriptorSetLayout(ctx.device(), m.setLayout, nullptr);
  m.pipeline = VK_NULL_HANDLE;
  m.layout = VK_NULL_HANDLE;
  m.setLayout = VK_NULL_HANDLE;
  detail::destroyFullscreenPipeline(ctx, m.copy);
  m.copy = {};
  destroyBuffer(ctx, m.eyeBuffer);
  for (GpuImage* image : {&m.iris, &m.sclera, &m.causticAtlas, &m.causticAmbient,
                          &m.reflectionOcclusion[0], &m.reflectionOcclusion[1]}) {
    destroyImage(ctx, *image);
  }
  m.haveCaustics = false;
  m.haveReflectionOcclusion = {};
}

}  // namespace ira::render
