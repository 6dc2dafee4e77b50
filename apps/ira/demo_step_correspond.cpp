// Demo step 8: Vuvuzela correspondence (notes 397-483) of the expression scan onto the neutral
// scan from step 6, against the ground truth, with OpenCV's flow alone as the baseline.

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/correspond/correspond_scans.h"
#include "ira/correspond/scan_io.h"
#include "scan_truth.h"

namespace ira::cli {

Status runCorrespondStep(const DemoContext& context, DemoStepRecord& record) {
  const std::string dir = record.id + "/";
  const std::filesystem::path scans = context.out / "06-synthetic-scans";
  std::filesystem::path expression;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scans, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.rfind("jawOpen", 0) == 0) expression = entry.path();
  }
  if (expression.empty()) return Error::notFound("no expression scan from step 06").inFile(scans);
  IRA_TRY_ASSIGN(correspond::ScanMaps source, correspond::loadScan(expression));
  IRA_TRY_ASSIGN(correspond::ScanMaps target, correspond::loadScan(scans / "neutral"));
  IRA_TRY_ASSIGN(auto sourceMarks, correspond::readLandmarksJson(expression / "landmarks.json"));
  IRA_TRY_ASSIGN(auto targetMarks, correspond::readLandmarksJson(scans / "neutral" / "landmarks.json"));
  IRA_TRY_ASSIGN(correspond::LandmarkPairs pairs, correspond::pairLandmarks(sourceMarks, targetMarks));
  IRA_TRY_ASSIGN(std::optional<ScanTruth> sourceTruth, readScanTruth(expression));
  IRA_TRY_ASSIGN(std::optional<ScanTruth> targetTruth, readScanTruth(scans / "neutral"));
  if (!sourceTruth || !targetTruth) return Error::notFound("synthetic scans without ground truth").inFile(scans);

  // Baseline: OpenCV's best flow alone, with its defaults, no pre-warp, masks, pins or sharpening.
  correspond::CorrespondParams baseline;
  baseline.flow = flow::ComputeFlowParams{};
  baseline.usePrewarp = false;
  baseline.paintMasks = false;
  baseline.rasterisePins = false;
  baseline.sharpenAmount = 0.0f;
  IRA_TRY_ASSIGN(correspond::CorrespondResult plain, correspond::correspondScans(source, target, pairs, baseline));
  IRA_TRY_ASSIGN(correspond::CorrespondResult full, correspond::correspondScans(source, target, pairs, {}));
  const auto score = [&](const correspond::CorrespondResult& r) {
    return correspond::warpErrorAgainstTruth(r.displacement, targetTruth->canonicalUv, sourceTruth->distortion, target.mask);
  };
  const correspond::WarpError plainError = score(plain);
  const correspond::WarpError fullError = score(full);
  IRA_TRY(correspond::saveCorrespondResult(context.out / (dir + "result"), full));
  for (const auto& [file, caption] : {std::pair{"albedo.png", "the expression scan's albedo warped into the neutral's layout"},
                                      std::pair{"difference.png", "|warped - neutral| albedo"},
                                      std::pair{"confidence.png", "NCC confidence of the correspondence"}}) {
    record.images.emplace_back(dir + "result/" + file, caption);
  }
  record.summary = "Corresponded " + expression.filename().string() + " onto the neutral scan: Delaunay pre-warp "
                   "from the 68 noisy landmarks, dense flow between the over-sharpened albedos with masks and pins, the "
                   "composed warp applied to every map. Scored against the synthetic ground truth, with OpenCV's "
                   "DIS-variational flow alone as the baseline.";
  record.numbers = {
      {"Ira correspondence", "mean " + fixed(fullError.mean, 3, "texels") + ", p99 " + fixed(fullError.p99, 2, "texels") +
                                 ", " + fixed(full.seconds, 2, "s")},
      {"OpenCV DIS-variational alone", "mean " + fixed(plainError.mean, 3, "texels") + ", p99 " +
                                           fixed(plainError.p99, 2, "texels")},
      {"ratio (Ira / baseline, mean)", fixed(fullError.mean / std::max(plainError.mean, 1e-9), 2)},
      {"texels scored", withThousands(fullError.pixels)},
  };
  return {};
}

}  // namespace ira::cli
