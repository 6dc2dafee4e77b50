#include "obj_scan.h"

#include <algorithm>

namespace ira::mesh::detail {

ObjStatementCounts countObjStatements(std::string_view text) {
  ObjStatementCounts counts;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    const std::size_t left = static_cast<std::size_t>(end - p);
    if (left >= 2) {
      if (p[0] == 'v') {
        if (isObjBlank(p[1])) ++counts.positions;
        else if (p[1] == 't') ++counts.uvs;
        else if (p[1] == 'n') ++counts.normals;
      } else if (p[0] == 'f' && isObjBlank(p[1])) {
        ++counts.faces;
      }
    }
    const void* nl = std::memchr(p, '\n', left);
    if (nl == nullptr) break;
    p = static_cast<const char*>(nl) + 1;
  }
  return counts;
}

std::size_t findControlByte(std::string_view text) {
  // Blocks without an early exit so that the compiler can vectorise the common, clean case.
  constexpr std::size_t kBlock = 4096;
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  for (std::size_t start = 0; start < text.size(); start += kBlock) {
    const std::size_t stop = std::min(text.size(), start + kBlock);
    unsigned char bad = 0;  // byte-wide so that the loop vectorises to 16/32 bytes a step
    for (std::size_t i = start; i < stop; ++i) {
      const unsigned char c = bytes[i];
      bad |= static_cast<unsigned char>((c < 0x20) & (c != '\t') & (c != '\n') & (c != '\r'));
    }
    if (bad != 0) {
      for (std::size_t i = start; i < stop; ++i) {
        const unsigned char c = bytes[i];
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return i;
      }
    }
  }
  return std::string_view::npos;
}

long lineNumberAt(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

std::string describeObjToken(const char* begin, const char* end) {
  constexpr std::size_t kMaxBytes = 40;
  std::string out;
  const char* p = begin;
  for (; p != end && out.size() < kMaxBytes; ++p) {
    const auto c = static_cast<unsigned char>(*p);
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '#') break;
    if (c < 0x20 || c >= 0x7F || c == '\'') {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (p != end && out.size() >= kMaxBytes && !isObjBlank(*p) && *p != '\n' && *p != '#') out += "...";
  return out;
}

}  // namespace ira::mesh::detail
