#pragma once
// Step 1 of Vuvuzela: a Delaunay triangulation of the landmarks and a piecewise-affine
// ("affine triangles") pre-warp of the source scan into the target's layout.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483 ("First, we construct a
// Delaunay triangulation between the user supplied points and apply affine triangles to roughly
// pre-warp the source diffuse texture to the target").
//
// Coordinates: pixels, pixel centres at integer + 0.5, y down (image/sampling.h). Displacements
// follow image/warp.h: warpImage(source, d)(p) = source(p + d(p)).

#include <array>
#include <vector>

#include "ira/core/math.h"
#include "ira/correspond/landmarks.h"
#include "ira/image/image.h"

namespace ira::correspond {

// Delaunay triangulation (OpenCV cv::Subdiv2D) of points: #T triangles as indices into points,
// counter-clockwise in image coordinates seen with y down (i.e. positive signed area in x-right,
// y-down axes). Exact duplicates are merged (their first index is used); triangles of zero area
// are dropped. Fewer than 3 distinct points give no triangles. Contract: finite points.
std::vector<std::array<int, 3>> delaunayTriangles(const std::vector<Vec2f>& points);

enum class CornerMode {
  kIdentity,   // the four image corners map to themselves (scan layouts that share their border,
               // as the cylindrical unwraps and ScanDistortion do: it fixes the unit square's edges)
  kAffineFit,  // corner c maps to A c + t, the least-squares affine fit source ~ A target + t of
               // the landmarks (for layouts that also shift or scale globally)
};

struct PiecewiseAffineParams {
  CornerMode corners = CornerMode::kIdentity;
  // Points spaced evenly along each image edge (between the corners), triangulated with the
  // corners and mapped like them (identity or the affine fit); 0 = the four corners only. They
  // keep the triangles between the landmarks' hull and the border small instead of fanning out to
  // the corners. With kIdentity this also fixes the tangential displacement on the edges to 0,
  // which a layout whose edges slide along themselves (ScanDistortion) does not satisfy: an
  // approximation, measured to help on Lee Perry-Smith and ICT jawOpen (docs/correspondence.md).
  int borderPointsPerEdge = 0;
};

// width x height x 2 displacement ("u","v", pixels) on the TARGET image: for every target pixel
// centre p, the triangle of the Delaunay triangulation of {pairs.target} + the 4 image corners
// (0,0), (W,0), (0,H), (W,H) (+ params.borderPointsPerEdge points per edge) that contains
// p, and the point s(p) with the same barycentric coordinates in the triangle of the matching
// source points (corners and border points mapped per params.corners); d(p) = s(p) - p. So
// warpImage(source, d) is the source pre-warped into the target's layout, exact for
// source = A * target + t inside the landmarks' hull (and everywhere with kAffineFit). A pixel
// that no triangle covers (landmarks outside the image can push the hull's corners inward) gets
// the corner map (identity or the affine fit).
// Contract (checked): width, height >= 1; pairs.source.size() == pairs.target.size() >= 3;
// finite points. Duplicate target points keep the first pair.
image::Image piecewiseAffineDisplacement(const LandmarkPairs& pairs, int width, int height,
                                         const PiecewiseAffineParams& params = {});

}  // namespace ira::correspond
