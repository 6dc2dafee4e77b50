#pragma once
// Internal helpers shared by the built-in passes.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "ira/render/frame_context.h"
#include "ira/render/vk/descriptors.h"  // [STRESS]
#include "ira/render/vk/pipeline.h"

namespace ira::render::detail {

// Set 0 of the mesh passes (frame_data.h kBinding*) and push constants DrawConstants.
struct MeshLayout {
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  VkPipelineLayout pipeline = VK_NULL_HANDLE;
};
MeshLayout createMeshLayout(VulkanContext& ctx);
void destroyMeshLayout(VulkanContext& ctx, MeshLayout& layout);

// Binds vertex/index buffers, pushes descriptors (frame UBO, and the material maps when
// `withMaterial`) and constants, and draws every item.
void drawItems(FrameContext& frame, const MeshLayout& layout, bool withMaterial);

// [STRESS] Writes binding kBindingStressVertices (the storage buffer read by
// gl_VertexIndex in the forward pass's vertex stage, mesh_forward_skin.vert) of `item`.
// Contract: item.material->stressVertices set (Renderer::addMesh does).
void writeStressVertices(PushDescriptorWriter& writer, const DrawItem& item);

// The pipeline of a pass that draws the scene's meshes with mesh_forward.vert over the Z
// pre-pass depth (depth tested with `depthCompare`, not written): vertex streams of GpuMesh,
// `fragment`, colour attachments `colorFormats`, D32 depth, counter-clockwise front faces.
GraphicsPipelineDesc meshPipelineDesc(std::string fragment, std::vector<VkFormat> colorFormats,
                                      VkCompareOp depthCompare, VkCullModeFlags cullMode,
                                      VkPipelineLayout layout);

// Begins dynamic rendering of mesh draws into `colors` (each transitioned to COLOR_ATTACHMENT;
// cleared to 0 when `clear`, else loaded) and frame.targets.depth (DEPTH_ATTACHMENT, loaded),
// over the targets' size, and sets the viewport. End with vkCmdEndRendering.
void beginMeshRendering(FrameContext& frame, std::span<GpuImage* const> colors, bool clear);

// Full-viewport viewport + scissor.
void setViewport(VkCommandBuffer cmd, std::uint32_t width, std::uint32_t height);

// A fullscreen-triangle pipeline: post_fullscreen.vert + `fragment`, set 0 = {0: frame UBO,
// 1: input sampler2D}, one colour attachment of `format`.
struct FullscreenPipeline {
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
FullscreenPipeline createFullscreenPipeline(VulkanContext& ctx, std::string_view fragment,
                                            VkFormat format);
void destroyFullscreenPipeline(VulkanContext& ctx, FullscreenPipeline& pipeline);
// Transitions input to SHADER_READ_ONLY and output to COLOR_ATTACHMENT, and draws.
void drawFullscreen(FrameContext& frame, const FullscreenPipeline& pipeline, GpuImage& input,
                    GpuImage& output);

}  // namespace ira::render::detail
