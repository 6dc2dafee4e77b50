#include "ira/image/image_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "ira/core/parallel.h"

namespace ira::image {
namespace {

struct Accumulator {
  double sum = 0.0, sumSquares = 0.0;
  std::size_t finite = 0, nan = 0, inf = 0;
  float min = std::numeric_limits<float>::infinity();
  float max = -std::numeric_limits<float>::infinity();

  void add(float v) {
    if (std::isnan(v)) { ++nan; return; }
    if (std::isinf(v)) { ++inf; return; }
    ++finite;
    sum += v;
    sumSquares += static_cast<double>(v) * v;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  void merge(const Accumulator& o) {
    sum += o.sum; sumSquares += o.sumSquares;
    finite += o.finite; nan += o.nan; inf += o.inf;
    min = std::min(min, o.min);
    max = std::max(max, o.max);
  }
};

}  // namespace

ImageStats imageStats(const Image& image) {
  const int channels = image.channels();
  std::vector<Accumulator> total(channels);
  std::mutex mutex;
  const float* values = image.data();
  parallelForRange(0, image.pixelCount(), [&](std::size_t begin, std::size_t end) {
    std::vector<Accumulator> local(channels);
    for (std::size_t p = begin; p < end; ++p) {
      for (int c = 0; c < channels; ++c) local[c].add(values[p * channels + c]);
    }
    std::lock_guard<std::mutex> lock(mutex);
    for (int c = 0; c < channels; ++c) total[c].merge(local[c]);
  }, 4096);
  ImageStats stats;
  for (int c = 0; c < channels; ++c) {
    const Accumulator& a = total[c];
    ChannelStats s;
    s.name = c < static_cast<int>(image.channelNames().size()) ? image.channelNames()[c] : "";
    s.nanCount = a.nan;
    s.infCount = a.inf;
    if (a.finite > 0) {
      s.min = a.min;
      s.max = a.max;
      s.mean = a.sum / static_cast<double>(a.finite);
      const double variance = a.sumSquares / static_cast<double>(a.finite) - s.mean * s.mean;
      s.stddev = std::sqrt(std::max(0.0, variance));
    }
    stats.channels.push_back(s);
  }
  return stats;
}

}  // namespace ira::image
