#include "data_locator.h"

#include <cstdlib>

namespace ira::cli {
namespace fs = std::filesystem;

fs::path ictFolder(const std::optional<fs::path>& ict, const std::optional<fs::path>& data) {
  return ict ? *ict : locateData(data).root / "ict-facekit";
}

DataLocation locateData(const std::optional<fs::path>& explicitDir) {
  std::error_code ec;
  if (explicitDir) {
    if (fs::is_directory(*explicitDir, ec)) return {*explicitDir, "--data"};
    return {*explicitDir, "--data (missing)"};
  }
  if (const char* env = std::getenv("IRA_DATA"); env != nullptr && *env != '\0') {
    if (fs::is_directory(env, ec)) return {env, "$IRA_DATA"};
  }
  if (fs::is_directory("../shared/data", ec)) return {fs::absolute("../shared/data").lexically_normal(), "../shared/data"};
  if (fs::is_directory(IRA_DEFAULT_DATA_DIR, ec)) return {fs::path(IRA_DEFAULT_DATA_DIR).lexically_normal(), "build default"};
  return {};
}

std::vector<Asset> demoAssets(const fs::path& root) {
  std::vector<Asset> assets = {
      {"ICT-FaceKit neutral mesh", "ict-facekit/FaceXModel/generic_neutral_mesh.obj"},
      {"Lee Perry-Smith head scan", "lee-perry-smith-head/away3d/head.obj"},
      {"Lee Perry-Smith albedo", "lee-perry-smith-head/away3d/head_diffuse.jpg"},
      {"Lee Perry-Smith normal map", "lee-perry-smith-head/away3d/head_normals.jpg"},
      {"Lee Perry-Smith specular map", "lee-perry-smith-head/away3d/head_specular.jpg"},
      {"Lee Perry-Smith ambient occlusion", "lee-perry-smith-head/away3d/head_AO.jpg"},
      {"speech performance (ARKit CSV)", "performances/speech_8s.csv"},
      {"Venice sunset environment (cube faces)", "hdr-venice-sunset-cubemap-ibl/m0_px.hdr"},
  };
  std::error_code ec;
  for (Asset& a : assets) a.present = !root.empty() && fs::is_regular_file(root / a.relative, ec);
  return assets;
}

}  // namespace ira::cli
