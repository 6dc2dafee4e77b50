#include "mesh_file.h"

#include <algorithm>
#include <cctype>

#include "ira/mesh/gltf_io.h"
#include "ira/mesh/obj_io.h"

namespace ira::cli {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Expected<mesh::Mesh> readMeshFile(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") return mesh::readObj(path);
  if (ext == ".gltf" || ext == ".glb") return mesh::readGltf(path);
  return Error::unsupported("unknown mesh extension '" + ext + "' (expected .obj, .gltf or .glb)").inFile(path);
}

Status writeMeshFile(const std::filesystem::path& path, const mesh::Mesh& mesh) {
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") return mesh::writeObj(path, mesh);
  if (ext == ".gltf" || ext == ".glb") return mesh::writeGltf(path, mesh);
  return Error::unsupported("unknown mesh extension '" + ext + "' (expected .obj, .gltf or .glb)").inFile(path);
}

}  // namespace ira::cli
