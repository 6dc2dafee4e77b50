#pragma once
// `ira bake caustics SOURCE --out ATLAS.exr` (docs/eyes.md): the photon-traced caustics bake of
// the eyes (bake/eye_caustics.h) written as an atlas + ambient map + metadata
// (bake/eye_caustics_io.h), which scenes load with the eye "caustics_atlas" key instead of baking
// at load. SOURCE is an ICT-FaceKit folder (the eye is measured with face::measureEyeGeometry)
// or the word "analytic" (the analytic eye's defaults); --cornea-radius etc. override either.

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "ira/core/error.h"

namespace ira::cli {

// Adds the caustics options to the `bake` subcommand.
void addBakeCausticsOptions(CLI::App& bake);

// Runs the bake. `size`: the --size text ("" = the caustics default, 64).
Status runBakeCaustics(const std::filesystem::path& source, const std::filesystem::path& out,
                       const std::string& size);

}  // namespace ira::cli
