#pragma once
// The per-vertex SH4 transmittance of a scene material for one drawn mesh (ambient SSS from SH,
// docs/skin.md, notes 3135-3163): read from an `ira bake sh4` CSV ("vertex,sh0,sh1,sh2,sh3", one
// row per vertex in order) or baked now (bake::vertexShTransmittance against the mesh itself,
// 128 directions). Used by `ira render` and `ira demo`.

#include <array>
#include <filesystem>
#include <vector>

#include "ira/core/error.h"
#include "ira/mesh/mesh.h"
#include "ira/render/scene.h"

namespace ira::cli {

// Empty when the material has no "sh_transmittance". Errors: unreadable or malformed CSV
// (file and line named), a row count that does not match mesh.vertexCount().
Expected<std::vector<std::array<float, 4>>> sceneShTransmittance(
    const render::SceneMaterial& material, const mesh::Mesh& mesh);

// The CSV reader alone. Errors as above (expectedRows = the mesh's vertex count).
Expected<std::vector<std::array<float, 4>>> readShTransmittanceCsv(
    const std::filesystem::path& path, std::size_t expectedRows);

}  // namespace ira::cli
