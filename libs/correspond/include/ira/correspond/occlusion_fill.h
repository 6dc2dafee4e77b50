#pragma once
// Masks around occlusion regions (the mouth interior, the nostrils) drawn from the landmarks, and
// the warp inside them interpolated from around them instead of taken from the flow.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483: "we paint black masks around
// occlusion regions in both source and target diffuse textures" so the flow does not try to match
// what one scan shows and the other hides. Here the masks come from landmark groups instead of an
// artist's brush, and since the flow has no data inside them, the flow residual (displacement
// minus the landmark pre-warp) there is replaced by a membrane (Laplace) interpolation of its
// values on the region's border. Ira's addition (not in the notes): measured on ICT, where the
// inner lips and nostrils are packed into few texels (docs/correspondence.md).

#include <vector>

#include "ira/correspond/landmarks.h"
#include "ira/image/image.h"

namespace ira::correspond {

struct OcclusionFillParams {
  bool enabled = false;
  // Landmark id groups (Multi-PIE 68): each group's convex hull (target positions) is a region.
  std::vector<std::vector<int>> groups = {{60, 61, 62, 63, 64, 65, 66, 67},  // inner lips: mouth interior
                                          {31, 32, 33, 34, 35}};            // nostrils
  // Hull dilation, pixels at 1024 px (scaled by max(W, H) / 1024), so that the region also covers
  // the lip contact around the inner-lip landmarks.
  float dilation = 12.0f;
  // true: the flow residual inside the regions is replaced by the membrane fill; false: the
  // regions are only painted black in both flow inputs (the notes' masks).
  bool fill = true;
};

// W x H x 1: 1 inside the dilated convex hull of each group's points (pairs.target of the pairs
// whose id is in the group; groups with fewer than 3 present are skipped), else 0. points are
// pixels of a W x H image. Empty result (all 0) when pairs.ids is empty.
image::Image occlusionRegions(const LandmarkPairs& pairs, int width, int height, const OcclusionFillParams& params);

// In place: every channel of `field` inside `region` (> 0.5) becomes the solution of Laplace's
// equation with the field's values outside the region as boundary condition (red-black SOR,
// omega 1.9, until the largest update is below 1e-4 or 4 x the region's bounding-box size
// iterations). Pixels outside the region are unchanged. Contract: same width and height, region 1 channel.
void membraneFill(image::Image& field, const image::Image& region);

}  // namespace ira::correspond
