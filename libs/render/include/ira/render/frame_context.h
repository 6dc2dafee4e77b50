#pragma once
// What a pass sees while it records one frame.

#include <array>
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "frame_data.h"
#include "ira/render/frame_targets.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/gpu_image.h"

namespace ira::render {

class VulkanContext;

// A material's GPU side: its maps (or the renderer's 1×1 defaults) and factors.
struct GpuMaterial {
  const GpuImage* albedo = nullptr;
  const GpuImage* normal = nullptr;
  const GpuImage* specGloss = nullptr;
  const GpuImage* occlusion = nullptr;       // [SKIN] r: AO, g: cavity (binding 9)
  const GpuImage* bentNormal = nullptr;      // [SKIN] tangent-space bent normals (binding 10)
  const GpuImage* microstructure = nullptr;  // [SKIN] tiled detail normal + variance (binding 8)
  const Buffer* shTransmittance = nullptr;   // [SKIN] SH4 per render vertex (binding 20) or null
  // [STRESS] bindings 16-19 (stress_data.h): the per-vertex stress buffer (the renderer's
  // stand-in, header z = 0, without stress maps) and the map-set arrays (or 1x1 stand-ins).
  const Buffer* stressVertices = nullptr;
  const GpuImage* stressNormal = nullptr;
  const GpuImage* stressAlbedo = nullptr;
  const GpuImage* stressDisplacement = nullptr;
  gpu::vec4 albedoFactor;
  gpu::vec4 material;  // DrawConstants::material
  gpu::vec4 skin;          // DrawConstants::skin
  gpu::vec4 translucency;  // DrawConstants::translucency
  bool castsShadow = true;  // [SHADOWS] drawn into the shadow maps (Material::castsShadow)
  int eye = -1;             // [EYES] Material::eye
  bool tearFilm = false;    // [EYES] Material::tearFilm: in FrameContext::transparentDraws
};

// One mesh instance to draw.
struct DrawItem {
  const GpuMesh* mesh = nullptr;
  const GpuMaterial* material = nullptr;
  gpu::mat4 model;
  gpu::mat4 previousModel;  // [POST] the model matrix of the previous frame (velocity)
};

struct FrameContext {
  VulkanContext& ctx;
  VkCommandBuffer cmd;
  FrameTargets& targets;
  const std::vector<DrawItem>& draws;
  const gpu::FrameData& frame;  // the values in frameBuffer
  const Buffer& frameBuffer;    // uniform buffer holding `frame`
  VkSampler linearSampler;      // repeat, mipmapped
  VkSampler pointSampler;       // clamp to edge, nearest
  std::uint64_t frameIndex;
  const GpuImage* probe = nullptr;     // prefiltered specular cube (a black 1x1 cube without one)
  const GpuImage* brdfLut = nullptr;   // environment BRDF table
  VkSampler clampSampler = VK_NULL_HANDLE;  // linear, mipmapped, clamp to edge
  // [SHADOWS] map i (R32F linear depth, SHADER_READ_ONLY) once the "shadows" pass rendered it
  // this frame; null otherwise (passes/shadow_pass.h).
  std::array<const GpuImage*, gpu::kMaxShadowMaps> shadowMaps{};
  // [EYES] Items drawn only by the "transparency" pass (tear films), not by the opaque passes.
  const std::vector<DrawItem>* transparentDraws = nullptr;
};

}  // namespace ira::render
