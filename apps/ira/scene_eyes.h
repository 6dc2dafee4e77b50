#pragma once
// The eyes of an ICT-FaceKit head in `ira render` scenes (docs/eyes.md): an "Eyeball left/right"
// part with an eye material is drawn as its outer shell ("Sclera left/right") by the renderer's
// "eyes" pass, configured here from the kit's geometry (face::measureEyeGeometry) with the
// procedural iris and sclera maps, the caustics bake and the reflection-occlusion bake; per frame
// the eye frames follow the pose (gaze blendshapes and head transform).

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/render/deform/tear_film_blend.h"
#include "ira/render/eye_settings.h"
#include "ira/render/renderer.h"

namespace ira::cli {

// "Sclera left" for "Eyeball left", "Sclera right" for "Eyeball right", else "".
std::string eyeShellPart(std::string_view part);
// 0 for the left eyeball (or its shell), 1 for the right, -1 otherwise.
int eyeIndexOfPart(std::string_view part);

// Sets up both eyes of the renderer's "eyes" pass for `kit` posed at `positions` (#V, cm) under
// `transform`, with the scene's eye settings (refraction, wetness, redness, SSR, caustics; the
// caustics come from settings.causticsAtlas, an `ira bake caustics` output, when set, else they
// are baked here). Errors: no eyes pass, the kit's eyes cannot be measured, the atlas cannot be
// read.
Status setupSceneEyes(render::VulkanContext& ctx, render::Renderer& renderer,
                      const face::FaceModel& kit, std::span<const Vec3f> positions,
                      const Affine3f& transform, const render::EyeSettings& settings = {});

// Moves the eye frames to the pose: `positions` (#V, cm, e.g. posedEyePositions) and the head
// transform. Eyes whose geometry cannot be measured keep their previous frame.
// settings.irisDepthCm (when >= 0) is kept against the re-measured apex.
void updateSceneEyes(render::Renderer& renderer, const face::FaceModel& kit,
                     std::span<const Vec3f> positions, const Affine3f& transform,
                     const render::EyeSettings& settings = {});

// The tear films of a scene that no performance deforms: each drawn "Lacrimal fluid left/right"
// part (`parts[i]` drawn as instance `instances[i]`, the kit's whole vertex set as
// face::partFacesMesh makes it) blended on the GPU between face::dryTearFilm and the kit's wet
// state at `wetness` (deform/tear_film_blend.h, in the renderer's deform pass). The blends must
// outlive the renderer's frames. Errors: the eyes or the film parts cannot be measured, GPU
// memory.
Expected<std::vector<std::unique_ptr<render::TearFilmBlend>>> setupSceneTearFilms(
    render::VulkanContext& ctx, render::Renderer& renderer, const face::FaceModel& kit,
    std::span<const std::string> parts, std::span<const std::uint32_t> instances, float wetness);

// The drying shapes of the kit's two lacrimal-fluid parts (wet neutral -> face::dryTearFilm), as
// kit-wide sparse deltas for a rig that already blends the films with the face: weight
// 1 - wetness each frame (render::TearFilmBlend::dryingDelta). Sides whose eye cannot be measured
// are left out (0-2 deltas).
std::vector<face::SparseDelta> tearFilmDryingShapes(const face::FaceModel& kit);

// The neutral with the expression deltas applied to the eyeball parts' vertices only (the rest
// stays neutral): cheap enough per frame. weights: one per kit expression (missing = 0).
std::vector<Vec3f> posedEyePositions(const face::FaceModel& kit, std::span<const float> weights);

}  // namespace ira::cli
