// `ira bake ao|bent|thickness|colorbleed MESH --out FILE`: the libs/bake ray-cast bakes
// (ambient_occlusion.h with bent normals, color_bleed_ao.h, thickness.h; edge padding by
// dilate.h) as per-texel maps in the mesh's UV layout (.exr, .png, .tif: image files) or as
// per-vertex values (.csv). docs/skin.md "ira bake" and docs/bake.md.

#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "cmd_bake_caustics.h"  // [EYES] ira bake caustics
#include "commands.h"
#include "ira/bake/ambient_occlusion.h"
#include "ira/bake/color_bleed_ao.h"
#include "ira/bake/ray_scene.h"
#include "ira/bake/sh_transmittance.h"
#include "ira/bake/thickness.h"
#include "ira/core/atomic_file.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/image/image_io.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/tangents.h"
#include "ira/mesh/uv_raster.h"
#include "mesh_file.h"
#include "report.h"

namespace ira::cli {
namespace {

struct BakeOptions {
  std::string what;  // ao, bent, thickness, colorbleed
  std::filesystem::path mesh;
  std::filesystem::path out;
  std::string size = "1024";
  int samples = 128;
  float maxDistance = -1.0f;  // < 0: the bake's default (AO 5 cm, thickness 10 cm)
  float bias = 1e-3f;
  int dilation = 8;
  std::uint32_t seed = 0;
  std::string space = "tangent";  // bent normals in texels: tangent (encoded) or object
  std::filesystem::path cavity;   // ao: optional cavity map, written to G
  std::filesystem::path occluders;  // ao, bent, thickness: the scene rays hit (default: the mesh)
  std::filesystem::path albedo;   // colorbleed: albedo texture in the mesh's UV layout
  std::vector<float> albedoColor = {0.75f, 0.45f, 0.37f};  // colorbleed: uniform linear albedo
  int passes = 3;
  float cone = 0.5f;  // thickness: cone half-angle, radians
};

bool perVertexOutput(const std::filesystem::path& out) {
  std::string ext = out.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".csv";
}

Expected<std::pair<int, int>> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (text.find('x') == std::string::npos) {
    in >> w;
    h = w;
  } else {
    in >> w >> x >> h;
  }
  if (!in || !in.eof() || w < 1 || h < 1 || w > 16384 || h > 16384) {
    return Error::invalidInput("--size '" + text + "': expected N or WxH with 1..16384 texels")
        .atField("--size");
  }
  return std::make_pair(w, h);
}

// CSV: a header, then one row per vertex ("vertex,<columns>").
Status writeVertexCsv(const std::filesystem::path& path, const std::string& columns,
                      std::size_t count, const std::function<void(std::ostream&, std::size_t)>& row) {
  std::ostringstream text;
  text << "vertex," << columns << "\n";
  text.precision(7);
  for (std::size_t v = 0; v < count; ++v) {
    text << v;
    row(text, v);
    text << "\n";
  }
  return writeTextAtomic(path, text.str());
}

// Object-space bent normals (texelAmbientOcclusion) -> the renderer's tangent-space bent normal
// map (Material::bentNormalMap: n * 0.5 + 0.5 in the frame of mesh::cornerTangents and the smooth
// vertex normals; flat (0.5, 0.5, 1) outside the layout).
image::Image tangentSpaceBentNormals(const mesh::Mesh& m, const image::Image& objectBent) {
  const int w = objectBent.width(), h = objectBent.height();
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(m, w, h, {.padding = 8});
  const std::vector<Vec4f> tangents = mesh::cornerTangents(m);
  const std::vector<Vec3f> normals = mesh::vertexNormals(m);
  image::Image out(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = raster.index(x, y);
      Vec3f encoded(0.5f, 0.5f, 1.0f);
      if (raster.face[i] >= 0) {
        Vec3f n = Vec3f::Zero(), t = Vec3f::Zero();
        float sign = 0.0f;
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t c = raster.corners[i][std::size_t(k)];
          const float b = raster.barycentric[i][k];
          n += b * normals[m.cornerPosition[c]];
          t += b * tangents[c].head<3>();
          sign += b * tangents[c].w();
        }
        n.normalize();
        t = (t - n * n.dot(t));
        if (t.squaredNorm() > 1e-12f) {
          t.normalize();
          const Vec3f bt = n.cross(t) * (sign < 0.0f ? -1.0f : 1.0f);
          const Vec3f bent(objectBent.pixel(x, y));
          const Vec3f local = Vec3f(bent.dot(t), bent.dot(bt), bent.dot(n)).normalized();
          encoded = local * 0.5f + Vec3f::Constant(0.5f);
        }
      }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = encoded[c];
    }
  }
  return out;
}

