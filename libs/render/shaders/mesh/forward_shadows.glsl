// Forward pass, part 2 (SHADOWS): per-light shadow visibility (PCSS, notes 2335-2358) and
// shadow-map transmittance (notes 2828-3163). Included by mesh_forward.frag after its bindings
// and inputs. Data: FrameData::shadows (shadow_data.h), filled by the "shadows" pass
// (passes/shadow_pass.h); maps at bindings 6-7 hold linear depth from the light in cm.
// CPU references: ira/render/shading/pcss.h, transmittance.h, shadow_jitter.h. docs/shadows.md.
#ifndef IRA_FORWARD_SHADOWS_GLSL
#define IRA_FORWARD_SHADOWS_GLSL

#include "common_pcss.glsl"
#include "transmittance_poisson.h"

layout(set = 0, binding = 6) uniform sampler2D shadowMap0;  // kBindingShadowMap0
layout(set = 0, binding = 7) uniform sampler2D shadowMap1;  // kBindingShadowMap1

const float kTransmittancePoisson[2 * IRA_TRANSMITTANCE_POISSON_COUNT] =
    float[](IRA_TRANSMITTANCE_POISSON_OFFSETS);

// Map index of light `index`, or -1 when it has none this frame.
int shadowMapOf(uint index) {
  float z = frame.lightSet.lights[index].spotShadow.z;
  if (z < 0.0) return -1;
  int map = int(z + 0.5);
  if (map >= int(kMaxShadowMaps) || frame.shadows.depthRange[map].w < 0.5) return -1;
  return map;
}

// shadow_jitter.h shadowJitterUnit: lowbias32 of a linear mix of (x, y, frame).
float shadowJitterAngle(uvec2 pixel) {
  if (frame.shadows.params.w < 0.5) return 0.0;
  uint frameIndex = uint(frame.shadows.transmittance2.z + 0.5);
  uint h = pixel.x * 1973u + pixel.y * 9277u + frameIndex * 26699u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return 2.0 * kPi * (float(h >> 8) * (1.0 / 16777216.0));
}

// Linear depth from the light (cm) and the map uv of a world position.
struct ShadowCoord {
  vec2 uv;
  float depth;
  bool inside;  // in front of the light and inside the map
};

ShadowCoord shadowCoord(int map, vec3 worldPosition) {
  ShadowCoord c;
  vec4 clip = frame.shadows.lightViewProjection[map] * vec4(worldPosition, 1.0);
  c.uv = clip.xy / clip.w * 0.5 + 0.5;
  c.depth = dot(worldPosition - frame.shadows.origin[map].xyz, frame.shadows.axis[map].xyz);
  c.inside = clip.w > 0.0 && all(greaterThanEqual(c.uv, vec2(0.0))) &&
             all(lessThanEqual(c.uv, vec2(1.0))) && c.depth > 0.0;
  return c;
}

// World width (cm) covered by the map at linear depth `depth`.
float shadowMapWorldWidth(int map, float depth) {
  float w = frame.shadows.origin[map].w;
  return w > 0.0 ? w * depth : -w;
}

float shadowMapFetch(int map, vec2 uv) {
  return map == 0 ? fetchShadowDepth(shadowMap0, uv) : fetchShadowDepth(shadowMap1, uv);
}

// 1 = fully lit, 0 = in shadow, for light `index` at world position (cm). The receiver is moved
// along its geometric normal by params.y texels (normal-offset bias), then PCSS (or one tap).
float lightVisibility(uint index, vec3 worldPosition, vec3 geometricNormal) {
  int map = shadowMapOf(index);
  if (map < 0) return 1.0;
  // Surfaces facing away from the light shadow themselves: no lookups there.
  GpuLight l = frame.lightSet.lights[index];
  vec3 toLight = uint(l.positionType.w + 0.5) == kLightDirectional
                     ? -l.directionRange.xyz
                     : l.positionType.xyz - worldPosition;
  if (dot(geometricNormal, toLight) <= 0.0) return 0.0;
  ShadowCoord c0 = shadowCoord(map, worldPosition);
  float texel = shadowMapWorldWidth(map, max(c0.depth, 0.0)) / frame.shadows.axis[map].w;
  ShadowCoord c = shadowCoord(map, worldPosition +
                                       geometricNormal * (frame.shadows.params.y * texel));
  if (!c.inside) return 1.0;
  float bias = frame.shadows.params.x;
  if (frame.shadows.params.z < 0.5) return shadowMapFetch(map, c.uv) >= c.depth - bias ? 1.0 : 0.0;
  float rotation = shadowJitterAngle(uvec2(gl_FragCoord.xy));
  vec4 range = frame.shadows.depthRange[map];
  return map == 0 ? pcssShadow(shadowMap0, c.uv, c.depth, range.z, range.x, bias, rotation)
                  : pcssShadow(shadowMap1, c.uv, c.depth, range.z, range.x, bias, rotation);
}

