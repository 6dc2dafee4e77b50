#pragma once
// The coverage areas of SMAA's diagonal patterns (Jimenez et al., "SMAA: Enhanced Subpixel
// Morphological Antialiasing", EG 2012, section 3.2, diagonal patterns), computed by Ira from
// their definitions for the diagonal half of the area texture (smaa_area_texture.h) and the
// "smaa" pass's diagonal search (smaa_weights.frag; notes 3820-3840).
//
// Screen coordinates, x right, y down, pixel (x, y) spans [x, x + 1] x [y, y + 1]; L(q) = the
// left edge of pixel q, T(q) = its top edge (the edges target's r and g).
//
// Up-right diagonal (kSmaaDiagonalUpRight): a run of pixels p_k = p_0 + k (1, -1) that all have
// both L and T: a 45 degree staircase, other side above-left. Its base line passes through the
// midpoints of every step's two edges, x + y = s + 1/2 (s = x + y of p_0's top-left corner).
// How the staircase goes on beyond each end is the end's code (bits: 1 horizontal, 2 vertical):
//   start (p_0, bottom-left):  horizontal = T(p_0 + (-1, 1)), vertical = L(p_0 + (0, 1));
//   end (p_n-1, top-right):    horizontal = T(p_n-1 + (1, 0)), vertical = L(p_n-1 + (1, -1)).
// A step to the next 45 degree run shifts the base line by one pixel in x + y; the end point of
// the reconstructed line is the step's half-way point, the pixel corner on the step with
// x + y = base -+ 1/2 (derived from the staircase; for a line of slope 2/3, runs of two
// diagonal pixels between single horizontal steps, this is exactly the line in the middle of
// all lines that rasterise to that staircase, see the test):
//   start: horizontal -> top-left corner of p_0 + (-1, 1) (x + y = s, height -1/2),
//          vertical   -> top-left corner of p_0 + (0, 1)  (x + y = s + 1, height +1/2);
//   end:   horizontal -> top-left corner of p_n-1 + (1, 0) (s + 1, +1/2),
//          vertical   -> top-left corner of p_n-1 + (1, -1) (s, -1/2);
//   none (0) or both (3): the point of the base line on the end pixel's outer column border
//          (height 0).
// Reconstructed line (as the orthogonal patterns): opposite non-zero heights (Z): the segment
// start -> end; otherwise through the base line at the middle of the two ends' x.
// The areas of the current pixel p (top edge y = p.y) are the parts of its column between that
// edge and the line (each clipped to one pixel): x = the line dips into p (p takes x of the
// pixel above), y = the line rises into the pixel above (that one takes y of p): the same
// meaning as the orthogonal areas of a top edge, so the diagonal weights go to the top-edge
// slot (SMAA does the same).
// d1 = diagonal steps from p to p_0, d2 from p to p_n-1; d1 = -1: p is the T-only pixel before
// an up-right run with a horizontal start (p = p_0 + (-1, 1)), whose column the line crosses
// from the start point on: such a pixel takes its areas from that line (the start code is then
// horizontal, whatever `e1` says).
//
// Down-right diagonal (kSmaaDiagonalDownRight): pixels q_k = q_0 + k (1, 1) with T(q_k) and
// L(q_k + (1, 0)); it is the up-right one mirrored left-right, so it is described in the
// mirrored frame: the mirrored start is its bottom-right end (d1, e1: horizontal =
// T(q + (1, 1)), vertical = L(q + (1, 1)) with q the bottom-right pixel; d1 = -1: p is the
// T-only pixel q + (1, 1)), the mirrored end its top-left end (d2, e2: horizontal =
// T(q_0 + (-1, 0)), vertical = L(q_0 + (0, -1))).
//
// Subsample offsets (SMAA T2x): the frame's jitter is (o, -o) pixels (temporal_data.h, Ira's
// diagonal pattern, o = kSmaaSubsampleOffsets[layer]); the unjittered coverage comes from the
// reconstructed line moved by -(o, -o) in screen space (the orthogonal texture does the same,
// smaa_area_texture.h), i.e. along an up-right diagonal and across a down-right one.

#include "ira/core/math.h"

namespace ira::render::shading {

inline constexpr int kSmaaDiagonalUpRight = 0;
inline constexpr int kSmaaDiagonalDownRight = 1;
// End codes (bits).
inline constexpr int kSmaaDiagEndNone = 0;
inline constexpr int kSmaaDiagEndHorizontal = 1;
inline constexpr int kSmaaDiagEndVertical = 2;
inline constexpr int kSmaaDiagEndBoth = 3;

// The reconstructed line of a diagonal pattern: up to three points, screen coordinates relative
// to the current pixel's top-left corner, in the mirrored frame for kSmaaDiagonalDownRight
// (x -> 1 - x), with the subsample offset applied. Contract: direction 0 or 1; e1, e2 in
// [0, 3]; d1 >= -1, d2 >= 0; |offset| < 0.5.
struct SmaaDiagonalLine {
  Vec2f points[3];
  int count = 0;  // 2 (Z) or 3
};
SmaaDiagonalLine smaaDiagonalLine(int direction, int e1, int e2, int d1, int d2,
                                  float offset = 0.0f);

// Exact areas (x: the current pixel takes x of the pixel above, y: the pixel above takes y of
// the current pixel) of the pattern above, each in [0, 1]. Same contract.
Vec2f smaaDiagonalArea(int direction, int e1, int e2, int d1, int d2, float offset = 0.0f);

}  // namespace ira::render::shading
