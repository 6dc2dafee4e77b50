#pragma once
// Cutting a rectangle out of an image and putting one back into a larger canvas (e.g. computing
// a flow only over the region of interest of a frame, capture/head_region.h).

#include "ira/image/image.h"

namespace ira::image {

// A rectangle of whole pixels: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;

  bool empty() const { return width <= 0 || height <= 0; }
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

// The pixels of `rect`, as a width × height image with the source's channels and channel names.
// Contract: rect non-empty and inside the image.
Image crop(const Image& image, const PixelRect& rect);

// A canvasWidth × canvasHeight image with the part's channels and channel names, `fill` in every
// channel outside `rect` and the part's pixels inside it (the inverse of crop).
// Contract: rect has the part's size and lies inside the canvas.
Image uncrop(const Image& part, const PixelRect& rect, int canvasWidth, int canvasHeight, float fill);

}  // namespace ira::image
