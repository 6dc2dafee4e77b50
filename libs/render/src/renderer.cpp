#include "ira/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <span>
#include <string>

#include "frame_data.h"
#include "ira/core/check.h"
#include "ira/render/frame_context.h"
#include "ira/render/passes/depth_prepass.h"
#include "ira/render/passes/eye_pass.h"
#include "ira/render/passes/transparency_pass.h"
#include "ira/render/passes/forward_pass.h"
#include "ira/render/passes/output_pass.h"
#include "ira/render/passes/shadow_pass.h"  // [SHADOWS]
#include "ira/render/passes/ssao_pass.h"  // [SKIN]
#include "ira/render/passes/sss_pass.h"  // [SSS]
#include "ira/render/passes/smaa_pass.h"  // [POST]
#include "ira/render/passes/dof_pass.h"    // [POST]
#include "ira/render/passes/bloom_pass.h"  // [POST]
#include "ira/render/passes/grain_pass.h"  // [POST]
#include "ira/render/passes/tonemap_pass.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/sampler.h"
#include "probe_upload.h"
#include "skin/skin_upload.h"  // [SKIN]
#include "stress/stress_upload.h"  // [STRESS]
#include "skin/sh_transmittance_upload.h"  // [SKIN]
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vk_check.h"
#include "ira/render/vk/vulkan_context.h"

namespace ira::render {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

gpu::mat4 toGpu(const Mat4f& m) {
  gpu::mat4 out;
  std::memcpy(out.m, m.data(), sizeof(out.m));  // both column-major
  return out;
}

gpu::vec4 toGpu(const Vec3f& v, float w) { return {v.x(), v.y(), v.z(), w}; }

Expected<GpuImage> makeSolidImage(VulkanContext& ctx, VkFormat format, const std::uint8_t rgba[4]) {
  ImageDesc desc;
  desc.width = 1;
  desc.height = 1;
  desc.format = format;
  IRA_TRY_ASSIGN(GpuImage image, createImage(ctx, desc));
  const std::byte bytes[4] = {std::byte{rgba[0]}, std::byte{rgba[1]}, std::byte{rgba[2]},
                              std::byte{rgba[3]}};
  Status status = uploadImage(ctx, image, bytes);
  if (!status) {
    destroyImage(ctx, image);
    return status.error();
  }
  return image;
}

// Fills every pixel of `image` with `value` (leaves it in TRANSFER_DST_OPTIMAL).
void clearTarget(VkCommandBuffer cmd, GpuImage& image, float value) {
  image.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // contents are replaced
  transitionImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkClearColorValue color{{value, value, value, value}};
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1, &range);
}

}  // namespace

struct Renderer::Instance {
  GpuMesh mesh;
  GpuMaterial material;
  GpuImage albedo, normal, specGloss;  // owned maps (invalid when the default is used)
  GpuImage occlusion, bentNormal;      // [SKIN] owned maps
  detail::GpuStressInstance stress;    // [STRESS] owned stress maps and buffer
  Buffer shTransmittance;              // [SKIN] SH4 per render vertex (binding 20)
  gpu::mat4 model;
  gpu::mat4 previousModel;  // [POST] model of the previous frame (velocity)
  bool visible = true;
};

Renderer::Renderer(VulkanContext& ctx) : ctx_(ctx) {}

Expected<std::unique_ptr<Renderer>> Renderer::create(VulkanContext& ctx,
                                                     const RendererParams& params) {
  std::unique_ptr<Renderer> renderer(new Renderer(ctx));
  IRA_TRY(renderer->init(params));
  return renderer;
}

