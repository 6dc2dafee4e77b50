#pragma once
// N-channel float image: the one pixel container of Ira. Row-major, channels interleaved, row 0 at
// the top, values linear (colour data is converted from sRGB on load, see image_io.h).

#include <cstddef>
#include <string>
#include <vector>

#include "ira/core/check.h"

namespace ira::image {

class Image {
 public:
  Image() = default;
  // width × height pixels of `channels` floats, all set to `fill`. Contract: sizes >= 0.
  Image(int width, int height, int channels, float fill = 0.0f);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  bool empty() const { return pixels_.empty(); }
  std::size_t pixelCount() const { return static_cast<std::size_t>(width_) * height_; }
  std::size_t valueCount() const { return pixels_.size(); }

  float* data() { return pixels_.data(); }
  const float* data() const { return pixels_.data(); }
  std::vector<float>& values() { return pixels_; }
  const std::vector<float>& values() const { return pixels_; }

  // Unchecked in release builds (IRA_ASSERT); x in [0,width), y in [0,height), c in [0,channels).
  float& at(int x, int y, int c = 0) { return pixels_[index(x, y, c)]; }
  float at(int x, int y, int c = 0) const { return pixels_[index(x, y, c)]; }
  float* pixel(int x, int y) { return pixels_.data() + index(x, y, 0); }
  const float* pixel(int x, int y) const { return pixels_.data() + index(x, y, 0); }

  // Channel names as stored in EXR ("R","G","B","A", or "u","v" for flow). Defaults from count.
  const std::vector<std::string>& channelNames() const { return channelNames_; }
  void setChannelNames(std::vector<std::string> names);

  bool sameShape(const Image& other) const {
    return width_ == other.width_ && height_ == other.height_ && channels_ == other.channels_;
  }

 private:
  std::size_t index(int x, int y, int c) const {
    IRA_ASSERT(x >= 0 && x < width_ && y >= 0 && y < height_ && c >= 0 && c < channels_);
    return (static_cast<std::size_t>(y) * width_ + x) * channels_ + c;
  }

  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  std::vector<float> pixels_;
  std::vector<std::string> channelNames_;
};

// Default names for n channels: Y; Y,A; R,G,B; R,G,B,A; else C0..Cn-1.
std::vector<std::string> defaultChannelNames(int channels);

}  // namespace ira::image
