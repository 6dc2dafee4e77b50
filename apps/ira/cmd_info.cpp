// `ira info FILE...`: counts, bounds, channels and units of meshes and images, as text or JSON.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "demo_format.h"
#include "file_kind.h"
#include "ira/image/image_io.h"
#include "mesh_file.h"
#include "report.h"

namespace ira::cli {
namespace {

Expected<nlohmann::json> meshInfo(const std::filesystem::path& path) {
  IRA_TRY_ASSIGN(mesh::Mesh m, readMeshFile(path));
  const AlignedBox3f box = m.bounds();
  const std::size_t triangles = m.countFacesOfSize(3);
  const std::size_t quads = m.countFacesOfSize(4);
  nlohmann::json info = {
      {"file", path.string()},
      {"kind", "mesh"},
      {"vertices", m.vertexCount()},
      {"uvs", m.uvs.size()},
      {"normals", m.normals.size()},
      {"faces", m.faceCount()},
      {"triangles", triangles},
      {"quads", quads},
      {"polygons", m.faceCount() - triangles - quads},
      {"corners", m.cornerCount()},
      {"materials", m.materials},
      {"units", "cm (Ira's convention; the file format carries no unit)"},
  };
  if (!box.isEmpty()) {
    info["bounds_min"] = {box.min().x(), box.min().y(), box.min().z()};
    info["bounds_max"] = {box.max().x(), box.max().y(), box.max().z()};
    const Vec3f size = box.sizes();
    info["size"] = {size.x(), size.y(), size.z()};
  }
  return info;
}

Expected<nlohmann::json> imageInfo(const std::filesystem::path& path) {
  IRA_TRY_ASSIGN(image::ImageFileInfo header, image::readImageInfo(path));
  IRA_TRY_ASSIGN(image::Image img, image::loadImage(path));
  nlohmann::json channels = nlohmann::json::array();
  for (int c = 0; c < img.channels(); ++c) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double sum = 0;
    std::size_t nonFinite = 0;
    for (std::size_t i = static_cast<std::size_t>(c); i < img.valueCount(); i += img.channels()) {
      const float v = img.values()[i];
      if (!std::isfinite(v)) {
        ++nonFinite;
        continue;
      }
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
      sum += v;
    }
    const std::size_t finite = img.pixelCount() - nonFinite;
    channels.push_back({{"name", c < int(header.channelNames.size()) ? header.channelNames[c] : ""},
                        {"min", finite ? lo : 0.0},
                        {"max", finite ? hi : 0.0},
                        {"mean", finite ? sum / double(finite) : 0.0},
                        {"non_finite", nonFinite}});
  }
  return nlohmann::json{{"file", path.string()},
                        {"kind", "image"},
                        {"format", header.format},
                        {"width", header.width},
                        {"height", header.height},
                        {"channels", header.channels},
                        {"pixel_type", header.pixelType},
                        {"encoding", header.srgb ? "sRGB (statistics are linear)" : "linear"},
                        {"channel_stats", channels}};
}

// "[-12.42, -19.31, -9.23]"
std::string vectorText(const nlohmann::json& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fixed(v[i].get<double>(), 2);
  return out + "]";
}

void printText(const nlohmann::json& info) {
  std::cout << info["file"].get<std::string>() << "\n";
  if (info["kind"] == "mesh") {
    std::cout << "  mesh: " << info["vertices"] << " vertices, " << info["uvs"] << " UVs, " << info["normals"]
              << " normals\n"
              << "  faces: " << info["faces"] << " (" << info["quads"] << " quads, " << info["triangles"]
              << " triangles, " << info["polygons"] << " larger polygons), " << info["corners"] << " corners\n";
    if (!info["materials"].empty()) std::cout << "  materials: " << info["materials"].size() << " " << info["materials"].dump() << "\n";
    if (info.contains("bounds_min")) {
      std::cout << "  bounds: " << vectorText(info["bounds_min"]) << " .. " << vectorText(info["bounds_max"])
                << " cm, size " << vectorText(info["size"]) << " cm\n";
    }
  } else {
    std::cout << "  image: " << info["width"] << " x " << info["height"] << ", " << info["channels"]
              << " channels, " << info["format"].get<std::string>() << " " << info["pixel_type"].get<std::string>()
              << ", " << info["encoding"].get<std::string>() << "\n";
    for (const auto& c : info["channel_stats"]) {
      std::cout << "  " << c["name"].get<std::string>() << ": min " << fixed(c["min"].get<double>(), 4)
                << "  max " << fixed(c["max"].get<double>(), 4) << "  mean " << fixed(c["mean"].get<double>(), 4);
      if (c["non_finite"].get<std::size_t>() > 0) std::cout << "  non-finite " << c["non_finite"];
      std::cout << "\n";
    }
  }
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("info", "Counts, bounds, channels and units of meshes (OBJ, glTF) and images");
  static std::vector<std::filesystem::path> files;
  static bool json = false;
  cmd->add_option("files", files, "Mesh or image files")->required();
  cmd->add_flag("--json", json, "Print one JSON object per file (one per line)");
  cmd->callback([] {
    exitCode() = 0;
    for (const auto& path : files) {
      Expected<nlohmann::json> info = Error::invalidInput("");
      switch (fileKind(path)) {
        case FileKind::kMesh: info = meshInfo(path); break;
        case FileKind::kImage: info = imageInfo(path); break;
        case FileKind::kUnknown:
          info = Error::unsupported("unknown file type (expected a mesh .obj/.gltf/.glb or an image "
                                    ".exr/.png/.jpg/.hdr/.tif)").inFile(path);
          break;
      }
      if (!info) {
        exitCode() = reportError("info", info.error());
        continue;
      }
      if (json) std::cout << info->dump() << "\n";
      else printText(*info);
    }
  });
}

}  // namespace ira::cli
