#pragma once
// Internal (Renderer::addMesh): the GPU side of a StressMaterial (stress_data.h): the three map
// sets as 2D-array images (layer = kStressLayer*, full mip chains) and the per-vertex stress
// buffer with its header.

#include <array>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "ira/core/error.h"
#include "ira/image/image.h"
#include "ira/render/frame_context.h"
#include "ira/render/stress_material.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/gpu_image.h"
#include "stress_data.h"

namespace ira::render {
class VulkanContext;
}

namespace ira::render::detail {

enum class StressMapKind { kNormal, kAlbedo, kDisplacement };

// One 2D-array image of kStressLayers layers from `maps` (all of one size): RGBA8 UNORM
// (normal), RGBA8 sRGB (albedo) or RG16F with r = value * scale (displacement); mips by blits;
// left in SHADER_READ_ONLY. Errors: sizes differ or a map is empty/missing (invalidInput), out of
// memory.
Expected<GpuImage> uploadStressArray(VulkanContext& ctx, const std::array<const image::Image*, 3>& maps,
                                     StressMapKind kind, float scale = 1.0f);
// A 1x1, one-layer 2D-array stand-in of `kind` (flat normal, white albedo, zero displacement).
Expected<GpuImage> makeStressArrayFallback(VulkanContext& ctx, StressMapKind kind);

// The per-vertex buffer: StressHeader + max(renderVertices, 4) zero floats (STORAGE, TRANSFER).
Expected<Buffer> createStressVertexBuffer(VulkanContext& ctx, std::uint32_t renderVertices,
                                          const gpu::StressHeader& header);
// Rewrites the header (a transfer; waits).
Status writeStressHeader(VulkanContext& ctx, Buffer& buffer, const gpu::StressHeader& header);

// What one renderer instance owns for its StressMaterial (all invalid without stress maps), and
// the renderer's stand-ins (1x1 arrays and a header-only buffer with z = 0).
struct GpuStressInstance {
  GpuImage normal, albedo, displacement;
  Buffer vertices;
  gpu::StressHeader header;  // as uploaded with enabled = material.enabled
  gpu::StressHeader onHeader;  // the same with the blend on (Renderer::setStressEnabled)
};
// Uploads `material`'s maps (when hasMaps()) and creates the buffer for `renderVertices`.
// Errors: maps of one kind differ in size, albedo/displacement sets incomplete (invalidInput),
// ranges <= 0 (invalidInput), out of memory. Nothing is left allocated on error.
Expected<GpuStressInstance> uploadStressMaterial(VulkanContext& ctx, const StressMaterial& material,
                                                 std::uint32_t renderVertices);
Expected<GpuStressInstance> makeStressFallback(VulkanContext& ctx);
void destroyStressInstance(VulkanContext& ctx, GpuStressInstance& stress);
// Points the material's stress bindings at `own` where it has them, else at `fallback`.
void bindStress(const GpuStressInstance& own, const GpuStressInstance& fallback, GpuMaterial& material);

}  // namespace ira::render::detail
