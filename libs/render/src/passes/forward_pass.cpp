#include "ira/render/passes/forward_pass.h"

#include "ira/render/gpu_mesh.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/descriptors.h"
#include "ira/render/vk/pipeline.h"
#include "ira/render/vk/vulkan_context.h"
#include "pass_helpers.h"

namespace ira::render {
namespace {

class ForwardPass final : public Pass {
 public:
  std::string_view name() const override { return "forward"; }
  PassResources resources() const override {
    return {{"depth", "ao"}, {"hdr", "specular", "albedo"}};
  }

  Status prepare(VulkanContext& ctx, const FrameTargets&) override {
    if (pipeline_) return {};
    layout_ = detail::createMeshLayout(ctx);
    GraphicsPipelineDesc desc = detail::meshPipelineDesc(
        "mesh_forward.frag", {kHdrFormat, kSpecularFormat, kAlbedoFormat},
        VK_COMPARE_OP_LESS_OR_EQUAL, VK_CULL_MODE_BACK_BIT, layout_.pipeline);
    desc.vertexShader = "mesh_forward_skin.vert";  // [SKIN] + per-vertex SH4 (20), stress (16)
    pipeline_ = createGraphicsPipeline(ctx, desc);
    GraphicsPipelineDesc background;
    background.vertexShader = "post_fullscreen.vert";
    background.fragmentShader = "mesh_background.frag";
    background.colorFormats = {kHdrFormat, kSpecularFormat, kAlbedoFormat};
    background.depthFormat = kDepthFormat;
    background.depthTest = false;
    background.depthWrite = false;
    background.layout = layout_.pipeline;
    backgroundPipeline_ = createGraphicsPipeline(ctx, background);
    return {};
  }

  void record(FrameContext& frame) override {
    transitionImage(frame.cmd, frame.targets.ao, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);  // [SKIN]
    GpuImage* colors[] = {&frame.targets.hdr, &frame.targets.specular, &frame.targets.albedo};
    detail::beginMeshRendering(frame, colors, true);
    if (frame.frame.background.x > 0.5f) {  // behind everything: meshes overwrite it
      vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backgroundPipeline_);
      PushDescriptorWriter()
          .buffer(gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.frameBuffer)
          .image(gpu::kBindingProbe, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, frame.probe->view,
                 frame.clampSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
          .push(frame.ctx, frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.pipeline);
      vkCmdDraw(frame.cmd, 3, 1, 0, 0);
    }
    vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    detail::drawItems(frame, layout_, true);
    vkCmdEndRendering(frame.cmd);
  }

  void release(VulkanContext& ctx) override {
    if (pipeline_) vkDestroyPipeline(ctx.device(), pipeline_, nullptr);
    if (backgroundPipeline_) vkDestroyPipeline(ctx.device(), backgroundPipeline_, nullptr);
    pipeline_ = VK_NULL_HANDLE;
    backgroundPipeline_ = VK_NULL_HANDLE;
    detail::destroyMeshLayout(ctx, layout_);
  }

 private:
  detail::MeshLayout layout_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipeline backgroundPipeline_ = VK_NULL_HANDLE;  // the probe behind the scene
};

}  // namespace

std::unique_ptr<Pass> makeForwardPass() { return std::make_unique<ForwardPass>(); }

}  // namespace ira::render
