#include "ira/render/deform/gpu_stress_deformer.h"

#include <span>
#include <string>

#include "deform_data.h"
#include "deform_helpers.h"
#include "ira/core/check.h"
#include "ira/mesh/adjacency.h"
#include "ira/mesh/triangulate.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/descriptors.h"
#include "ira/render/vk/vulkan_context.h"
#include "stress_data.h"

namespace ira::render {

Expected<std::unique_ptr<GpuStressDeformer>> GpuStressDeformer::create(VulkanContext& ctx, const mesh::Mesh& mesh,
                                                                       Buffer& target) {
  const mesh::IndexedTriangles tris = mesh::toIndexedTriangles(mesh);
  const std::size_t w = tris.vertexCount();
  IRA_CHECK(target.size >= (gpu::kStressHeaderFloats + w) * sizeof(float),
            "GpuStressDeformer: the stress buffer holds fewer than " + std::to_string(w) + " render vertices");
  const mesh::Adjacency adjacency = mesh::computeAdjacency(mesh);
  std::unique_ptr<GpuStressDeformer> result(new GpuStressDeformer(ctx));
  IRA_TRY_ASSIGN(result->stress_, GpuStress::create(ctx, mesh.positions, adjacency.neighbourStart, adjacency.neighbours));
  result->target_ = &target;
  result->renderVertices_ = w;
  IRA_TRY_ASSIGN(result->sourceVertex_, detail::createStorageBuffer(ctx, std::as_bytes(std::span(tris.sourceVertex))));
  detail::createDeformPipeline(ctx, 3, "deform_stress_scatter.comp", result->set_, result->layout_, result->pipeline_);
  return result;
}

GpuStressDeformer::~GpuStressDeformer() {
  ctx_.waitIdle();
  detail::destroyDeformPipeline(ctx_, set_, layout_, pipeline_);
  destroyBuffer(ctx_, sourceVertex_);
}

void GpuStressDeformer::record(VkCommandBuffer cmd, const Buffer& positions) {
  stress_->record(cmd, positions);  // ends with a compute -> compute / vertex barrier
  // The previous frame's vertex-shader reads of the target, before this frame's writes.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  PushDescriptorWriter()
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, stress_->output())
      .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sourceVertex_)
      .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *target_)
      .push(ctx_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
  gpu::DeformConstants constants;
  constants.counts = {static_cast<std::uint32_t>(renderVertices_), 0, 0, 0};
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
  vkCmdDispatch(cmd, static_cast<std::uint32_t>((renderVertices_ + gpu::kDeformGroupSize - 1) / gpu::kDeformGroupSize),
                1, 1);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace ira::render
