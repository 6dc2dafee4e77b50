#pragma once
// Per-frame switches of the skin detail and occlusion shading (FrameInput::skin), packed into
// FrameData::skin (shaders/shared/skin_data.h). Per-material parameters (microstructure, cavity,
// AO / bent normal maps) are in Material. docs/skin.md.
// Based on: notes 1792-1830 (variance to gloss), 2041-2098 (cavity), 2114-2316 (occlusion),
// 3135-3163 (ambient SSS from SH).

#include "frame_data.h"
#include "ira/core/math.h"

namespace ira::render {

enum class AoMode {
  kRegular = 0,     // ao * albedo (notes 2278-2279)
  kSaturated = 1,   // ao * pow(albedo, (1 + s) - s * ao) (notes 2276-2277, [Driancourt2012])
  kColorBleed = 2,  // pow(ao, 1 - strength) * albedo (notes 2314-2316)
};

struct SkinSettings {
  bool ssao = true;       // multiply ambient by the `ao` target (all 1 while the ssao pass is off)
  bool bakedAo = true;    // use the materials' occlusion maps (R); final AO = min(baked, SSAO)
  float specularOcclusionPower = 8.0f;  // notes 2218; 0 = no specular occlusion on the probe
  AoMode aoMode = AoMode::kRegular;
  Vec3f colorBleedStrength{0.4f, 0.15f, 0.13f};  // notes 2318 (Lauren)
  float aoSaturation = 1.0f;     // s of the saturated AO, >= 0
  bool varianceToGloss = true;   // normal / detail map variance lowers gloss (notes 1792-1830)
  bool bentNormals = true;       // bent normal maps light the ambient / probe terms
  bool cavityInFresnel = true;   // false: the notes' "not good" cavity * specular (for images)
  // false: one Blinn-Phong lobe at full weight instead of the notes' 85 % / 15 % pair (notes
  // 1602-1606), for the one-lobe vs two-lobe comparison.
  bool twoLobes = true;
  // Ambient SSS from SH (notes 3135-3163): materials with baked SH4 transmittance
  // (Material::shTransmittance) add probeScale * albedo / pi * transmittance colour * strength *
  // sum_i L_i c_i (probe radiance SH L, transmittance SH c) to the diffuse, before SSS.
  // bands 1: SH1, "just taking the ambient term" (the notes' choice when the light is not very
  // directional); 2: SH4 x SH4. Off, or a mesh without SH data: nothing is added.
  bool ambientSss = true;
  int ambientSssBands = 2;         // 1 or 2
  float ambientSssStrength = 1.0f; // >= 0

  bool operator==(const SkinSettings&) const = default;
};

// The FrameData::skin values for `settings`.
gpu::SkinFrameData packSkinFrame(const SkinSettings& settings);

}  // namespace ira::render
