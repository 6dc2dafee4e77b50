#pragma once
// The headless renderer: owns the frame targets (HDR RGBA16F, D32, tone-mapped RGBA16F, RGBA8
// sRGB output), the meshes and materials it draws and the pass graph, and renders one frame at
// a time (record, submit, wait) with per-pass GPU timings.
//
// Default pass order (notes 3981-4250, "tone map option 3"; * = disabled until enabled):
//   deform (when compute steps were added), shadows, z_prepass, ssao*, forward, eyes, sss,
//   transparency, tonemap, smaa*, dof*, bloom*, grain*, output (docs/render.md)

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"
#include "ira/render/camera.h"
#include "ira/render/environment_probe.h"
#include "ira/render/frame_targets.h"
#include "ira/render/gpu_mesh.h"
#include "ira/render/material.h"
#include "ira/render/pass_graph.h"
#include "ira/render/passes/compute_steps_pass.h"
#include "ira/render/skin_settings.h"  // [SKIN]
#include "ira/render/vk/gpu_timer.h"
#include "light_data.h"

namespace ira::render {

class VulkanContext;
namespace detail {
struct GpuStressInstance;  // [STRESS] stress/stress_upload.h
}

struct RendererParams {
  std::uint32_t width = 256;   // pixels, > 0
  std::uint32_t height = 256;  // pixels, > 0
};

// Everything that changes per frame.
struct FrameInput {
  Camera camera;
  // Up to gpu::kMaxLights lights (ira/render/shading/light_evaluation.h makeDirectionalLight,
  // makePointLight, makeSpotLight). Units: lux / candela (light_data.h).
  std::vector<gpu::GpuLight> lights;
  // Luminance (cd/m^2) multiplier before the filmic curve; shading::exposureFromEv100(ev).
  float exposure = 1.0f;
  // Uniform ambient: luminance reflected by albedo 1 (cd/m^2), i.e. ambient illuminance / pi.
  Vec3f ambient = Vec3f::Zero();
  // Multiplies the probe light's intensity (EnvironmentProbe::intensity); 0 turns it off.
  float probeScale = 1.0f;
  // Draw the probe (mip 0, times its intensity) where no mesh covers the pixel (scene
  // environment.background); hdr.a stays 0 there. Needs setEnvironment.
  bool environmentBackground = false;
  SkinSettings skin;  // [SKIN] AO / specular occlusion / variance switches (skin_settings.h)
};

struct FrameStats {
  double cpuRecordMs = 0.0;  // command recording, uniform update
  double cpuSubmitMs = 0.0;  // vkQueueSubmit2
  double waitMs = 0.0;       // fence wait (GPU execution as seen by the CPU)
  PassTimings gpu;           // per-pass GPU milliseconds (timestamps)
};

class Renderer {
 public:
  // Errors: zero width/height (Error::invalidInput), out of memory. `ctx` must outlive it.
  static Expected<std::unique_ptr<Renderer>> create(VulkanContext& ctx,
                                                    const RendererParams& params = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads a mesh with its material; returns its instance index. Errors: an empty mesh or one
  // failing mesh.validate() (Error::invalidInput), out of memory.
  Expected<std::uint32_t> addMesh(const mesh::Mesh& mesh, const Material& material = {},
                                  const Affine3f& transform = Affine3f::Identity());
  // Contract: instance < instanceCount(). Rotation + translation + uniform scale only.
  void setTransform(std::uint32_t instance, const Affine3f& transform);
  void setVisible(std::uint32_t instance, bool visible);
  std::size_t instanceCount() const { return instances_.size(); }
  GpuMesh& gpuMesh(std::uint32_t instance);
  // [STRESS] An instance added with stress maps (Material::stress, docs/stress.md): its stress
  // buffer (gpu::StressHeader + one float per render vertex, stress_data.h), written every frame
  // by GpuStressDeformer in a compute step; and the blend switch (off = the rest set only).
  // Contract: instance < instanceCount() and it was added with stress maps.
  Buffer& stressBuffer(std::uint32_t instance);
  Status setStressEnabled(std::uint32_t instance, bool enabled);

  // Records `step` every frame in the "deform" pass, before the Z pre-pass (e.g. GpuBlendshapes
  // ::record then GpuMeshDeformer::record on gpuMesh(i)). Objects it uses must outlive the
  // renderer or be removed with clearComputeSteps().
  void addComputeStep(ComputeStepsPass::Step step);
  // The probe light (notes 1297-1306): uploads probe.specularMips as a cube with those mips
  // (RGBA16F), the BRDF table and the SH coefficients; the forward pass then adds
  // intensity * (irradianceSh9(n) albedo / pi + specularScale * environmentSpecular(...)).
  // Replaces a previous probe. Errors: out of memory. Contract: >= 2 mips, face sizes halving.
  Status setEnvironment(const EnvironmentProbe& probe);
  void clearEnvironment();  // back to no probe light
  bool hasEnvironment() const { return probeMips_ > 0; }
  void clearComputeSteps();

  // Renders one frame and waits for it. Contract: input.lights.size() <= gpu::kMaxLights.
  Status render(const FrameInput& input);

  // The last frame's images (Image conventions: row 0 at the top, linear values).
  Expected<image::Image> readOutput();  // RGBA, decoded from sRGB
  Expected<image::Image> readHdr();     // RGBA: luminance (cd/m^2), a = 1/depth (1/cm)
  Expected<image::Image> readLdr();     // RGBA: tone-mapped linear, before sRGB encoding
  Expected<image::Image> readDepth();   // 1 channel, Vulkan depth in [0, 1]

  const FrameStats& lastFrame() const { return stats_; }
  PassGraph& passes() { return graph_; }
  FrameTargets& targets() { return targets_; }
  VulkanContext& context() { return ctx_; }
  std::uint32_t width() const { return targets_.width; }
  std::uint32_t height() const { return targets_.height; }

 private:
  struct Instance;
  explicit Renderer(VulkanContext& ctx);
  Status init(const RendererParams& params);
  Expected<GpuImage> uploadMap(const image::Image& map, bool srgb);

  VulkanContext& ctx_;
  FrameTargets targets_;
  PassGraph graph_;
  std::unique_ptr<GpuTimer> timer_;
  ComputeStepsPass* computeSteps_ = nullptr;
  Buffer frameBuffer_;
  VkSampler linearSampler_ = VK_NULL_HANDLE;
  VkSampler pointSampler_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  GpuImage defaultAlbedo_, defaultNormal_, defaultSpecGloss_;
  GpuImage microstructure_;  // [SKIN] tiled detail normals + variance, made by the first user
  GpuImage defaultProbe_, defaultLut_;  // black 1x1 cube and 1x1 table (no probe)
  GpuImage probeCube_, brdfLut_;        // the probe light's, when set
  VkSampler clampSampler_ = VK_NULL_HANDLE;
  std::array<Vec3f, 9> probeSh_{};
  float probeIntensity_ = 0.0f;
  std::uint32_t probeMips_ = 0;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::unique_ptr<detail::GpuStressInstance> defaultStress_;  // [STRESS] stand-ins
  FrameStats stats_;
  std::uint64_t frameIndex_ = 0;
  bool rendered_ = false;
  // [POST] previous frame's unjittered view-projection and jitter (temporal_data.h)
  Mat4f previousViewProjection_ = Mat4f::Identity();
  Vec2f previousJitter_ = Vec2f::Zero();
  bool hasPreviousFrame_ = false;
};

}  // namespace ira::render
