#include "ira/flow/flo_io.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "ira/core/atomic_file.h"
#include "ira/flow/flow_field.h"

namespace ira::flow {
namespace {

static_assert(std::endian::native == std::endian::little,
              ".flo is little-endian; this reader copies bytes as they are");
static_assert(sizeof(float) == 4);

constexpr float kFloTag = 202021.25f;
constexpr std::size_t kHeaderBytes = 12;

}  // namespace

Expected<image::Image> readFlo(const std::filesystem::path& path) {
  IRA_TRY_ASSIGN(const std::string bytes, readTextFile(path));
  if (bytes.size() < kHeaderBytes) {
    return Error::invalidInput("file is " + std::to_string(bytes.size()) +
                               " bytes, shorter than the 12-byte .flo header")
        .inFile(path);
  }
  float tag = 0.0f;
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::memcpy(&tag, bytes.data(), 4);
  std::memcpy(&width, bytes.data() + 4, 4);
  std::memcpy(&height, bytes.data() + 8, 4);
  if (tag != kFloTag) {
    return Error::invalidInput("not a Middlebury .flo file: tag is " + std::to_string(tag) +
                               ", expected 202021.25")
        .inFile(path)
        .atField("tag");
  }
  if (width <= 0 || width > kMaxFloDimension) {
    return Error::invalidInput("width " + std::to_string(width) + " is not in [1, " +
                               std::to_string(kMaxFloDimension) + "]")
        .inFile(path)
        .atField("width");
  }
  if (height <= 0 || height > kMaxFloDimension) {
    return Error::invalidInput("height " + std::to_string(height) + " is not in [1, " +
                               std::to_string(kMaxFloDimension) + "]")
        .inFile(path)
        .atField("height");
  }
  const std::size_t values = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 2;
  const std::size_t expected = kHeaderBytes + values * sizeof(float);
  if (bytes.size() != expected) {
    return Error::invalidInput("file is " + std::to_string(bytes.size()) + " bytes, expected " +
                               std::to_string(expected) + " (12 + 8 x " + std::to_string(width) +
                               " x " + std::to_string(height) + ")" +
                               (bytes.size() < expected ? ": truncated" : ": trailing bytes"))
        .inFile(path);
  }
  image::Image flow = makeFlowField(width, height);
  std::memcpy(flow.data(), bytes.data() + kHeaderBytes, values * sizeof(float));
  return flow;
}

Status writeFlo(const std::filesystem::path& path, const image::Image& flow) {
  if (!isFlowField(flow)) {
    return Error::invalidInput("flow must be a non-empty 2-channel image, got " +
                               std::to_string(flow.width()) + "x" + std::to_string(flow.height()) +
                               "x" + std::to_string(flow.channels()))
        .inFile(path);
  }
  if (flow.width() > kMaxFloDimension || flow.height() > kMaxFloDimension) {
    return Error::invalidInput("flow " + std::to_string(flow.width()) + "x" +
                               std::to_string(flow.height()) + " exceeds the .flo size limit " +
                               std::to_string(kMaxFloDimension))
        .inFile(path);
  }
  const std::size_t valueBytes = flow.valueCount() * sizeof(float);
  std::string bytes(kHeaderBytes + valueBytes, '\0');
  const std::int32_t width = flow.width();
  const std::int32_t height = flow.height();
  std::memcpy(bytes.data(), &kFloTag, 4);
  std::memcpy(bytes.data() + 4, &width, 4);
  std::memcpy(bytes.data() + 8, &height, 4);
  std::memcpy(bytes.data() + kHeaderBytes, flow.data(), valueBytes);
  return writeTextAtomic(path, bytes);
}

}  // namespace ira::flow
