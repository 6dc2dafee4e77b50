// Forward pass, part 1 (SKIN): the shading inputs from the material maps, and the ambient and
// probe light with occlusion. Included by mesh_forward.frag after its bindings and inputs.
//   normals    base normal map (its mip variance, notes 1824-1850) + the tiled microstructure
//              (notes 1700-1730) blended by RNM (notes 1733-1741); both variances lower gloss
//   cavity     inside the Fresnel term: F0 *= mix(1, cavity, strength) (notes 2080-2084)
//   occlusion  min(baked AO, SSAO) (notes 2163-2170) on the ambient / SH diffuse, with the
//              regular, saturated or colour-bleed variant (notes 2272-2316); specular
//              occlusion (notes 2207-2223) on the probe specular; bent normals (notes 2251-2262)
//              for the ambient / SH and probe terms
//   ambient SSS the probe's SH radiance times the baked per-vertex SH4 transmittance (notes
//              3135-3163; SH1 or SH4 x SH4), added to the diffuse before SSS
// Parameters: DrawConstants::skin and FrameData::skin (shared/skin_data.h). docs/skin.md.
#ifndef IRA_FORWARD_SURFACE_GLSL
#define IRA_FORWARD_SURFACE_GLSL

#include "common_skin.glsl"

layout(set = 0, binding = kBindingMicrostructure) uniform sampler2D microstructureMap;
layout(set = 0, binding = kBindingOcclusion) uniform sampler2D occlusionMap;
layout(set = 0, binding = kBindingBentNormal) uniform sampler2D bentNormalMap;
layout(set = 0, binding = kBindingSsao) uniform sampler2D ssaoMap;
// [SKIN] locations 10-12 (written by mesh_forward_skin.vert)
layout(location = kLocationShTransmittance) in vec4 inShTransmittance;

// Ambient transmittance integral of L(w) T(w) dw = sum_i L_i c_i over the first bands^2
// coefficients (the C++ twin: bake::ambientShTransmittance), radiance SH in projectSh9 order.
vec3 ambientShTransmittance(vec4 c, vec4 sh[9], uint bands) {
  vec3 sum = c.x * sh[0].rgb;
  if (bands >= 2u) sum += c.y * sh[1].rgb + c.z * sh[2].rgb + c.w * sh[3].rgb;
  return sum;
}

// Set by buildSurface for ambientLighting (the SurfaceSample is shared with the light loop).
vec3 skinAmbientNormal;  // world: the bent normal frame applied to the shading normal
float skinAmbientOcclusion;  // min(baked, ssao) in [0, 1]

