#pragma once
// The ground truth a synthetic scan folder carries (ira synth scans): the distortion of its UV
// layout, read back from landmarks.json, and its canonical_uv.exr.

#include <filesystem>
#include <optional>

#include "ira/core/error.h"
#include "ira/face/scan_distortion.h"
#include "ira/image/image.h"

namespace ira::cli {

struct ScanTruth {
  face::ScanDistortion distortion;  // scan UV = distortion.apply(canonical UV)
  image::Image canonicalUv;         // W x H x 2
};

// nullopt when the folder has no canonical_uv.exr (a real scan); an error when the files are
// there but malformed (names the file and field).
Expected<std::optional<ScanTruth>> readScanTruth(const std::filesystem::path& scanDir);

}  // namespace ira::cli
