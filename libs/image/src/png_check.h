#pragma once
// Structural check of a PNG file before it reaches libpng: OpenImageIO 2.4's PNG reader prints
// libpng errors to stderr and leaks memory when a file is truncated or a critical chunk is
// corrupt, so loadImage rejects such files first, with a clearer message.

#include <filesystem>

#include "ira/core/error.h"

namespace ira::image::detail {

// True when the file starts with the 8-byte PNG signature.
bool hasPngSignature(const std::filesystem::path& path);

// Walks the chunks of a file with the PNG signature: every chunk must fit inside the file, the
// first must be IHDR (13 bytes), critical chunks (IHDR, PLTE, IDAT, IEND, ...) must pass their
// CRC-32, at least one IDAT must appear and the file must reach IEND. Errors name the file.
Status checkPngStructure(const std::filesystem::path& path);

}  // namespace ira::image::detail
