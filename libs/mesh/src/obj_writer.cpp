// Mesh -> OBJ text through a fixed buffer flushed to a sink (a file or a string); numbers with
// std::to_chars (floats in their shortest round-trip form).

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>

#include "ira/core/atomic_file.h"
#include "ira/mesh/obj_io.h"

namespace ira::mesh {
namespace {

namespace fs = std::filesystem;

// Buffered text output; the sink returns false when it cannot take a chunk.
class ObjTextWriter {
 public:
  using Sink = std::function<bool(std::string_view chunk)>;

  explicit ObjTextWriter(Sink sink) : sink_(std::move(sink)), buffer_(new char[kCapacity]) {}

  // Room for n more bytes (n <= kSlack) at cursor(); advance with commit().
  char* reserve(std::size_t n) {
    if (kCapacity - used_ < n) flush();
    return buffer_.get() + used_;
  }
  void commit(char* cursor) { used_ = static_cast<std::size_t>(cursor - buffer_.get()); }

  void put(char c) { *reserve(1) = c; ++used_; }
  void put(std::string_view text) {
    if (text.size() > kCapacity - used_) {
      flush();
      if (text.size() > kCapacity) {
        ok_ = ok_ && sink_(text);
        return;
      }
    }
    std::memcpy(buffer_.get() + used_, text.data(), text.size());
    used_ += text.size();
  }

  // Hands the buffered bytes to the sink; false once any hand-over failed.
  bool flush() {
    if (used_ > 0) ok_ = ok_ && sink_(std::string_view(buffer_.get(), used_));
    used_ = 0;
    return ok_;
  }

  static constexpr std::size_t kCapacity = 1 << 18;
  static constexpr std::size_t kSlack = 64;  // enough for one "v x y z" line or one corner

