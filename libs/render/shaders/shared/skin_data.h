// Skin shading switches and parameters (microstructure, variance to gloss, cavity, occlusion;
// notes 1532-2334), shared by C++ (ira::render::gpu::SkinFrameData) and GLSL; a member of
// FrameData (frame_data.h). vec4/mat4 members only (glsl_cpp.h). docs/skin.md describes them.
//
// Per draw, DrawConstants::skin (frame_data.h) holds the material's part:
//   x  microstructure strength: scales the tangent-space xy of the tiled detail normal (notes
//      1700-1741) before RNM; 0 = no microstructure (the detail map is then not sampled)
//   y  microstructure tile frequency: tiles per UV unit (u and v)
//   z  cavity strength in [0, 1]: F0 *= mix(1, cavity, z) (notes 2080-2084, cavity in Fresnel)
//   w  flags, an integer stored as float: kSkinFlagOcclusionMap (binding 9 holds the material's
//      AO + cavity map), kSkinFlagBentNormalMap (binding 10 holds its bent normal map)
#ifndef IRA_RENDER_SKIN_DATA_H
#define IRA_RENDER_SKIN_DATA_H

#include "glsl_cpp.h"

IRA_SHARED_BEGIN

// Bindings 8-11 of the mesh passes' set 0 (frame_data.h reserves them for skin).
IRA_CONST(uint, kBindingMicrostructure, 8)  // sampler2D RGBA16F: rgb = mean normal * 0.5 + 0.5,
                                            // a = normal variance sigma^2 (notes 1796)
IRA_CONST(uint, kBindingOcclusion, 9)       // sampler2D: r = baked AO, g = cavity, [0, 1]
IRA_CONST(uint, kBindingBentNormal, 10)     // sampler2D: tangent-space bent normal, * 0.5 + 0.5
IRA_CONST(uint, kBindingSsao, 11)           // sampler2D R16F: the `ao` target (SSAO pass)

IRA_CONST(uint, kSkinFlagOcclusionMap, 1)
IRA_CONST(uint, kSkinFlagBentNormalMap, 2)
IRA_CONST(uint, kSkinFlagShTransmittance, 4)  // binding 20 holds this mesh's SH4 transmittance

// Bindings 20-23 of the forward pass's set 0 (ambient SSS from SH, notes 3135-3163).
// 20: readonly storage buffer, vec4 per RENDER vertex (gpu_mesh.h, indexed by gl_VertexIndex in
//     mesh_forward_skin.vert): the baked SH4 transmittance (bake/sh_transmittance.h, order Y00,
//     y, z, x, object space) times the material's ambientSssStrength. Read only when the draw's
//     flags have kSkinFlagShTransmittance; otherwise the mesh's vertex buffer is bound as a
//     never-read stand-in. 21-23: free.
IRA_CONST(uint, kBindingShTransmittance, 20)
// Varyings of the forward vertex stage (locations 10-12 reserved for skin): 10 = vec4 SH4
// transmittance, band 1 rotated to world space. 11-12: free.
IRA_CONST(uint, kLocationShTransmittance, 10)

// Ambient-occlusion variants of SkinFrameData::occlusion.w (notes 2272-2316).
IRA_CONST(uint, kAoModeRegular, 0)     // ao * colour
IRA_CONST(uint, kAoModeSaturated, 1)   // ao * pow(colour, (1 + s) - s * ao) [Driancourt2012]
IRA_CONST(uint, kAoModeColorBleed, 2)  // pow(ao, 1 - strength) per channel (notes 2314)

struct SkinFrameData {
  // x: 1 = multiply by the SSAO target (binding 11), y: 1 = use the materials' baked AO maps,
  // combined as min(baked, ssao) (notes 2163-2170); z: specular occlusion power (notes 2218:
  // 8; 0 = no specular occlusion); w: AO mode kAoMode*.
  vec4 occlusion;
  // rgb: colour-bleed strength (notes 2316: Lauren (0.4, 0.15, 0.13)); w: saturated-AO s.
  vec4 colorBleed;
  // x: 1 = normal variance reduces gloss (notes 1792-1830), y: 1 = bent normals light the
  // ambient/SH and probe terms (notes 2251-2262), z: 1 = cavity in Fresnel (else cavity
  // multiplies the specular, the notes' "not good" variant 2082), w: 1 = one specular lobe
  // at full weight instead of the two-lobe blend (notes 1602-1606; for comparisons).
  vec4 switches;
  // Ambient SSS from the probe's SH (notes 3135-3163): x: 1 = on (for draws with SH4
  // transmittance), y: bands of the product, 1 = SH1 (the ambient term alone) or 2 = SH4 x SH4;
  // z: strength (>= 0); w: unused. Adds to the diffuse, before SSS:
  //   probeScale * albedo / pi * translucency.rgb * z * sum_{i < y^2} L_i c_i
  vec4 ambientSss;
};

IRA_SHARED_END

#endif  // IRA_RENDER_SKIN_DATA_H
