// readObj: the whole file in one read, then readObjFromMemory.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "ira/mesh/obj_io.h"

namespace ira::mesh {
namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

Expected<std::string> readWholeFile(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return Error::notFound("no such file").inFile(path);
  if (fs::is_directory(status)) return Error::invalidInput("is a folder, expected an OBJ file").inFile(path);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return Error::io(std::string("cannot open: ") + std::strerror(errno)).inFile(path);
  std::string text;
  const std::uintmax_t size = fs::is_regular_file(status) ? fs::file_size(path, ec) : 0;
  // One spare byte so that a file of the expected size ends with a zero-byte read.
  if (!ec && size > 0) text.resize(static_cast<std::size_t>(size) + 1);
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) text.resize(text.empty() ? 1 << 16 : text.size() * 2);
    const std::size_t got = std::fread(text.data() + used, 1, text.size() - used, file.get());
    used += got;
    if (got == 0) break;
  }
  if (std::ferror(file.get())) return Error::io(std::string("read failed: ") + std::strerror(errno)).inFile(path);
  text.resize(used);
  return text;
}

}  // namespace

Expected<Mesh> readObj(const fs::path& path) {
  IRA_TRY_ASSIGN(const std::string text, readWholeFile(path));
  return readObjFromMemory(text, path.string());
}

}  // namespace ira::mesh
