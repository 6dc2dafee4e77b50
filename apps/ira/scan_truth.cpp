#include "scan_truth.h"

#include "ira/core/json_config.h"
#include "ira/image/image_io.h"

namespace ira::cli {
namespace fs = std::filesystem;

Expected<std::optional<ScanTruth>> readScanTruth(const fs::path& scanDir) {
  std::error_code ec;
  if (!fs::exists(scanDir / "canonical_uv.exr", ec)) return std::optional<ScanTruth>{};
  ScanTruth truth;
  IRA_TRY_ASSIGN(truth.canonicalUv, image::loadImage(scanDir / "canonical_uv.exr"));
  IRA_TRY_ASSIGN(JsonConfig json, JsonConfig::load(scanDir / "landmarks.json"));
  IRA_TRY_ASSIGN(JsonConfig components, json.child("distortion.components"));
  for (std::size_t i = 0; i < components.json().size(); ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    face::DistortionComponent c;
    IRA_TRY_ASSIGN(c.axis, components.get<int>(k + ".axis"));
    IRA_TRY_ASSIGN(c.amplitude, components.get<double>(k + ".amplitude"));
    IRA_TRY_ASSIGN(c.along, components.get<int>(k + ".along"));
    IRA_TRY_ASSIGN(c.across, components.get<int>(k + ".across"));
    IRA_TRY_ASSIGN(c.phase, components.get<double>(k + ".phase"));
    truth.distortion.components.push_back(c);
  }
  return std::optional<ScanTruth>(std::move(truth));
}

}  // namespace ira::cli
