// `ira correspond SOURCE TARGET --out DIR`: Vuvuzela scan correspondence (notes lines 397-483):
// landmark pairs -> Delaunay affine pre-warp -> dense flow -> every source map in the target's
// UV layout. Reports the warp error against the ground truth when the scans are synthetic.

#include <algorithm>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ira/core/atomic_file.h"
#include "ira/core/log.h"
#include "ira/correspond/blendshape_export.h"
#include "ira/correspond/correspond_scans.h"
#include "ira/correspond/landmarks.h"
#include "ira/correspond/scan_io.h"
#include "ira/image/image_io.h"
#include "ira/mesh/obj_io.h"
#include "report.h"
#include "scan_truth.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct CorrespondOptions {
  fs::path source, target, out;
  std::optional<fs::path> sourceLandmarks, targetLandmarks;
  std::string method = "dis-variational";
  bool noPrewarp = false;
  bool noFlow = false;
  correspond::CorrespondParams params;
};

Status runCorrespond(const CorrespondOptions& o) {
  IRA_TRY_ASSIGN(correspond::ScanMaps source, correspond::loadScan(o.source));
  IRA_TRY_ASSIGN(correspond::ScanMaps target, correspond::loadScan(o.target));
  IRA_TRY_ASSIGN(std::vector<correspond::Landmark> sourceMarks,
                 correspond::readLandmarksJson(o.sourceLandmarks.value_or(o.source / "landmarks.json")));
  IRA_TRY_ASSIGN(std::vector<correspond::Landmark> targetMarks,
                 correspond::readLandmarksJson(o.targetLandmarks.value_or(o.target / "landmarks.json")));
  IRA_TRY_ASSIGN(correspond::LandmarkPairs pairs, correspond::pairLandmarks(sourceMarks, targetMarks));
  correspond::CorrespondParams params = o.params;
  const std::optional<flow::FlowMethod> method = flow::parseFlowMethod(o.method);
  if (!method) {
    return Error::invalidInput("unknown flow method '" + o.method + "'; expected one of: " + flow::flowMethodNames())
        .atField("--method");
  }
  params.flow.backend.method = *method;
  params.usePrewarp = !o.noPrewarp;
  params.useFlow = !o.noFlow;
  IRA_TRY_ASSIGN(correspond::CorrespondResult result, correspond::correspondScans(source, target, pairs, params));
  IRA_TRY(correspond::saveCorrespondResult(o.out, result));
  logInfo("ira correspond: {} landmark pairs, {:.2f} s; source maps in the target layout written to {}",
          pairs.source.size(), result.seconds, o.out.string());

  IRA_TRY_ASSIGN(std::optional<ScanTruth> sourceTruth, readScanTruth(o.source));
  IRA_TRY_ASSIGN(std::optional<ScanTruth> targetTruth, readScanTruth(o.target));
  if (sourceTruth && targetTruth) {
    const correspond::WarpError error = correspond::warpErrorAgainstTruth(
        result.displacement, targetTruth->canonicalUv, sourceTruth->distortion, target.mask);
    logInfo("warp error against the ground truth over {} target texels: mean {:.3f}, p99 {:.3f} texels", error.pixels,
            error.mean, error.p99);
  }
  return {};
}

struct ExportOptions {
  fs::path artistMesh, neutral, out;
  std::vector<fs::path> shapes;
  std::vector<fs::path> truth;
  std::string faces = "all";
};

// Vertex error of an exported shape against its true geometry over the looked-up vertices, mm.
struct ShapeError {
  std::size_t vertices = 0;
  double meanMm = 0, p99Mm = 0, maxMm = 0;
};