Status Renderer::init(const RendererParams& params) {
  IRA_TRY_ASSIGN(targets_, createFrameTargets(ctx_, params.width, params.height));
  computeSteps_ = static_cast<ComputeStepsPass*>(&graph_.add(std::make_unique<ComputeStepsPass>()));
  graph_.add(makeShadowPass());  // [SHADOWS]
  graph_.add(makeDepthPrepass());
  graph_.add(makeSsaoPass());  // [SKIN] disabled until enabled (ssao_pass.h)
  graph_.add(makeForwardPass());
  graph_.add(std::make_unique<EyePass>());  // [EYES]
  graph_.add(makeSssPass());  // [SSS]
  graph_.add(std::make_unique<TransparencyPass>());  // [EYES] tear films (transparency_pass.h)
  graph_.add(makeTonemapPass());
  graph_.add(makeSmaaPass());  // [POST]
  graph_.add(makeDofPass());  // [POST]
  graph_.add(makeBloomPass());  // [POST]
  graph_.add(makeGrainPass());  // [POST]
  graph_.add(makeOutputPass());
  IRA_TRY(graph_.prepare(ctx_, targets_));

  timer_ = std::make_unique<GpuTimer>(ctx_, 64);
  IRA_TRY_ASSIGN(frameBuffer_, createBuffer(ctx_, sizeof(gpu::FrameData),
                                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                            MemoryUsage::kUpload));
  SamplerDesc linear;
  linear.maxAnisotropy = 8.0f;
  linearSampler_ = createSampler(ctx_, linear);
  SamplerDesc point;
  point.filter = VK_FILTER_NEAREST;
  point.mipmap = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  point.address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  pointSampler_ = createSampler(ctx_, point);
  SamplerDesc clamp;
  clamp.address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  clampSampler_ = createSampler(ctx_, clamp);

  const std::uint8_t white[4] = {255, 255, 255, 255};
  const std::uint8_t flat[4] = {128, 128, 255, 255};
  IRA_TRY_ASSIGN(defaultAlbedo_, makeSolidImage(ctx_, VK_FORMAT_R8G8B8A8_SRGB, white));
  IRA_TRY_ASSIGN(defaultNormal_, makeSolidImage(ctx_, VK_FORMAT_R8G8B8A8_UNORM, flat));
  IRA_TRY_ASSIGN(defaultSpecGloss_, makeSolidImage(ctx_, VK_FORMAT_R8G8B8A8_UNORM, white));
  {  // [STRESS]
    IRA_TRY_ASSIGN(detail::GpuStressInstance stress, detail::makeStressFallback(ctx_));
    defaultStress_ = std::make_unique<detail::GpuStressInstance>(stress);
  }
  {
    std::vector<shading::CubeMap> black(1, shading::makeCubeMap(1, 3, 0.0f));
    IRA_TRY_ASSIGN(defaultProbe_, detail::uploadProbeCube(ctx_, black));
    shading::EnvironmentBrdfLut zero;
    zero.size = 1;
    zero.scaleBias = {Vec2f::Zero()};
    IRA_TRY_ASSIGN(defaultLut_, detail::uploadBrdfLut(ctx_, zero));
  }

  VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocInfo.commandPool = ctx_.commandPool();
  allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocInfo.commandBufferCount = 1;
  IRA_VK_TRY(vkAllocateCommandBuffers(ctx_.device(), &allocInfo, &cmd_));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  IRA_VK_TRY(vkCreateFence(ctx_.device(), &fenceInfo, nullptr, &fence_));
  return {};
}

Renderer::~Renderer() {
  ctx_.waitIdle();
  graph_.release(ctx_);
  for (auto& instance : instances_) {
    destroyGpuMesh(ctx_, instance->mesh);
    destroyImage(ctx_, instance->albedo);
    destroyImage(ctx_, instance->normal);
    destroyImage(ctx_, instance->specGloss);
    destroyImage(ctx_, instance->occlusion);   // [SKIN]
    destroyImage(ctx_, instance->bentNormal);  // [SKIN]
    destroyBuffer(ctx_, instance->shTransmittance);  // [SKIN]
    detail::destroyStressInstance(ctx_, instance->stress);  // [STRESS]
  }
  if (defaultStress_) detail::destroyStressInstance(ctx_, *defaultStress_);  // [STRESS]
  destroyImage(ctx_, microstructure_);  // [SKIN]
  destroyImage(ctx_, defaultAlbedo_);
  destroyImage(ctx_, defaultNormal_);
  destroyImage(ctx_, defaultSpecGloss_);
  destroyImage(ctx_, defaultProbe_);
  destroyImage(ctx_, defaultLut_);
  destroyImage(ctx_, probeCube_);
  destroyImage(ctx_, brdfLut_);
  destroySampler(ctx_, clampSampler_);
  destroySampler(ctx_, linearSampler_);
  destroySampler(ctx_, pointSampler_);
  destroyBuffer(ctx_, frameBuffer_);
  timer_.reset();
  if (fence_) vkDestroyFence(ctx_.device(), fence_, nullptr);
  if (cmd_) vkFreeCommandBuffers(ctx_.device(), ctx_.commandPool(), 1, &cmd_);
  destroyFrameTargets(ctx_, targets_);
}

