#include "png_check.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace ira::image::detail {
namespace fs = std::filesystem;

namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// CRC-32 as in the PNG specification (ISO/IEC 15948 annex D), polynomial 0xEDB88320.
std::uint32_t crc32(const unsigned char* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

}  // namespace

bool hasPngSignature(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), 8);
  return in.gcount() == 8 && std::equal(head, head + 8, kSignature);
}

Status checkPngStructure(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  auto fail = [&](const std::string& what) { return Error::invalidInput("corrupt PNG: " + what).inFile(path); };
  std::size_t offset = 8;
  bool first = true, sawData = false;
  while (true) {
    if (offset + 12 > size) {
      return fail("truncated (file ends at byte " + std::to_string(size) + " before the IEND chunk)");
    }
    const std::uint32_t length = bigEndian32(data + offset);
    std::string type(bytes, offset + 4, 4);
    for (char& c : type) {
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';  // printable in messages
    }
    const std::string where = "chunk '" + type + "' at byte " + std::to_string(offset);
    if (length > 0x7FFFFFFFu || offset + 12 + length > size) {
      return fail("truncated (" + where + " runs past the end of the file)");
    }
    if (first && (type != "IHDR" || length != 13)) return fail("the first chunk must be a 13-byte IHDR");
    const bool critical = type[0] >= 'A' && type[0] <= 'Z';
    if (critical && crc32(data + offset + 4, length + 4) != bigEndian32(data + offset + 8 + length)) {
      return fail(where + " fails its CRC check");
    }
    sawData = sawData || type == "IDAT";
    first = false;
    offset += 12 + length;
    if (type == "IEND") break;
  }
  if (!sawData) return fail("no image data (IDAT chunk)");
  return {};
}

}  // namespace ira::image::detail
