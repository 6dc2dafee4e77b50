#version 460
// SSS stages 2 and 3 of 3: the separable blur along push.axis.xy (horizontal, then vertical;
// notes 2448-2478 kernel loop, 2530-2560 hybrid jittered/separable). Offsets are world cm
// perpendicular to the view; 1/depth in alpha turns them into screen space:
//   uv offset = offset * 0.5 * (P00, |P11|) * (1/depth).
// Per-pixel axis rotation (Huang 2011, notes 2497-2512) from a 64x64 tiled hash (the notes'
// 64x64 noise texture), lerped to the unrotated axis with the distance to the centre tap:
//   dist = saturate(factor * |offset|), axes = mix(rotation, identity, dist^2).
// push.axis.z = 1: last stage, recombines hdr = mix(diffuse, blurred * texturing, strength) +
// specular; pixels without SSS keep hdr exactly.
#include "sss_common.glsl"

layout(set = 0, binding = 1) uniform sampler2D inputImage;  // linear, clamp to edge
layout(set = 0, binding = 2) uniform sampler2D hdrImage;
layout(set = 0, binding = 3) uniform sampler2D specularImage;
layout(set = 0, binding = 4) uniform sampler2D albedoImage;
layout(push_constant) uniform SssPush { vec4 axis; } push;

layout(location = 0) out vec4 outColor;

// A hash of the pixel within its 64x64 tile -> rotation angle in [0, 2 pi).
float tileAngle(ivec2 p) {
  uvec2 q = uvec2(p & 63);
  uint h = q.x * 0x8da6b343u ^ q.y * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return float(h & 0xffffu) * (6.28318530718 / 65536.0);
}

vec3 blur(ivec2 p, vec4 centre) {
  float invDepth = centre.a;
  vec2 uv = gl_FragCoord.xy * frame.viewport.zw;
  vec2 toUv = 0.5 * vec2(frame.projection[0][0], abs(frame.projection[1][1])) * invDepth;
  float centreDepth = 1.0 / invDepth;
  float follow = sss.params.y;
  float jitterFactor = sss.params.z;
  bool rotate = sss.params2.y > 0.5;
  float angle = tileAngle(p);
  // [POST] T2x (notes 3850-3870): while temporal AA is on, odd frames turn the axes by 45
  // degrees, halfway between the even frame's two axes, so the resolve averages four axes.
  angle += 0.78539816 * frame.temporal.params.x * frame.temporal.params.y;
  mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
  vec3 sum = centre.rgb * sss.taps[0].rgb;
  uint count = uint(sss.params.x + 0.5);
  for (uint i = 1u; i < count; ++i) {
    float offset = sss.taps[i].a;
    vec2 step = push.axis.xy * offset;
    if (rotate) {
      float dist = clamp(jitterFactor * abs(offset), 0.0, 1.0);
      float t = dist * dist;
      step = (rotation * (1.0 - t) + mat2(1.0) * t) * step;
    }
    vec4 tap = textureLod(inputImage, uv + step * toUv, 0.0);
    // Follow the surface: taps off it (another depth, or no SSS: a = 0) count as the centre.
    float s = 1.0;
    if (tap.a > 0.0) s = clamp(0.5 * follow * abs(centreDepth - 1.0 / tap.a), 0.0, 1.0);
    sum += sss.taps[i].rgb * mix(tap.rgb, centre.rgb, s);
  }
  return sum;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  bool last = push.axis.z > 0.5;
  if (last) {
    vec4 hdr = texelFetch(hdrImage, p, 0);
    vec4 albedo = texelFetch(albedoImage, p, 0);
    vec4 centre = texelFetch(inputImage, p, 0);
    if (albedo.a <= 0.0 || centre.a <= 0.0) {
      outColor = hdr;
      return;
    }
    vec3 specular = texelFetch(specularImage, p, 0).rgb;
    vec3 diffuse = max(hdr.rgb - specular, vec3(0.0));
    vec3 scattered = blur(p, centre) * sssTexturing(albedo.rgb);
    outColor = vec4(mix(diffuse, scattered, albedo.a) + specular, hdr.a);
    return;
  }
  vec4 centre = texelFetch(inputImage, p, 0);
  outColor = centre.a > 0.0 ? vec4(blur(p, centre), centre.a) : centre;
}