Expected<GpuImage> Renderer::uploadMap(const image::Image& map, bool srgb) {
  if (map.empty()) return Error::invalidInput("material map is empty");
  ImageDesc desc;
  desc.width = static_cast<std::uint32_t>(map.width());
  desc.height = static_cast<std::uint32_t>(map.height());
  desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
               VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  desc.mipLevels = 0;  // full chain
  IRA_TRY_ASSIGN(GpuImage image, createImage(ctx_, desc));
  const std::vector<std::byte> pixels = packRgba8(map, srgb);
  Status status = uploadImage(ctx_, image, pixels);
  if (!status) {
    destroyImage(ctx_, image);
    return status.error();
  }
  return image;
}

Expected<std::uint32_t> Renderer::addMesh(const mesh::Mesh& mesh, const Material& material,
                                          const Affine3f& transform) {
  if (mesh.faceCount() == 0) return Error::invalidInput("addMesh: the mesh has no faces");
  IRA_TRY(mesh.validate());
  auto instance = std::make_unique<Instance>();
  IRA_TRY_ASSIGN(instance->mesh, createGpuMesh(ctx_, mesh));
  auto fail = [&](const Error& error) -> Expected<std::uint32_t> {
    destroyGpuMesh(ctx_, instance->mesh);
    destroyImage(ctx_, instance->albedo);
    destroyImage(ctx_, instance->normal);
    destroyImage(ctx_, instance->specGloss);
    destroyImage(ctx_, instance->occlusion);   // [SKIN]
    destroyImage(ctx_, instance->bentNormal);  // [SKIN]
    destroyBuffer(ctx_, instance->shTransmittance);  // [SKIN]
    detail::destroyStressInstance(ctx_, instance->stress);  // [STRESS]
    return error;
  };
  struct MapSpec {
    const image::Image* source;
    GpuImage* owned;
    const GpuImage* fallback;
    const GpuImage** slot;
    bool srgb;
  };
  const MapSpec maps[] = {
      {material.albedoMap, &instance->albedo, &defaultAlbedo_, &instance->material.albedo, true},
      {material.normalMap, &instance->normal, &defaultNormal_, &instance->material.normal, false},
      {material.specGlossMap, &instance->specGloss, &defaultSpecGloss_,
       &instance->material.specGloss, false},
      // [SKIN] AO + cavity (white = none), bent normals (flat = none)
      {material.occlusionMap, &instance->occlusion, &defaultSpecGloss_,
       &instance->material.occlusion, false},
      {material.bentNormalMap, &instance->bentNormal, &defaultNormal_,
       &instance->material.bentNormal, false},
  };
  for (const MapSpec& map : maps) {
    if (map.source) {
      auto image = map.owned == &instance->normal  // [SKIN] mips with normal variance
                       ? detail::uploadNormalMapWithVariance(ctx_, *map.source)
                   : map.owned == &instance->occlusion  // [SKIN] 1-channel AO: cavity 1
                       ? detail::uploadOcclusionMap(ctx_, *map.source)
                       : uploadMap(*map.source, map.srgb);
      if (!image) return fail(image.error());
      *map.owned = *image;
      *map.slot = map.owned;
    } else {
      *map.slot = map.fallback;
    }
  }
  instance->material.albedoFactor = toGpu(material.albedo, 1.0f);
  instance->material.material = {material.gloss, material.f0, material.specularScale,
                                 material.normalMap ? 1.0f : 0.0f};
  instance->material.translucency.w = std::clamp(material.sssStrength, 0.0f, 1.0f);  // [SSS]
  {  // [SKIN] DrawConstants::skin (skin_data.h) and the shared microstructure map
    if (material.microstructureStrength > 0.0f && !microstructure_.valid()) {
      auto detailMap = detail::uploadMicrostructure(ctx_);
      if (!detailMap) return fail(detailMap.error());
      microstructure_ = *detailMap;
    }
    instance->material.microstructure =
        microstructure_.valid() ? &microstructure_ : &defaultNormal_;
    const bool ambientSss = !material.shTransmittance.empty() && material.ambientSssStrength > 0.0f;
    if (ambientSss) {  // ambient SSS from SH (sh_transmittance_upload.h)
      auto buffer = detail::uploadShTransmittance(ctx_, mesh, material.shTransmittance,
                                                  material.ambientSssStrength);
      if (!buffer) return fail(buffer.error());
      instance->shTransmittance = *buffer;
      instance->material.shTransmittance = &instance->shTransmittance;
    }
    const std::uint32_t flags = (material.occlusionMap ? gpu::kSkinFlagOcclusionMap : 0u) |
                                (material.bentNormalMap ? gpu::kSkinFlagBentNormalMap : 0u) |
                                (ambientSss ? gpu::kSkinFlagShTransmittance : 0u);
    instance->material.skin = {material.microstructureStrength, material.microstructureFrequency,
                               material.cavityStrength, static_cast<float>(flags)};
  }
  {  // [SHADOWS] transmittance colour (DrawConstants::translucency.rgb), shadow casting
    const Vec3f t = material.transmittanceColor * std::max(material.transmittanceStrength, 0.0f);
    instance->material.translucency.x = t.x();
    instance->material.translucency.y = t.y();
    instance->material.translucency.z = t.z();
    instance->material.castsShadow = material.castsShadow;
  }
  {  // [STRESS] stress map sets and the per-vertex stress buffer (stress/stress_upload.h)
    auto stress = detail::uploadStressMaterial(ctx_, material.stress, instance->mesh.vertexCount);
    if (!stress) return fail(stress.error());
    instance->stress = *stress;
    detail::bindStress(instance->stress, *defaultStress_, instance->material);
  }
  instance->material.eye = material.eye;  // [EYES] shaded by the "eyes" pass when 0 or 1
  instance->material.tearFilm = material.tearFilm;  // [EYES] drawn by the "transparency" pass
  instance->model = toGpu(transform.matrix());
  instance->previousModel = instance->model;  // [POST]
  instances_.push_back(std::move(instance));
  return static_cast<std::uint32_t>(instances_.size() - 1);
}

