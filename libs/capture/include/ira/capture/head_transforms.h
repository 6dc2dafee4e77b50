#pragma once
// Per-frame rigid head transforms read from the transforms.json that `ira capture solve` writes
// (apps/ira/cmd_capture_solve.cpp): a JSON array with one object per frame,
//   [{"frame": 0, "R": [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]], "t": [tx, ty, tz]}, ...]
// R (3 x 3, row-major rows) and t (cm) map head coordinates to world (the capture's), world =
// R p + t: the same convention as GroundTruth::head (ground_truth.h, "head_transforms").
//
// Used to pose the relit statics by a solve's head-pose estimate instead of the truth (course notes
// lines 683-689: "relighted rendering of each static scan with roughly similar rigid head motion";
// line 685: "we (roughly) rigidly posed the head by hand, though automated techniques could be
// employed"); relit_statics.h, `ira capture relight --poses`.
#include <filesystem>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"

namespace ira::capture {

// Reads transforms.json. Result: element f = the head -> world transform of frame f (cm), for
// f = 0 .. N-1 where N = the number of entries; the entries may come in any order but their
// "frame" values must be exactly 0 .. N-1. Errors name the file and the field (e.g. "[3].R[1][2]"):
// JSON syntax, not an array, an entry that is not an object or has other keys than frame / R / t,
// a missing key, a non-integer or duplicate or out-of-range frame, non-finite numbers, wrong array
// sizes, an R that is not a rotation (|R^T R - I| > 1e-3 per element or det R <= 0), an empty list.
Expected<std::vector<Affine3f>> readHeadTransforms(const std::filesystem::path& transformsJson);

}  // namespace ira::capture
