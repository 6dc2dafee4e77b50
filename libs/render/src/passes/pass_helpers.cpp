#include "pass_helpers.h"

#include <utility>

#include "ira/core/check.h"  // [STRESS]
#include "ira/render/gpu_mesh.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/descriptors.h"
#include "ira/render/vk/pipeline.h"
#include "ira/render/vk/vulkan_context.h"

namespace ira::render::detail {

static_assert(sizeof(gpu::DrawConstants) == 128, "DrawConstants must fit the 128-byte minimum");

MeshLayout createMeshLayout(VulkanContext& ctx) {
  MeshLayout layout;
  const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  layout.set = DescriptorLayoutBuilder()
                   .add(gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both)
                   .add(gpu::kBindingAlbedo, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingSpecGloss, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingProbe, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingBrdfLut, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   // [SHADOWS] bindings 6-7
                   .add(gpu::kBindingShadowMap0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingShadowMap1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   // [SKIN] bindings 8-11
                   .add(gpu::kBindingMicrostructure, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingOcclusion, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingBentNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingSsao, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   // [POST] bindings 12-13
                   // [SSS] bindings 14-15
                   // [STRESS] bindings 16-19 (stress_data.h)
                   .add(gpu::kBindingStressVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT)
                   .add(gpu::kBindingStressNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingStressAlbedo, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(gpu::kBindingStressDisplacement, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT)
                   // [SKIN] binding 20: SH4 transmittance per render vertex (vertex stage)
                   .add(gpu::kBindingShTransmittance, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                        VK_SHADER_STAGE_VERTEX_BIT)
                   .build(ctx);
  layout.pipeline =
      createPipelineLayout(ctx, {layout.set}, {{both, 0, sizeof(gpu::DrawConstants)}});
  return layout;
}

void destroyMeshLayout(VulkanContext& ctx, MeshLayout& layout) {
  if (layout.pipeline) vkDestroyPipelineLayout(ctx.device(), layout.pipeline, nullptr);
  if (layout.set) vkDestroyDescriptorSetLayout(ctx.device(), layout.set, nullptr);
  layout = MeshLayout{};
}

GraphicsPipelineDesc meshPipelineDesc(std::string fragment, std::vector<VkFormat> colorFormats,
                                      VkCompareOp depthCompare, VkCullModeFlags cullMode,
                                      VkPipelineLayout layout) {
  GraphicsPipelineDesc desc;
  desc.vertexShader = "mesh_forward.vert";
  desc.fragmentShader = std::move(fragment);
  desc.vertexBindings = meshVertexBindings();
  desc.vertexAttributes = meshVertexAttributes();
  desc.colorFormats = std::move(colorFormats);
  desc.depthFormat = kDepthFormat;
  desc.depthTest = true;
  desc.depthWrite = false;
  desc.depthCompare = depthCompare;
  desc.cullMode = cullMode;
  desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.layout = layout;
  return desc;
}

void beginMeshRendering(FrameContext& frame, std::span<GpuImage* const> colors, bool clear) {
  std::vector<VkRenderingAttachmentInfo> attachments;
  for (GpuImage* image : colors) {
    if (clear) image->layout = VK_IMAGE_LAYOUT_UNDEFINED;  // contents replaced by the clear
    transitionImage(frame.cmd, *image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = image->view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    attachments.push_back(color);
  }
  GpuImage& depth = frame.targets.depth;
  transitionImage(frame.cmd, depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth.view;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {frame.targets.width, frame.targets.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = static_cast<std::uint32_t>(attachments.size());
  rendering.pColorAttachments = attachments.data();
  rendering.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(frame.cmd, &rendering);
  setViewport(frame.cmd, frame.targets.width, frame.targets.height);
}

void setViewport(VkCommandBuffer cmd, std::uint32_t width, std::uint32_t height) {
  VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// [STRESS]
void writeStressVertices(PushDescriptorWriter& writer, const DrawItem& item) {
  IRA_CHECK(item.material && item.material->stressVertices, "draw item without a stress buffer (Renderer::addMesh sets it)");
  writer.buffer(gpu::kBindingStressVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *item.material->stressVertices);
}

void drawItems(FrameContext& frame, const MeshLayout& layout, bool withMaterial) {
  PushDescriptorWriter writer;
  for (const DrawItem& item : frame.draws) {
    writer.buffer(gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.frameBuffer);
    writeStressVertices(writer, item);  // [STRESS] binding 16 (mesh_forward.vert)
    if (withMaterial) {
      const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
      writer.image(gpu::kBindingAlbedo, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->albedo->view, frame.linearSampler, read);
      writer.image(gpu::kBindingNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->normal->view, frame.linearSampler, read);
      writer.image(gpu::kBindingSpecGloss, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->specGloss->view, frame.linearSampler, read);
      writer.image(gpu::kBindingProbe, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   frame.probe->view, frame.clampSampler, read);
      writer.image(gpu::kBindingBrdfLut, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   frame.brdfLut->view, frame.clampSampler, read);
      // [SHADOWS] bindings 6-7: the shadow maps, or the BRDF table as a never-read stand-in
      for (std::uint32_t m = 0; m < gpu::kMaxShadowMaps; ++m) {
        const GpuImage* map = frame.shadowMaps[m] ? frame.shadowMaps[m] : frame.brdfLut;
        writer.image(gpu::kBindingShadowMap0 + m, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                     map->view, frame.pointSampler, read);
      }
      // [SKIN] bindings 8-11
      writer.image(gpu::kBindingMicrostructure, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->microstructure->view, frame.linearSampler, read);
      writer.image(gpu::kBindingOcclusion, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->occlusion->view, frame.linearSampler, read);
      writer.image(gpu::kBindingBentNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->bentNormal->view, frame.linearSampler, read);
      writer.image(gpu::kBindingSsao, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   frame.targets.ao.view, frame.pointSampler, read);
      // [POST] bindings 12-13
      // [SSS] bindings 14-15
      // [STRESS] bindings 17-19: the stress map sets (2D arrays)
      writer.image(gpu::kBindingStressNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->stressNormal->view, frame.linearSampler, read);
      writer.image(gpu::kBindingStressAlbedo, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->stressAlbedo->view, frame.linearSampler, read);
      writer.image(gpu::kBindingStressDisplacement, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   item.material->stressDisplacement->view, frame.linearSampler, read);
      // [SKIN] binding 20: the mesh's SH4 transmittance, or its vertex buffer (never read)
      writer.buffer(gpu::kBindingShTransmittance, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    item.material->shTransmittance ? *item.material->shTransmittance
                                                   : item.mesh->vertices);
    }
    writer.push(frame.ctx, frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout.pipeline);
    gpu::DrawConstants constants;
    constants.model = item.model;
    constants.albedoFactor = item.material->albedoFactor;
    constants.material = item.material->material;
    constants.skin = item.material->skin;
    constants.translucency = item.material->translucency;
    vkCmdPushConstants(frame.cmd, layout.pipeline,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(constants), &constants);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(frame.cmd, 0, 1, &item.mesh->vertices.buffer, &offset);
    vkCmdBindIndexBuffer(frame.cmd, item.mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(frame.cmd, item.mesh->indexCount, 1, 0, 0, 0);
  }
}

FullscreenPipeline createFullscreenPipeline(VulkanContext& ctx, std::string_view fragment,
                                            VkFormat format) {
  FullscreenPipeline result;
  result.set = DescriptorLayoutBuilder()
                   .add(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT)
                   .add(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
                   .build(ctx);
  result.layout = createPipelineLayout(ctx, {result.set});
  GraphicsPipelineDesc desc;
  desc.vertexShader = "post_fullscreen.vert";
  desc.fragmentShader = std::string(fragment);
  desc.colorFormats = {format};
  desc.layout = result.layout;
  result.pipeline = createGraphicsPipeline(ctx, desc);
  return result;
}

void destroyFullscreenPipeline(VulkanContext& ctx, FullscreenPipeline& pipeline) {
  if (pipeline.pipeline) vkDestroyPipeline(ctx.device(), pipeline.pipeline, nullptr);
  if (pipeline.layout) vkDestroyPipelineLayout(ctx.device(), pipeline.layout, nullptr);
  if (pipeline.set) vkDestroyDescriptorSetLayout(ctx.device(), pipeline.set, nullptr);
  pipeline = FullscreenPipeline{};
}

void drawFullscreen(FrameContext& frame, const FullscreenPipeline& pipeline, GpuImage& input,
                    GpuImage& output) {
  transitionImage(frame.cmd, input, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  transitionImage(frame.cmd, output, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = output.view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, output.extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  vkCmdBeginRendering(frame.cmd, &rendering);
  vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
  setViewport(frame.cmd, output.extent.width, output.extent.height);
  PushDescriptorWriter()
      .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.frameBuffer)
      .image(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, input.view, frame.pointSampler,
             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
      .push(frame.ctx, frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout);
  vkCmdDraw(frame.cmd, 3, 1, 0, 0);
  vkCmdEndRendering(frame.cmd);
}

}  // namespace ira::render::detail