Expected<ShapeError> shapeError(const mesh::Mesh& artist, const correspond::ExportedShape& shape,
                                const fs::path& truthPath) {
  IRA_TRY_ASSIGN(mesh::Mesh truth, mesh::readObj(truthPath));
  if (truth.vertexCount() != artist.vertexCount()) {
    return Error::invalidInput("the true mesh has " + std::to_string(truth.vertexCount()) + " vertices, the artist mesh " +
                               std::to_string(artist.vertexCount()) + "; expected the same vertex order")
        .inFile(truthPath);
  }
  std::vector<Vec3f> exported = artist.positions;
  for (std::size_t i = 0; i < shape.delta.vertices.size(); ++i) exported[shape.delta.vertices[i]] += shape.delta.offsets[i];
  std::vector<double> errors;
  for (std::size_t v = 0; v < exported.size(); ++v) {
    if (shape.lookedUp[v]) errors.push_back(10.0 * double((exported[v] - truth.positions[v]).norm()));
  }
  ShapeError e;
  e.vertices = errors.size();
  if (errors.empty()) return e;
  double sum = 0;
  for (double x : errors) sum += x;
  e.meanMm = sum / double(errors.size());
  std::sort(errors.begin(), errors.end());
  e.p99Mm = errors[std::min(errors.size() - 1, static_cast<std::size_t>(0.99 * double(errors.size())))];
  e.maxMm = errors.back();
  return e;
}

// Blendshapes from corresponded scans: each folder's position.exr (in the target layout) looked up
// at the artist mesh's UVs, relative to the neutral target's position.exr.
Status runExport(const ExportOptions& o) {
  IRA_TRY_ASSIGN(mesh::Mesh artist, mesh::readObj(o.artistMesh));
  IRA_TRY_ASSIGN(image::Image neutral, image::loadImage(o.neutral / "position.exr"));
  correspond::ExportParams params;
  if (o.faces != "all") {
    const auto colon = o.faces.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument(o.faces);
      params.faceBegin = std::stoul(o.faces.substr(0, colon));
      params.faceEnd = std::stoul(o.faces.substr(colon + 1));
    } catch (const std::exception&) {
      return Error::invalidInput("expected FIRST:END face indices or all, got '" + o.faces + "'").atField("--faces");
    }
  }
  if (!o.truth.empty() && o.truth.size() != o.shapes.size()) {
    return Error::invalidInput("expected one true mesh per shape folder (" + std::to_string(o.shapes.size()) + "), got " +
                               std::to_string(o.truth.size()))
        .atField("--truth");
  }
  std::vector<correspond::ExportedShape> shapes;
  nlohmann::json errorsJson = nlohmann::json::array();
  for (const fs::path& dir : o.shapes) {
    IRA_TRY_ASSIGN(image::Image position, image::loadImage(dir / "position.exr"));
    IRA_TRY_ASSIGN(correspond::ExportedShape shape,
                   correspond::exportBlendshape(artist, neutral, position, dir.filename().string(), params));
    logInfo("{}: {} vertices move", shape.name, shape.delta.vertices.size());
    if (!o.truth.empty()) {
      const fs::path& truthPath = o.truth[shapes.size()];
      IRA_TRY_ASSIGN(ShapeError error, shapeError(artist, shape, truthPath));
      logInfo("{}: vertex error against {} over {} vertices: mean {:.4f} mm, p99 {:.4f} mm, max {:.3f} mm", shape.name,
              truthPath.string(), error.vertices, error.meanMm, error.p99Mm, error.maxMm);
      errorsJson.push_back({{"shape", shape.name}, {"truth", truthPath.string()}, {"vertices", error.vertices},
                            {"meanMm", error.meanMm}, {"p99Mm", error.p99Mm}, {"maxMm", error.maxMm}});
    }
    shapes.push_back(std::move(shape));
  }
  IRA_TRY(correspond::writeBlendshapes(o.out, artist, shapes));
  if (!o.truth.empty()) {
    IRA_TRY(writeTextAtomic(o.out / "errors.json", nlohmann::json({{"version", 1}, {"shapes", errorsJson}}).dump(2) + "\n"));
  }
  logInfo("ira correspond export: {} blendshapes (OBJ each, blendshapes.glb) in {}", shapes.size(), o.out.string());
  return {};
}

}  // namespace

