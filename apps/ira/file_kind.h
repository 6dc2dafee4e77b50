#pragma once
// What kind of file a path names, by extension: the CLI picks mesh or image code from it.

#include <filesystem>

namespace ira::cli {

enum class FileKind { kMesh, kImage, kUnknown };

// .obj .gltf .glb -> kMesh; .exr .png .jpg .jpeg .hdr .tif .tiff -> kImage (case-insensitive).
FileKind fileKind(const std::filesystem::path& path);

}  // namespace ira::cli
