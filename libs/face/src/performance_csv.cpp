#include "ira/face/performance_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "ira/core/log.h"

namespace ira::face {
namespace {

constexpr std::array<const char*, 9> kAngleColumns = {
    "HeadYaw",     "HeadPitch",     "HeadRoll",     "LeftEyeYaw", "LeftEyePitch",
    "LeftEyeRoll", "RightEyeYaw",   "RightEyePitch", "RightEyeRoll"};
constexpr std::string_view kTimecode = "Timecode";
constexpr std::string_view kBlendShapeCount = "BlendShapeCount";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      return out;
    }
    out.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

std::optional<float> parseFloat(std::string_view text) {
  float value = 0;
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  if (*begin == '+') ++begin;  // from_chars does not accept a leading '+'
  auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// "HH:MM:SS:FF.mmm" -> (whole seconds, FF); the caller has already validated the syntax.
std::pair<long, long> secondsAndFrame(std::string_view tc) {
  long fields[4] = {0, 0, 0, 0};
  size_t pos = 0;
  for (long& f : fields) {
    size_t end = pos;
    while (end < tc.size() && tc[end] >= '0' && tc[end] <= '9') ++end;
    std::from_chars(tc.data() + pos, tc.data() + end, f);
    pos = end + 1;
  }
  return {fields[0] * 3600 + fields[1] * 60 + fields[2], fields[3]};
}

std::string columnField(const std::string& name, size_t column) {
  return name + " (column " + std::to_string(column + 1) + ")";
}

std::string formatFloat(float value) {
  char buffer[64];
  auto fixed = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 5);
  if (fixed.ec == std::errc()) {
    float back = 0;
    auto [ptr, ec] = std::from_chars(buffer, fixed.ptr, back);
    if (ec == std::errc() && ptr == fixed.ptr && back == value) return std::string(buffer, fixed.ptr);
  }
  auto shortest = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, shortest.ptr);
}

}  // namespace

Expected<Performance> readPerformanceCsv(const std::filesystem::path& path, const CsvReadOptions& options) {
  IRA_TRY_ASSIGN(std::string text, readTextFile(path));
  std::string_view all = text;
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);

  // Lines with their 1-based numbers, blank ones skipped.
  std::vector<std::pair<long, std::string_view>> lines;
  {
    long number = 0;
    size_t start = 0;
    while (start <= all.size()) {
      size_t end = all.find('\n', start);
      if (end == std::string_view::npos) end = all.size();
      ++number;
      std::string_view line = trim(all.substr(start, end - start));
      if (!line.empty()) lines.emplace_back(number, line);
      start = end + 1;
    }
  }
  if (lines.empty()) return Error::invalidInput("empty file: expected a Live Link Face CSV header").inFile(path);

  // Header.
  std::vector<std::string> header;
  for (std::string_view f : splitFields(lines[0].second)) header.emplace_back(f);
  std::unordered_map<std::string, size_t> columnOf;
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty()) {
      return Error::invalidInput("header: column " + std::to_string(c + 1) + " has no name").inFile(path);
    }
    if (!columnOf.emplace(header[c], c).second) {
      return Error::invalidInput("header: column '" + header[c] + "' appears twice").inFile(path);
    }
  }
  auto require = [&](std::string_view name) -> Expected<size_t> {
    auto it = columnOf.find(std::string(name));
    if (it == columnOf.end()) {
      return Error::invalidInput("header: missing column '" + std::string(name) + "'").inFile(path);
    }
    return it->second;
  };
  IRA_TRY_ASSIGN(const size_t timecodeColumn, require(kTimecode));
  std::array<size_t, 9> angleColumn{};
  for (size_t a = 0; a < kAngleColumns.size(); ++a) {
    IRA_TRY_ASSIGN(angleColumn[a], require(kAngleColumns[a]));
  }
  if (options.requireAllArkitShapes) {
    for (const std::string& name : arkitShapeNames()) IRA_TRY(require(name));
  }
  std::optional<size_t> countColumn;
  if (auto it = columnOf.find(std::string(kBlendShapeCount)); it != columnOf.end()) countColumn = it->second;

  Performance perf;
  std::vector<size_t> shapeColumn;
  std::vector<std::string> unknown;
  const auto& arkit = arkitShapeNames();
  for (size_t c = 0; c < header.size(); ++c) {
    if (c == timecodeColumn || (countColumn && c == *countColumn) ||
        std::find(angleColumn.begin(), angleColumn.end(), c) != angleColumn.end()) {
      continue;
    }
    shapeColumn.push_back(c);
    perf.shapeNames.push_back(header[c]);
    if (std::find(arkit.begin(), arkit.end(), header[c]) == arkit.end()) unknown.push_back(header[c]);
  }
  if (!unknown.empty()) {
    std::string list;
    for (const std::string& name : unknown) list += (list.empty() ? "'" : ", '") + name + "'";
    logWarn("{}: {} column(s) are not ARKit names, kept as extra shapes: {}", path.string(),
            unknown.size(), list);
  }
  const long valueColumns = static_cast<long>(header.size()) - 1 - (countColumn ? 1 : 0);

  const size_t frames = lines.size() - 1;
  if (frames == 0) return Error::invalidInput("no frames after the header").inFile(path);
  perf.weights.resize(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(shapeColumn.size()));
  perf.head.resize(static_cast<Eigen::Index>(frames), 3);
  perf.leftEye.resize(static_cast<Eigen::Index>(frames), 3);
  perf.rightEye.resize(static_cast<Eigen::Index>(frames), 3);
  perf.timecodes.reserve(frames);

  long clamped = 0;
  std::string firstClamped;
  long maxFrameField = -1;
  bool crossesSecond = false;
  long firstSecond = -1;

  for (size_t r = 0; r < frames; ++r) {
    const long lineNumber = lines[r + 1].first;
    const std::vector<std::string_view> fields = splitFields(lines[r + 1].second);
    if (fields.size() != header.size()) {
      return Error::invalidInput("expected " + std::to_string(header.size()) + " values, got " +
                                 std::to_string(fields.size()))
          .inFile(path).atLine(lineNumber);
    }
    const auto row = static_cast<Eigen::Index>(r);
    auto number = [&](size_t c) -> Expected<float> {
      std::optional<float> v = parseFloat(fields[c]);
      if (!v) {
        return Error::invalidInput("expected a number, got '" + std::string(fields[c]) + "'")
            .inFile(path).atLine(lineNumber).atField(columnField(header[c], c));
      }
      return *v;
    };

    // Timecode.
    std::string_view tc = fields[timecodeColumn];
    if (!parseTimecode(tc, 30.0)) {
      return Error::invalidInput("expected a timecode HH:MM:SS:FF.mmm, got '" + std::string(tc) + "'")
          .inFile(path).atLine(lineNumber).atField(columnField(header[timecodeColumn], timecodeColumn));
    }
    const auto [second, frameField] = secondsAndFrame(tc);
    if (firstSecond < 0) firstSecond = second;
    if (second != firstSecond) crossesSecond = true;
    maxFrameField = std::max(maxFrameField, frameField);
    perf.timecodes.emplace_back(tc);

    // BlendShapeCount.
    if (countColumn) {
      std::string_view countText = fields[*countColumn];
      long count = -1;
      auto [ptr, ec] = std::from_chars(countText.data(), countText.data() + countText.size(), count);
      if (ec != std::errc() || ptr != countText.data() + countText.size()) {
        return Error::invalidInput("expected an integer, got '" + std::string(countText) + "'")
            .inFile(path).atLine(lineNumber).atField(columnField(header[*countColumn], *countColumn));
      }
      if (count != valueColumns) {
        return Error::invalidInput("says " + std::to_string(count) + " values follow, but the header has " +
                                   std::to_string(valueColumns))
            .inFile(path).atLine(lineNumber).atField(columnField(header[*countColumn], *countColumn));
      }
    }

    for (size_t s = 0; s < shapeColumn.size(); ++s) {
      IRA_TRY_ASSIGN(float w, number(shapeColumn[s]));
      if (w < 0.0f || w > 1.0f) {
        if (clamped++ == 0) {
          firstClamped = "line " + std::to_string(lineNumber) + " column '" + header[shapeColumn[s]] + "' (" +
                         std::string(fields[shapeColumn[s]]) + ")";
        }
        w = std::clamp(w, 0.0f, 1.0f);
      }
      perf.weights(row, static_cast<Eigen::Index>(s)) = w;
    }
    for (size_t a = 0; a < 9; ++a) {
      IRA_TRY_ASSIGN(const float angle, number(angleColumn[a]));
      Eigen::MatrixXf& target = a < 3 ? perf.head : (a < 6 ? perf.leftEye : perf.rightEye);
      target(row, static_cast<Eigen::Index>(a % 3)) = angle;
    }
  }
  if (clamped > 0) {
    logWarn("{}: {} weight(s) outside [0, 1] clamped; first at {}", path.string(), clamped, firstClamped);
  }

  if (options.fps > 0) {
    perf.fps = options.fps;
  } else if (crossesSecond && maxFrameField > 0) {
    perf.fps = static_cast<double>(maxFrameField + 1);
  } else {
    perf.fps = 30.0;
  }
  return perf;
}

