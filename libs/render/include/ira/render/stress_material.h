#pragma once
// A material's stress-driven detail (docs/stress.md): the three map sets that `ira stress
// extract` writes (rest, compression, stretch; normal, albedo, displacement each) and how the
// run-time vertex stress selects between them (shaders/shared/stress_data.h).
//
// Based on: course notes lines 75, 131-135 ("uses surface stress values to blend diffuse
// texture, specular, normal, and displacement maps") and 4446-4493 (the three map sets).

#include <array>

#include "ira/image/image.h"

namespace ira::render {

struct StressMaterial {
  // Indexed by gpu::kStressLayerRest / Compression / Stretch. Pointers need only be valid during
  // Renderer::addMesh. normal: RGB encoded n * 0.5 + 0.5; albedo: RGB linear; displacement:
  // 1 channel, cm along the normal. Normal maps are required for a stress material (all three
  // of the same size); albedo and displacement sets are optional but all-or-none, each set of
  // one size. A material with stress maps ignores its albedoMap (the blended albedo replaces it)
  // and applies the blended normal on top of normalMap/microstructure.
  std::array<const image::Image*, 3> normal{};
  std::array<const image::Image*, 3> albedo{};
  std::array<const image::Image*, 3> displacement{};
  // Log units of edge-length stress (ln L / L_rest) that give the full compression / stretch
  // set; > 0. Smaller = stronger. Defaults: 0.15 (about -14 % / +16 % mean edge length).
  float compressionRange = 0.15f;
  float stretchRange = 0.15f;
  // Rest dead zone, log units of stress (>= 0, below both ranges): |stress| up to it blends
  // nothing (the rest set), beyond it the weight rises linearly to 1 at the range. Set it to the
  // rig's stress noise (stress::stressNoiseRms: the RMS error of the rig's vertex stress against
  // the dense motion's), so that the noise of a near-rest pose does not blend in detail extracted
  // at other frames. Default 0 (the plain linear blend).
  float deadZone = 0.0f;
  bool enabled = true;          // false: the rest set only (Renderer::setStressEnabled)
  bool parallax = true;         // parallax offset mapping by the displacement sets
  float parallaxScale = 1.0f;   // multiplies the displacement (cm) for the parallax offset

  bool hasMaps() const { return normal[0] && normal[1] && normal[2]; }
};

}  // namespace ira::render
