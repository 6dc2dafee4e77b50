#include "file_kind.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace ira::cli {

FileKind fileKind(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj" || ext == ".gltf" || ext == ".glb") return FileKind::kMesh;
  if (ext == ".exr" || ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".hdr" ||
      ext == ".tif" || ext == ".tiff") {
    return FileKind::kImage;
  }
  return FileKind::kUnknown;
}

}  // namespace ira::cli
