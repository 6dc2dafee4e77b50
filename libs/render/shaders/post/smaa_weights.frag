#version 460
// SMAA blending-weight calculation (Jimenez et al. 2012, section 3.2; orthogonal patterns):
// for the top edge and the left edge of this pixel, walk along the edge to both ends (up to
// search steps pixels each way; texel by texel, or two texels a fetch with the search texture),
// classify the crossing edge at each end, read the coverage areas from the area texture
// (ira/render/shading/smaa_area_texture.h) and apply SMAA's corner detection. Before that, for a
// top edge, SMAA's diagonal patterns (section 3.2, "diagonal patterns";
// ira/render/shading/smaa_diagonal_area.h): a diagonal search in both directions, the crossing
// edges at both ends and the areas of the area texture's diagonal half; a pixel on a diagonal
// skips the orthogonal search.
// Output: r = this pixel takes r of the pixel above, g = the pixel above takes g of this one,
//         b = this pixel takes b of the pixel on the left, a = the left pixel takes a of this.
layout(set = 0, binding = 1) uniform sampler2D edgesImage;
layout(set = 0, binding = 2) uniform sampler2D areaImage;
layout(set = 0, binding = 3) uniform sampler2D searchImage;  // smaa_search_texture.h, R32F
layout(set = 0, binding = 4) uniform sampler2D edgesLinear;  // edgesImage, bilinear, clamp
layout(push_constant) uniform Push {
  vec4 params;  // x: search steps (<= area distance), y: area texture max distance D,
                // z: area layer of top edges (subsample offset = jitter y), w: of left edges
                // (jitter x); smaa_area_texture.h
  vec4 params2;  // x: corner rounding in [0, 1] (SMAA_CORNER_ROUNDING / 100; > 1: corner
                 // detection off), y: 1 = search with the search texture (two texels a fetch),
                 // z: its entries - 1
  vec4 params3;  // x: diagonal search steps each way (0: no diagonal patterns), y: diagonal
                 // layer (jitter (o, -o)), z: minimum diagonal pixels, w: Dd
} pc;

layout(location = 0) out vec4 outWeights;

ivec2 gSize;

vec2 edgesAt(ivec2 p) {
  if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, gSize))) return vec2(0.0);
  return texelFetch(edgesImage, p, 0).rg;
}

// Crossing code (smaa_area_texture.h): 1 = current side, 2 = other side, 3 = both.
int crossing(float other, float current) {
  return (other > 0.5 ? 2 : 0) + (current > 0.5 ? 1 : 0);
}

vec2 area(int e1, int e2, int d1, int d2, float layer) {
  int d = int(pc.params.y);
  return texelFetch(areaImage, ivec2(e1 * d + d1, (int(layer) * 4 + e2) * d + d2), 0).rg;
}

// Distance to the end of the run along `dir` of edge channel `channel`; `limited` when the
// search stopped at its maximum length.
int searchRun(ivec2 p, ivec2 dir, int channel, int steps, out bool limited) {
  int d = 0;
  limited = false;
  for (int i = 1; i <= steps; ++i) {
    if (edgesAt(p + dir * i)[channel] < 0.5) return d;
    d = i;
  }
  limited = true;
  return min(d, steps - 1);
}

// SMAA's corner detection (Jimenez et al. 2012, section 3.2, "sharp geometric features"): at
// the nearer end of the run, a crossing edge that continues beyond the first pixel marks a real
// corner of the silhouette, not a step of a sloped line; the area on that side is reduced to
// `cornerRounding` of itself (0: sharp corners kept, 1: no corner detection). `along` is the
// run direction (+x or +y), `across` the unit step from the current pixel towards the other
// side, `channel` the crossing edges' channel; `area.x` dips into the current pixel (the
// continuation is one more pixel on the current side), `area.y` rises into the other pixel (one
// more pixel beyond the other side).
vec2 cornerRounding(vec2 area, ivec2 firstEnd, ivec2 lastEnd, ivec2 across, int channel, int d1,
                    int d2) {
  float rounding = pc.params2.x;
  if (rounding > 1.0) return area;
  vec2 nearer = vec2(d1 <= d2 ? 1.0 : 0.0, d2 <= d1 ? 1.0 : 0.0);
  nearer *= (1.0 - rounding) / (nearer.x + nearer.y);  // a pixel in the middle: half of each
  vec2 factor = vec2(1.0);
  factor.x -= nearer.x * edgesAt(firstEnd - across)[channel];
  factor.x -= nearer.y * edgesAt(lastEnd - across)[channel];
  factor.y -= nearer.x * edgesAt(firstEnd + 2 * across)[channel];
  factor.y -= nearer.y * edgesAt(lastEnd + 2 * across)[channel];
  return area * clamp(factor, 0.0, 1.0);
}