void Renderer::setTransform(std::uint32_t instance, const Affine3f& transform) {
  IRA_CHECK(instance < instances_.size(), "Renderer::setTransform: no instance " +
                                              std::to_string(instance));
  instances_[instance]->model = toGpu(transform.matrix());
}

void Renderer::setVisible(std::uint32_t instance, bool visible) {
  IRA_CHECK(instance < instances_.size(), "Renderer::setVisible: no instance " +
                                              std::to_string(instance));
  instances_[instance]->visible = visible;
}

GpuMesh& Renderer::gpuMesh(std::uint32_t instance) {
  IRA_CHECK(instance < instances_.size(), "Renderer::gpuMesh: no instance " +
                                              std::to_string(instance));
  return instances_[instance]->mesh;
}

// [STRESS]
Buffer& Renderer::stressBuffer(std::uint32_t instance) {
  IRA_CHECK(instance < instances_.size(), "Renderer::stressBuffer: no instance " + std::to_string(instance));
  IRA_CHECK(instances_[instance]->stress.vertices.valid(),
            "Renderer::stressBuffer: instance " + std::to_string(instance) + " has no stress maps");
  return instances_[instance]->stress.vertices;
}

Status Renderer::setStressEnabled(std::uint32_t instance, bool enabled) {
  Buffer& buffer = stressBuffer(instance);  // checks the contract
  detail::GpuStressInstance& stress = instances_[instance]->stress;
  gpu::StressHeader header = stress.onHeader;
  if (!enabled) header.params.x = header.params.y = 0.0f;
  ctx_.waitIdle();
  IRA_TRY(detail::writeStressHeader(ctx_, buffer, header));
  stress.header = header;
  return {};
}

