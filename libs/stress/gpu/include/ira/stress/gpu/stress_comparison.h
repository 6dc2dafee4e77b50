#pragma once
// The run-time check of the stress maps (docs/stress.md, "Must show"): renders the game rig with
// its stress-blended maps (GpuStressDeformer on the skinned positions every frame, the forward
// pass blending the three sets), the same rig with its rest maps only, and the dense posed source
// with its own expression skin maps (face::makeExpressionSkinMaps, the detail the maps were
// extracted from), at the same camera and lights, and scores the two rig images against the
// source over the pixels both cover (PSNR, SSIM). Used by the table data test, `ira demo` and the
// bench. Part of the ira::stress_gpu library (libs/stress/CMakeLists.txt: only where ira::render
// is built).
//
// Based on: course notes lines 75, 131-135 (the run-time blend) and 4446-4493 (the maps).

#include <memory>
#include <vector>

#include "ira/core/error.h"
#include "ira/face/skin_maps.h"
#include "ira/image/image.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/deform/gpu_skinning.h"
#include "ira/render/deform/gpu_stress_deformer.h"
#include "ira/render/renderer.h"
#include "ira/rig/mesh_sequence.h"
#include "ira/rig/skinned_rig.h"
#include "ira/stress/stress_maps.h"

namespace ira::stress {

// Images of one frame: output colour (linear RGBA) and coverage (hdr alpha > 0).
struct CompareFrame {
  image::Image source, stressed, restOnly;
  std::vector<std::uint8_t> mask;  // source and game mesh both cover the pixel, inside the face
};

struct CompareScores {
  double psnrStress = 0.0, psnrRest = 0.0;  // dB over the mask, sRGB-encoded RGB in [0, 1]
  double ssimStress = 0.0, ssimRest = 0.0;  // mean SSIM of sRGB luma over the mask (7x7 windows)
};

// How the rig's stress maps are blended (render::StressMaterial).
struct CompareBlend {
  float range = 0.2f;      // compression / stretch range, log units (used without reference maps)
  float deadZone = 0.0f;   // rest dead zone, log units, [0, range) (e.g. stressNoiseRms of the rig)
  bool parallax = true;    // parallax offset mapping by the displacement sets (docs/stress.md:
                           // measured worse than none at 256 px)
};

class StressComparison {
 public:
  // dense: the source animation (frames as the rig's); rig: the game rig; maps: its extraction
  // (with albedo; displacement drives parallax); neutral/skin: the source's neutral skin maps
  // and their parameters (expression variants are made per frame); size: square image side in
  // pixels; blend: how the sets are blended. All references
  // outlive the object. The rig is skinned on the GPU (GpuSkinning, then GpuMeshDeformer and
  // GpuStressDeformer on its output in the "deform" pass) when it has 4 influences, else on the
  // CPU (rig::skinFrame) and uploaded. The camera frames the front of the dense rest mesh's box;
  // one key light from the upper left and a uniform ambient. Errors: out of memory, uploads.
  static Expected<std::unique_ptr<StressComparison>> create(render::VulkanContext& ctx, const rig::MeshSequence& dense,
                                                            const rig::SkinnedRig& rig, const StressMaps& maps,
                                                            const face::SkinMaps& neutral,
                                                            const face::SkinMapParams& skin, std::uint32_t size,
                                                            const CompareBlend& blend);
  ~StressComparison();
  // The three images of `frame` (< dense.frameCount()). Each call adds the posed source as a new
  // instance (its maps change per frame). Errors: rendering failures.
  Expected<CompareFrame> render(std::size_t frame);
  // PSNR and SSIM of the stressed and rest-only images against the source over frame.mask.
  static CompareScores score(const CompareFrame& frame);
  render::Renderer& renderer() { return *renderer_; }
  render::FrameInput& frameInput() { return input_; }

 private:
  StressComparison() = default;
  render::VulkanContext* ctx_ = nullptr;
  const rig::MeshSequence* dense_ = nullptr;
  const rig::SkinnedRig* rig_ = nullptr;
  const face::SkinMaps* neutral_ = nullptr;
  face::SkinMapParams skin_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::GpuMeshDeformer> deformer_;
  std::unique_ptr<render::GpuStressDeformer> stress_;
  std::unique_ptr<render::GpuSkinning> skinning_;  // 4-influence rigs: skinned on the GPU
  render::Buffer positions_;
  std::uint32_t game_ = 0;
  std::vector<std::uint32_t> sourceInstances_;
  render::FrameInput input_;
};

// Side by side with 4-pixel gaps (3 channels).
image::Image sideBySide(const std::vector<const image::Image*>& images);

}  // namespace ira::stress
