// `ira correspond SOURCE TARGET --out DIR`: Vuvuzela scan correspondence (notes lines 397-483):
// landmark pairs -> Delaunay affine pre-warp -> dense flow -> every source map in the target's
// UV layout. Reports the warp error against the ground truth when the scans are synthetic.

#include "commands.h"
#include "ira/core/log.h"
#include "ira/correspond/correspond_scans.h"
#include "ira/correspond/landmarks.h"
#include "ira/correspond/scan_io.h"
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
};

Status runCorrespond(const CorrespondOptions& o) {
  IRA_TRY_ASSIGN(correspond::ScanMaps source, correspond::loadScan(o.source));
  IRA_TRY_ASSIGN(correspond::ScanMaps target, correspond::loadScan(o.target));
  IRA_TRY_ASSIGN(std::vector<correspond::Landmark> sourceMarks,
                 correspond::readLandmarksJson(o.sourceLandmarks.value_or(o.source / "landmarks.json")));
  IRA_TRY_ASSIGN(std::vector<correspond::Landmark> targetMarks,
                 correspond::readLandmarksJson(o.targetLandmarks.value_or(o.target / "landmarks.json")));
  IRA_TRY_ASSIGN(correspond::LandmarkPairs pairs, correspond::pairLandmarks(sourceMarks, targetMarks));
  correspond::CorrespondParams params;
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

}  // namespace

void addCorrespondCommand(CLI::App& app) {
  static CorrespondOptions o;
  CLI::App* cmd = app.add_subcommand(
      "correspond", "Correspond a source scan to a target scan (landmarks, Delaunay pre-warp, dense flow)");
  cmd->add_option("source", o.source, "Source scan folder (albedo.exr, specular.exr, normal.exr, position.exr, mask.png)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("target", o.target, "Target scan folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--source-landmarks", o.sourceLandmarks, "Default: SOURCE/landmarks.json");
  cmd->add_option("--target-landmarks", o.targetLandmarks, "Default: TARGET/landmarks.json");
  cmd->add_option("--method", o.method, "Flow method (see `ira flow --help`)")->capture_default_str();
  cmd->add_flag("--no-prewarp", o.noPrewarp, "Skip the landmark pre-warp (flow alone)");
  cmd->add_flag("--no-flow", o.noFlow, "Skip the flow (landmark pre-warp alone)");
  cmd->add_option("--out", o.out, "Output folder")->required();
  cmd->callback([] {
    Status s = runCorrespond(o);
    exitCode() = s ? 0 : reportError("correspond", s.error());
  });
}

}  // namespace ira::cli
