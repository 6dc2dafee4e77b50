#pragma once
// The part of a view where a head's flows matter: the box around the head's projection, grown by
// the motion a flow from the head's pose to a nearby frame can have. Used to compute the relit
// static-to-frame flows (solve_problem.h, section 6 of the notes, lines 683-689) over the head
// only: at 640 x 360 with the synthetic captures' cameras the face covers about a fifth of the
// frame, so the flows cost and weigh a fraction of full-frame ones (docs/capture-solve.md,
// seventh pass).
#include <vector>

#include "ira/capture/capture_camera.h"
#include "ira/core/math.h"
#include "ira/image/crop.h"

namespace ira::capture {

struct HeadRegionParams {
  // Added on every side: marginFraction of the projected box's larger side plus marginPixels.
  // The defaults cover a relit static two frames from its frame (key frames every 5th frame,
  // notes 684) with the jaw opened 3 cm (about 27 px at 640 x 360, fx 1,020 px, 114 cm away).
  double marginFraction = 0.25;
  int marginPixels = 16;
};

// The rectangle of camera's width x height image that holds the projections of `points` (head
// space, cm) posed by world = R p + T, grown by the margin and clipped to the image. Empty when
// no point projects (all behind the camera) or the box misses the image.
image::PixelRect headRegion(const std::vector<Vec3d>& points, const Mat3d& R, const Vec3d& T,
                            const CaptureCamera& camera, const HeadRegionParams& params = {});

}  // namespace ira::capture
