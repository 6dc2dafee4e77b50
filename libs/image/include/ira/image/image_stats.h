#pragma once
// Per-channel statistics of an image, for `ira info` and for tests.

#include <cstddef>
#include <string>
#include <vector>

#include "ira/image/image.h"

namespace ira::image {

struct ChannelStats {
  std::string name;           // Image::channelNames()[c]
  float min = 0.0f;           // over finite values; 0 when there are none
  float max = 0.0f;
  double mean = 0.0;          // over finite values, accumulated in double
  double stddev = 0.0;        // population standard deviation over finite values
  std::size_t nanCount = 0;   // values that are NaN
  std::size_t infCount = 0;   // values that are +inf or -inf
};

struct ImageStats {
  std::vector<ChannelStats> channels;  // one per image channel, in order
};

// Min, max, mean, standard deviation and NaN/inf counts of every channel. NaN and inf values
// are counted but excluded from the other statistics. An empty image gives one entry per channel
// with zeros.
ImageStats imageStats(const Image& image);

}  // namespace ira::image
