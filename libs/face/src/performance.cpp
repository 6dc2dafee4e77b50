#include "ira/face/performance.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace ira::face {

const std::vector<std::string>& arkitShapeNames() {
  static const std::vector<std::string> kNames = {
      "EyeBlinkLeft",     "EyeLookDownLeft",    "EyeLookInLeft",     "EyeLookOutLeft",
      "EyeLookUpLeft",    "EyeSquintLeft",      "EyeWideLeft",       "EyeBlinkRight",
      "EyeLookDownRight", "EyeLookInRight",     "EyeLookOutRight",   "EyeLookUpRight",
      "EyeSquintRight",   "EyeWideRight",       "JawForward",        "JawRight",
      "JawLeft",          "JawOpen",            "MouthClose",        "MouthFunnel",
      "MouthPucker",      "MouthRight",         "MouthLeft",         "MouthSmileLeft",
      "MouthSmileRight",  "MouthFrownLeft",     "MouthFrownRight",   "MouthDimpleLeft",
      "MouthDimpleRight", "MouthStretchLeft",   "MouthStretchRight", "MouthRollLower",
      "MouthRollUpper",   "MouthShrugLower",    "MouthShrugUpper",   "MouthPressLeft",
      "MouthPressRight",  "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft",
      "MouthUpperUpRight", "BrowDownLeft",      "BrowDownRight",     "BrowInnerUp",
      "BrowOuterUpLeft",  "BrowOuterUpRight",   "CheekPuff",         "CheekSquintLeft",
      "CheekSquintRight", "NoseSneerLeft",      "NoseSneerRight",    "TongueOut"};
  return kNames;
}

int Performance::shapeIndex(std::string_view name) const {
  for (size_t i = 0; i < shapeNames.size(); ++i) {
    if (shapeNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// Parses exactly `digits` decimal digits at text[pos...]; advances pos.
bool parseDigits(std::string_view text, size_t& pos, size_t minDigits, size_t maxDigits, long& out) {
  size_t start = pos;
  while (pos < text.size() && pos - start < maxDigits && text[pos] >= '0' && text[pos] <= '9') ++pos;
  if (pos - start < minDigits) return false;
  auto [ptr, ec] = std::from_chars(text.data() + start, text.data() + pos, out);
  return ec == std::errc() && ptr == text.data() + pos;
}

}  // namespace

std::optional<double> parseTimecode(std::string_view text, double fps) {
  if (!(fps > 0)) return std::nullopt;
  long field[4] = {0, 0, 0, 0};
  size_t pos = 0;
  for (int i = 0; i < 4; ++i) {
    if (!parseDigits(text, pos, 1, i == 0 ? 6 : 3, field[i])) return std::nullopt;
    if (i < 3) {
      if (pos >= text.size() || text[pos] != ':') return std::nullopt;
      ++pos;
    }
  }
  if (pos < text.size()) {
    if (text[pos] != '.') return std::nullopt;
    ++pos;
    long millis = 0;
    if (!parseDigits(text, pos, 1, 3, millis)) return std::nullopt;
  }
  if (pos != text.size() || field[1] > 59 || field[2] > 59) return std::nullopt;
  return static_cast<double>(field[0]) * 3600.0 + static_cast<double>(field[1]) * 60.0 +
         static_cast<double>(field[2]) + static_cast<double>(field[3]) / fps;
}

std::string formatTimecode(double seconds, double fps) {
  if (!(seconds >= 0)) seconds = 0;
  constexpr double kEps = 1e-6;  // so that 3/30 s prints frame 3, 100 ms, not 2 and 99
  double whole = std::floor(seconds + kEps);
  double fraction = std::max(0.0, seconds - whole);
  long total = static_cast<long>(whole);
  long frame = static_cast<long>(std::floor(fraction * fps + kEps));
  long millis = std::min(999L, static_cast<long>(std::floor(fraction * 1000.0 + kEps)));
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%02ld:%02ld:%02ld:%02ld.%03ld", total / 3600,
                (total / 60) % 60, total % 60, frame, millis);
  return buffer;
}

}  // namespace ira::face
