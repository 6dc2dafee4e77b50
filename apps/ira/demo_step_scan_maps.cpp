// Demo step 3: scan maps (Lee Perry-Smith head scan, or the built-in head) through ira::image:
// sRGB decoding to linear, data maps kept linear, EXR export, a pyramid and a textured preview.

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/timer.h"
#include "ira/face/skin_maps.h"
#include "ira/face/synthetic_subject.h"
#include "ira/image/image_io.h"
#include "ira/image/pyramid.h"
#include "ira/image/resize.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/obj_io.h"
#include "preview_render.h"

namespace ira::cli {
namespace {

// Places pyramid levels side by side on one canvas (level 0 left), for a preview.
image::Image pyramidStrip(const image::Pyramid& pyramid, int levels) {
  const image::Image& base = pyramid.level(0);
  int width = 0;
  for (int k = 0; k < levels; ++k) width += pyramid.level(k).width();
  image::Image strip(width, base.height(), base.channels(), 0.05f);
  int x0 = 0;
  for (int k = 0; k < levels; ++k) {
    const image::Image& level = pyramid.level(k);
    for (int y = 0; y < level.height(); ++y) {
      for (int x = 0; x < level.width(); ++x) {
        for (int c = 0; c < level.channels(); ++c) strip.at(x0 + x, y, c) = level.at(x, y, c);
      }
    }
    x0 += level.width();
  }
  return strip;
}

}  // namespace

Status runScanMapsStep(const DemoContext& context, DemoStepRecord& record) {
  const std::string dir = record.id + "/";
  const int mapSize = context.full ? 2048 : 1024;
  const int previewSize = context.previewSize();
  const std::filesystem::path headPath = context.asset("lee-perry-smith-head/away3d/head.obj");
  const std::filesystem::path albedoPath = context.asset("lee-perry-smith-head/away3d/head_diffuse.jpg");

  mesh::Mesh head;
  image::Image albedo;
  Timer timer;
  if (!headPath.empty() && !albedoPath.empty()) {
    IRA_TRY_ASSIGN(head, mesh::readObj(headPath));
    IRA_TRY_ASSIGN(albedo, image::loadImage(albedoPath));  // sRGB JPEG -> linear
    record.summary = "Read the Lee Perry-Smith head scan (Infinite-Realities, CC BY 3.0) and its maps. The albedo "
                     "is decoded from sRGB to linear reflectance; normal, specular and AO maps are data and stay "
                     "as stored. Each map is written as a linear EXR at " + std::to_string(mapSize) +
                     " px with an 8-bit preview, and the albedo is shown as a Gaussian pyramid and on the mesh.";
    struct MapFile {
      const char* relative;
      const char* name;
      image::ColorSpace space;
    };
    const MapFile maps[] = {
        {"lee-perry-smith-head/away3d/head_diffuse.jpg", "albedo", image::ColorSpace::kSrgb},
        {"lee-perry-smith-head/away3d/head_normals.jpg", "normal", image::ColorSpace::kLinear},
        {"lee-perry-smith-head/away3d/head_specular.jpg", "specular", image::ColorSpace::kLinear},
        {"lee-perry-smith-head/away3d/head_AO.jpg", "ao", image::ColorSpace::kLinear},
    };
    for (const MapFile& map : maps) {
      const std::filesystem::path path = context.asset(map.relative);
      if (path.empty()) continue;
      IRA_TRY_ASSIGN(image::Image loaded, image::loadImage(path, {map.space}));
      const image::Image sized = resize(loaded, mapSize, mapSize);
      IRA_TRY(image::saveImage(context.out / (dir + map.name + ".exr"), sized));
      image::SaveOptions preview;
      preview.colorSpace = map.space == image::ColorSpace::kSrgb ? image::ColorSpace::kAuto : image::ColorSpace::kLinear;
      const std::string previewFile = dir + map.name + ".png";
      IRA_TRY(image::saveImage(context.out / previewFile, resize(loaded, previewSize, previewSize), preview));
      record.images.emplace_back(previewFile, std::string(map.name) + " map (" + std::to_string(loaded.width()) + " px source)");
      record.files.emplace_back(dir + map.name + ".exr", std::string(map.name) + ", linear float EXR");
    }
  } else {
    const face::FaceModel subject = face::makeSyntheticSubject();
    head = subject.neutral;
    face::SkinMapParams skin;
    skin.size = mapSize;
    albedo = face::makeSkinMaps(head, nullptr, skin).albedo;
    record.summary = "No head scan found: used the built-in procedural head and its procedural skin albedo.";
    IRA_TRY(image::saveImage(context.out / (dir + "albedo.exr"), albedo));
    IRA_TRY(image::saveImage(context.out / (dir + "albedo.png"), resize(albedo, previewSize, previewSize)));
    record.images.emplace_back(dir + "albedo.png", "procedural albedo");
    record.files.emplace_back(dir + "albedo.exr", "albedo, linear float EXR");
  }
  const double mapSeconds = timer.seconds();

  image::PyramidParams pyramidParams;
  const image::Pyramid pyramid(resize(albedo, previewSize, previewSize), pyramidParams);
  const int shown = std::min(pyramid.levelCount(), 5);
  IRA_TRY(image::saveImage(context.out / (dir + "albedo_pyramid.png"), pyramidStrip(pyramid, shown)));
  record.images.emplace_back(dir + "albedo_pyramid.png",
                             "Gaussian pyramid of the albedo, " + std::to_string(shown) + " of " +
                                 std::to_string(pyramid.levelCount()) + " levels");

  const std::vector<Vec3f> normals = mesh::vertexNormals(head);
  for (float yaw : {0.0f, 60.0f}) {
    PreviewOptions options;
    options.width = options.height = previewSize;
    options.yawDegrees = yaw;
    options.albedo = &albedo;
    const std::string file = dir + "textured_" + std::to_string(int(yaw)) + ".png";
    IRA_TRY(image::saveImage(context.out / file, renderPreview(head, normals, options)));
    record.images.emplace_back(file, "Head with its linear albedo, Lambert preview (yaw " + std::to_string(int(yaw)) + " deg)");
  }
  record.numbers = {
      {"head vertices / faces", withThousands(head.vertexCount()) + " / " + withThousands(head.faceCount())},
      {"albedo", std::to_string(albedo.width()) + " x " + std::to_string(albedo.height()) + " x " + std::to_string(albedo.channels())},
      {"maps load + resize + write", fixed(mapSeconds, 2, "s")},
  };
  return {};
}

}  // namespace ira::cli
