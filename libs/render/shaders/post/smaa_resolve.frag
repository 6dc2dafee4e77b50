#version 460
// SMAA T2x: neighbourhood blending merged with the temporal resolve (notes 4000-4020). The
// current (jittered) frame is blended as in SMAA 1x, then mixed with the previous frame's
// blended colour reprojected by the velocity (pixels, current - previous):
//   w = reprojectionWeight * sqrt(|length(v) - length(v_previous)|)
//   w *= enhancedWeight * length(v)        (notes 4060-4080: off for slow-moving pixels)
//   blend = 0.5 - 0.5 * saturate(w);  out = lerp(current, previous, blend)
// The velocity is antialiased with the colour (notes 4020-4050): the blended neighbour's
// velocity when it is nearer (larger 1/depth). Outputs: 0 the resolved image, 1 this frame's
// blended colour (next frame's history), 2 this frame's antialiased velocity. The history
// colour is read by Catmull-Rom (historyCatmullRom) or bilinear.
#include "frame_data.h"
#include "smaa_common.glsl"

layout(set = 0, binding = 0) uniform FrameUbo { FrameData frame; };
layout(set = 0, binding = 1) uniform sampler2D colorImage;
layout(set = 0, binding = 2) uniform sampler2D weightsImage;
layout(set = 0, binding = 3) uniform sampler2D velocityImage;
layout(set = 0, binding = 4) uniform sampler2D historyColor;     // linear, clamp
layout(set = 0, binding = 5) uniform sampler2D historyVelocity;  // linear, clamp
layout(push_constant) uniform Push {
  vec4 params;  // x: reprojection weight, y: enhanced weight (per pixel of speed; < 0: off),
                // z: 1 = history valid, w: bit 0 = antialias the data buffers, bit 1 = linear
                // light (the history holds linear light then)
  vec4 params2;  // x: 1 = Catmull-Rom history fetch, 0 = bilinear
} pc;

layout(location = 0) out vec4 outColor;

layout(location = 1) out vec4 outHistory;
layout(location = 2) out vec2 outVelocity;

// Catmull-Rom weights of the four texels around fraction t.
vec4 catmullRom(float t) {
  float t2 = t * t, t3 = t2 * t;
  return vec4(-0.5 * t3 + t2 - 0.5 * t, 1.5 * t3 - 2.5 * t2 + 1.0, -1.5 * t3 + 2.0 * t2 + 0.5 * t,
              0.5 * t3 - 0.5 * t2);
}

// The history at uv (texture coordinates) by Catmull-Rom (bicubic, 4x4 texels): a sharp
// reprojection, so that the two jittered subsamples cancel under motion the way they do in a
// static view (a bilinear fetch blurs the previous frame by the fractional motion, and what the
// blur removes of the previous subsample's pattern is left over as alternation). The result is
// clamped to the 2x2 texels around uv (no ringing overshoot).
vec4 historyCatmullRom(vec2 uv) {
  ivec2 size = textureSize(historyColor, 0);
  vec2 pos = uv * vec2(size) - 0.5;
  ivec2 base = ivec2(floor(pos));
  vec2 f = pos - vec2(base);
  vec4 wx = catmullRom(f.x), wy = catmullRom(f.y);
  vec4 sum = vec4(0.0);
  vec4 lo = vec4(1e30), hi = vec4(-1e30);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      vec4 c = texelFetch(historyColor, clamp(base + ivec2(i - 1, j - 1), ivec2(0), size - 1), 0);
      sum += c * (wx[i] * wy[j]);
      if (i >= 1 && i <= 2 && j >= 1 && j <= 2) {
        lo = min(lo, c);
        hi = max(hi, c);
      }
    }
  }
  return clamp(sum, lo, hi);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int flags = int(pc.params.w + 0.5);
  bool data = (flags & 1) != 0;
  bool linear = (flags & 2) != 0;
  ivec2 neighbour;
  vec4 current = neighbourhoodBlend(colorImage, weightsImage, p, data, linear, neighbour);
  vec2 velocity = texelFetch(velocityImage, p, 0).rg;
  if (data && neighbour != ivec2(0)) {
    ivec2 q = clamp(p + neighbour, ivec2(0), gBlendSize - 1);
    if (texelFetch(colorImage, q, 0).a > texelFetch(colorImage, p, 0).a) {
      velocity = texelFetch(velocityImage, q, 0).rg;
    }
  }
  vec2 uv = (gl_FragCoord.xy - velocity) * frame.viewport.zw;
  float blend = 0.0;
  vec4 previous = current;
  if (pc.params.z > 0.5 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))) {
    previous = pc.params2.x > 0.5 ? historyCatmullRom(uv) : texture(historyColor, uv);
    vec2 previousVelocity = texture(historyVelocity, uv).rg;
    float speed = length(velocity);
    float w = pc.params.x * sqrt(abs(speed - length(previousVelocity)));
    if (pc.params.y >= 0.0) w *= pc.params.y * speed;  // < 0: the improvement is off
    blend = 0.5 - 0.5 * clamp(w, 0.0, 1.0);
  }
  outColor = fromWorkingSpace(vec4(mix(current.rgb, previous.rgb, blend), current.a), linear);
  outHistory = current;
  outVelocity = velocity;
}
