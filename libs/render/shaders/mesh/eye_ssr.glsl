// Screen-space reflections for the eyes (notes 3405-3500, after [Kasyan2011]), included by
// mesh_eye.frag after FrameUbo. The eyes pass copies hdr (the forward pass's colour, a = 1 / view
// depth) into hdrScratch before it draws; the reflected ray is marched in view space against that
// copy's depth: a hit is a ray point behind the stored surface by less than `thickness`, refined
// by bisection. Its weight fades with the distance the ray travelled (the notes: "attenuate the
// effect in the distance, to avoid a sharp, noisy reflection") and at the screen's borders (no
// data beyond them). The caller uses it twice (notes): weight * Fresnel * hit colour is added,
// and the probe's reflection is scaled by 1 - weight (occluded where a hit was found).
#ifndef IRA_EYE_SSR_GLSL
#define IRA_EYE_SSR_GLSL

// The opaque scene before the eyes pass: rgb luminance (cd/m^2), a = 1 / view depth (1/cm).
layout(set = 0, binding = 24) uniform sampler2D ssrScene;

struct SsrHit {
  vec3 radiance;  // cd/m^2 seen along the reflected ray
  float weight;   // [0, 1]: 0 = no hit (use the probe)
};

// Texture coordinate of a view-space point (Vulkan clip space: y down, as the targets' rows).
vec2 ssrViewToUv(vec3 p) {
  vec4 clip = frame.projection * vec4(p, 1.0);
  return clip.xy / clip.w * 0.5 + 0.5;
}

// Depth below the stored surface at the point's pixel: > 0 behind it; -1e9 off screen, -1e6 over
// the background (nothing to hit there, the march goes on).
float ssrDepthBehind(vec3 p, out vec2 uv) {
  uv = ssrViewToUv(p);
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return -1e9;
  float inverseDepth = textureLod(ssrScene, uv, 0.0).a;
  if (inverseDepth <= 0.0) return -1e6;  // background
  return -p.z - 1.0 / inverseDepth;
}

// params = EyeFrameData::ssr, fade = ::ssrFade; jitter in [0, 1) offsets the samples.
SsrHit eyeScreenSpaceReflection(vec3 worldPosition, vec3 worldDirection, vec4 params, vec4 fade,
                                float jitter) {
  SsrHit hit;
  hit.radiance = vec3(0.0);
  hit.weight = 0.0;
  if (params.x <= 0.0) return hit;
  vec3 origin = (frame.view * vec4(worldPosition, 1.0)).xyz;
  vec3 direction = normalize(mat3(frame.view) * worldDirection);
  int steps = max(int(params.w + 0.5), 1);
  float stepLength = params.y / float(steps);
  float thickness = params.z;
  const float kBias = 0.01;  // cm: the 16-bit 1/depth's rounding at the start
  float tPrevious = 0.0;
  for (int i = 0; i < steps; ++i) {
    float t = (float(i) + 0.5 + jitter * 0.5) * stepLength;
    vec3 p = origin + t * direction;
    if (-p.z < 1e-3) return hit;  // behind the camera
    vec2 uv;
    float behind = ssrDepthBehind(p, uv);
    if (behind < -1e8) return hit;  // left the screen: no data
    if (behind > kBias && behind < thickness) {
      float lo = tPrevious, hi = t;
      for (int k = 0; k < int(fade.z + 0.5); ++k) {
        float mid = 0.5 * (lo + hi);
        vec2 uvMid;
        float b = ssrDepthBehind(origin + mid * direction, uvMid);
        if (b > kBias && b < thickness) {
          hi = mid;
          uv = uvMid;
        } else {
          lo = mid;
        }
      }
      vec2 edge = min(uv, 1.0 - uv);
      float edgeFade = clamp(min(edge.x, edge.y) / max(fade.x, 1e-4), 0.0, 1.0);
      float distanceFade = 1.0 - smoothstep(fade.y * params.y, params.y, hi);
      hit.radiance = textureLod(ssrScene, uv, 0.0).rgb;
      hit.weight = clamp(params.x, 0.0, 1.0) * edgeFade * distanceFade;
      return hit;
    }
    tPrevious = t;
  }
  return hit;
}

#endif  // IRA_EYE_SSR_GLSL
