// Forward pass (STRESS): stress-driven detail (docs/stress.md, shared/stress_data.h). The vertex
// stress, computed every frame from the deformed positions (GpuStressDeformer) and interpolated
// across the triangle, blends the rest, compression and stretch map sets per pixel:
//   weights   w_c = clamp(-s * gain_c, 0, 1), w_s = clamp(s * gain_s, 0, 1), w_r = 1 - w_c - w_s
//   parallax  offset-limited parallax mapping (Welsh 2004) by h = w_c (d_c - d_r) + w_s (d_s - d_r),
//             the displacement relative to the rest set's (so the rest pose samples the maps
//             unshifted): uv += grad(uv) . h (V - N (N.V)), grad(uv) from screen derivatives
//             (no tessellation in the mesh pipeline)
//   normal    normalize(sum_i w_i n_i) in tangent space, applied on the shading normal of
//             buildSurface (normal map + microstructure) and on its ambient normal
//   albedo    sum_i w_i albedo_i times the material's albedo factor, replacing the albedo map
//             (the compression set carries the redder, blood-filled compressed skin)
// Based on: course notes lines 75 and 131-135. Included by mesh_forward.frag after
// forward_surface.glsl.
#ifndef IRA_FORWARD_STRESS_GLSL
#define IRA_FORWARD_STRESS_GLSL

layout(set = 0, binding = kBindingStressNormal) uniform sampler2DArray stressNormalMaps;
layout(set = 0, binding = kBindingStressAlbedo) uniform sampler2DArray stressAlbedoMaps;
layout(set = 0, binding = kBindingStressDisplacement) uniform sampler2DArray stressDisplacementMaps;

// Interpolated vertex stress (ln L / L_rest), shrunk toward 0 by the rest dead zone in the
// vertex stage (mesh_forward_skin.vert).
layout(location = 8) in float inStress;
layout(location = 9) flat in vec4 inStressParams;     // StressHeader::params

vec3 stressWeights() {
  float c = clamp(-inStress * inStressParams.x, 0.0, 1.0);
  float s = clamp(inStress * inStressParams.y, 0.0, 1.0);
  return vec3(1.0 - c - s, c, s);
}

// Parallax-offset texture coordinates of the stress maps (inUv when parallax is off).
vec2 stressUv(vec3 weights, vec3 n, vec3 toEye) {
  // Derivatives first, in uniform control flow.
  vec3 dp1 = dFdx(inWorldPosition);
  vec3 dp2 = dFdy(inWorldPosition);
  vec2 duv1 = dFdx(inUv);
  vec2 duv2 = dFdy(inUv);
  float hr = texture(stressDisplacementMaps, vec3(inUv, kStressLayerRest)).r;
  float hc = texture(stressDisplacementMaps, vec3(inUv, kStressLayerCompression)).r;
  float hs = texture(stressDisplacementMaps, vec3(inUv, kStressLayerStretch)).r;
  float h = weights.y * (hc - hr) + weights.z * (hs - hr);
  vec3 offset = h * (toEye - n * dot(n, toEye));  // cm, in the tangent plane
  vec3 dp2perp = cross(dp2, n);
  vec3 dp1perp = cross(n, dp1);
  float det = dot(dp1, dp2perp);
  if (inStressParams.w < 0.5 || abs(det) < 1e-20) return inUv;
  vec3 gradU = (dp2perp * duv1.x + dp1perp * duv2.x) / det;
  vec3 gradV = (dp2perp * duv1.y + dp1perp * duv2.y) / det;
  return inUv + vec2(dot(gradU, offset), dot(gradV, offset));
}

// `normal` rotated by the tangent-space normal `tangentNormal` in the frame of inTangent.
vec3 stressApplyNormal(vec3 normal, vec3 tangentNormal) {
  vec3 t = inTangent.xyz - normal * dot(normal, inTangent.xyz);
  if (dot(t, t) <= 1e-12) return normal;
  t = normalize(t);
  vec3 b = cross(normal, t) * (inTangent.w < 0.0 ? -1.0 : 1.0);
  return normalize(mat3(t, b, normal) * tangentNormal);
}

void applyStressDetail(inout SurfaceSample surface, vec3 geometricNormal) {
  if (inStressParams.z < 0.5) return;  // the mesh has no stress maps (draw-uniform)
  vec3 weights = stressWeights();
  vec2 uv = stressUv(weights, geometricNormal, surface.toEye);
  vec3 tangentNormal = vec3(0.0);
  vec3 albedo = vec3(0.0);
  for (uint layer = 0; layer < kStressLayers; ++layer) {
    float w = weights[layer];
    tangentNormal += w * (texture(stressNormalMaps, vec3(uv, float(layer))).xyz * 2.0 - 1.0);
    albedo += w * texture(stressAlbedoMaps, vec3(uv, float(layer))).rgb;
  }
  tangentNormal = dot(tangentNormal, tangentNormal) > 1e-12 ? normalize(tangentNormal) : vec3(0.0, 0.0, 1.0);
  surface.normal = stressApplyNormal(surface.normal, tangentNormal);
  skinAmbientNormal = stressApplyNormal(skinAmbientNormal, tangentNormal);
  surface.albedo = albedo * draw.albedoFactor.rgb;
}

#endif  // IRA_FORWARD_STRESS_GLSL
