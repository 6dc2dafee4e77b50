#pragma once
// The shrink-wrap target of one vertex of a static pose (notes 650-667, (9)-(10)), shared by the
// Gauss-Newton model (solve_energy.cpp) and the lazy TRW-S terms (solve_trws_model.cpp): the
// vertex's world estimate y = R x + t is projected into every view where it is softly visible,
// the scan's rasterised surface (ScanView) is read at the nearest pixel, and the scan points and
// normals are averaged with weights omega = visibility * exp(-|d - y|^2) (cm^2).
#include <cstddef>
#include <vector>

#include "ira/capture/capture_camera.h"
#include "ira/capture/solve_energy.h"
#include "ira/capture/solve_problem.h"

namespace ira::capture {

struct ShrinkWrapSample {
  Vec3d normal = Vec3d::Zero();  // unit blended scan normal, head coordinates
  Vec3d point = Vec3d::Zero();   // blended scan point, head coordinates (cm)
  double weight = 0.0;           // sum of omega over the views
};

// Returns false when no view sees a covered scan pixel at the vertex (or the normals cancel).
// `visibility[c][i]` is the soft visibility of vertex i in camera c; cameras beyond scans.size()
// are ignored.
bool shrinkWrapSample(const std::vector<CaptureCamera>& cameras, const std::vector<ScanView>& scans,
                      const std::vector<std::vector<float>>& visibility, const PoseState& state, std::size_t i,
                      ShrinkWrapSample& out);

}  // namespace ira::capture
