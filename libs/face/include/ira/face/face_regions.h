#pragma once
// The twelve facial regions over which the performance-capture pipeline averages per-pixel flow
// confidence (NCC) to build the performance flow graph: soft, smooth per-vertex weights on the
// face part of a neutral mesh, seeded from its 68 Multi-PIE landmarks.
//
// Based on: Fyffe, Jones, Alexander, Ichikari, Debevec, "Driving High-Resolution Facial Scans
// with Video Performance Capture" (ACM TOG 2014), section 4.1 and Fig. 4 — "we average the
// resulting confidence over twelve facial regions"; regions "are defined once on the neutral
// pose"; Fig. 5 names the "center forehead" and "mouth" regions. Course notes
// (../shared/reference/digital-ira-course-notes.txt) lines 547-566. The paper does not list the
// twelve regions; the set below is Ira's choice: forehead, brows, eyes, nose, cheeks, mouth, chin
// and jaw, split left / right where the face is symmetric.
//
// Method (computeFaceRegions):
//  1. Seeds from the semantic groups of the 68-point layout (0-based): jaw line 0-16, brows
//     17-21 / 22-26, nose 27-35, eyes 36-41 / 42-47, mouth 48-67. In Multi-PIE order the first
//     of each pair is the subject's RIGHT (on ICT-FaceKit: -x). Seeds per region:
//       forehead  brows 17-26 moved "up" by the brow-to-eye distance, and the point between the
//                 inner brows (21, 22) moved up by twice that distance;
//       brow_*    the five brow points;  eye_* the six eye points and their centroid;
//       nose      27-35;                 mouth 48-67;
//       chin      6-10 and the midpoints of the lower lip (57, 58, 56) with (8, 7, 9);
//       cheek_*   midpoints eye-to-jaw (41-2, 40-3 / 47-14, 46-13), nose-wing-to-jaw (31-3 / 35-13)
//                 and mouth-corner-to-jaw (48-4 / 54-12) — the points between eye, nose and jaw;
//       jaw_*     jaw line 0-5 / 11-16.
//     "Up" = unit(mean brow - mean of lower-lip landmarks); every seed point is snapped to its
//     nearest face-part vertex, starting with the distance to that vertex.
//  2. Per region, multi-source Dijkstra over the edges of the face part (edge length in cm, both
//     ends inside the part): d_r(v), an approximate geodesic distance to the region's seeds.
//     Face-part vertices that no seed reaches (islands) use the Euclidean distance to the seeds.
//  3. Softmin: w_r = exp(-(d_r - min_s d_s) / softness), normalised to sum 1.
//  4. smoothingIterations of Laplacian smoothing w <- (1 - step) w + step * mean(one-ring w) over
//     the face part (a convex combination, so the weights still sum to 1).
// Generic for any mesh carrying 68 landmarks in Multi-PIE order (ICT-FaceKit, procedural heads).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/mesh/mesh.h"

namespace ira::face {

inline constexpr int kFaceRegionCount = 12;

// Region indices, in the order of faceRegionNames(). _L = the subject's left (+x on ICT).
enum FaceRegion : int {
  kRegionForehead = 0,
  kRegionBrowL,
  kRegionBrowR,
  kRegionEyeL,
  kRegionEyeR,
  kRegionNose,
  kRegionCheekL,
  kRegionCheekR,
  kRegionMouth,
  kRegionChin,
  kRegionJawL,
  kRegionJawR,
};

// "forehead", "brow_L", "brow_R", "eye_L", "eye_R", "nose", "cheek_L", "cheek_R", "mouth",
// "chin", "jaw_L", "jaw_R".
const std::array<const char*, kFaceRegionCount>& faceRegionNames();

// The region with the same meaning on the other side of the face (brow_L <-> brow_R, ...);
// forehead, nose, mouth and chin map to themselves. Contract: 0 <= region < kFaceRegionCount.
int mirroredFaceRegion(int region);

struct RegionParams {
  float softness = 1.0f;          // cm: width of the blend between neighbouring regions (> 0)
  int smoothingIterations = 4;    // Laplacian smoothing passes after the softmin (>= 0)
  float smoothingStep = 0.5f;     // weight of the one-ring mean per pass, in [0, 1]
};

struct FaceRegions {
  // #V x 12: weight of each region per vertex. Rows of face-part vertices are >= 0 and sum to 1;
  // rows of vertices outside the face part are 0.
  Eigen::MatrixXf weights;
  // #V: the region of largest weight, or -1 outside the face part.
  std::vector<int> dominant;

  // Number of vertices whose dominant region is `region`.
  std::size_t dominantCount(int region) const;
};

// Computes the twelve regions on the face part of `neutral` (see the method above).
// Contract (IRA_CHECK): neutral.validate() passes; landmarks68.size() == 68, each < #V;
// facePart lies within the mesh and has at least one vertex; params as documented.
// Cost: 12 Dijkstra runs over the face part, O(12 E log V); ~tens of ms on ICT's 9,408 vertices.
FaceRegions computeFaceRegions(const mesh::Mesh& neutral, std::span<const std::uint32_t> landmarks68,
                               const GeometryPart& facePart, const RegionParams& params = {});

// The fixed, distinct colour of each region (linear RGB in [0, 1]), in region order.
const std::array<Vec3f, kFaceRegionCount>& faceRegionPalette();

// #V colours for pictures: the palette blended by each vertex's weights; grey (0.5) outside the
// face part (rows that are all zero).
std::vector<Vec3f> regionColors(const FaceRegions& regions);

}  // namespace ira::face
