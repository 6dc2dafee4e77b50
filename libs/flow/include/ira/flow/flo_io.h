#pragma once
// Middlebury .flo files (Baker et al. 2011, "A Database and Evaluation Methodology for Optical
// Flow"; format of the Middlebury flow-code README). Layout, little-endian:
//   bytes 0-3   float  202021.25 (the tag, "PIEH" in ASCII)
//   bytes 4-7   int32  width
//   bytes 8-11  int32  height
//   then width × height × 2 float32, row-major from the top row, (u, v) interleaved.
// File length must be exactly 12 + 8 · width · height.
#include <filesystem>

#include "ira/core/error.h"
#include "ira/image/image.h"

namespace ira::flow {

// Largest width or height readFlo accepts (a sanity bound against corrupt headers).
inline constexpr int kMaxFloDimension = 1 << 16;

// Reads a .flo file into a flow field (flow_field.h: width × height × 2, channels "u", "v").
// Values are returned bit-exact, unknown markers (1e10) included. Errors (each names the file):
// kNotFound / kIo when it cannot be read; kInvalidInput for a file shorter than the header, a
// wrong tag, width or height <= 0 or > kMaxFloDimension, or a length other than 12 + 8wh.
Expected<image::Image> readFlo(const std::filesystem::path& path);

// Writes flow (2 channels, non-empty) to path atomically (core/atomic_file.h). Values are
// written bit-exact, so readFlo(writeFlo(f)) == f. Error kInvalidInput (naming the file) when
// flow is empty, not 2-channel, or larger than kMaxFloDimension; kIo when the write fails.
Status writeFlo(const std::filesystem::path& path, const image::Image& flow);

}  // namespace ira::flow
