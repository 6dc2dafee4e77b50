#include "ira/capture/shrink_wrap_sample.h"

#include <cmath>

namespace ira::capture {

bool shrinkWrapSample(const std::vector<CaptureCamera>& cameras, const std::vector<ScanView>& scans,
                      const std::vector<std::vector<float>>& visibility, const PoseState& state, std::size_t i,
                      ShrinkWrapSample& out) {
  const Vec3d y = state.world(i);
  Vec3d nsum = Vec3d::Zero(), dsum = Vec3d::Zero();
  double wsum = 0;
  for (std::size_t c = 0; c < cameras.size() && c < scans.size() && c < visibility.size(); ++c) {
    const float v = visibility[c][i];
    if (v <= 0) continue;
    const Vec2d uv = cameras[c].project(y);
    const int px = int(std::lround(uv.x())), py = int(std::lround(uv.y()));
    const ScanView& sv = scans[c];
    if (!(px >= 0 && py >= 0 && px < sv.covered.width() && py < sv.covered.height())) continue;
    if (sv.covered.at(px, py) < 0.5f) continue;
    const Vec3d d(sv.position.at(px, py, 0), sv.position.at(px, py, 1), sv.position.at(px, py, 2));
    const Vec3d n(sv.normal.at(px, py, 0), sv.normal.at(px, py, 1), sv.normal.at(px, py, 2));
    const double omega = v * std::exp(-(d - y).squaredNorm());
    nsum += omega * (state.R.transpose() * n);
    dsum += omega * (state.R.transpose() * (d - state.t));
    wsum += omega;
  }
  if (wsum <= 1e-9 || nsum.norm() <= 1e-12) return false;
  out.normal = nsum.normalized();
  out.point = dsum / wsum;
  out.weight = wsum;
  return true;
}

}  // namespace ira::capture
