// Per-frame uniforms and per-draw push constants of the mesh passes, shared by C++
// (ira::render::gpu::FrameData / DrawConstants) and GLSL. vec4/mat4 members only (glsl_cpp.h).
// Units: centimetres (world space, DESIGN.md section 3); luminance in cd/m^2 (light_data.h).
#ifndef IRA_RENDER_FRAME_DATA_H
#define IRA_RENDER_FRAME_DATA_H

#include "glsl_cpp.h"
#include "light_data.h"
#include "shadow_data.h"
#include "skin_data.h"
#include "stress_data.h"  // [STRESS]
#include "temporal_data.h"

IRA_SHARED_BEGIN

// Vertex stream of GpuMesh (interleaved, 48 bytes): location 0 position (vec3, cm),
// 1 normal (vec3), 2 uv (vec2, OBJ convention v up), 3 tangent (vec4, glTF convention).
IRA_CONST(uint, kVertexStride, 48)

// Bindings of the mesh passes' push-descriptor set 0.
IRA_CONST(uint, kBindingFrame, 0)
IRA_CONST(uint, kBindingAlbedo, 1)
IRA_CONST(uint, kBindingNormal, 2)
IRA_CONST(uint, kBindingSpecGloss, 3)
IRA_CONST(uint, kBindingProbe, 4)    // samplerCube: prefiltered specular radiance, mip 0 = gloss 1
IRA_CONST(uint, kBindingBrdfLut, 5)  // sampler2D: split-sum (A, B) at (n.v, gloss)
// Reserved ranges of later features (each names its bindings in its own shared header):
// 6-7 shadows and transmittance, 8-11 skin (microstructure, occlusion), 12-13 temporal
// (SMAA T2x), 14-15 subsurface scattering.
IRA_CONST(uint, kBindingFirstShadow, 6)
IRA_CONST(uint, kBindingFirstSkin, 8)
IRA_CONST(uint, kBindingFirstTemporal, 12)
IRA_CONST(uint, kBindingFirstSss, 14)
IRA_CONST(uint, kBindingFirstStress, 16)  // [STRESS] 16-19: stress_data.h

struct FrameData {
  mat4 view;            // world (cm) -> camera; camera looks along -z
  mat4 projection;      // camera -> Vulkan clip space (y down, z in [0, 1])
  mat4 viewProjection;  // projection * view
  vec4 cameraPosition;  // xyz: camera position in world cm; w: exposure (luminance multiplier)
  vec4 viewport;        // width, height, 1 / width, 1 / height (pixels)
  vec4 ambient;         // rgb: uniform ambient illuminance / pi (cd/m^2 on albedo 1); w: 0
  GpuLightSet lightSet;  // probe.x: probe luminance scale (0 = no probe), probe.y: its mips
  vec4 sh[9];           // rgb: 9 SH coefficients of the probe radiance (projectSh9 order)
  mat4 inverseViewProjection;  // Vulkan clip space -> world (cm)
  vec4 background;      // x: 1 = the forward pass draws the probe's mip 0 behind the scene
  ShadowFrameData shadows;
  SkinFrameData skin;
  TemporalFrameData temporal;
};

// Push constants of one draw: exactly 128 bytes, the Vulkan minimum maxPushConstantsSize; do not
// grow it (put more per-material data in a buffer).
struct DrawConstants {
  mat4 model;         // object -> world (cm); rotation + translation + uniform scale only
  vec4 albedoFactor;  // rgb multiplies the albedo map (linear); a: unused
  vec4 material;      // x: gloss multiplier of the spec-gloss map's G, y: F0,
                      // z: specular scale multiplier of the map's R, w: 1 = use the normal map
  vec4 skin;          // skin shading parameters of this material (skin_data.h documents them)
  vec4 translucency;  // rgb: transmittance colour (shadow_data.h); w: SSS strength in [0, 1]
};

IRA_SHARED_END

#endif  // IRA_RENDER_FRAME_DATA_H