SurfaceSample buildSurface(vec3 geometricNormal) {
  vec3 n = geometricNormal;
  vec3 ambientNormal = geometricNormal;
  float variance = 0.0;
  uint flags = uint(draw.skin.w + 0.5);
  bool useNormalMap = draw.material.w > 0.5;
  bool useDetail = draw.skin.x > 0.0;
  bool useBent = (flags & kSkinFlagBentNormalMap) != 0u && frame.skin.switches.y > 0.5;
  if (useNormalMap || useDetail || useBent) {
    vec3 t = inTangent.xyz - n * dot(n, inTangent.xyz);
    if (dot(t, t) > 1e-12) {
      t = normalize(t);
      vec3 b = cross(n, t) * inTangent.w;
      vec3 tangentNormal = vec3(0.0, 0.0, 1.0);
      if (useNormalMap) {
        vec4 base = texture(normalMap, inUv);  // rgb: mean normal * 0.5 + 0.5, a: variance
        tangentNormal = normalize(base.xyz * 2.0 - 1.0);
        variance += base.a;
      }
      if (useDetail) {
        vec4 detail = texture(microstructureMap, inUv * draw.skin.y);
        vec3 d = scaleDetailNormal(normalize(detail.xyz * 2.0 - 1.0), draw.skin.x);
        tangentNormal = normalize(reorientedNormalBlend(tangentNormal, d));
        // Scaling the slopes by k scales their variance by about k^2.
        variance += detail.a * draw.skin.x * draw.skin.x;
      }
      n = normalize(mat3(t, b, n) * tangentNormal);
      ambientNormal = n;
      if (useBent) {
        vec3 bentTangent = normalize(texture(bentNormalMap, inUv).xyz * 2.0 - 1.0);
        vec3 bent = normalize(mat3(t, b, geometricNormal) * bentTangent);
        // The TBN frame rebuilt around the bent normal (re-orthonormalised), notes 2255.
        vec3 tb = normalize(t - bent * dot(bent, t));
        vec3 bb = cross(bent, tb) * inTangent.w;
        ambientNormal = normalize(mat3(tb, bb, bent) * tangentNormal);
      }
    }
  }
  vec4 specGloss = texture(specGlossMap, inUv);
  vec4 occlusion = (flags & kSkinFlagOcclusionMap) != 0u ? texture(occlusionMap, inUv)
                                                          : vec4(1.0);
  float bakedAo = frame.skin.occlusion.y > 0.5 ? occlusion.r : 1.0;
  float ssao = frame.skin.occlusion.x > 0.5 ? texelFetch(ssaoMap, ivec2(gl_FragCoord.xy), 0).r
                                            : 1.0;
  skinAmbientOcclusion = clamp(combineAmbientOcclusion(bakedAo, ssao), 0.0, 1.0);
  skinAmbientNormal = ambientNormal;

  SurfaceSample surface;
  surface.normal = n;
  surface.toEye = normalize(frame.cameraPosition.xyz - inWorldPosition);
  surface.albedo = texture(albedoMap, inUv).rgb * draw.albedoFactor.rgb;
  surface.gloss = clamp(draw.material.x * specGloss.g, 0.0, 1.0);
  if (frame.skin.switches.x > 0.5 && variance > 0.0) {
    surface.gloss = glossWithVariance(surface.gloss, variance);
  }
  surface.f0 = draw.material.y;
  surface.specularScale = draw.material.z * specGloss.r;
  float cavity = mix(1.0, occlusion.g, clamp(draw.skin.z, 0.0, 1.0));
  if (frame.skin.switches.z > 0.5) {
    surface.f0 = cavityReflectance(surface.f0, occlusion.g, clamp(draw.skin.z, 0.0, 1.0));
  } else {
    surface.specularScale *= cavity;  // the notes' "not good" cavity * Specular (2082)
  }
  return surface;
}

// Uniform ambient and the probe light: SH irradiance * albedo / pi + split-sum two-lobe
// specular (notes 1297-1306), occluded. Adds to diffuse and specular (cd/m^2).
void ambientLighting(SurfaceSample surface, inout vec3 diffuse, inout vec3 specular) {
  float ao = skinAmbientOcclusion;
  vec3 albedo = occludedAlbedo(ao, surface.albedo, uint(frame.skin.occlusion.w + 0.5),
                               frame.skin.colorBleed);
  diffuse += frame.ambient.rgb * albedo;
  float probeScale = frame.lightSet.probe.x;
  if (probeScale > 0.0) {
    vec3 irradiance = max(irradianceSh9(frame.sh, skinAmbientNormal), vec3(0.0));
    diffuse += probeScale * irradiance * albedo * (1.0 / kPi);
    // Ambient SSS from SH (notes 3135-3163): not occluded (the light comes through the part).
    if (frame.skin.ambientSss.x > 0.5 &&
        (uint(draw.skin.w + 0.5) & kSkinFlagShTransmittance) != 0u) {
      vec3 transmitted = max(ambientShTransmittance(inShTransmittance, frame.sh,
                                                    uint(frame.skin.ambientSss.y + 0.5)),
                             vec3(0.0));
      diffuse += probeScale * frame.skin.ambientSss.z * lambertBrdf(surface.albedo) *
                 draw.translucency.rgb * transmitted;
    }
    float specularAo = frame.skin.occlusion.z > 0.0
                           ? specularOcclusion(ao, dot(skinAmbientNormal, surface.toEye),
                                               frame.skin.occlusion.z)
                           : 1.0;
    specular += probeScale * surface.specularScale * specularAo *
                environmentSpecularLobes(probeMap, brdfLut, skinAmbientNormal, surface.toEye,
                                         surface.gloss, surface.f0, frame.lightSet.probe.y,
                                         frame.skin.switches.w < 0.5);
  }
}

#endif  // IRA_FORWARD_SURFACE_GLSL
