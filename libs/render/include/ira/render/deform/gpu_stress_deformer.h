#pragma once
// The run-time stress step of a deforming mesh (docs/stress.md): every frame, from the deformed
// positions of the source vertices (e.g. GpuSkinning::output(), the same buffer GpuMeshDeformer
// reads), the edge-length stress per source vertex (GpuStress, deform_stress.comp) scattered to
// the render vertices (deform_stress_scatter.comp, through the same source-vertex map as
// GpuMeshDeformer's scatter) into the mesh's stress buffer (Renderer::stressBuffer), which
// mesh_forward.vert reads by gl_VertexIndex (stress_data.h). Record it in the "deform" pass
// (Renderer::addComputeStep) after the skinning dispatch.
//
// Based on: course notes lines 131-135 ("uses surface stress values to blend ... maps") and
// 4416-4444 (stress as the average length of neighbour edges).

#include <memory>

#include <vulkan/vulkan.h>

#include "ira/core/error.h"
#include "ira/mesh/mesh.h"
#include "ira/render/deform/gpu_stress.h"
#include "ira/render/vk/buffer.h"

namespace ira::render {

class VulkanContext;

class GpuStressDeformer {
 public:
  // mesh: the source mesh in its rest pose (the one given to Renderer::addMesh); target: that
  // instance's Renderer::stressBuffer (kStressHeaderFloats + #render-vertex floats). Both outlive
  // the deformer. Contract: target is large enough. Errors: out of memory.
  static Expected<std::unique_ptr<GpuStressDeformer>> create(VulkanContext& ctx, const mesh::Mesh& mesh,
                                                             Buffer& target);
  ~GpuStressDeformer();
  GpuStressDeformer(const GpuStressDeformer&) = delete;
  GpuStressDeformer& operator=(const GpuStressDeformer&) = delete;

  // Records the stress of `positions` (>= 3V floats, cm) and the scatter into the target, with
  // barriers (compute -> compute, vertex-shader reads).
  void record(VkCommandBuffer cmd, const Buffer& positions);
  // Per source vertex stress of the last recorded frame (#V floats).
  const Buffer& sourceStress() const { return stress_->output(); }
  std::size_t renderVertexCount() const { return renderVertices_; }

 private:
  explicit GpuStressDeformer(VulkanContext& ctx) : ctx_(ctx) {}
  VulkanContext& ctx_;
  std::unique_ptr<GpuStress> stress_;
  Buffer* target_ = nullptr;
  std::size_t renderVertices_ = 0;
  Buffer sourceVertex_;
  VkDescriptorSetLayout set_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace ira::render
