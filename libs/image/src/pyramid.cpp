#include "ira/image/pyramid.h"

#include <algorithm>
#include <cmath>

#include "ira/image/filter.h"
#include "ira/image/resize.h"

namespace ira::image {

Pyramid::Pyramid(const Image& image, const PyramidParams& params) {
  IRA_CHECK(!image.empty(), "cannot build a pyramid of an empty image");
  IRA_CHECK(params.minSize >= 1 && params.maxLevels >= 0, "invalid PyramidParams");
  levels_.push_back(image);
  while (params.maxLevels == 0 || levelCount() < params.maxLevels) {
    const Image& last = levels_.back();
    const int nextW = (last.width() + 1) / 2, nextH = (last.height() + 1) / 2;
    if (std::min(nextW, nextH) < params.minSize) break;
    if (nextW == last.width() && nextH == last.height()) break;  // 1×1 cannot shrink further
    levels_.push_back(downsample2(gaussianBlur(last, params.sigma), Downsample2Filter::kBox));
  }
}

const Image& Pyramid::level(int k) const {
  IRA_CHECK(k >= 0 && k < levelCount(), "pyramid level out of range");
  return levels_[k];
}

double Pyramid::levelScale(int k) {
  IRA_CHECK(k >= 0, "pyramid level must be non-negative");
  return std::ldexp(1.0, -k);
}

}  // namespace ira::image
