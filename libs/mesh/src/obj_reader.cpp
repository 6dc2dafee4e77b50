// OBJ text -> Mesh: one pass over the text with ObjScanner; statements are dispatched on their
// keyword and stored straight into the mesh arrays (no per-line strings or per-face vectors).

#include <array>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "ira/mesh/obj_io.h"
#include "obj_scan.h"

namespace ira::mesh {
namespace {

using detail::NumberStatus;

// Corner formats of a face, by which indices are present.
enum CornerFormat : unsigned { kV = 0, kVT = 1, kVN = 2, kVTN = 3 };
constexpr std::array<const char*, 4> kCornerFormatNames{"v", "v/vt", "v//vn", "v/vt/vn"};

bool isIgnoredStatement(std::string_view k) {
  static constexpr std::array<std::string_view, 32> kIgnored{
      "o",     "g",        "s",        "l",        "p",         "vp",   "csh",   "cstype",
      "deg",   "bmat",     "step",     "curv",     "curv2",     "surf", "parm",  "trim",
      "hole",  "scrv",     "sp",       "end",      "con",       "mg",   "bevel", "c_interp",
      "lod",   "d_interp", "usemap",   "maplib",   "shadow_obj", "trace_obj", "ctech", "stech"};
  for (std::string_view name : kIgnored) {
    if (k == name) return true;
  }
  return false;
}

// Some exporters pad the end of the file with NUL bytes (ZBrush 3.5) or end it with a DOS
// end-of-file mark (0x1A); both are dropped. A NUL anywhere else is an error.
std::string_view withoutEndPadding(std::string_view text) {
  while (!text.empty() && (text.back() == '\0' || text.back() == '\x1a')) text.remove_suffix(1);
  return text;
}

class ObjReader {
 public:
  ObjReader(std::string_view text, const std::string& sourceName)
      : text_(withoutEndPadding(text)), scan_(text_), source_(sourceName) {}

  Expected<Mesh> read();

 private:
  // Records an error at the current statement's line; returns false for `return fail(...)`.
  bool fail(std::string what) {
    error_ = Error::invalidInput(std::move(what)).inFile(source_).atLine(statementLine_);
    return false;
  }
  bool failNumber(NumberStatus status, const char* keyword);

  bool readStatement();
  int readNumbers(const char* keyword, float* values, int maxValues);
  bool readPosition();
  bool readUv();
  bool readNormal();
  bool readFace();
  // 1-based or negative (relative) OBJ index -> 0-based index into count elements.
  bool resolveIndex(std::int64_t index, std::size_t count, const char* what, std::uint32_t& out) {
    const auto n = static_cast<std::int64_t>(count);
    if (index > 0 && index <= n) {
      out = static_cast<std::uint32_t>(index - 1);
      return true;
    }
    if (index < 0 && index >= -n) {
      out = static_cast<std::uint32_t>(n + index);
      return true;
    }
    return failIndex(index, count, what);
  }
  [[gnu::cold]] bool failIndex(std::int64_t index, std::size_t count, const char* what);
  bool readUseMtl();
  bool readMtlLib();

  std::string_view text_;
  detail::ObjScanner scan_;
  const std::string& source_;
  Mesh mesh_;
  long statementLine_ = 1;
  std::optional<Error> error_;

