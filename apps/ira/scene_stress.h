#pragma once
// `ira render`: a scene material's stress-driven detail (docs/stress.md, docs/scene-format.md
// "stress_maps"): the three map sets that `ira stress extract` wrote, loaded for
// render::StressMaterial. The vertex stress comes from GpuStressDeformer on the deformed
// positions of a performance-driven ICT rig (cmd_render.cpp); static meshes show the rest set.

#include <array>

#include "ira/core/error.h"
#include "ira/image/image.h"
#include "ira/render/material.h"
#include "ira/render/scene.h"

namespace ira::cli {

struct SceneStressMaps {
  std::array<image::Image, 3> normal, albedo, displacement;  // rest, compression, stretch
  bool loaded() const { return !normal[0].empty(); }
};

// Reads {rest,compression,stretch}_{normal,displacement}.exr (required) and _albedo.exr (optional,
// all three or none) from scene.stressMaps; nothing when that is empty. Errors: a missing or
// unreadable file (named).
Expected<SceneStressMaps> loadSceneStressMaps(const render::SceneMaterial& scene);

// Points material.stress at `maps` (when loaded) with the scene's ranges, switch and parallax.
void applySceneStress(const render::SceneMaterial& scene, const SceneStressMaps& maps, render::Material& material);

}  // namespace ira::cli
