#pragma once
// Files of a caustics bake (eye_caustics.h), written by `ira bake caustics` and read by scenes
// (eye "caustics_atlas" key) instead of baking at load:
//   ATLAS.exr          1 channel, size x (K size): slice k in rows [k size, (k + 1) size) (the
//                      layout the eyes pass uploads), values as in eye_caustics.h
//   ATLAS_ambient.exr  1 channel, size x size: the ambient (probe) map
//   ATLAS.json         {"format": "ira-eye-caustics", "version": 1, "size", "slices",
//                       "limbus_radius_cm", "inclinations_rad": [K], "flux": [{entered, iris,
//                       ...} per slice]}
// Written atomically (core/atomic_file.h; the JSON last, so a reader never sees a partial set).

#include <filesystem>

#include "ira/bake/eye_caustics.h"
#include "ira/core/error.h"

namespace ira::bake {

// The side files of an atlas path: "<stem>_ambient.exr" and "<stem>.json" next to it.
std::filesystem::path causticsAmbientPath(const std::filesystem::path& atlas);
std::filesystem::path causticsMetadataPath(const std::filesystem::path& atlas);

// Errors: an empty volume (no slices), the path not ending in .exr, write failures.
Status writeEyeCaustics(const std::filesystem::path& atlas, const EyeCausticsVolume& volume);

// Reads the three files back (slices, ambient, size, limbusRadius, inclinations; flux and seconds
// stay 0). Errors (naming the file): missing files, a wrong format tag, sizes that disagree with
// the metadata.
Expected<EyeCausticsVolume> readEyeCaustics(const std::filesystem::path& atlas);

}  // namespace ira::bake
