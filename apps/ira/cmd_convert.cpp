// `ira convert IN OUT`: OBJ <-> glTF for meshes; format and bit-depth conversion for images.

#include <map>

#include "commands.h"
#include "file_kind.h"
#include "ira/core/log.h"
#include "ira/image/image_io.h"
#include "mesh_file.h"
#include "report.h"

namespace ira::cli {
namespace {

struct ConvertOptions {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string depth = "auto";
  bool data = false;
};

Status convertMesh(const ConvertOptions& o) {
  IRA_TRY_ASSIGN(mesh::Mesh m, readMeshFile(o.input));
  IRA_TRY(writeMeshFile(o.output, m));
  logInfo("wrote {} ({} vertices, {} faces)", o.output.string(), m.vertexCount(), m.faceCount());
  return {};
}

Status convertImage(const ConvertOptions& o) {
  static const std::map<std::string, image::PixelFormat> kDepths = {
      {"auto", image::PixelFormat::kAuto}, {"8", image::PixelFormat::kUint8},
      {"16", image::PixelFormat::kUint16}, {"half", image::PixelFormat::kHalf},
      {"float", image::PixelFormat::kFloat}};
  image::LoadOptions load;
  image::SaveOptions save;
  save.format = kDepths.at(o.depth);
  if (o.data) {
    load.colorSpace = image::ColorSpace::kLinear;
    save.colorSpace = image::ColorSpace::kLinear;
  }
  IRA_TRY_ASSIGN(image::Image img, image::loadImage(o.input, load));
  IRA_TRY(image::saveImage(o.output, img, save));
  logInfo("wrote {} ({} x {}, {} channels)", o.output.string(), img.width(), img.height(), img.channels());
  return {};
}

}  // namespace

void addConvertCommand(CLI::App& app) {
  static ConvertOptions o;
  CLI::App* cmd = app.add_subcommand(
      "convert", "Convert meshes (OBJ <-> glTF/GLB) and images (EXR, PNG, JPEG, HDR, TIFF; bit depth)");
  cmd->add_option("input", o.input, "Input mesh or image")->required()->check(CLI::ExistingFile);
  cmd->add_option("output", o.output, "Output file; its extension picks the format")->required();
  cmd->add_option("--depth", o.depth, "Image output depth: auto, 8, 16, half, float")
      ->check(CLI::IsMember({"auto", "8", "16", "half", "float"}));
  cmd->add_flag("--data", o.data,
                "Image holds data (normal map, mask): no sRGB conversion on load or save");
  cmd->callback([] {
    const FileKind in = fileKind(o.input);
    const FileKind out = fileKind(o.output);
    Status status;
    if (in == FileKind::kUnknown || out == FileKind::kUnknown || in != out) {
      status = Error::unsupported(
          "cannot convert '" + o.input.string() + "' to '" + o.output.string() +
          "': both must be meshes (.obj .gltf .glb) or both images (.exr .png .jpg .hdr .tif)");
    } else if (in == FileKind::kMesh) {
      status = convertMesh(o);
    } else {
      status = convertImage(o);
    }
    exitCode() = status ? 0 : reportError("convert", status.error());
  });
}

}  // namespace ira::cli
