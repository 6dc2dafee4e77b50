#include "ira/render/deform/tear_film_blend.h"

#include <algorithm>
#include <array>
#include <vector>

#include "ira/core/check.h"
#include "ira/render/deform/gpu_blendshapes.h"
#include "ira/render/deform/gpu_mesh_deformer.h"

namespace ira::render {

TearFilmBlend::~TearFilmBlend() = default;

face::SparseDelta TearFilmBlend::dryingDelta(std::span<const Vec3f> wet,
                                             std::span<const Vec3f> dry) {
  IRA_CHECK(wet.size() == dry.size(), "TearFilmBlend::dryingDelta: sizes differ");
  face::SparseDelta delta;
  for (std::size_t v = 0; v < wet.size(); ++v) {
    const Vec3f d = dry[v] - wet[v];
    if (d.norm() > 1e-6f) {
      delta.vertices.push_back(std::uint32_t(v));
      delta.offsets.push_back(d);
    }
  }
  return delta;
}

Expected<std::unique_ptr<TearFilmBlend>> TearFilmBlend::create(VulkanContext& ctx,
                                                               const mesh::Mesh& wet,
                                                               std::span<const Vec3f> dry,
                                                               GpuMesh& target) {
  if (dry.size() != wet.positions.size()) {
    return Error::invalidInput("TearFilmBlend: " + std::to_string(dry.size()) +
                               " dry positions for " + std::to_string(wet.positions.size()) +
                               " film vertices");
  }
  std::unique_ptr<TearFilmBlend> blend(new TearFilmBlend());
  // Neutral = dry, shape = wet - dry (the drying delta reversed), weight = wetness.
  face::SparseDelta wetting = dryingDelta(dry, wet.positions);
  const std::array<face::SparseDelta, 1> shapes{std::move(wetting)};
  IRA_TRY_ASSIGN(blend->shapes_, GpuBlendshapes::create(ctx, dry, shapes));
  IRA_TRY_ASSIGN(blend->deformer_, GpuMeshDeformer::create(ctx, wet, target));
  blend->setWetness(1.0f);
  return blend;
}

void TearFilmBlend::setWetness(float wetness) {
  wetness_ = std::clamp(wetness, 0.0f, 1.0f);
  const float weights[] = {wetness_};
  shapes_->setWeights(weights);
}

void TearFilmBlend::record(VkCommandBuffer cmd) {
  shapes_->record(cmd);
  deformer_->record(cmd, shapes_->output());
}

}  // namespace ira::render
