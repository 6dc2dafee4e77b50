#include "ira/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ira {
namespace fs = std::filesystem;

namespace {

fs::path temporarySibling(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter.fetch_add(1));
  return path.parent_path() / name;
}

}  // namespace

Status writeFileAtomic(const fs::path& path,
                       const std::function<Status(const fs::path& tmpPath)>& write) {
  if (path.empty()) return Error::invalidInput("empty output path");
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
      return Error::io("cannot create folder '" + path.parent_path().string() + "': " + ec.message())
          .inFile(path);
    }
  }
  const fs::path tmp = temporarySibling(path);
  Status status;
  try {
    status = write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (!status) {
    fs::remove(tmp, ec);
    return status;
  }
  if (!fs::exists(tmp, ec)) {
    return Error::internal("writer reported success but wrote no file").inFile(path);
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error::io("cannot rename temporary file into place: " + ec.message()).inFile(path);
  }
  return {};
}

Status writeTextAtomic(const fs::path& path, std::string_view bytes) {
  return writeFileAtomic(path, [&](const fs::path& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error::io(std::string("cannot open for writing: ") + std::strerror(errno)).inFile(path);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) return Error::io("write failed (disk full?)").inFile(path);
    return {};
  });
}

Expected<std::string> readTextFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error::notFound("no such file").inFile(path);
  if (fs::is_directory(path, ec)) return Error::invalidInput("is a folder, expected a file").inFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(std::string("cannot open: ") + std::strerror(errno)).inFile(path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return Error::io("read failed").inFile(path);
  return buffer.str();
}

}  // namespace ira
