#pragma once
// Reading and writing images through OpenImageIO: OpenEXR, PNG, JPEG, Radiance HDR and TIFF.
//
// Colour: an Image holds linear values (image.h). By default integer files (8- and 16-bit PNG,
// JPEG, TIFF) are taken to be sRGB-encoded and float files (EXR, HDR, float TIFF) linear; the
// ColorSpace options override that for data such as normal maps and masks. The alpha channel
// (color.h alphaChannel) is never colour-converted and never (un)premultiplied: PNG/TIFF alpha is
// read and written as stored (straight), EXR alpha as stored (premultiplied by convention).
//
// Errors name the file and say what was wrong (missing, not an image, truncated, unsupported,
// 0×0, too large); OpenImageIO's own messages are captured into the Error, never printed.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/image/image.h"

namespace ira::image {

enum class ColorSpace {
  kAuto,    // load: integer files are sRGB, float files linear; save: see SaveOptions
  kLinear,  // no conversion: normal maps, masks, displacement, any data
  kSrgb,    // always convert (load: sRGB -> linear; save: linear -> sRGB)
};

struct LoadOptions {
  ColorSpace colorSpace = ColorSpace::kAuto;
};

// Loads the first subimage, full resolution (MIP level 0), data window, all channels, as float.
// Integer samples become exact code/255 (8-bit) or code/65535 (16-bit) before the sRGB curve.
// Channel names come from the file (EXR: as stored, e.g. "R","G","B","A" or "u","v"; order: see
// .exr under SaveOptions). Fails on
// images with more than kMaxLoadValues values (a guard against garbage headers).
Expected<Image> loadImage(const std::filesystem::path& path, const LoadOptions& options = {});

// Largest width × height × channels that loadImage accepts (2^30 floats = 4 GiB).
inline constexpr std::size_t kMaxLoadValues = std::size_t{1} << 30;

enum class PixelFormat { kAuto, kUint8, kUint16, kHalf, kFloat };

// Output formats by extension (case-insensitive), and what each stores:
//   .exr          any channel count; kHalf or kFloat (kAuto: kFloat); ZIP compression;
//                 channel names written from Image::channelNames(). OpenEXR sorts channels by
//                 name inside the file; the original order is recorded in the header attribute
//                 "ira:channelOrder" and loadImage restores it (files from other tools come
//                 back in OpenImageIO's order: R,G,B,A first within a layer, then by name).
//   .png          1-4 channels (Y, YA, RGB, RGBA); kUint8 or kUint16 (kAuto: kUint8).
//   .jpg .jpeg    1 or 3 channels; kUint8 only. A 2- or 4-channel image whose alpha channel is
//                 last has the alpha dropped; other counts are an error.
//   .hdr          3 channels (a 4th, alpha, is dropped); RGBE, kFloat only (kAuto: kFloat).
//   .tif .tiff    any channel count; any format (kAuto: kUint16).
// Integer outputs clamp to [0, 1] and round to the nearest code; NaN is written as 0.
struct SaveOptions {
  PixelFormat format = PixelFormat::kAuto;
  // kAuto: integer outputs are sRGB-encoded from linear, float outputs stay linear.
  ColorSpace colorSpace = ColorSpace::kAuto;
  int jpegQuality = 95;  // 1..100, JPEG only
};

// Writes image to path atomically (core/atomic_file.h): on any failure no file and no temporary
// file is left, and an existing file at path is untouched. Creates missing parent folders.
// Errors (naming the file): unknown extension, empty image, channel count or pixel format the
// format cannot store, jpegQuality outside 1..100 (JPEG only), folder not creatable, write
// failure.
Status saveImage(const std::filesystem::path& path, const Image& image,
                 const SaveOptions& options = {});

// What readImageInfo() learns from a file's header.
struct ImageFileInfo {
  int width = 0, height = 0, channels = 0;
  std::string format;     // OpenImageIO format name: "openexr", "png", "jpeg", "hdr", "tiff"...
  std::string pixelType;  // "uint8", "uint16", "half", "float"... (an EXR with mixed channel
                          // types reports OpenImageIO's overall type for the file)
  std::vector<std::string> channelNames;
  bool srgb = false;      // true when loadImage with ColorSpace::kAuto would apply sRGB -> linear
};

// Reads only the header of path (no pixels decoded). Same errors as loadImage for missing or
// non-image files; a truncated EXR or JPEG whose header is intact succeeds here and fails in
// loadImage. PNG files are checked chunk by chunk first (truncation, critical-chunk CRCs) by
// both functions, so a damaged PNG fails in both.
Expected<ImageFileInfo> readImageInfo(const std::filesystem::path& path);

}  // namespace ira::image
