#version 460
// SMAA edge detection (Jimenez et al. 2012, section 3.1; notes 3820-3840): left (r) and top (g)
// edges of each pixel from luma, colour or depth differences, with SMAA's local contrast
// adaptation (an edge survives only if its contrast is at least 1/factor of the largest
// neighbouring one). Depth edges use the 1/depth the forward pass carries in alpha (notes
// 4215-4232): relative difference above the depth threshold. Predicated thresholding (SMAA
// paper section 3.1, SMAA_PREDICATION; off by default): luma / colour edges use the threshold
// scale * threshold * (1 - strength * depthEdge), depthEdge = 1 where the relative 1/depth
// difference to that neighbour exceeds the predication threshold: geometric edges stay as
// sensitive, shading and texture edges need more contrast.
layout(set = 0, binding = 1) uniform sampler2D colorImage;
layout(push_constant) uniform Push {
  vec4 params;  // x: threshold, y: mode (0 luma, 1 colour, 2 depth), z: local contrast factor,
                // w: relative 1/depth threshold
  vec4 params2;  // x: 1 = predicated thresholding, y: its relative 1/depth threshold,
                 // z: scale, w: strength
} pc;

layout(location = 0) out vec2 outEdges;

ivec2 gSize;

vec4 fetchPixel(ivec2 p) { return texelFetch(colorImage, clamp(p, ivec2(0), gSize - 1), 0); }

float contrast(vec4 a, vec4 b) {
  if (pc.params.y < 0.5) {
    const vec3 kLuma = vec3(0.2126, 0.7152, 0.0722);
    return abs(dot(a.rgb - b.rgb, kLuma));
  }
  vec3 d = abs(a.rgb - b.rgb);
  return max(max(d.r, d.g), d.b);
}

float depthContrast(float a, float b) { return abs(a - b) / max(max(a, b), 1e-8); }

void main() {
  gSize = textureSize(colorImage, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = fetchPixel(p);
  vec4 left = fetchPixel(p + ivec2(-1, 0));
  vec4 top = fetchPixel(p + ivec2(0, -1));
  if (pc.params.y > 1.5) {
    vec2 delta = vec2(depthContrast(c.a, left.a), depthContrast(c.a, top.a));
    outEdges = step(vec2(pc.params.w), delta);
    return;
  }
  vec2 delta = vec2(contrast(c, left), contrast(c, top));
  vec2 threshold = vec2(pc.params.x);
  if (pc.params2.x > 0.5) {
    vec2 depthEdges = step(vec2(pc.params2.y),
                           vec2(depthContrast(c.a, left.a), depthContrast(c.a, top.a)));
    threshold = pc.params2.z * pc.params.x * (1.0 - pc.params2.w * depthEdges);
  }
  vec2 edges = step(threshold, delta);
  if (edges.x + edges.y == 0.0) {
    outEdges = vec2(0.0);
    return;
  }
  float right = contrast(c, fetchPixel(p + ivec2(1, 0)));
  float bottom = contrast(c, fetchPixel(p + ivec2(0, 1)));
  float leftLeft = contrast(left, fetchPixel(p + ivec2(-2, 0)));
  float topTop = contrast(top, fetchPixel(p + ivec2(0, -2)));
  float maxDelta = max(max(max(delta.x, delta.y), max(right, bottom)), max(leftLeft, topTop));
  edges *= step(vec2(maxDelta), pc.params.z * delta);
  outEdges = edges;
}
