#include "ira/bake/eye_caustics_io.h"

#include <string>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/core/json_config.h"
#include "ira/image/image_io.h"

namespace ira::bake {
namespace {

constexpr const char* kFormat = "ira-eye-caustics";

image::SaveOptions linearFloat() {
  image::SaveOptions options;
  options.format = image::PixelFormat::kFloat;
  options.colorSpace = image::ColorSpace::kLinear;
  return options;
}

}  // namespace

std::filesystem::path causticsAmbientPath(const std::filesystem::path& atlas) {
  return atlas.parent_path() / (atlas.stem().string() + "_ambient.exr");
}

std::filesystem::path causticsMetadataPath(const std::filesystem::path& atlas) {
  return atlas.parent_path() / (atlas.stem().string() + ".json");
}

Status writeEyeCaustics(const std::filesystem::path& atlas, const EyeCausticsVolume& volume) {
  if (volume.slices.empty() || volume.size < 1) {
    return Error::invalidInput("writeEyeCaustics: an empty caustics volume").inFile(atlas);
  }
  if (atlas.extension() != ".exr") {
    return Error::invalidInput("the caustics atlas is an .exr file").inFile(atlas);
  }
  const int size = volume.size;
  const int slices = int(volume.slices.size());
  image::Image stacked(size, size * slices, 1);
  for (int k = 0; k < slices; ++k) {
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) stacked.at(x, k * size + y, 0) = volume.slices[k].at(x, y, 0);
    }
  }
  IRA_TRY(image::saveImage(atlas, stacked, linearFloat()));
  IRA_TRY(image::saveImage(causticsAmbientPath(atlas), volume.ambient, linearFloat()));
  nlohmann::json meta;
  meta["format"] = kFormat;
  meta["version"] = 1;
  meta["size"] = size;
  meta["slices"] = slices;
  meta["limbus_radius_cm"] = volume.limbusRadius;
  meta["inclinations_rad"] = volume.inclinations;
  nlohmann::json flux = nlohmann::json::array();
  for (const EyeCausticsFlux& f : volume.flux) {
    flux.push_back({{"beam", f.beam}, {"entered", f.entered}, {"reflected", f.reflected},
                    {"iris", f.iris}, {"pupil", f.pupil}, {"wall", f.wall},
                    {"escaped", f.escaped}, {"lost", f.lost}});
  }
  meta["flux"] = flux;
  return writeTextAtomic(causticsMetadataPath(atlas), meta.dump(2) + "\n");
}

Expected<EyeCausticsVolume> readEyeCaustics(const std::filesystem::path& atlas) {
  const std::filesystem::path metaPath = causticsMetadataPath(atlas);
  IRA_TRY_ASSIGN(const JsonConfig meta, JsonConfig::load(metaPath));
  IRA_TRY_ASSIGN(const std::string format, meta.get<std::string>("format"));
  if (format != kFormat) {
    return Error::invalidInput("not an eye caustics bake (format '" + format + "')")
        .inFile(metaPath)
        .atField("format");
  }
  EyeCausticsVolume volume;
  IRA_TRY_ASSIGN(volume.size, meta.get<int>("size"));
  IRA_TRY_ASSIGN(const int slices, meta.get<int>("slices"));
  IRA_TRY_ASSIGN(volume.limbusRadius, meta.get<float>("limbus_radius_cm"));
  IRA_TRY_ASSIGN(volume.inclinations, meta.get<std::vector<float>>("inclinations_rad"));
  if (volume.size < 1 || slices < 2 || int(volume.inclinations.size()) != slices) {
    return Error::invalidInput("size, slices and inclinations_rad disagree").inFile(metaPath);
  }
  image::LoadOptions linear;
  linear.colorSpace = image::ColorSpace::kLinear;
  IRA_TRY_ASSIGN(const image::Image stacked, image::loadImage(atlas, linear));
  if (stacked.width() != volume.size || stacked.height() != volume.size * slices) {
    return Error::invalidInput("the atlas is " + std::to_string(stacked.width()) + "x" +
                               std::to_string(stacked.height()) + ", the metadata says " +
                               std::to_string(slices) + " slices of " +
                               std::to_string(volume.size) + "^2")
        .inFile(atlas);
  }
  const std::filesystem::path ambientPath = causticsAmbientPath(atlas);
  IRA_TRY_ASSIGN(image::Image ambient, image::loadImage(ambientPath, linear));
  if (ambient.width() != volume.size || ambient.height() != volume.size) {
    return Error::invalidInput("the ambient map does not match the atlas's slice size")
        .inFile(ambientPath);
  }
  volume.ambient = image::Image(volume.size, volume.size, 1);
  for (int y = 0; y < volume.size; ++y) {
    for (int x = 0; x < volume.size; ++x) volume.ambient.at(x, y, 0) = ambient.at(x, y, 0);
  }
  for (int k = 0; k < slices; ++k) {
    image::Image slice(volume.size, volume.size, 1);
    for (int y = 0; y < volume.size; ++y) {
      for (int x = 0; x < volume.size; ++x) {
        slice.at(x, y, 0) = stacked.at(x, k * volume.size + y, 0);
      }
    }
    volume.slices.push_back(std::move(slice));
  }
  volume.flux.resize(std::size_t(slices));
  return volume;
}

}  // namespace ira::bake
