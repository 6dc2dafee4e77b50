#include "ira/correspond/scan_io.h"

#include <string>
#include <system_error>

#include "ira/image/image_io.h"

namespace ira::correspond {
namespace fs = std::filesystem;
namespace {

Expected<image::Image> loadOptional(const fs::path& path, const image::Image& albedo, image::ColorSpace space) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return image::Image();
  image::LoadOptions opt;
  opt.colorSpace = space;
  IRA_TRY_ASSIGN(image::Image img, image::loadImage(path, opt));
  if (img.width() != albedo.width() || img.height() != albedo.height()) {
    return Error::invalidInput("expected " + std::to_string(albedo.width()) + " x " + std::to_string(albedo.height()) +
                               " (the albedo's size), got " + std::to_string(img.width()) + " x " +
                               std::to_string(img.height()))
        .inFile(path);
  }
  return img;
}

Status saveIfAny(const fs::path& path, const image::Image& img, const image::SaveOptions& opt = {}) {
  if (img.empty()) return {};
  return image::saveImage(path, img, opt);
}

}  // namespace

Expected<ScanMaps> loadScan(const fs::path& dir) {
  ScanMaps s;
  const fs::path albedoPath = dir / "albedo.exr";
  std::error_code ec;
  if (!fs::exists(albedoPath, ec)) return Error::notFound("a scan folder needs albedo.exr").inFile(albedoPath);
  IRA_TRY_ASSIGN(s.albedo, image::loadImage(albedoPath));
  IRA_TRY_ASSIGN(s.specular, loadOptional(dir / "specular.exr", s.albedo, image::ColorSpace::kLinear));
  IRA_TRY_ASSIGN(s.normal, loadOptional(dir / "normal.exr", s.albedo, image::ColorSpace::kLinear));
  IRA_TRY_ASSIGN(s.position, loadOptional(dir / "position.exr", s.albedo, image::ColorSpace::kLinear));
  IRA_TRY_ASSIGN(image::Image mask, loadOptional(dir / "mask.png", s.albedo, image::ColorSpace::kLinear));
  if (!mask.empty()) {
    s.mask = image::Image(mask.width(), mask.height(), 1);
    for (std::size_t i = 0; i < s.mask.pixelCount(); ++i) {
      s.mask.data()[i] = mask.data()[i * std::size_t(mask.channels())] >= 0.5f ? 1.0f : 0.0f;
    }
  }
  return s;
}

Status saveCorrespondResult(const fs::path& dir, const CorrespondResult& result) {
  image::SaveOptions linear8;
  linear8.colorSpace = image::ColorSpace::kLinear;
  IRA_TRY(saveIfAny(dir / "displacement.exr", result.displacement));
  IRA_TRY(saveIfAny(dir / "prewarp.exr", result.prewarp));
  IRA_TRY(saveIfAny(dir / "flow.exr", result.flow));
  IRA_TRY(saveIfAny(dir / "albedo.exr", result.warped.albedo));
  IRA_TRY(saveIfAny(dir / "specular.exr", result.warped.specular));
  IRA_TRY(saveIfAny(dir / "normal.exr", result.warped.normal));
  IRA_TRY(saveIfAny(dir / "position.exr", result.warped.position));
  IRA_TRY(saveIfAny(dir / "mask.png", result.warped.mask, linear8));
  IRA_TRY(saveIfAny(dir / "difference.exr", result.difference));
  IRA_TRY(saveIfAny(dir / "confidence.exr", result.confidence));
  IRA_TRY(saveIfAny(dir / "albedo.png", result.warped.albedo));
  image::Image diff = result.difference;
  for (float& v : diff.values()) v *= 4.0f;
  IRA_TRY(saveIfAny(dir / "difference.png", diff));
  IRA_TRY(saveIfAny(dir / "confidence.png", result.confidence, linear8));
  return {};
}

}  // namespace ira::correspond
