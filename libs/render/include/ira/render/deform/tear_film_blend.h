#pragma once
// The wetness blendshape of a tear film (notes 3312-3340, "Wetness Geometry Blendshape": "we
// created three different geometries for wetness ... and just blend shape them"): one drawn
// instance whose positions are lerp(dry, wet, wetness), evaluated on the GPU each frame in the
// renderer's "deform" pass (GpuBlendshapes with the dry state as neutral and wet - dry as its one
// shape, then GpuMeshDeformer for the normals and the vertex stream). The transparency pass then
// draws it as a soft particle (passes/transparency_pass.h), so a drained (dry) film lying on the
// globe fades out by itself. ICT-FaceKit ships the wet state; face::dryTearFilm makes the dry one.
//
// Usage: renderer.addComputeStep([blend](VkCommandBuffer cmd) { blend->record(cmd); }).

#include <memory>
#include <span>

#include <vulkan/vulkan.h>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/mesh/mesh.h"

namespace ira::render {

class VulkanContext;
class GpuBlendshapes;
class GpuMeshDeformer;
struct GpuMesh;

class TearFilmBlend {
 public:
  // `wet`: the film mesh as uploaded to `target` (Renderer::addMesh / createGpuMesh), its
  // positions the wet state; `dry`: the dry state, one position per wet vertex (cm). Both and
  // `target` outlive the blend. Errors: sizes differ (Error::invalidInput), out of memory.
  static Expected<std::unique_ptr<TearFilmBlend>> create(VulkanContext& ctx, const mesh::Mesh& wet,
                                                         std::span<const Vec3f> dry,
                                                         GpuMesh& target);
  ~TearFilmBlend();
  TearFilmBlend(const TearFilmBlend&) = delete;
  TearFilmBlend& operator=(const TearFilmBlend&) = delete;

  // Wetness in [0, 1] (clamped): 0 = dry, 1 = wet (default). Takes effect in the next record().
  void setWetness(float wetness);
  float wetness() const { return wetness_; }
  // Records the blend and the vertex-stream update (compute; ends with a barrier to vertex input).
  void record(VkCommandBuffer cmd);

  // The drying shape wet -> dry as a sparse delta over the vertices that move (|d| > 1e-6 cm), for
  // rigs that already blend the film with the face (weight 1 - wetness). Contract: same sizes.
  static face::SparseDelta dryingDelta(std::span<const Vec3f> wet, std::span<const Vec3f> dry);

 private:
  TearFilmBlend() = default;
  std::unique_ptr<GpuBlendshapes> shapes_;
  std::unique_ptr<GpuMeshDeformer> deformer_;
  float wetness_ = 1.0f;
};

}  // namespace ira::render