  std::unordered_map<std::string, std::uint32_t> materialIndex_;
  std::string pendingMaterial_;         // set by usemtl, resolved by the next face
  bool materialPending_ = false;
  std::uint32_t currentMaterial_ = kNoIndex;
};

Expected<Mesh> ObjReader::read() {
  if (const std::size_t bad = detail::findControlByte(text_); bad != std::string_view::npos) {
    const auto byte = static_cast<unsigned char>(text_[bad]);
    static constexpr char kHex[] = "0123456789abcdef";
    std::string what = "unexpected control byte 0x";
    what += kHex[byte >> 4];
    what += kHex[byte & 15];
    what += " (binary data? expected OBJ text)";
    return Error::invalidInput(std::move(what)).inFile(source_).atLine(detail::lineNumberAt(text_, bad));
  }
  const detail::ObjStatementCounts counts = detail::countObjStatements(text_);
  mesh_.positions.reserve(counts.positions);
  mesh_.uvs.reserve(counts.uvs);
  mesh_.normals.reserve(counts.normals);
  mesh_.faceStart.reserve(counts.faces + 1);
  mesh_.cornerPosition.reserve(counts.faces * 4);

  while (!scan_.done()) {
    if (!readStatement()) return *error_;
  }
  if (mesh_.positions.empty() && mesh_.faceCount() == 0) {
    return Error::invalidInput("empty OBJ: no vertices and no faces").inFile(source_);
  }
  if (Status valid = mesh_.validate(); !valid) {
    Error error = valid.error();
    return error.inFile(source_);
  }
  return std::move(mesh_);
}

bool ObjReader::readStatement() {
  scan_.skipBlanks();
  statementLine_ = scan_.line();
  if (scan_.atStatementEnd()) {
    scan_.endStatement();
    return true;
  }
  const char* keywordBegin = scan_.cursor();
  const std::string_view keyword = scan_.readToken();
  bool ok = true;
  if (keyword == "v") ok = readPosition();
  else if (keyword == "vt") ok = readUv();
  else if (keyword == "vn") ok = readNormal();
  else if (keyword == "f" || keyword == "fo") ok = readFace();
  else if (keyword == "usemtl") ok = readUseMtl();
  else if (keyword == "mtllib") ok = readMtlLib();
  else if (isIgnoredStatement(keyword)) scan_.skipStatement();
  else if (keyword == "call") {
    error_ = Error::unsupported("'call' (including another OBJ file) is not supported")
                 .inFile(source_).atLine(statementLine_);
    return false;
  } else {
    return fail("unknown statement '" + detail::describeObjToken(keywordBegin, scan_.end()) +
                "' (expected v, vt, vn, f, usemtl, mtllib, o, g, s or a comment)");
  }
  return ok;
}

bool ObjReader::failNumber(NumberStatus status, const char* keyword) {
  const std::string token = detail::describeObjToken(scan_.cursor(), scan_.end());
  if (status == NumberStatus::kOutOfRange) {
    return fail("number '" + token + "' after '" + keyword + "' is out of range for a 32-bit float");
  }
  return fail(std::string("expected a number after '") + keyword + "', got '" + token + "'");
}

// Parses all numbers up to the statement end, storing the first maxValues; returns how many
// there were, or -1 after fail().
int ObjReader::readNumbers(const char* keyword, float* values, int maxValues) {
  int count = 0;
  for (;;) {
    scan_.skipBlanks();
    if (scan_.atStatementEnd()) break;
    const char* token = scan_.cursor();
    float value = 0.0f;
    if (const NumberStatus status = scan_.readFloat(value); status != NumberStatus::kOk) {
      failNumber(status, keyword);
      return -1;
    }
    if (!std::isfinite(value)) {
      fail("'" + detail::describeObjToken(token, scan_.end()) + "' after '" + keyword +
           "' is not a finite number");
      return -1;
    }
    if (count < maxValues) values[count] = value;
    ++count;
  }
  scan_.endStatement();
  return count;
}

bool ObjReader::readPosition() {
  std::array<float, 7> v{};
  const int n = readNumbers("v", v.data(), 7);
  if (n < 0) return false;
  if (n < 3) return fail("expected 3 numbers after 'v', got " + std::to_string(n));
  if (n == 5 || n > 7) {
    return fail("expected 3 numbers after 'v' (4 with w, 6 or 7 with a vertex colour), got " +
                std::to_string(n));
  }
  if (mesh_.positions.size() >= kNoIndex - 1) return fail("too many vertices for 32-bit indices");
  mesh_.positions.emplace_back(v[0], v[1], v[2]);
  return true;
}

bool ObjReader::readUv() {
  std::array<float, 3> t{};
  const int n = readNumbers("vt", t.data(), 3);
  if (n < 0) return false;
  if (n < 1 || n > 3) {
    return fail("expected 2 numbers after 'vt' (u v, optionally w), got " + std::to_string(n));
  }
  if (mesh_.uvs.size() >= kNoIndex - 1) return fail("too many texture coordinates for 32-bit indices");
  mesh_.uvs.emplace_back(t[0], n >= 2 ? t[1] : 0.0f);
  return true;
}

bool ObjReader::readNormal() {
  std::array<float, 3> v{};
  const int n = readNumbers("vn", v.data(), 3);
  if (n < 0) return false;
  if (n != 3) return fail("expected 3 numbers after 'vn', got " + std::to_string(n));
  if (mesh_.normals.size() >= kNoIndex - 1) return fail("too many normals for 32-bit indices");
  mesh_.normals.emplace_back(v[0], v[1], v[2]);
  return true;
}

bool ObjReader::failIndex(std::int64_t index, std::size_t count, const char* what) {
  if (index == 0) {
    return fail(std::string(what) +
                " index 0 in a face (OBJ indices start at 1; negative ones count back from the last)");
  }
  return fail(std::string(what) + " index " + std::to_string(index) + " out of range: " +
              std::to_string(count) + " " + what + "s defined so far");
}

bool ObjReader::readFace() {
  const std::size_t before = mesh_.cornerPosition.size();
  unsigned format = 0;
  std::uint32_t corners = 0;
  for (;;) {
    scan_.skipBlanks();
    if (scan_.atStatementEnd()) break;
    const char* token = scan_.cursor();
    auto invalidCorner = [&] {
      return fail("invalid face corner '" + detail::describeObjToken(token, scan_.end()) +
                  "' (expected v, v/vt, v//vn or v/vt/vn with 1-based or negative indices)");
    };
    auto outOfRange = [&](const char* what) {
      return fail(std::string(what) + " index '" + detail::describeObjToken(token, scan_.end()) +
                  "' out of range");
    };
    std::int64_t vi = 0;
    std::int64_t ti = 0;
    std::int64_t ni = 0;
    unsigned cornerFormat = kV;
    NumberStatus status = scan_.readInteger(vi);
    if (status == NumberStatus::kOutOfRange) return outOfRange("position");
    if (status != NumberStatus::kOk) return invalidCorner();
    if (scan_.consume('/')) {
      if (scan_.consume('/')) {
        cornerFormat = kVN;
      } else {
        status = scan_.readInteger(ti);
        if (status == NumberStatus::kOutOfRange) return outOfRange("uv");
        if (status != NumberStatus::kOk) return invalidCorner();
        cornerFormat = kVT;
        if (scan_.consume('/')) cornerFormat = kVTN;
      }
      if (cornerFormat & kVN) {
        status = scan_.readInteger(ni);
        if (status == NumberStatus::kOutOfRange) return outOfRange("normal");
        if (status != NumberStatus::kOk) return invalidCorner();
      }
    }
    if (!scan_.isDelimiterAt(scan_.cursor())) return invalidCorner();
    if (corners == 0) {
      format = cornerFormat;
    } else if (cornerFormat != format) {
      return fail(std::string("face mixes corner formats: '") + kCornerFormatNames[cornerFormat] +
                  "' after '" + kCornerFormatNames[format] + "' corners");
    }
    std::uint32_t index = 0;
    if (!resolveIndex(vi, mesh_.positions.size(), "position", index)) return false;
    mesh_.cornerPosition.push_back(index);
    if (format & kVT) {
      if (!resolveIndex(ti, mesh_.uvs.size(), "uv", index)) return false;
      if (mesh_.cornerUv.size() < before) mesh_.cornerUv.resize(before, kNoIndex);
      mesh_.cornerUv.push_back(index);
    }
    if (format & kVN) {
      if (!resolveIndex(ni, mesh_.normals.size(), "normal", index)) return false;
      if (mesh_.cornerNormal.size() < before) mesh_.cornerNormal.resize(before, kNoIndex);
      mesh_.cornerNormal.push_back(index);
    }
    if (mesh_.cornerPosition.size() >= kNoIndex) return fail("too many face corners for 32-bit indices");
    ++corners;
  }
  if (corners < 3) return fail("a face needs at least 3 corners, got " + std::to_string(corners));
  scan_.endStatement();

  // Faces without UVs (normals) get kNoIndex once some face has them, as Mesh::addFace does.
  if (!(format & kVT) && !mesh_.cornerUv.empty()) mesh_.cornerUv.resize(before + corners, kNoIndex);
  if (!(format & kVN) && !mesh_.cornerNormal.empty()) mesh_.cornerNormal.resize(before + corners, kNoIndex);

  if (materialPending_) {
    materialPending_ = false;
    auto [it, inserted] = materialIndex_.try_emplace(pendingMaterial_, 0u);
    if (inserted) {
      it->second = static_cast<std::uint32_t>(mesh_.materials.size());
      mesh_.materials.push_back(pendingMaterial_);
    }
    currentMaterial_ = it->second;
  }
  // faceMaterial stays empty until a face has a material; then earlier faces get kNoIndex.
  if (currentMaterial_ != kNoIndex || !mesh_.faceMaterial.empty()) {
    mesh_.faceMaterial.resize(mesh_.faceCount(), kNoIndex);
    mesh_.faceMaterial.push_back(currentMaterial_);
  }
  mesh_.faceStart.push_back(static_cast<std::uint32_t>(mesh_.cornerPosition.size()));
  return true;
}

bool ObjReader::readUseMtl() {
  std::string name = scan_.readRestOfStatement();
  scan_.endStatement();
  if (name.empty()) {
    materialPending_ = false;
    currentMaterial_ = kNoIndex;
    return true;
  }
  if (name.back() == '\\') return fail("a material name cannot end with '\\'");
  pendingMaterial_ = std::move(name);
  materialPending_ = true;
  return true;
}

bool ObjReader::readMtlLib() {
  std::string name = scan_.readRestOfStatement();
  scan_.endStatement();
  if (name.empty()) return true;
  if (name.back() == '\\') return fail("a material library name cannot end with '\\'");
  if (mesh_.materialLibrary.empty()) mesh_.materialLibrary = std::move(name);
  else if (mesh_.materialLibrary != name) mesh_.materialLibrary += " " + name;
  return true;
}

}  // namespace

Expected<Mesh> readObjFromMemory(std::string_view text, const std::string& sourceName) {
  return ObjReader(text, sourceName).read();
}

}  // namespace ira::mesh