Status writePerformanceCsv(const std::filesystem::path& path, const Performance& perf) {
  const Eigen::Index frames = perf.weights.rows();
  IRA_CHECK(perf.weights.cols() == static_cast<Eigen::Index>(perf.shapeNames.size()),
            "weights must have one column per shape name");
  IRA_CHECK(perf.head.rows() == frames && perf.head.cols() == 3, "head must be #frames x 3");
  IRA_CHECK(perf.leftEye.rows() == frames && perf.leftEye.cols() == 3, "leftEye must be #frames x 3");
  IRA_CHECK(perf.rightEye.rows() == frames && perf.rightEye.cols() == 3, "rightEye must be #frames x 3");
  IRA_CHECK(perf.fps > 0, "fps must be > 0");

  std::string out;
  out.reserve(static_cast<size_t>(frames + 1) * (perf.shapeNames.size() + 12) * 9);
  out += "Timecode,BlendShapeCount";
  for (const std::string& name : perf.shapeNames) out += "," + name;
  for (const char* name : kAngleColumns) out += std::string(",") + name;
  out += "\n";
  const std::string count = std::to_string(perf.shapeNames.size() + kAngleColumns.size());
  const bool haveTimecodes = perf.timecodes.size() == static_cast<size_t>(frames);
  for (Eigen::Index r = 0; r < frames; ++r) {
    out += haveTimecodes ? perf.timecodes[static_cast<size_t>(r)]
                         : formatTimecode(static_cast<double>(r) / perf.fps, perf.fps);
    out += "," + count;
    for (Eigen::Index c = 0; c < perf.weights.cols(); ++c) out += "," + formatFloat(perf.weights(r, c));
    for (const Eigen::MatrixXf* m : {&perf.head, &perf.leftEye, &perf.rightEye}) {
      for (Eigen::Index c = 0; c < 3; ++c) out += "," + formatFloat((*m)(r, c));
    }
    out += "\n";
  }
  return writeTextAtomic(path, out);
}

}  // namespace ira::face
