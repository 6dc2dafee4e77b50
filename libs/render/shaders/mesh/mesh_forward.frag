#version 460
// Forward HDR pass (notes 3981-4250: after the Z pre-pass and SSAO, before SSS). Each feature's
// code lives in its own include, called from main() below:
//   forward_surface.glsl  the SurfaceSample from the material maps, and the ambient + probe light
//   forward_shadows.glsl  per-light shadow visibility and transmittance
//   forward_outputs.glsl  the MRT outputs (hdr, specular, albedo)
// Procedural lights use the skin BRDF of common_lights.glsl (Lambert + two-lobe Black Ops 2
// specular). Units: luminance cd/m^2 before exposure; 1 / view depth in 1/cm (notes 4215-4232).
#include "frame_data.h"
#include "common_lights.glsl"
#include "common_environment.glsl"

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };
layout(set = 0, binding = 1) uniform sampler2D albedoMap;    // linear (sRGB format)
layout(set = 0, binding = 2) uniform sampler2D normalMap;    // tangent space, [0,1] encoded
layout(set = 0, binding = 3) uniform sampler2D specGlossMap; // r: specular scale, g: gloss
layout(set = 0, binding = 4) uniform samplerCube probeMap;  // prefiltered radiance, mip 0 = gloss 1
layout(set = 0, binding = 5) uniform sampler2D brdfLut;     // split-sum (A, B) at (n.v, gloss)
layout(push_constant) uniform DrawPush { DrawConstants draw; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;

#include "forward_surface.glsl"
#include "forward_stress.glsl"  // [STRESS]
#include "forward_shadows.glsl"
#include "forward_outputs.glsl"

void main() {
  vec3 geometricNormal = normalize(inNormal);
  SurfaceSample surface = buildSurface(geometricNormal);
  applyStressDetail(surface, geometricNormal);  // [STRESS] stress-blended map sets
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  ambientLighting(surface, diffuse, specular);
  uint lightCount = min(frame.lightSet.counts.x, kMaxLights);
  for (uint i = 0; i < lightCount; ++i) {
    LightSample light = evaluateLight(frame.lightSet.lights[i], inWorldPosition);
    float visibility = lightVisibility(i, inWorldPosition, geometricNormal);
    float nDotL = max(dot(surface.normal, light.toLight), 0.0);
    diffuse += lambertBrdf(surface.albedo) * light.illuminance * (nDotL * visibility);
    specular += surface.specularScale *
                specularLobesBrdf(surface.normal, surface.toEye, light.toLight, surface.gloss,
                                  surface.f0, frame.skin.switches.w < 0.5) *
                light.illuminance * (nDotL * visibility);
    diffuse += lightTransmittance(i, surface, light, inWorldPosition, geometricNormal);
  }
  float viewDepth = -(frame.view * vec4(inWorldPosition, 1.0)).z;
  writeForwardOutputs(diffuse, specular, surface, viewDepth);
}