// The shadow-map transmittance profile (transmittance.h shadowMapTransmittance): the mean of
// exp(-(transmittanceScale * max(|d - blocker|, minTransmittance))^2) over one sample (single)
// or `count` Poisson samples rotated per pixel and scaled by transmittanceBlurScale (multi),
// notes 2884-2914.
float shadowMapTransmittance(int map, vec2 uv, float depth, float blurUv, float rotation) {
  vec4 t = frame.shadows.transmittance;
  bool multi = uint(t.x + 0.5) == kTransmittanceMulti;
  int count = multi ? int(t.y + 0.5) : 1;
  int start = count - 1;
  float c = cos(rotation), s = sin(rotation);
  float sum = 0.0;
  for (int j = 0; j < count; ++j) {
    vec2 offset = vec2(0.0);
    if (multi) {
      vec2 o = vec2(kTransmittancePoisson[2 * (start + j)], kTransmittancePoisson[2 * (start + j) + 1]);
      offset = blurUv * vec2(o.x * c - o.y * s, o.x * s + o.y * c);
    }
    float blocker = shadowMapFetch(map, uv + offset);
    float thickness = t.z * max(abs(depth - blocker), t.w);
    sum += exp(-thickness * thickness);
  }
  return sum / float(count);
}

// [POST] T2x (notes 3850-3870, issue 7): while temporal AA is on (frame.temporal.params.y),
// the transmittance's Poisson set is fixed per pixel (a hash of the pixel alone, or no
// rotation without shadow jitter) and turned by a quarter turn on odd frames (frame parity,
// temporal.params.x), so each pair of frames the resolve averages samples two different sets
// (measured against a half turn and per-frame random angles: post_temporal_jitter_test,
// docs/post.md). Otherwise shadowJitterAngle as for PCSS.
float transmittanceRotation(uvec2 pixel) {
  if (frame.temporal.params.y < 0.5) return shadowJitterAngle(pixel);
  float base = 0.0;
  if (frame.shadows.params.w > 0.5) {
    uint h = pixel.x * 1973u + pixel.y * 9277u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    base = 2.0 * kPi * (float(h >> 8) * (1.0 / 16777216.0));
  }
  return base + 0.5 * kPi * frame.temporal.params.x;
}

// Light transmitted through the skin from the back (cd/m^2, added to the diffuse lighting):
// albedo / pi * E * transmittanceColor * profile * saturate(0.3 + dot(l, -n)) * strength.
vec3 lightTransmittance(uint index, SurfaceSample surface, LightSample light,
                        vec3 worldPosition, vec3 geometricNormal) {
  uint mode = uint(frame.shadows.transmittance.x + 0.5);
  vec3 color = draw.translucency.rgb * frame.shadows.transmittance2.y;
  if (mode == kTransmittanceOff || max(color.r, max(color.g, color.b)) <= 0.0) return vec3(0.0);
  int map = shadowMapOf(index);
  if (map < 0) return vec3(0.0);
  float fade = clamp(frame.shadows.transmittance2.w + dot(light.toLight, -geometricNormal), 0.0, 1.0);
  if (fade <= 0.0) return vec3(0.0);  // lit from the front: no lookups
  ShadowCoord c = shadowCoord(map, worldPosition);
  if (!c.inside) return vec3(0.0);
  float blurUv = frame.shadows.transmittance2.x / shadowMapWorldWidth(map, c.depth);
  float rotation = transmittanceRotation(uvec2(gl_FragCoord.xy));  // [POST]
  float profile = shadowMapTransmittance(map, c.uv, c.depth, blurUv, rotation);
  return lambertBrdf(surface.albedo) * light.illuminance * color * (profile * fade);
}

#endif  // IRA_FORWARD_SHADOWS_GLSL
