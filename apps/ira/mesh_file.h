#pragma once
// Mesh files for the CLI: OBJ or glTF chosen by extension.

#include <filesystem>

#include "ira/mesh/mesh.h"

namespace ira::cli {

Expected<mesh::Mesh> readMeshFile(const std::filesystem::path& path);
Status writeMeshFile(const std::filesystem::path& path, const mesh::Mesh& mesh);

}  // namespace ira::cli
