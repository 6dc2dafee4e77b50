#include "ira/correspond/correspond_preview.h"

#include <cmath>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/image/resize.h"

namespace ira::correspond {

CorrespondParams previewCorrespondParams() {
  CorrespondParams p;
  p.flowPasses = 1;
  p.flow.backend.disFinestScale = 1;
  p.flow.backend.disVariationalIterations = 5;
  p.warpAllMaps = false;
  p.greyConfidence = true;
  p.consistencyFill = false;  // one flow less: the Update's time
  return p;
}

ScanMaps resizeScan(const ScanMaps& scan, int size) {
  IRA_CHECK(size >= 1, "resizeScan: size must be >= 1");
  auto r = [size](const image::Image& map) {
    return map.empty() ? image::Image() : image::resize(map, size, size, image::Interpolation::kBilinear);
  };
  ScanMaps out{r(scan.albedo), r(scan.specular), r(scan.normal), r(scan.position), r(scan.mask)};
  if (!out.normal.empty() && out.normal.channels() >= 3) {
    const std::size_t nc = std::size_t(out.normal.channels());
    parallelForRange(0, out.normal.pixelCount(), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        float* v = out.normal.data() + i * nc;
        const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (len > 1e-8f) for (int c = 0; c < 3; ++c) v[c] /= len;
      }
    });
  }
  for (std::size_t i = 0; i < out.mask.valueCount(); ++i) out.mask.data()[i] = out.mask.data()[i] >= 0.5f ? 1.0f : 0.0f;
  return out;
}

LandmarkPairs scaleLandmarkPairs(const LandmarkPairs& pairs, int fromSize, int toSize) {
  IRA_CHECK(fromSize >= 1 && toSize >= 1, "scaleLandmarkPairs: sizes must be >= 1");
  const float s = float(toSize) / float(fromSize);
  LandmarkPairs out = pairs;
  for (Vec2f& p : out.source) p *= s;
  for (Vec2f& p : out.target) p *= s;
  return out;
}

}  // namespace ira::correspond
