#version 460
// The eye pass (notes 3164-3764): the eyeball's outer shell (cornea + sclera) shaded as two
// layers in one shader, after the forward pass, with depth test EQUAL against the Z pre-pass.
//   layers     iris seen through the cornea and sclera, blended by the limbus sigmoid (3700-3716)
//   refraction none / parallax (3552-3562) / physical through the cornea, Snell with n = 1.376
//              (3564-3576), in the eye's local frame (frontal projection, 3530-3540)
//   iris light the photon-traced caustics texture (3590-3660): slice by light inclination, lookup
//              rotated by the light's azimuth; the ambient map for the probe
//   sclera     energy-conserving wrapped diffuse (3718-3735), redness with the veins mask from the
//              sclera's blue channel (3737-3764), sine tear-film normals plus the wetness layer
//              (3230-3310), sharp on the cornea
//   specular   two-lobe BRDF of the tear film, Fresnel F0 of the cornea; probe reflections
//              occluded by the baked reflection-occlusion map with the notes' parallax (3380-3392)
//              and by screen-space reflections, which also reflect the face (3405-3500, eye_ssr.glsl)
// Outputs through forward_outputs.glsl, like the forward pass (no SSS on eyes: strength 0).
#include "frame_data.h"
#include "eye_data.h"
#include "common_lights.glsl"
#include "common_environment.glsl"
#include "common_eye.glsl"

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };
layout(set = 0, binding = 1) uniform EyeUbo { EyeFrameData eyeData; };
layout(set = 0, binding = 2) uniform sampler2D irisMap;     // frontal projection, limbus radius
layout(set = 0, binding = 3) uniform sampler2D scleraMap;   // frontal projection, eyeball radius
layout(set = 0, binding = 4) uniform samplerCube probeMap;
layout(set = 0, binding = 5) uniform sampler2D brdfLut;
// Bindings 6 and 7 are the shadow maps, as in the forward pass (forward_shadows.glsl).
// The caustics slices stacked vertically (slice k in rows [k size, (k + 1) size)), R16F.
layout(set = 0, binding = 10) uniform sampler2D causticAtlas;
layout(set = 0, binding = 11) uniform sampler2D causticAmbient;
// Baked reflection occlusion of each eye in its mesh UV layout (bake/reflection_occlusion.h).
layout(set = 0, binding = 12) uniform sampler2D reflectionOcclusion0;
layout(set = 0, binding = 13) uniform sampler2D reflectionOcclusion1;
layout(push_constant) uniform DrawPush { DrawConstants draw; };  // skin.x = eye index

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;

#include "forward_outputs.glsl"
#include "forward_shadows.glsl"
#include "eye_ssr.glsl"  // binding 24: the hdr copy (notes 3405-3500)

// Frontal-projection texcoord of a local point (x, y) over `radius`: row 0 at +y.
vec2 frontalTexcoord(vec2 xy, float radius) {
  return vec2(xy.x / radius + 1.0, 1.0 - xy.y / radius) * 0.5;
}

// Tear-film height on the sclera: the sine layer plus the wetness layer (eye_shading.h).
float tearHeight(vec2 s, GpuEye eye) {
  vec2 wet = wetnessLayer(eye.params.z, 6.0, 2.0, 1.0);
  return scleraTearHeight(s, eye.tear.y, 1.0) + scleraTearHeight(s * 1.7 + 0.3, wet.x, wet.y);
}

// Bilinear lookup in slice `slice` of the atlas, clamped inside the slice.
float causticSlice(vec2 uv, float slice, float slices) {
  float size = float(textureSize(causticAtlas, 0).x);
  vec2 t = clamp(uv, vec2(0.5 / size), vec2(1.0 - 0.5 / size));
  return texture(causticAtlas, vec2(t.x, (slice + t.y) / slices)).r;
}

// Iris irradiance relative to the light's perpendicular illuminance, at inclination index s
// (fractional), linear between slices; 0 past the last slice (light behind the bake's range).
float causticIrradiance(vec2 uv, float s, float slices) {
  if (s > slices - 1.0 + 1e-3) return 0.0;
  float s0 = floor(s);
  float s1 = min(s0 + 1.0, slices - 1.0);
  return mix(causticSlice(uv, s0, slices), causticSlice(uv, s1, slices), s - s0);
}

