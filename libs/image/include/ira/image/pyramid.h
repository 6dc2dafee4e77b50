#pragma once
// Gaussian image pyramid: level 0 is the input, each further level is the previous one blurred
// and halved. Used coarse-to-fine by optical flow and correspondence.

#include <vector>

#include "ira/image/image.h"

namespace ira::image {

struct PyramidParams {
  // Stop before a level whose smaller side would be below minSize pixels (level 0 is always
  // kept, even when the input is smaller).
  int minSize = 16;
  // At most this many levels including level 0; 0 = no limit (only minSize stops).
  int maxLevels = 0;
  // Gaussian blur (pixels, of the finer level) applied before each 2×2 box downsample. With the
  // box that follows, 1.0 removes most content above the new Nyquist frequency.
  float sigma = 1.0f;
};

// Level sizes round up: level k is ceil(width / 2^k) × ceil(height / 2^k) (downsample2 in
// resize.h). A point at (x, y) in level-0 pixels lies exactly at (x, y) * levelScale(k) =
// (x, y) / 2^k in level k (sampling.h coordinates); for odd sizes a level reaches up to half a
// pixel beyond the finer level's far edge (the missing row/column is clamped).
class Pyramid {
 public:
  Pyramid() = default;
  // Contract: image non-empty, params.minSize >= 1, params.maxLevels >= 0.
  explicit Pyramid(const Image& image, const PyramidParams& params = {});

  int levelCount() const { return static_cast<int>(levels_.size()); }
  // Contract: 0 <= k < levelCount().
  const Image& level(int k) const;
  // 0.5^k: level-0 coordinates times this are level-k coordinates. Contract: k >= 0.
  static double levelScale(int k);
  const std::vector<Image>& levels() const { return levels_; }

 private:
  std::vector<Image> levels_;
};

}  // namespace ira::image