void addCorrespondCommand(CLI::App& app) {
  static CorrespondOptions o;
  CLI::App* cmd = app.add_subcommand(
      "correspond", "Correspond a source scan to a target scan (landmarks, Delaunay pre-warp, dense flow)");
  cmd->require_subcommand(0, 1);
  cmd->add_option("source", o.source, "Source scan folder (albedo.exr, specular.exr, normal.exr, position.exr, mask.png)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("target", o.target, "Target scan folder")->check(CLI::ExistingDirectory);
  cmd->add_option("--source-landmarks", o.sourceLandmarks, "Default: SOURCE/landmarks.json");
  cmd->add_option("--target-landmarks", o.targetLandmarks, "Default: TARGET/landmarks.json");
  cmd->add_option("--method", o.method, "Flow method (see `ira flow --help`)")->capture_default_str();
  cmd->add_flag("--no-prewarp", o.noPrewarp, "Skip the landmark pre-warp (flow alone)");
  cmd->add_flag("--no-flow", o.noFlow, "Skip the flow (landmark pre-warp alone)");
  cmd->add_option("--passes", o.params.flowPasses, "Flow passes (later ones refine the residual)")
      ->check(CLI::Range(1, 8))->capture_default_str();
  cmd->add_option("--sharpen", o.params.sharpenAmount, "Over-sharpening amount of the flow inputs (0 = off)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--sharpen-sigma", o.params.sharpenSigma, "Over-sharpening scale, pixels")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--normalize-sigma", o.params.localNormalizeSigma,
                  "Local contrast normalisation of the flow inputs, pixels (0 = off)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--flow-max-size", o.params.flowMaxSize,
                  "Compute the flows at most this many pixels wide and upsample them (0 = full size; "
                  "2048 keeps a 4096 px scan in the 2-minute budget)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_flag("--scale-sigmas", o.params.scaleSigmasWithSize,
                "Scale the sharpening and normalisation sigmas by the scan size / 1024");
  cmd->add_option("--out", o.out, "Output folder");
  cmd->callback([cmd] {
    if (!cmd->get_subcommands().empty()) return;
    if (o.source.empty() || o.target.empty() || o.out.empty()) {
      exitCode() = reportError("correspond", Error::invalidInput("expected SOURCE TARGET --out DIR (or `ira correspond export`)"));
      return;
    }
    Status s = runCorrespond(o);
    exitCode() = s ? 0 : reportError("correspond", s.error());
  });

  static ExportOptions e;
  CLI::App* exp = cmd->add_subcommand("export", "Blendshapes on an artist mesh from corresponded scans (OBJ each + one glTF)");
  exp->add_option("shapes", e.shapes, "Folders written by `ira correspond` (position.exr in the target layout)")
      ->required()->check(CLI::ExistingDirectory);
  exp->add_option("--artist-mesh", e.artistMesh, "The artist mesh (OBJ) with UVs in the target scan's layout")
      ->required()->check(CLI::ExistingFile);
  exp->add_option("--neutral", e.neutral, "The neutral target scan folder (its position.exr)")->required()->check(CLI::ExistingDirectory);
  exp->add_option("--faces", e.faces, "FIRST:END artist faces looked up (others keep the neutral), or all")->capture_default_str();
  exp->add_option("--truth", e.truth,
                  "True meshes (OBJ, the artist mesh's vertex order), one per shape folder: reports each "
                  "shape's vertex error in mm and writes errors.json (synthetic scans carry mesh_true.obj)")
      ->check(CLI::ExistingFile);
  exp->add_option("--out", e.out, "Output folder")->required();
  exp->callback([] {
    Status s = runExport(e);
    exitCode() = s ? 0 : reportError("correspond export", s.error());
  });
}

}  // namespace ira::cli
