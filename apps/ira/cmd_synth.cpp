// `ira synth scans`: synthetic expression scans whose true correspondence is known.

#include "commands.h"
#include "data_locator.h"
#include "demo_format.h"
#include "ira/core/log.h"
#include "ira/face/synthetic_scan.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "report.h"
#include "synth_scans.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct SynthOptions {
  std::optional<fs::path> data;
  std::optional<fs::path> ict;
  bool builtIn = false;
  std::vector<std::string> expressions{"neutral", "jawOpen=0.7", "mouthSmile_L,mouthSmile_R",
                                       "browInnerUp_L,browInnerUp_R", "eyeSquint_L,eyeSquint_R"};
  int size = 1024;
  float amplitude = 0.02f;
  float noise = 1.0f;
  std::uint32_t seed = 1;
  bool leePerrySmith = false;
  fs::path out;
};

Status runSynthScans(const SynthOptions& o) {
  fs::path ictFolder;
  fs::path dataRoot;
  if (o.ict) {
    ictFolder = *o.ict;
  } else if (!o.builtIn) {
    const DataLocation location = locateData(o.data);
    if (location.how == "--data (missing)") return Error::notFound("data folder does not exist").inFile(location.root);
    dataRoot = location.root;
    std::error_code ec;
    if (!dataRoot.empty() && fs::exists(dataRoot / "ict-facekit" / "FaceXModel" / "generic_neutral_mesh.obj", ec)) {
      ictFolder = dataRoot / "ict-facekit";
    }
  }
  IRA_TRY_ASSIGN(Subject subject, loadSubject(ictFolder));
  logInfo("ira synth scans: {} expression scans of {} at {} px", o.expressions.size(), subject.description, o.size);
  SynthScansJob job;
  job.expressions = o.expressions;
  job.size = o.size;
  job.scan.distortionAmplitude = o.amplitude;
  job.scan.landmarkNoisePixels = o.noise;
  job.scan.seed = o.seed;
  job.out = o.out;
  IRA_TRY_ASSIGN(SynthScansResult result, writeSynthScans(subject, job));
  logInfo("ground truth self-consistency (position.exr at each face vertex's scan UV): mean {:.4f} mm, max {:.3f} mm, "
          "{:.1f}% within 0.05 mm", result.meanErrorMm, result.maxErrorMm, 100.0 * result.within005mm);

  if (o.leePerrySmith) {
    const fs::path albedoPath = dataRoot / "lee-perry-smith-head/away3d/head_diffuse.jpg";
    const fs::path normalPath = dataRoot / "lee-perry-smith-head/away3d/head_normals.jpg";
    IRA_TRY_ASSIGN(image::Image albedo, image::loadImage(albedoPath));
    IRA_TRY_ASSIGN(image::Image normal, image::loadImage(normalPath, {image::ColorSpace::kLinear}));
    face::SyntheticScanParams params = job.scan;
    params.size = o.size;
    const face::SyntheticScan scan = face::distortRealScan(image::resize(albedo, o.size, o.size),
                                                           image::resize(normal, o.size, o.size), params);
    IRA_TRY(face::saveSyntheticScan(o.out / "lee-perry-smith", scan));
    logInfo("wrote the Lee Perry-Smith maps under a known distortion to {}", (o.out / "lee-perry-smith").string());
  }
  logInfo("ira synth scans: {} folders in {} ({} kept from an earlier run)", result.folders.size(), o.out.string(), result.kept);
  return {};
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  static SynthOptions o;
  CLI::App* synth = app.add_subcommand("synth", "Synthetic data with known ground truth");
  synth->require_subcommand(1);
  CLI::App* scans = synth->add_subcommand(
      "scans", "Expression scans of the subject in per-scan UV layouts, with the true map to the canonical UVs");
  scans->add_option("--data", o.data, "Shared data folder (uses ict-facekit/ and lee-perry-smith-head/)");
  scans->add_option("--ict", o.ict, "The ict-facekit folder");
  scans->add_flag("--built-in", o.builtIn, "Use the built-in procedural head even when data is present");
  scans->add_option("--expressions", o.expressions,
                    "Space-separated scans, each a comma list of shapes with optional weights: jawOpen=0.6,mouthSmile_L")
      ->capture_default_str();
  scans->add_option("--size", o.size, "Scan and map size in texels")->check(CLI::Range(64, 8192))->capture_default_str();
  scans->add_option("--amplitude", o.amplitude, "UV distortion amplitude (UV units)")->check(CLI::Range(0.0, 0.1))->capture_default_str();
  scans->add_option("--noise", o.noise, "Landmark noise sigma, pixels")->check(CLI::NonNegativeNumber)->capture_default_str();
  scans->add_option("--seed", o.seed, "Random seed (distortion, noise, pores)")->capture_default_str();
  scans->add_flag("--lee-perry-smith", o.leePerrySmith, "Also write the real Lee Perry-Smith maps under a known distortion");
  scans->add_option("--out", o.out, "Output folder")->required();
  scans->callback([] {
    Status s = runSynthScans(o);
    exitCode() = s ? 0 : reportError("synth scans", s.error());
  });
}

}  // namespace ira::cli