void main() {
  GpuEye eye = eyeData.eyes[min(uint(draw.skin.x + 0.5), kMaxEyes - 1u)];
  vec3 front = eye.front.xyz;
  vec3 up = eye.up.xyz;
  vec3 right = cross(up, front);
  mat3 toWorld = mat3(right, up, front);
  mat3 toLocal = transpose(toWorld);
  vec3 local = toLocal * (inWorldPosition - eye.centre.xyz);
  float limbus = eye.centre.w;
  vec3 n = normalize(inNormal);
  vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
  float scleraWeight = limbusScleraWeight(length(local.xy), limbus, eye.up.w);

  // --- Iris: where the view ray through the cornea meets the iris plane. ---
  float height = max(local.z - eye.front.w, 0.0);
  vec2 irisPoint = local.xy;
  uint mode = uint(eye.params.x + 0.5);
  if (mode == kEyeRefractionParallax) {
    vec3 viewL = toLocal * v;
    irisPoint = local.xy - eye.params.y * height * viewL.xy;
  } else if (mode == kEyeRefractionPhysical) {
    vec3 refracted = refract(-v, n, 1.0 / kCorneaIndex);
    float cosAlpha = max(dot(front, -refracted), 1e-3);
    irisPoint = local.xy + (toLocal * ((height / cosAlpha) * refracted)).xy;
  }
  // Pupil dilation: stretch the map's pupil radius p0 to p0 * scale, keeping the limbus.
  float r = length(irisPoint) / limbus;
  float p0 = eye.veinTint.w;
  float p1 = clamp(p0 * eye.params.w, 0.05, 0.9);
  float rTex = r < p1 ? r * p0 / p1 : p0 + (r - p1) * (1.0 - p0) / (1.0 - p1);
  vec2 irisTexPoint = r > 1e-6 ? irisPoint * (rTex / r) : irisPoint;
  vec3 irisAlbedo = texture(irisMap, frontalTexcoord(irisTexPoint, limbus)).rgb;

  // --- Sclera: albedo with redness, tear-film normal (not on the cornea). ---
  float eyeRadius = eye.maps.x;
  vec3 scleraAlbedo = texture(scleraMap, frontalTexcoord(local.xy, eyeRadius)).rgb;
  scleraAlbedo = applyEyeRedness(scleraAlbedo, eye.redness.z, eye.redness.x, eye.scleraTint.rgb,
                                 eye.redness.y, eye.veinTint.rgb);
  vec2 s = local.xy / eyeRadius;
  float e = 0.01;
  vec2 gradient = vec2(tearHeight(s + vec2(e, 0.0), eye) - tearHeight(s - vec2(e, 0.0), eye),
                       tearHeight(s + vec2(0.0, e), eye) - tearHeight(s - vec2(0.0, e), eye)) /
                  (2.0 * e);
  vec3 bumped = normalize(n - eye.tear.x * (gradient.x * right + gradient.y * up));
  vec3 specularNormal = normalize(mix(n, bumped, scleraWeight));

  // --- Lights ---
  SurfaceSample surface;
  surface.normal = specularNormal;
  surface.toEye = v;
  surface.albedo = mix(irisAlbedo, scleraAlbedo, scleraWeight);
  surface.gloss = eye.tear.z;
  surface.f0 = kCorneaF0;
  surface.specularScale = 1.0;
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  float slices = max(eye.maps.z, 1.0);
  uint lightCount = min(frame.lightSet.counts.x, kMaxLights);
  for (uint i = 0; i < lightCount; ++i) {
    LightSample light = evaluateLight(frame.lightSet.lights[i], inWorldPosition);
    vec3 toLightL = toLocal * light.toLight;
    float irisIrradiance;  // relative to the light's perpendicular illuminance
    if (eye.tear.w > 0.5) {
      float inclination = acos(clamp(toLightL.z, -1.0, 1.0));
      float azimuth = atan(toLightL.y, toLightL.x);
      float c = cos(azimuth), sn = sin(azimuth);
      vec2 q = vec2(c * irisPoint.x + sn * irisPoint.y, -sn * irisPoint.x + c * irisPoint.y);
      float slice = inclination / eye.maps.y * (slices - 1.0);
      irisIrradiance = causticIrradiance(frontalTexcoord(q, limbus), slice, slices);
    } else {
      irisIrradiance = max(toLightL.z, 0.0);  // a flat iris facing front, no cornea
    }
    // Shadows of the lids and brows (the eyeballs cast none, notes 3662-3676). The iris is lit
    // through the cornea: its visibility is tested along the eye's axis, not the shell normal,
    // so the refracted light of a grazing lamp is not cut by the shell's terminator.
    // lightVisibility returns 0 where its normal faces away from the light (self-shadowing of
    // shadow casters); the eyeball casts none, and its wrapped diffuse goes past the terminator,
    // so the sclera is tested with its normal tipped towards the light there (else a hard dark
    // band runs along the terminator: docs/eyes.md, "Shadows on the eyes").
    vec3 scleraShadowNormal = normalize(n + max(0.1 - dot(n, light.toLight), 0.0) * light.toLight);
    float scleraVisibility = lightVisibility(i, inWorldPosition, scleraShadowNormal);
    float irisVisibility = lightVisibility(i, inWorldPosition, front);
    vec3 irisDiffuse = irisAlbedo / kPi * irisIrradiance * irisVisibility;
    vec3 scleraDiffuse = scleraAlbedo / kPi * wrappedDiffuse(dot(n, light.toLight), eye.redness.w) *
                         scleraVisibility;
    diffuse += mix(irisDiffuse, scleraDiffuse, scleraWeight) * light.illuminance;
    float nDotL = max(dot(specularNormal, light.toLight), 0.0);
    specular += twoLobeSpecularBrdf(specularNormal, v, light.toLight, surface.gloss,
                                    surface.f0) * light.illuminance * nDotL * scleraVisibility;
  }
  // --- Ambient and probe ---
  float ambientIris = eye.tear.w > 0.5
                          ? texture(causticAmbient, frontalTexcoord(irisPoint, limbus)).r / kPi
                          : 1.0;
  vec3 ambientAlbedo = mix(irisAlbedo * ambientIris, scleraAlbedo, scleraWeight);
  diffuse += frame.ambient.rgb * ambientAlbedo;
  // Reflection occlusion (notes 3380-3392): the baked map with the notes' parallax,
  //   viewW.y = -viewW.y; texcoord -= 0.14 * viewW.xy; texcoord -= 0.01 * normalT;
  // in the eye-local frame (so it holds for any head pose) and the mesh UV (v down here).
  vec3 viewLocal = toLocal * v;
  viewLocal.y = -viewLocal.y;
  vec2 roUv = inUv - eye.occlusion.y * viewLocal.xy - eye.occlusion.z * (toLocal * specularNormal).xy;
  float ro = uint(draw.skin.x + 0.5) == 0u ? texture(reflectionOcclusion0, roUv).r
                                           : texture(reflectionOcclusion1, roUv).r;
  float reflectionVisibility = mix(1.0, ro, eye.occlusion.x);
  // Screen-space reflections (notes 3405-3500): a hit adds the face's colour by Schlick Fresnel
  // and occludes the probe; interleaved-gradient jitter of the march per pixel.
  float jitter = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  SsrHit ssr = eyeScreenSpaceReflection(inWorldPosition, reflect(-v, specularNormal), eyeData.ssr,
                                        eyeData.ssrFade, jitter);
  float nDotV = clamp(dot(specularNormal, v), 0.0, 1.0);
  float ssrFresnel = kCorneaF0 + (1.0 - kCorneaF0) * pow(1.0 - nDotV, 5.0);
  specular += ssr.weight * ssrFresnel * ssr.radiance;
  float probeScale = frame.lightSet.probe.x;
  if (probeScale > 0.0) {
    vec3 irisE = max(irradianceSh9(frame.sh, front), vec3(0.0)) * ambientIris;
    vec3 scleraE = max(irradianceSh9(frame.sh, n), vec3(0.0));
    diffuse += probeScale / kPi * mix(irisAlbedo * irisE, scleraAlbedo * scleraE, scleraWeight);
    specular += probeScale * reflectionVisibility * (1.0 - ssr.weight) *
                environmentSpecular(probeMap, brdfLut, specularNormal, v, surface.gloss,
                                    surface.f0, frame.lightSet.probe.y);
  }
  float viewDepth = -(frame.view * vec4(inWorldPosition, 1.0)).z;
  writeForwardOutputs(diffuse, specular, surface, viewDepth);
}
