#pragma once
// Atomic file writes: every writer in Ira writes to a temporary file beside the target, then
// renames it over the target, so a crash, an error or Ctrl-C never leaves a half-written output.

#include <filesystem>
#include <functional>
#include <string_view>

#include "ira/core/error.h"

namespace ira {

// Calls write(tmpPath) where tmpPath is a fresh file name in path's folder (same file system, so
// the rename is atomic); on success renames tmpPath to path, on failure (an Error or an
// exception) removes tmpPath and leaves any existing file at path untouched. Creates path's
// parent folders. The writer must write the whole file to tmpPath and close it.
Status writeFileAtomic(const std::filesystem::path& path,
                       const std::function<Status(const std::filesystem::path& tmpPath)>& write);

// Writes bytes to path atomically.
Status writeTextAtomic(const std::filesystem::path& path, std::string_view bytes);

// Reads a whole file. Error names the file when it is missing or unreadable.
Expected<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace ira
