#include "ira/image/crop.h"

#include <algorithm>

namespace ira::image {
namespace {

bool inside(const PixelRect& r, int width, int height) {
  return !r.empty() && r.x >= 0 && r.y >= 0 && r.x + r.width <= width && r.y + r.height <= height;
}

}  // namespace

Image crop(const Image& image, const PixelRect& rect) {
  IRA_CHECK(inside(rect, image.width(), image.height()), "crop: rectangle outside the image");
  const int c = image.channels();
  Image out(rect.width, rect.height, c);
  out.setChannelNames(image.channelNames());
  for (int y = 0; y < rect.height; ++y) {
    const float* from = image.pixel(rect.x, rect.y + y);
    std::copy(from, from + std::size_t(rect.width) * c, out.pixel(0, y));
  }
  return out;
}

Image uncrop(const Image& part, const PixelRect& rect, int canvasWidth, int canvasHeight, float fill) {
  IRA_CHECK(part.width() == rect.width && part.height() == rect.height, "uncrop: rectangle and part differ in size");
  IRA_CHECK(inside(rect, canvasWidth, canvasHeight), "uncrop: rectangle outside the canvas");
  const int c = part.channels();
  Image out(canvasWidth, canvasHeight, c, fill);
  out.setChannelNames(part.channelNames());
  for (int y = 0; y < rect.height; ++y) {
    const float* from = part.pixel(0, y);
    std::copy(from, from + std::size_t(rect.width) * c, out.pixel(rect.x, rect.y + y));
  }
  return out;
}

}  // namespace ira::image
