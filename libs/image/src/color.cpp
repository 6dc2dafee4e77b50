#include "ira/image/color.h"

#include <cctype>
#include <cmath>
#include <string>

#include "ira/core/parallel.h"

namespace ira::image {
namespace {

bool isAlphaName(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  std::string last = dot == std::string::npos ? name : name.substr(dot + 1);
  for (char& c : last) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return last == "a" || last == "alpha";
}

template <class F>
void applyExceptAlpha(Image& image, F f) {
  const int channels = image.channels();
  const int alpha = alphaChannel(image);
  float* values = image.data();
  parallelForRange(0, image.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      float* px = values + p * channels;
      for (int c = 0; c < channels; ++c) {
        if (c != alpha) px[c] = f(px[c]);
      }
    }
  });
}

}  // namespace

float srgbToLinear(float encoded) {
  const double v = encoded;
  if (v <= 0.04045) return static_cast<float>(v / 12.92);
  return static_cast<float>(std::pow((v + 0.055) / 1.055, 2.4));
}

float linearToSrgb(float linear) {
  const double v = linear;
  if (v <= 0.0031308) return static_cast<float>(v * 12.92);
  return static_cast<float>(1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

int alphaChannel(const Image& image) {
  const auto& names = image.channelNames();
  for (int c = 0; c < static_cast<int>(names.size()); ++c) {
    if (isAlphaName(names[c])) return c;
  }
  return -1;
}

void srgbToLinearInPlace(Image& image) {
  applyExceptAlpha(image, [](float v) { return srgbToLinear(v); });
}

void linearToSrgbInPlace(Image& image) {
  applyExceptAlpha(image, [](float v) { return linearToSrgb(v); });
}

Image srgbToLinear(const Image& image) {
  Image out = image;
  srgbToLinearInPlace(out);
  return out;
}

Image linearToSrgb(const Image& image) {
  Image out = image;
  linearToSrgbInPlace(out);
  return out;
}

}  // namespace ira::image
