#pragma once
// The eye pass (notes 3164-3764), after "forward": redraws the meshes whose Material::eye is 0 or
// 1 (the eyeballs' outer cornea + sclera shell) with mesh_eye.frag, depth test EQUAL against the
// Z pre-pass, writing the same MRT outputs as the forward pass. See mesh_eye.frag for the
// shading and docs/eyes.md. The inner iris layer of a two-layer eye mesh (ICT-FaceKit's "Iris"
// part) is not needed: hide it (Renderer::setVisible), the shader finds the iris through the
// cornea.
//
// Textures: the iris and sclera maps in the frontal projection (ira/face/eye_maps.h conventions)
// and the caustics slices and ambient map (ira/bake/eye_caustics.h) — until set, a flat grey iris,
// white sclera and no caustics (flat Lambert iris).

#include <memory>
#include <span>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/image/image.h"
#include "ira/render/pass.h"

namespace ira::render {

enum class EyeRefraction { kNone = 0, kParallax = 1, kPhysical = 2 };

// One eye, world space, centimetres.
struct EyeParams {
  bool enabled = false;
  Vec3f centre = Vec3f::Zero();     // eyeball centre
  Vec3f front = Vec3f::UnitZ();     // optical axis, out of the eye (unit)
  Vec3f up = Vec3f::UnitY();        // made perpendicular to front
  float limbusRadius = 0.70f;       // cm; ICT-FaceKit's shell: the cornea bulge ends ~0.7 cm
  float limbusWidth = 0.03f;        // cm, sigmoid width (notes 3700-3716)
  float irisPlane = 1.45f;          // cm along front from the centre (ICT: apex at 1.67)
  float eyeRadius = 1.55f;          // cm, radius the sclera map covers
  EyeRefraction refraction = EyeRefraction::kPhysical;
  float parallaxScale = 1.0f;       // parallax mode (notes 3552-3562)
  float wetness = 0.5f;             // [0, 1] (notes 3290-3310)
  float pupilScale = 1.0f;          // pupil radius multiplier (dilation > 1)
  float irisPupilFraction = 0.35f;  // the iris map's pupil radius / limbus radius
  float scleraRedness = 0.0f;       // [0, 1] (notes 3737-3764)
  float veinRedness = 0.0f;
  float scleraBlue = 0.72f;         // blue of clean sclera in the sclera map
  Vec3f scleraTint{0.85f, 0.55f, 0.52f};
  Vec3f veinTint{0.60f, 0.04f, 0.04f};
  float wrap = 0.4f;                // sclera wrap lighting (notes 3718-3735)
  float tearStrength = 0.03f;       // tear-film bump (notes 3230-3262), 0 = mirror-like
  float tearFrequency = 3.0f;       // cycles per eyeball radius
  float gloss = 0.92f;              // tear film / cornea gloss [0, 1]
  bool caustics = true;             // use the caustics texture when one is set
  float reflectionOcclusion = 1.0f; // strength of the baked map when one is set, [0, 1]
  // The notes' parallax 0.14 is for an eye UV of unit diameter; ICT-FaceKit's eyeball spans
  // 0.66 of its UV square (0.218 UV/cm x 3.04 cm), hence 0.09 (and 0.01 -> 0.0066).
  float reflectionOcclusionParallax = 0.09f;
  float reflectionOcclusionNormalOffset = 0.0066f;
};

// Screen-space reflections of both eyes (notes 3405-3500; shaders/mesh/eye_ssr.glsl). When on, the
// pass first copies hdr (the forward pass's colour and 1/depth) into hdrScratch and marches the
// cornea/sclera reflection vector against it in view space; a hit adds strength * fade * Schlick
// Fresnel * the hit's colour and scales the probe reflection by 1 - strength * fade. fade = the
// distance fade (1 up to fadeStart * maxDistance, 0 at maxDistance) times the screen-edge fade.
struct EyeSsrParams {
  bool enabled = false;
  float strength = 1.0f;      // [0, 1]
  float maxDistance = 4.0f;   // cm along the reflected ray (> 0)
  float thickness = 0.5f;     // cm: how far behind the stored surface a ray point still hits
  int steps = 24;             // ray-march steps over maxDistance (1..128)
  int refineSteps = 4;        // bisection steps after the first hit (0..8)
  float edgeFade = 0.08f;     // fraction of the screen over which hits fade out at its borders
  float fadeStart = 0.5f;     // [0, 1): fraction of maxDistance where the distance fade begins
};

class EyePass : public Pass {
 public:
  static constexpr int kMaxEyes = 2;
  EyePass();
  ~EyePass() override;

  std::string_view name() const override { return "eyes"; }
  PassResources resources() const override;
  Status prepare(VulkanContext& ctx, const FrameTargets& targets) override;
  void record(FrameContext& frame) override;
  void release(VulkanContext& ctx) override;

  // Contract: 0 <= index < kMaxEyes.
  EyeParams& eye(int index);
  EyeSsrParams& ssr();

  // Maps in the frontal projection (3+ channels, linear). Replaces earlier ones.
  // Errors: empty image, out of memory.
  Status setMaps(VulkanContext& ctx, const image::Image& iris, const image::Image& sclera);
  // The caustics bake: `slices` images of size^2 (1 channel, eye_caustics.h), the ambient map of
  // the same size, and the bake's inclination range (radians). Errors: sizes differ, none given.
  Status setCaustics(VulkanContext& ctx, std::span<const image::Image> slices,
                     const image::Image& ambient, float maxInclination);
  // The baked reflection occlusion of eye `index` in its mesh's UV layout (1+ channels, r used;
  // bake/reflection_occlusion.h). Errors: empty image, out of memory.
  Status setReflectionOcclusion(VulkanContext& ctx, int index, const image::Image& map);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ira::render