// The same search two texels per fetch (smaa_search_texture.h): one bilinear fetch a quarter
// texel from the nearer texel a towards the farther b gives 3/4 a + 1/4 b, and the search
// texture decodes how many of the two continue the run. The last odd texel and pairs that
// leave the image are read one at a time (outside the image there are no edges).
int searchRunPairs(ivec2 p, ivec2 dir, int channel, int steps, out bool limited) {
  int d = 0;
  limited = false;
  for (int i = 1; i <= steps; i += 2) {
    ivec2 a = p + dir * i, b = p + dir * (i + 1);
    bool inside = all(greaterThanEqual(min(a, b), ivec2(0))) && all(lessThan(max(a, b), gSize));
    if (i + 1 > steps || !inside) {
      for (int j = i; j <= steps; ++j) {
        if (edgesAt(p + dir * j)[channel] < 0.5) return d;
        d = j;
      }
      limited = true;
      return min(d, steps - 1);
    }
    vec2 uv = (vec2(a) + 0.5 + 0.25 * vec2(dir)) / vec2(gSize);
    float v = textureLod(edgesLinear, uv, 0.0)[channel];
    int n = int(texelFetch(searchImage, ivec2(int(round(v * pc.params2.z)), 0), 0).r + 0.5);
    d = i - 1 + n;
    if (n < 2) return d;
  }
  limited = true;
  return min(d, steps - 1);
}

int search(ivec2 p, ivec2 dir, int channel, int steps, out bool limited) {
  if (pc.params2.y > 0.5) return searchRunPairs(p, dir, channel, steps, limited);
  return searchRun(p, dir, channel, steps, limited);
}

// Diagonal pixels (smaa_diagonal_area.h): up-right (direction 0) = L and T; down-right (1) = T
// and the right neighbour's L.
bool diagonalAt(ivec2 q, int direction) {
  vec2 e = edgesAt(q);
  if (direction == 0) return e.r > 0.5 && e.g > 0.5;
  return e.g > 0.5 && edgesAt(q + ivec2(1, 0)).r > 0.5;
}

// Diagonal pixels after p along dir (up to `steps`); `limited` when the search hit its limit.
int searchDiagonal(ivec2 p, ivec2 dir, int direction, int steps, out bool limited) {
  limited = false;
  for (int i = 1; i <= steps; ++i) {
    if (!diagonalAt(p + dir * i, direction)) return i - 1;
  }
  limited = true;
  return steps;
}

bool innerPixel(ivec2 q) {
  return all(greaterThanEqual(q, ivec2(1))) && all(lessThanEqual(q, gSize - 2));
}

// End code: 1 horizontal continuation, 2 vertical (smaa_diagonal_area.h).
int diagonalEnd(bool horizontal, bool vertical) {
  return (horizontal ? 1 : 0) + (vertical ? 2 : 0);
}