Status runBake(const BakeOptions& o) {
  const bool perVertex = perVertexOutput(o.out);
  IRA_TRY_ASSIGN(mesh::Mesh m, readMeshFile(o.mesh));
  if (m.faceCount() == 0) return Error::invalidInput("mesh has no faces").inFile(o.mesh);
  if (!perVertex && !m.hasUvs()) {
    return Error::invalidInput(
               "mesh has no UVs: per-texel maps need a UV layout (write per-vertex values with "
               "--out FILE.csv)")
        .inFile(o.mesh);
  }
  if (o.samples < 1) return Error::invalidInput("--samples must be >= 1").atField("--samples");
  std::pair<int, int> size{0, 0};
  if (!perVertex) {
    IRA_TRY_ASSIGN(size, parseSize(o.size));
  }
  std::optional<mesh::Mesh> occluderMesh;
  std::unique_ptr<bake::RayScene> occluderScene;
  if (!o.occluders.empty()) {
    if (o.what == "colorbleed") {
      return Error::invalidInput("--occluders is not supported by colorbleed").atField("--occluders");
    }
    IRA_TRY_ASSIGN(occluderMesh, readMeshFile(o.occluders));
    occluderScene = std::make_unique<bake::RayScene>(*occluderMesh);
  }
  const bake::RayScene* occluders = occluderScene.get();
  Progress progress("bake " + o.what, 3, "steps");  // read + checked, baked, written
  progress.advance();
  logInfo("bake {}: {} ({} vertices, {} faces), {} rays per {}", o.what, o.mesh.string(),
          m.vertexCount(), m.faceCount(), o.samples, perVertex ? "vertex" : "texel");

  bake::AmbientOcclusionParams ao;
  ao.rayCount = o.samples;
  if (o.maxDistance > 0.0f) ao.maxDistance = o.maxDistance;
  ao.bias = o.bias;
  ao.seed = o.seed;
  ao.dilation = o.dilation;
  const auto [w, h] = size;
  Status written;
  double seconds = 0.0;
  if (o.what == "ao" || o.what == "bent") {
    if (perVertex) {
      const bake::AmbientOcclusionResult r = bake::vertexAmbientOcclusion(m, ao, {}, occluders);
      seconds = r.seconds;
      progress.advance();
      if (o.what == "ao") {
        written = writeVertexCsv(o.out, "ao", r.ao.size(),
                                 [&](std::ostream& s, std::size_t v) { s << ',' << r.ao[v]; });
      } else {
        written = writeVertexCsv(o.out, "bent_x,bent_y,bent_z", r.bentNormal.size(),
                                 [&](std::ostream& s, std::size_t v) {
                                   const Vec3f& b = r.bentNormal[v];
                                   s << ',' << b.x() << ',' << b.y() << ',' << b.z();
                                 });
      }
    } else {
      const bake::TexelAmbientOcclusionResult r = bake::texelAmbientOcclusion(m, w, h, ao, {}, occluders);
      seconds = r.seconds;
      progress.advance();
      if (o.what == "ao") {
        if (o.cavity.empty()) {
          written = image::saveImage(o.out, r.ao);
        } else {
          image::LoadOptions linear;
          linear.colorSpace = image::ColorSpace::kLinear;
          IRA_TRY_ASSIGN(image::Image cavity, image::loadImage(o.cavity, linear));
          if (cavity.width() != w || cavity.height() != h) {
            return Error::invalidInput("cavity map is " + std::to_string(cavity.width()) + "x" +
                                       std::to_string(cavity.height()) + ", the bake is " +
                                       std::to_string(w) + "x" + std::to_string(h))
                .inFile(o.cavity);
          }
          image::Image packed(w, h, 3);  // R: AO, G: cavity (Material::occlusionMap), B: AO
          for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
              packed.at(x, y, 0) = r.ao.at(x, y);
              packed.at(x, y, 1) = cavity.at(x, y, 0);
              packed.at(x, y, 2) = r.ao.at(x, y);
            }
          }
          written = image::saveImage(o.out, packed);
        }
      } else {
        image::SaveOptions data;
        data.colorSpace = image::ColorSpace::kLinear;
        written = image::saveImage(
            o.out, o.space == "object" ? r.bentNormal : tangentSpaceBentNormals(m, r.bentNormal),
            data);
      }
    }
  } else if (o.what == "thickness") {
    bake::ThicknessParams t;
    t.rayCount = o.samples;
    if (o.maxDistance > 0.0f) t.maxDistance = o.maxDistance;
    t.bias = o.bias;
    t.seed = o.seed;
    t.dilation = o.dilation;
    t.coneHalfAngle = o.cone;
    if (!(o.cone >= 0.0f && o.cone < 1.5707f)) {
      return Error::invalidInput("--cone must be in [0, pi/2) radians").atField("--cone");
    }
    if (perVertex) {
      const bake::ThicknessResult r = bake::vertexThickness(m, t, {}, occluders);
      seconds = r.seconds;
      progress.advance();
      written = writeVertexCsv(o.out, "thickness_cm", r.thickness.size(),
                               [&](std::ostream& s, std::size_t v) { s << ',' << r.thickness[v]; });
    } else {
      const bake::TexelThicknessResult r = bake::texelThickness(m, w, h, t, {}, occluders);
      seconds = r.seconds;
      progress.advance();
      written = image::saveImage(o.out, r.thickness);
    }
  } else if (o.what == "sh4") {
    // SH4 transmittance per vertex (notes 3100-3163; bake/sh_transmittance.h): 4 coefficients of
    // the one-Gaussian transmittance for light from every direction.
    if (!perVertex) {
      return Error::invalidInput("sh4 is baked per vertex: give an --out file ending in .csv")
          .atField("--out");
    }
    bake::ShTransmittanceParams t;
    t.directionCount = std::max(o.samples, 16);
    t.bias = std::max(o.bias, 1e-6f);
    const bake::ShTransmittanceResult r = bake::vertexShTransmittance(m, t, {}, occluders);
    seconds = r.seconds;
    progress.advance();
    written = writeVertexCsv(o.out, "sh0,sh1,sh2,sh3", r.coefficients.size(),
                             [&](std::ostream& s, std::size_t v) {
                               for (float c : r.coefficients[v]) s << ',' << c;
                             });
  } else {  // colorbleed
    if (o.passes < 1) return Error::invalidInput("--passes must be >= 1").atField("--passes");
    bake::ColorBleedAoParams c;
    c.ao = ao;
    c.passes = o.passes;
    image::Image albedoTexture;
    std::vector<Vec3f> vertexAlbedo;
    if (!o.albedo.empty()) {
      if (!m.hasUvs()) return Error::invalidInput("--albedo needs a mesh with UVs").inFile(o.mesh);
      IRA_TRY_ASSIGN(albedoTexture, image::loadImage(o.albedo));  // sRGB files decode to linear
      if (albedoTexture.channels() < 3) {
        return Error::invalidInput("albedo texture needs 3 channels").inFile(o.albedo);
      }
      c.albedoTexture = &albedoTexture;
    } else {
      if (o.albedoColor.size() != 3) {
        return Error::invalidInput("--albedo-color needs 3 values R,G,B").atField("--albedo-color");
      }
      vertexAlbedo.assign(m.vertexCount(), Vec3f(o.albedoColor[0], o.albedoColor[1], o.albedoColor[2]));
      c.vertexAlbedo = vertexAlbedo;
    }
    if (perVertex) {
      const bake::ColorBleedAoResult r = bake::colorBleedAmbientOcclusion(m, c);
      seconds = r.seconds;
      progress.advance();
      written = writeVertexCsv(o.out, "r,g,b", r.ao.size(), [&](std::ostream& s, std::size_t v) {
        s << ',' << r.ao[v].x() << ',' << r.ao[v].y() << ',' << r.ao[v].z();
      });
    } else {
      const bake::TexelColorBleedAoResult r = bake::texelColorBleedAmbientOcclusion(m, w, h, c);
      seconds = r.seconds;
      progress.advance();
      written = image::saveImage(o.out, r.ao);
    }
  }
  IRA_TRY(written);
  progress.advance();
  progress.finish();
  logInfo("wrote {} ({}; bake {:.2f} s)", o.out.string(),
          perVertex ? std::to_string(m.vertexCount()) + " vertices"
                    : std::to_string(w) + "x" + std::to_string(h) + " texels",
          seconds);
  return {};
}

}  // namespace

