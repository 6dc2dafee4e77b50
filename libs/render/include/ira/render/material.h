#pragma once
// What the forward pass needs to shade one mesh: factors and optional maps. Maps are copied to
// the GPU when the mesh is added; a missing map is a 1×1 default (white albedo, flat normal,
// white spec-gloss), so the factors alone describe an untextured material.

#include <array>
#include <span>

#include "ira/core/math.h"
#include "ira/image/image.h"
#include "ira/render/stress_material.h"  // [STRESS]

namespace ira::render {

struct Material {
  Vec3f albedo{0.8f, 0.8f, 0.8f};  // linear multiplier of the albedo map, [0, 1]
  float gloss = 86.0f / 255.0f;    // [0, 1] (notes 1898, "Main" skin), multiplies the map's G
  float f0 = 0.028f;               // specular reflectance at normal incidence (skin)
  float specularScale = 1.0f;      // multiplies the map's R; 0 = diffuse only
  // [SSS] Screen-space subsurface scattering strength in [0, 1] (DrawConstants::translucency.w;
  // the "sss" pass, docs/sss.md): 0 = none (default), 1 = skin.
  float sssStrength = 0.0f;
  // [SHADOWS] Transmittance (docs/shadows.md, notes 2828-3163): the one-Gaussian colour
  // (notes 3014, DrawConstants::translucency.rgb = colour * strength); black = none (default).
  Vec3f transmittanceColor = Vec3f::Zero();
  float transmittanceStrength = 1.0f;  // >= 0
  bool castsShadow = true;  // false: not drawn into shadow maps (eyeballs, notes 3666-3681)
  // [EYES] 0 or 1: this mesh is that eye's outer shell and the "eyes" pass shades it
  // (passes/eye_pass.h); -1 = not an eye.
  int eye = -1;
  // [EYES] A tear film (the lacrimal fluid of the eyes, notes 3312-3340): not drawn by the opaque
  // passes but by "transparency" as a soft, blurring water layer (passes/transparency_pass.h).
  bool tearFilm = false;
  // Optional maps in ira::image::Image conventions (row 0 at the top, linear values). Pointers
  // need only be valid during Renderer::addMesh.
  const image::Image* albedoMap = nullptr;     // RGB(A), linear; stored as sRGB 8-bit
  const image::Image* normalMap = nullptr;     // tangent space, xyz in [0,1] (glTF convention)
  const image::Image* specGlossMap = nullptr;  // R: specular scale, G: gloss, [0,1]
  // [SKIN] microstructure, cavity and occlusion (docs/skin.md, shaders/shared/skin_data.h).
  const image::Image* occlusionMap = nullptr;   // R: baked AO, G: cavity, [0,1] (white = none)
  const image::Image* bentNormalMap = nullptr;  // tangent-space bent normal, encoded as normalMap
  float microstructureStrength = 0.0f;   // tiled detail normal xy scale; 0 = off (notes 1700-1741)
  float microstructureFrequency = 64.0f; // detail tiles per UV unit
  float cavityStrength = 1.0f;           // [0,1]: F0 *= mix(1, cavity, strength) (notes 2084)
  // [STRESS] rest / compression / stretch map sets blended by the run-time vertex stress
  // (stress_material.h, docs/stress.md); none by default.
  StressMaterial stress;
  // [SKIN] Ambient SSS from SH (notes 3135-3163, SkinSettings::ambientSss): the baked SH4
  // transmittance per mesh vertex (#V of the mesh given to addMesh, or empty = none; order Y00,
  // y, z, x in object space: bake::vertexShTransmittance, `ira bake sh4`), and its strength
  // (>= 0; 0 = off). Also needs a transmittanceColor. Valid only during Renderer::addMesh.
  std::span<const std::array<float, 4>> shTransmittance;
  float ambientSssStrength = 1.0f;
};

}  // namespace ira::render