// The areas of the diagonal through p in `direction`, or (-1, -1) when p is on none (at least
// pc.params3.z diagonal pixels). Up-right: start = bottom-left end; down-right (mirrored):
// start = bottom-right end, end = top-left end.
vec2 diagonalAreas(ivec2 p, int direction) {
  int steps = int(pc.params3.x);
  int dd = int(pc.params3.w);
  ivec2 toStart = direction == 0 ? ivec2(-1, 1) : ivec2(1, 1);
  ivec2 toEnd = -toStart;
  int d1, d2;
  bool limited1 = false, limited2;
  if (diagonalAt(p, direction)) {
    d1 = searchDiagonal(p, toStart, direction, min(steps, dd - 2), limited1);
    d2 = searchDiagonal(p, toEnd, direction, min(steps, dd - 1), limited2);
  } else if (diagonalAt(p + toEnd, direction)) {
    // p is the T-only pixel before a horizontal start: the line crosses its column.
    d1 = -1;
    d2 = 1 + searchDiagonal(p + toEnd, toEnd, direction, min(steps, dd - 1) - 1, limited2);
  } else {
    return vec2(-1.0);
  }
  if (d1 + d2 + 1 < int(pc.params3.z)) return vec2(-1.0);
  ivec2 first = p + toStart * d1, last = p + toEnd * d2;
  int e1 = 1, e2;
  if (direction == 0) {
    if (d1 >= 0) e1 = diagonalEnd(edgesAt(first + ivec2(-1, 1)).g > 0.5,
                                  edgesAt(first + ivec2(0, 1)).r > 0.5);
    e2 = diagonalEnd(edgesAt(last + ivec2(1, 0)).g > 0.5, edgesAt(last + ivec2(1, -1)).r > 0.5);
  } else {
    if (d1 >= 0) e1 = diagonalEnd(edgesAt(first + ivec2(1, 1)).g > 0.5,
                                  edgesAt(first + ivec2(1, 1)).r > 0.5);
    e2 = diagonalEnd(edgesAt(last + ivec2(-1, 0)).g > 0.5, edgesAt(last + ivec2(0, -1)).r > 0.5);
  }
  // No code where the search stopped at its limit, or where the run met the image border (no
  // left edges in column 0 or top edges in row 0: a false vertical / horizontal continuation).
  if (limited1 || !innerPixel(first + toStart)) e1 = d1 < 0 ? 1 : 0;
  if (limited2 || !innerPixel(last + toEnd)) e2 = 0;
  int size = 4 * int(pc.params.y);
  int block = (2 * int(pc.params3.y) + direction) * 4 * dd;
  return texelFetch(areaImage, ivec2(size + e1 * dd + d1 + 1, block + e2 * dd + d2), 0).rg;
}

void main() {
  gSize = textureSize(edgesImage, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  int steps = int(pc.params.x);
  vec4 weights = vec4(0.0);
  vec2 e = edgesAt(p);
  if (e.g > 0.5 && pc.params3.x > 0.5) {  // diagonal patterns first
    vec2 diagonal = diagonalAreas(p, 0);
    if (diagonal.x < 0.0) diagonal = diagonalAreas(p, 1);
    if (diagonal.x >= 0.0) {
      outWeights = vec4(diagonal, 0.0, 0.0);
      return;
    }
  }
  if (e.g > 0.5) {  // top edge: run along x, other side = the row above
    bool limitedLeft, limitedRight;
    int d1 = search(p, ivec2(-1, 0), 1, steps - 1, limitedLeft);
    int d2 = search(p, ivec2(1, 0), 1, steps - 1, limitedRight);
    ivec2 leftEnd = p - ivec2(d1, 0);
    ivec2 rightEnd = p + ivec2(d2 + 1, 0);
    int e1 = limitedLeft ? 0 : crossing(edgesAt(leftEnd + ivec2(0, -1)).r, edgesAt(leftEnd).r);
    int e2 = limitedRight ? 0 : crossing(edgesAt(rightEnd + ivec2(0, -1)).r, edgesAt(rightEnd).r);
    weights.rg = area(e1, e2, d1, d2, pc.params.z);
    weights.rg = cornerRounding(weights.rg, leftEnd, rightEnd, ivec2(0, -1), 0, d1, d2);
  }
  if (e.r > 0.5) {  // left edge: run along y, other side = the column on the left
    bool limitedTop, limitedBottom;
    int d1 = search(p, ivec2(0, -1), 0, steps - 1, limitedTop);
    int d2 = search(p, ivec2(0, 1), 0, steps - 1, limitedBottom);
    ivec2 topEnd = p - ivec2(0, d1);
    ivec2 bottomEnd = p + ivec2(0, d2 + 1);
    int e1 = limitedTop ? 0 : crossing(edgesAt(topEnd + ivec2(-1, 0)).g, edgesAt(topEnd).g);
    int e2 = limitedBottom ? 0 : crossing(edgesAt(bottomEnd + ivec2(-1, 0)).g, edgesAt(bottomEnd).g);
    weights.ba = area(e1, e2, d1, d2, pc.params.w);
    weights.ba = cornerRounding(weights.ba, topEnd, bottomEnd, ivec2(-1, 0), 1, d1, d2);
  }
  outWeights = weights;
}
