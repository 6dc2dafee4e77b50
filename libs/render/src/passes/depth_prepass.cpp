#include "ira/render/passes/depth_prepass.h"

#include <cstring>
#include <unordered_map>
#include <utility>

#include "ira/core/math.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/descriptors.h"
#include "ira/render/vk/pipeline.h"
#include "ira/render/vk/vulkan_context.h"
#include "pass_helpers.h"

namespace ira::render {
namespace {

// The pre-pass push block (mesh_velocity.vert VelocityPush): 128 bytes.
struct VelocityPush {
  gpu::mat4 model;
  gpu::mat4 previousModel;
};
static_assert(sizeof(VelocityPush) == 128, "the Vulkan minimum push-constant size");

// The previous frame's vertex stream of a mesh (velocity of deforming meshes): two copies,
// ping-pong by frame parity. At the end of frame t the pre-pass copies the mesh's current
// stream (after the "deform" pass) into copies[t & 1]; frame t + 1 reads copies[t & 1].
struct PreviousVertices {
  Buffer copies[2];
  std::uint64_t written[2] = {~0ull, ~0ull};  // frame index of each copy's contents
  std::uint64_t lastUsed = 0;
};

class DepthPrepass final : public Pass {
 public:
  std::string_view name() const override { return "z_prepass"; }
  PassResources resources() const override { return {{}, {"depth", "velocity"}}; }

  Status prepare(VulkanContext& ctx, const FrameTargets&) override {
    if (pipeline_) return {};
    const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    set_ = DescriptorLayoutBuilder()
               .add(gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both)
               .add(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT)
               .build(ctx);
    layout_ = createPipelineLayout(ctx, {set_}, {{both, 0, sizeof(VelocityPush)}});
    GraphicsPipelineDesc desc;
    desc.vertexShader = "mesh_velocity.vert";
    desc.fragmentShader = "mesh_velocity.frag";
    desc.vertexBindings = meshVertexBindings();
    desc.vertexAttributes = meshVertexAttributes();
    desc.vertexAttributes.resize(1);  // mesh_velocity.vert reads the position only
    desc.colorFormats = {kVelocityFormat};
    desc.depthFormat = kDepthFormat;
    desc.depthTest = true;
    desc.depthWrite = true;
    desc.depthCompare = VK_COMPARE_OP_LESS;
    desc.cullMode = VK_CULL_MODE_BACK_BIT;
    desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    desc.layout = layout_;
    pipeline_ = createGraphicsPipeline(ctx, desc);
    return {};
  }

  void record(FrameContext& frame) override {
    GpuImage& depth = frame.targets.depth;
    GpuImage& velocity = frame.targets.velocity;
    depth.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // cleared: previous contents not needed
    transitionImage(frame.cmd, depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    velocity.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    transitionImage(frame.cmd, velocity, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = depth.view;
    attachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.clearValue.depthStencil = {1.0f, 0};
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = velocity.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;  // background: no motion
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, depth.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &attachment;
    vkCmdBeginRendering(frame.cmd, &rendering);
    vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    detail::setViewport(frame.cmd, depth.extent.width, depth.extent.height);
    PushDescriptorWriter writer;
    for (const DrawItem& item : frame.draws) {
      writer.buffer(gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.frameBuffer);
      writer.buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, previousVertices(frame, *item.mesh));
      writer.push(frame.ctx, frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
      VelocityPush push;
      push.model = item.model;
      push.previousModel = item.previousModel;
      vkCmdPushConstants(frame.cmd, layout_,
                         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                         sizeof(push), &push);
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(frame.cmd, 0, 1, &item.mesh->vertices.buffer, &offset);
      vkCmdBindIndexBuffer(frame.cmd, item.mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(frame.cmd, item.mesh->indexCount, 1, 0, 0, 0);
    }
    vkCmdEndRendering(frame.cmd);
    keepVertexStreams(frame);
  }

  void release(VulkanContext& ctx) override {
    for (auto& [mesh, previous] : previous_) {
      destroyBuffer(ctx, previous.copies[0]);
      destroyBuffer(ctx, previous.copies[1]);
    }
    previous_.clear();
    if (pipeline_) vkDestroyPipeline(ctx.device(), pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(ctx.device(), layout_, nullptr);
    if (set_) vkDestroyDescriptorSetLayout(ctx.device(), set_, nullptr);
    pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    set_ = VK_NULL_HANDLE;
  }

 private:
  // The stream mesh_velocity.vert reads as the previous frame's: the copy written in the
  // previous frame, or the current stream (no deformation known: first frame, new mesh).
  const Buffer& previousVertices(const FrameContext& frame, const GpuMesh& mesh) {
    auto found = previous_.find(&mesh);
    if (found == previous_.end() || frame.frameIndex == 0) return mesh.vertices;
    const int slot = int((frame.frameIndex - 1) & 1u);
    PreviousVertices& previous = found->second;
    if (previous.written[slot] != frame.frameIndex - 1 ||
        previous.copies[slot].size != mesh.vertices.size) {
      return mesh.vertices;
    }
    return previous.copies[slot];
  }

  // Copies every drawn mesh's current vertex stream for the next frame (after this frame's
  // reads of the other copy); drops the copies of meshes not drawn for 8 frames.
  void keepVertexStreams(FrameContext& frame) {
    VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    before.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    before.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    vkCmdPipelineBarrier(frame.cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &before, 0, nullptr, 0, nullptr);
    const int slot = int(frame.frameIndex & 1u);
    for (const DrawItem& item : frame.draws) {
      PreviousVertices& previous = previous_[item.mesh];
      previous.lastUsed = frame.frameIndex;
      Buffer& copy = previous.copies[slot];
      if (copy.size != item.mesh->vertices.size) {
        destroyBuffer(frame.ctx, copy);
        auto created = createBuffer(
            frame.ctx, item.mesh->vertices.size,
            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
            MemoryUsage::kGpuOnly);
        if (!created) continue;  // out of memory: this mesh's velocity stays rigid
        copy = std::move(*created);
      }
      if (previous.written[slot] == frame.frameIndex) continue;  // instanced mesh
      VkBufferCopy region{0, 0, item.mesh->vertices.size};
      vkCmdCopyBuffer(frame.cmd, item.mesh->vertices.buffer, copy.buffer, 1, &region);
      previous.written[slot] = frame.frameIndex;
    }
    VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    after.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    after.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
    vkCmdPipelineBarrier(frame.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         0, 1, &after, 0, nullptr, 0, nullptr);
    for (auto it = previous_.begin(); it != previous_.end();) {
      if (frame.frameIndex - it->second.lastUsed > 8) {
        // Not read since: its last use finished (frames are waited for).
        destroyBuffer(frame.ctx, it->second.copies[0]);
        destroyBuffer(frame.ctx, it->second.copies[1]);
        it = previous_.erase(it);
      } else {
        ++it;
      }
    }
  }

  std::unordered_map<const GpuMesh*, PreviousVertices> previous_;
  VkDescriptorSetLayout set_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace

std::unique_ptr<Pass> makeDepthPrepass() { return std::make_unique<DepthPrepass>(); }

}  // namespace ira::render