void Renderer::addComputeStep(ComputeStepsPass::Step step) { computeSteps_->add(std::move(step)); }

void Renderer::clearComputeSteps() { computeSteps_->clear(); }

Status Renderer::setEnvironment(const EnvironmentProbe& probe) {
  IRA_CHECK(probe.specularMips.size() >= 2, "Renderer::setEnvironment: needs >= 2 specular mips");
  IRA_TRY_ASSIGN(GpuImage cube, detail::uploadProbeCube(ctx_, probe.specularMips));
  auto lut = detail::uploadBrdfLut(ctx_, probe.lut);
  if (!lut) {
    destroyImage(ctx_, cube);
    return lut.error();
  }
  clearEnvironment();
  probeCube_ = cube;
  brdfLut_ = *lut;
  probeSh_ = probe.sh;
  probeIntensity_ = probe.intensity;
  probeMips_ = static_cast<std::uint32_t>(probe.specularMips.size());
  return {};
}

void Renderer::clearEnvironment() {
  ctx_.waitIdle();
  destroyImage(ctx_, probeCube_);
  destroyImage(ctx_, brdfLut_);
  probeSh_ = {};
  probeIntensity_ = 0.0f;
  probeMips_ = 0;
}

Status Renderer::render(const FrameInput& input) {
  IRA_CHECK(input.lights.size() <= gpu::kMaxLights,
            "Renderer::render: " + std::to_string(input.lights.size()) + " lights, at most " +
                std::to_string(gpu::kMaxLights));
  const auto recordStart = Clock::now();
  const float aspect = float(targets_.width) / float(targets_.height);
  const Mat4f view = input.camera.viewMatrix();
  const Mat4f projection = input.camera.projectionMatrix(aspect);
  gpu::FrameData frame;
  // [POST] temporal data (temporal_data.h): unjittered matrices, T2x subpixel jitter, parity.
  const Mat4f unjittered = projection * view;
  const bool jitter = wantsTemporalJitter(graph_);
  const Vec2f jitterPx = jitter ? t2xJitter(frameIndex_) : Vec2f::Zero();
  Mat4f jitterNdc = Mat4f::Identity();  // clip.xy += clip.w * 2 * jitter / size
  jitterNdc(0, 3) = 2.0f * jitterPx.x() / float(targets_.width);
  jitterNdc(1, 3) = 2.0f * jitterPx.y() / float(targets_.height);
  frame.temporal.viewProjection = toGpu(unjittered);
  frame.temporal.previousViewProjection = toGpu(hasPreviousFrame_ ? previousViewProjection_ : unjittered);
  frame.temporal.jitter = {jitterPx.x(), jitterPx.y(), previousJitter_.x(), previousJitter_.y()};
  frame.temporal.params = {float(frameIndex_ & 1u), jitter ? 1.0f : 0.0f,
                           float(frameIndex_ % (1u << 20)), hasPreviousFrame_ ? 1.0f : 0.0f};
  previousViewProjection_ = unjittered;
  previousJitter_ = jitterPx;
  hasPreviousFrame_ = true;
  frame.view = toGpu(view);
  frame.projection = toGpu(Mat4f(jitterNdc * projection));
  frame.viewProjection = toGpu(Mat4f(jitterNdc * unjittered));
  frame.cameraPosition = toGpu(input.camera.position, input.exposure);
  frame.viewport = {float(targets_.width), float(targets_.height), 1.0f / float(targets_.width),
                    1.0f / float(targets_.height)};
  frame.ambient = toGpu(input.ambient, 0.0f);
  frame.lightSet.counts = {static_cast<std::uint32_t>(input.lights.size()), 0, 0, 0};
  for (std::size_t i = 0; i < input.lights.size(); ++i) frame.lightSet.lights[i] = input.lights[i];
  frame.lightSet.probe = {probeMips_ > 0 ? probeIntensity_ * input.probeScale : 0.0f,
                          float(std::max(probeMips_, 1u)), 0.0f, 0.0f};
  for (int i = 0; i < 9; ++i) frame.sh[i] = toGpu(probeSh_[std::size_t(i)], 0.0f);
  frame.inverseViewProjection = toGpu(Mat4f((jitterNdc * unjittered).inverse()));  // [POST] jittered
  frame.background = {input.environmentBackground && probeMips_ > 0 ? 1.0f : 0.0f, 0.0f, 0.0f,
                      0.0f};
  frame.skin = packSkinFrame(input.skin);  // [SKIN]
  std::memcpy(frameBuffer_.mapped, &frame, sizeof(frame));  // the previous frame has finished

  std::vector<DrawItem> draws;
  std::vector<DrawItem> transparentDraws;  // [EYES] tear films: the "transparency" pass only
  draws.reserve(instances_.size());
  for (const auto& instance : instances_) {
    if (instance->visible) {
      (instance->material.tearFilm ? transparentDraws : draws)
          .push_back({&instance->mesh, &instance->material, instance->model,
                      instance->previousModel});
    }
    instance->previousModel = instance->model;  // [POST]
  }

  IRA_VK_TRY(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  IRA_VK_TRY(vkBeginCommandBuffer(cmd_, &begin));
  timer_->reset(cmd_);
  // Targets a pass may not write this frame get neutral values: no occlusion, no motion.
  clearTarget(cmd_, targets_.ao, 1.0f);
  // [POST] velocity: cleared and written by the Z pre-pass.
  const bool probe = probeMips_ > 0;
  FrameContext context{ctx_,           cmd_,           targets_,       draws,
                       frame,          frameBuffer_,   linearSampler_, pointSampler_,
                       frameIndex_,    probe ? &probeCube_ : &defaultProbe_,
                       probe ? &brdfLut_ : &defaultLut_, clampSampler_};
  context.transparentDraws = &transparentDraws;  // [EYES]
  graph_.record(context, *timer_);
  IRA_VK_TRY(vkEndCommandBuffer(cmd_));
  stats_.cpuRecordMs = msSince(recordStart);

  const auto submitStart = Clock::now();
  IRA_VK_TRY(vkResetFences(ctx_.device(), 1, &fence_));
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  IRA_VK_TRY(vkQueueSubmit2(ctx_.queue(), 1, &submit, fence_));
  stats_.cpuSubmitMs = msSince(submitStart);

  const auto waitStart = Clock::now();
  IRA_VK_TRY(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  stats_.waitMs = msSince(waitStart);
  stats_.gpu = timer_->read();
  ++frameIndex_;
  rendered_ = true;
  return {};
}

Expected<image::Image> Renderer::readOutput() {
  if (!rendered_) return Error::invalidInput("Renderer::readOutput: nothing rendered yet");
  return readbackToImage(ctx_, targets_.output);
}

Expected<image::Image> Renderer::readHdr() {
  if (!rendered_) return Error::invalidInput("Renderer::readHdr: nothing rendered yet");
  return readbackToImage(ctx_, targets_.hdr);
}

Expected<image::Image> Renderer::readLdr() {
  if (!rendered_) return Error::invalidInput("Renderer::readLdr: nothing rendered yet");
  return readbackToImage(ctx_, targets_.ldr);
}

Expected<image::Image> Renderer::readDepth() {
  if (!rendered_) return Error::invalidInput("Renderer::readDepth: nothing rendered yet");
  return readbackToImage(ctx_, targets_.depth);
}

}  // namespace ira::render
