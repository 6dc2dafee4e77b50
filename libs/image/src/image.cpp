#include "ira/image/image.h"

namespace ira::image {

std::vector<std::string> defaultChannelNames(int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 2: return {"Y", "A"};
    case 3: return {"R", "G", "B"};
    case 4: return {"R", "G", "B", "A"};
    default: break;
  }
  std::vector<std::string> names;
  for (int c = 0; c < channels; ++c) names.push_back("C" + std::to_string(c));
  return names;
}

Image::Image(int width, int height, int channels, float fill)
    : width_(width), height_(height), channels_(channels) {
  IRA_CHECK(width >= 0 && height >= 0 && channels >= 0, "image sizes must be non-negative");
  pixels_.assign(static_cast<std::size_t>(width) * height * channels, fill);
  channelNames_ = defaultChannelNames(channels);
}

void Image::setChannelNames(std::vector<std::string> names) {
  IRA_CHECK(static_cast<int>(names.size()) == channels_, "one name per channel");
  channelNames_ = std::move(names);
}

}  // namespace ira::image