 private:
  Sink sink_;
  std::unique_ptr<char[]> buffer_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

char* putFloat(char* p, float value) {
  return std::to_chars(p, p + 24, value).ptr;  // shortest form is at most 15 bytes for a float
}

char* putIndex(char* p, std::uint32_t zeroBased) {
  return std::to_chars(p, p + 12, static_cast<std::uint64_t>(zeroBased) + 1).ptr;
}

// Why `name` cannot be written after usemtl/mtllib so that readObj gives it back, or nullptr.
const char* nameProblem(std::string_view name) {
  if (name.empty()) return "is empty";
  for (const char c : name) {
    if (c == '\n' || c == '#') return "holds a newline or '#'";
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') return "holds a control byte";
  }
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  if (blank(name.front()) || blank(name.back())) return "starts or ends with a blank";
  if (name.back() == '\\') return "ends with '\\'";
  return nullptr;
}

void putVectorLine(ObjTextWriter& out, const char* keyword, const float* values, int count) {
  char* p = out.reserve(ObjTextWriter::kSlack + 16);
  for (const char* k = keyword; *k != '\0'; ++k) *p++ = *k;
  for (int i = 0; i < count; ++i) {
    *p++ = ' ';
    p = putFloat(p, values[i]);
  }
  *p++ = '\n';
  out.commit(p);
}

Status writeObjText(const Mesh& mesh, const ObjWriteOptions& options, ObjTextWriter& out) {
  IRA_TRY(mesh.validate());

  // Header: each line as a comment.
  std::string_view header = options.header;
  while (!header.empty()) {
    const std::size_t nl = header.find('\n');
    std::string_view line = header.substr(0, nl);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.put(line.empty() ? "#" : "# ");
    out.put(line);
    out.put('\n');
    header = nl == std::string_view::npos ? std::string_view() : header.substr(nl + 1);
  }

  if (options.writeMaterials && !mesh.materialLibrary.empty()) {
    if (const char* problem = nameProblem(mesh.materialLibrary)) {
      return Error::invalidInput(std::string("material library name ") + problem).atField("materialLibrary");
    }
    out.put("mtllib ");
    out.put(mesh.materialLibrary);
    out.put('\n');
  }

  for (const Vec3f& v : mesh.positions) putVectorLine(out, "v", v.data(), 3);
  if (options.writeUvs) {
    for (const Vec2f& t : mesh.uvs) putVectorLine(out, "vt", t.data(), 2);
  }
  if (options.writeNormals) {
    for (const Vec3f& n : mesh.normals) putVectorLine(out, "vn", n.data(), 3);
  }

  const bool withUvs = options.writeUvs && mesh.hasUvs();
  const bool withNormals = options.writeNormals && mesh.hasNormals();
  const bool withMaterials = options.writeMaterials && !mesh.faceMaterial.empty();
  std::vector<bool> materialChecked(withMaterials ? mesh.materials.size() : 0, false);
  std::uint32_t currentMaterial = kNoIndex;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (withMaterials && mesh.faceMaterial[f] != currentMaterial) {
      currentMaterial = mesh.faceMaterial[f];
      if (currentMaterial == kNoIndex) {
        out.put("usemtl\n");
      } else {
        const std::string& name = mesh.materials[currentMaterial];
        if (!materialChecked[currentMaterial]) {
          if (const char* problem = nameProblem(name)) {
            return Error::invalidInput(std::string("material name ") + problem)
                .atField("materials[" + std::to_string(currentMaterial) + "]");
          }
          materialChecked[currentMaterial] = true;
        }
        out.put("usemtl ");
        out.put(name);
        out.put('\n');
      }
    }
    const std::uint32_t begin = mesh.faceStart[f];
    const std::uint32_t end = mesh.faceStart[f + 1];
    const bool faceUvs = withUvs && mesh.cornerUv[begin] != kNoIndex;
    const bool faceNormals = withNormals && mesh.cornerNormal[begin] != kNoIndex;
    char* p = out.reserve(ObjTextWriter::kSlack);
    *p++ = 'f';
    out.commit(p);
    for (std::uint32_t c = begin; c < end; ++c) {
      if (withUvs && (mesh.cornerUv[c] != kNoIndex) != faceUvs) {
        return Error::invalidInput("face has UVs on some corners only, which OBJ cannot store")
            .atField("face " + std::to_string(f));
      }
      if (withNormals && (mesh.cornerNormal[c] != kNoIndex) != faceNormals) {
        return Error::invalidInput("face has normals on some corners only, which OBJ cannot store")
            .atField("face " + std::to_string(f));
      }
      p = out.reserve(ObjTextWriter::kSlack);
      *p++ = ' ';
      p = putIndex(p, mesh.cornerPosition[c]);
      if (faceUvs || faceNormals) *p++ = '/';
      if (faceUvs) p = putIndex(p, mesh.cornerUv[c]);
      if (faceNormals) {
        *p++ = '/';
        p = putIndex(p, mesh.cornerNormal[c]);
      }
      out.commit(p);
    }
    out.put('\n');
  }
  return {};
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Status writeObj(const fs::path& path, const Mesh& mesh, const ObjWriteOptions& options) {
  return writeFileAtomic(path, [&](const fs::path& tmp) -> Status {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.c_str(), "wb"));
    if (!file) return Error::io(std::string("cannot open for writing: ") + std::strerror(errno)).inFile(path);
    ObjTextWriter out([&](std::string_view chunk) {
      return std::fwrite(chunk.data(), 1, chunk.size(), file.get()) == chunk.size();
    });
    if (Status status = writeObjText(mesh, options, out); !status) {
      Error error = status.error();
      return error.inFile(path);
    }
    if (!out.flush()) return Error::io(std::string("write failed: ") + std::strerror(errno)).inFile(path);
    if (std::fclose(file.release()) != 0) {
      return Error::io(std::string("write failed (disk full?): ") + std::strerror(errno)).inFile(path);
    }
    return {};
  });
}

Expected<std::string> writeObjToString(const Mesh& mesh, const ObjWriteOptions& options) {
  std::string text;
  text.reserve(mesh.positions.size() * 36 + mesh.uvs.size() * 24 + mesh.normals.size() * 32 +
               mesh.cornerPosition.size() * 16 + options.header.size() + 64);
  ObjTextWriter out([&](std::string_view chunk) {
    text.append(chunk);
    return true;
  });
  IRA_TRY(writeObjText(mesh, options, out));
  out.flush();
  return text;
}

}  // namespace ira::mesh