void addBakeCommand(CLI::App& app) {
  static BakeOptions o;
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "Ray-cast bakes of a mesh: ambient occlusion, bent normals, thickness, colour-bleed AO, as "
      "maps in its UV layout (.exr/.png) or per-vertex values (.csv); SH4 transmittance per "
      "vertex (.csv)");
  cmd->add_option("what", o.what, "ao, bent, thickness, colorbleed or sh4 (per vertex, .csv)")
      ->required()
      ->check(CLI::IsMember({"ao", "bent", "thickness", "colorbleed", "sh4",
                             "caustics"}));  // [EYES] caustics: cmd_bake_caustics.cpp
  cmd->add_option("mesh", o.mesh,
                  "Input mesh (OBJ, glTF/GLB; centimetres); caustics: an ICT-FaceKit folder or "
                  "'analytic'")  // [EYES]
      ->required()
      ->check(CLI::ExistingPath | CLI::IsMember({"analytic"}));  // [EYES] folders for caustics
  cmd->add_option("--out,-o", o.out,
                  "Output: an image (.exr, .png, .tif) per texel of the UV layout, or .csv per "
                  "vertex")
      ->required();
  cmd->add_option("--size", o.size, "Map size: N or WxH texels (default 1024)");
  cmd->add_option("--samples", o.samples, "Rays per texel / vertex (default 128)");
  cmd->add_option("--max-distance", o.maxDistance,
                  "Ray length in cm (default: AO 5, thickness 10)");
  cmd->add_option("--bias", o.bias, "Ray origin offset along the normal, cm (default 0.001)");
  cmd->add_option("--dilation", o.dilation, "Edge padding of maps, texels (default 8)");
  cmd->add_option("--seed", o.seed, "Decorrelates the per-point ray rotations");
  cmd->add_option("--space", o.space, "bent: tangent (encoded n*0.5+0.5, the renderer's map) or object")
      ->check(CLI::IsMember({"tangent", "object"}));
  cmd->add_option("--cavity", o.cavity,
                  "ao: a cavity map of the same size, packed into G (the renderer's occlusion "
                  "map: R AO, G cavity)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--occluders", o.occluders,
                  "ao, bent, thickness: a mesh (same space, including MESH itself) whose surface "
                  "the rays hit, e.g. the whole head when MESH is its face part")
      ->check(CLI::ExistingFile);
  cmd->add_option("--albedo", o.albedo, "colorbleed: albedo texture in the mesh's UV layout")
      ->check(CLI::ExistingFile);
  cmd->add_option("--albedo-color", o.albedoColor, "colorbleed: uniform linear albedo R G B")
      ->delimiter(',');
  cmd->add_option("--passes", o.passes, "colorbleed: bounce passes (default 3)");
  cmd->add_option("--cone", o.cone, "thickness: cone half-angle, radians (default 0.5)");
  addBakeCausticsOptions(*cmd);  // [EYES]
  cmd->callback([cmd] {
    const Status status = o.what == "caustics"  // [EYES]
                              ? runBakeCaustics(o.mesh, o.out,
                                                cmd->count("--size") > 0 ? o.size : std::string())
                              : runBake(o);
    exitCode() = status ? 0 : reportError("bake", status.error());
  });
}

}  // namespace ira::cli
