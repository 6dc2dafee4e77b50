#pragma once
// Reading a scan folder and writing a correspondence result (DESIGN.md section 3: a scan is a
// folder of UV-space images albedo.exr, specular.exr, normal.exr, position.exr, optional
// mask.png, landmarks.json; face/synthetic_scan.h describes the files).
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483 ("we choose instead to store
// our scans as images ... 32 bit float EXR images, including diffuse, specular, specular
// normals, and a high resolution point cloud").

#include <filesystem>

#include "ira/core/error.h"
#include "ira/correspond/correspond_scans.h"

namespace ira::correspond {

// Loads dir/albedo.exr (required), specular.exr, normal.exr, position.exr (each optional: empty
// when absent) and mask.png (optional, read linear, channel 0 thresholded at 0.5 to 0/1; empty
// when absent). Errors name the file: missing albedo, unreadable files, maps whose size differs
// from the albedo's.
Expected<ScanMaps> loadScan(const std::filesystem::path& dir);

// Writes into dir (created): displacement.exr ("u","v" pixels, D of CorrespondResult),
// prewarp.exr, flow.exr, the warped maps albedo.exr, specular.exr, normal.exr, position.exr and
// mask.png (empty maps skipped), difference.exr, confidence.exr, and 8-bit previews albedo.png
// (sRGB), difference.png (sRGB, x4), confidence.png (linear). Every file atomically
// (image::saveImage). Errors name the file that failed.
Status saveCorrespondResult(const std::filesystem::path& dir, const CorrespondResult& result);

}  // namespace ira::correspond
