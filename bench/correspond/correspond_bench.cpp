// Correspondence speed (issue 9 bench goals): the interactive Update (preview mode at 1024^2)
// under 2 s and a full 4096^2 correspondence (pre-warp, flow, five maps warped) under 2 minutes,
// on 2 cores. Prints the time per step and, for synthetic scans (canonical_uv.exr), the warp error
// against the ground truth, so the preview's accuracy cost is measured with its time.
//   ira_bench_correspond SOURCE_SCAN TARGET_SCAN [--mode full|preview|both] [--size N]
//                        [--runs R] [--json FILE] [--flow-max-size 2048]
// --size N resizes both scans (and landmarks) to N x N first (not timed: the tool keeps them).
// Diagnostics: --error-map E.exr (per-texel warp error), --vertex-csv V.csv (per-vertex error
// with --vertex-error), --pin ID... (pin landmarks), --set key=value (one CorrespondParams field).
// Scans: `ira synth scans --size 4096 --expressions neutral jawOpen --out S`.
#include <algorithm>
#include <cstdio>
#include <random>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/core/timer.h"
#include "ira/correspond/blendshape_export.h"
#include "ira/correspond/correspond_preview.h"
#include "ira/correspond/correspond_scans.h"
#include "ira/correspond/landmarks.h"
#include "ira/correspond/scan_io.h"
#include "ira/flow/noise_estimate.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "ira/mesh/obj_io.h"
#include "scan_truth.h"

namespace {
namespace fs = std::filesystem;
using namespace ira;

struct Row {
  std::string mode;
  int size = 0;
  double seconds = 0;  // best of the runs
  correspond::CorrespondResult::Timings timings;
  double meanTexels = -1, p99Texels = -1;
  double meanMm = -1, p99Mm = -1, maxMm = -1;  // exported blendshape vs the true mesh (--vertex-error)
};

// The blendshape of the corresponded position map on the target's artist mesh against the true
// expression mesh (as `ira correspond export --truth`): mean, p99 and max vertex error in mm.
void vertexError(const correspond::ScanMaps& target, const correspond::CorrespondResult& result, const mesh::Mesh& artist,
                 const mesh::Mesh& truth, std::size_t faceEnd, Row& row, const std::optional<fs::path>& dump) {
  correspond::ExportParams params;
  params.faceEnd = faceEnd;
  auto shape = correspond::exportBlendshape(artist, target.position, result.warped.position, "shape", params);
  if (!shape.ok()) {
    std::cerr << "export: " << shape.error().message() << "\n";
    return;
  }
  std::vector<Vec3f> p = artist.positions;
  for (std::size_t i = 0; i < shape->delta.vertices.size(); ++i) p[shape->delta.vertices[i]] += shape->delta.offsets[i];
  std::vector<double> e;
  std::string csv = "vertex,error_mm\n";
  for (std::size_t v = 0; v < p.size(); ++v) {
    if (!shape->lookedUp[v]) continue;
    e.push_back(10.0 * double((p[v] - truth.positions[v]).norm()));
    csv += std::to_string(v) + "," + std::to_string(e.back()) + "\n";
  }
  if (dump) (void)writeTextAtomic(*dump, csv);
  if (e.empty()) return;
  std::sort(e.begin(), e.end());
  double sum = 0;
  for (double x : e) sum += x;
  row.meanMm = sum / double(e.size());
  row.p99Mm = e[std::min(e.size() - 1, std::size_t(0.99 * double(e.size())))];
  row.maxMm = e.back();
}

template <class T>
T orDie(Expected<T> e, const std::string& what) {
  if (!e.ok()) {
    std::cerr << "ira_bench_correspond: " << what << ": " << e.error().message() << "\n";
    std::exit(1);
  }
  return std::move(*e);
}

// Experiments on the full mode: --variant NAME.
void applyVariant(const std::string& v, correspond::CorrespondParams& p) {
  if (v.empty()) return;
  if (v == "occlusion-fill") {
    p.occlusionFill.enabled = true;
  } else if (v == "occlusion-fill-wide") {
    p.occlusionFill.enabled = true;
    p.occlusionFill.dilation = 24.0f;
  } else if (v == "occlusion-paint") {
    p.occlusionFill.enabled = true;
    p.occlusionFill.fill = false;
  } else if (v == "opencv-alone") {  // the best OpenCV flow alone: raw albedo, no pre-warp, masks, pins
    p = correspond::CorrespondParams{};
    p.flow.backend = flow::FlowParams{};  // DIS variational at finest scale 0, OpenCV's settings
    p.usePrewarp = false;
    p.paintMasks = false;
    p.rasterisePins = false;
    p.sharpenAmount = 0.0f;
    p.localNormalizeSigma = 0.0f;
    p.flowPasses = 1;
    p.textureFill = 0.0f;  // none of Ira's fills either
    p.consistencyFill = false;
  } else if (v == "deepflow-alone") {
    applyVariant("opencv-alone", p);
    p.flow.backend.method = flow::FlowMethod::kDeepFlow;
  } else if (v == "mild-sharpen") {  // for real photographs (JPEG): less over-sharpening, no normalisation
    p.sharpenAmount = 1.0f;
    p.sharpenSigma = 1.5f;
    p.localNormalizeSigma = 0.0f;
  } else if (v == "no-normalize") {
    p.localNormalizeSigma = 0.0f;
  } else if (v == "no-prewarp") {
    p.usePrewarp = false;
  } else if (v == "deepflow-mild") {  // Ira's pipeline (pre-warp, masks, pins) with DeepFlow, mild sharpening
    applyVariant("mild-sharpen", p);
    p.flow.backend.method = flow::FlowMethod::kDeepFlow;
    p.flowPasses = 1;
  } else if (v == "prewarp-only") {
    p.useFlow = false;
  } else if (v == "one-pass") {
    p.flowPasses = 1;
  } else {
    std::cerr << "unknown --variant " << v << "\n";
    std::exit(2);
  }
}

// --set key=value (after --variant): one CorrespondParams field.
void applySetting(const std::string& kv, correspond::CorrespondParams& p) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos) {
    std::cerr << "--set needs key=value: " << kv << "\n";
    std::exit(2);
  }
  const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
  const float f = std::strtof(v.c_str(), nullptr);
  if (k == "sharpenAmount") p.sharpenAmount = f;
  else if (k == "sharpenSigma") p.sharpenSigma = f;
  else if (k == "localNormalizeSigma") p.localNormalizeSigma = f;
  else if (k == "noiseCoring") p.noiseCoring = f;
  else if (k == "noiseFloor") p.noiseFloor = f;
  else if (k == "flowPasses") p.flowPasses = int(f);
  else if (k == "alpha") p.flow.backend.disVariationalAlpha = f;
  else if (k == "iterations") p.flow.backend.disVariationalIterations = int(f);
  else if (k == "usePrewarp") p.usePrewarp = f != 0.0f;
  else if (k == "textureFill") p.textureFill = f;
  else if (k == "consistencyFill") p.consistencyFill = f != 0.0f;
  else if (k == "borderPoints") p.prewarp.borderPointsPerEdge = int(f);
  else if (k == "method") {
    const auto m = flow::parseFlowMethod(v);
    if (!m) {
      std::cerr << "--set method: unknown " << v << "\n";
      std::exit(2);
    }
    p.flow.backend.method = *m;
  } else {
    std::cerr << "unknown --set key " << k << "\n";
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Correspondence timings: full and preview mode"};
  fs::path sourceDir, targetDir;
  std::string mode = "both";
  int size = 0, runs = 1;
  std::optional<fs::path> jsonPath;
  int flowMaxSize = -1;
  bool vertexErrors = false;
  std::size_t faceEnd = 9230;  // ICT "Face" faces [0, 9230)
  std::string variant;
  int gridLandmarks = 0;
  std::optional<fs::path> errorMapPath, vertexCsvPath;
  std::vector<std::string> settings;
  std::vector<int> pinIds;
  app.add_option("source", sourceDir, "Source scan folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("target", targetDir, "Target scan folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--mode", mode, "full, preview or both")->check(CLI::IsMember({"full", "preview", "both"}));
  app.add_option("--size", size, "Resize both scans to N x N first (0 = as stored)")->check(CLI::NonNegativeNumber);
  app.add_option("--runs", runs, "Runs per mode (best time kept)")->check(CLI::Range(1, 20));
  app.add_option("--json", jsonPath, "Write the rows as JSON");
  app.add_flag("--vertex-error", vertexErrors,
               "Full mode: export the blendshape onto TARGET/mesh_in_scan_layout.obj and compare with SOURCE/mesh_true.obj");
  app.add_option("--faces", faceEnd, "--vertex-error: artist faces [0, N) looked up")->capture_default_str();
  app.add_option("--variant", variant, "Full mode: a named change of CorrespondParams (see the source)");
  app.add_option("--grid-landmarks", gridLandmarks,
                 "Synthetic scans without landmarks (Lee Perry-Smith): N x N user-like points from the ground "
                 "truth (canonical UV grid over [0.2, 0.8]^2 through each scan's distortion, 1 px noise)");
  app.add_option("--pin", pinIds, "Landmark ids to pin (black dots in both flow inputs, as an artist marks them)");
  app.add_option("--set", settings, "key=value of CorrespondParams (both modes; after --variant in full mode; see applySetting)");
  app.add_option("--error-map", errorMapPath, "Full mode, synthetic scans: write the per-texel warp error (texels) as EXR");
  app.add_option("--vertex-csv", vertexCsvPath, "--vertex-error: write the per-vertex error (mm) as CSV");
  app.add_option("--flow-max-size", flowMaxSize, "Full mode: CorrespondParams::flowMaxSize (0 = flows at full size; default: the params default, 2048)");
  CLI11_PARSE(app, argc, argv);

  Timer load;
  correspond::ScanMaps source = orDie(correspond::loadScan(sourceDir), "source");
  correspond::ScanMaps target = orDie(correspond::loadScan(targetDir), "target");
  auto sourceTruth = orDie(cli::readScanTruth(sourceDir), "truth");
  auto targetTruth = orDie(cli::readScanTruth(targetDir), "truth");
  std::vector<correspond::Landmark> sm, tm;
  if (gridLandmarks > 0) {
    if (!sourceTruth || !targetTruth) {
      std::cerr << "ira_bench_correspond: --grid-landmarks needs synthetic scans (canonical_uv.exr)\n";
      return 1;
    }
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    const int w = target.albedo.width(), h = target.albedo.height();
    for (int j = 0; j < gridLandmarks; ++j) {
      for (int i = 0; i < gridLandmarks; ++i) {
        const Vec2f c(0.2f + 0.6f * float(i) / float(std::max(1, gridLandmarks - 1)),
                      0.2f + 0.6f * float(j) / float(std::max(1, gridLandmarks - 1)));
        const Vec2f s = sourceTruth->distortion.apply(c), t = targetTruth->distortion.apply(c);
        const Vec2f sp(s.x() * float(w) + noise(rng), (1.0f - s.y()) * float(h) + noise(rng));
        const Vec2f tp(t.x() * float(w) + noise(rng), (1.0f - t.y()) * float(h) + noise(rng));
        const int id = j * gridLandmarks + i;
        sm.push_back({id, sp, false});
        tm.push_back({id, tp, false});
      }
    }
  } else {
    sm = orDie(correspond::readLandmarksJson(sourceDir / "landmarks.json"), "landmarks");
    tm = orDie(correspond::readLandmarksJson(targetDir / "landmarks.json"), "landmarks");
  }
  correspond::LandmarkPairs pairs = orDie(correspond::pairLandmarks(sm, tm), "pairs");
  for (std::size_t i = 0; i < pairs.ids.size(); ++i) {
    if (std::find(pinIds.begin(), pinIds.end(), pairs.ids[i]) != pinIds.end()) pairs.pinned[i] = true;
  }
  const int stored = target.albedo.width();
  if (size > 0 && size != stored) {
    source = correspond::resizeScan(source, size);
    target = correspond::resizeScan(target, size);
    pairs = correspond::scaleLandmarkPairs(pairs, stored, size);
    if (targetTruth) targetTruth->canonicalUv = image::resize(targetTruth->canonicalUv, size, size, image::Interpolation::kBilinear);
  }
  std::printf("loaded %d^2 scans in %.1f s (not timed below); albedo noise sigma (Immerkaer MAD) source %.5f target %.5f\n",
              target.albedo.width(), load.seconds(), flow::estimateNoiseSigma(source.albedo, source.mask),
              flow::estimateNoiseSigma(target.albedo, target.mask));

  mesh::Mesh artist, truthMesh;
  if (vertexErrors) {
    artist = orDie(mesh::readObj(targetDir / "mesh_in_scan_layout.obj"), "artist mesh");
    truthMesh = orDie(mesh::readObj(sourceDir / "mesh_true.obj"), "true mesh");
  }
  std::vector<std::string> modes;
  if (mode != "preview") modes.push_back("full");
  if (mode != "full") modes.push_back("preview");
  std::vector<Row> rows;
  for (const std::string& m : modes) {
    correspond::CorrespondParams params = m == "full" ? correspond::CorrespondParams{} : correspond::previewCorrespondParams();
    if (m == "full" && flowMaxSize >= 0) params.flowMaxSize = flowMaxSize;
    if (m == "full") applyVariant(variant, params);
    for (const std::string& kv : settings) applySetting(kv, params);
    Row row;
    row.mode = m;
    row.size = target.albedo.width();
    row.seconds = 1e30;
    for (int r = 0; r < runs; ++r) {
      const correspond::CorrespondResult result = orDie(correspond::correspondScans(source, target, pairs, params), m);
      if (result.seconds < row.seconds) {
        row.seconds = result.seconds;
        row.timings = result.timings;
      }
      if (r == 0 && vertexErrors && m == "full") vertexError(target, result, artist, truthMesh, faceEnd, row, vertexCsvPath);
      if (r == 0 && sourceTruth && targetTruth) {
        const correspond::WarpError e = correspond::warpErrorAgainstTruth(result.displacement, targetTruth->canonicalUv,
                                                                          sourceTruth->distortion, target.mask);
        row.meanTexels = e.mean;
        row.p99Texels = e.p99;
        if (errorMapPath && m == "full") {
          const image::Image& d = result.displacement;
          image::Image err(d.width(), d.height(), 1);
          for (int y = 0; y < d.height(); ++y) {
            for (int x = 0; x < d.width(); ++x) {
              if (!target.mask.empty() && target.mask.at(x, y) < 0.5f) continue;
              const Vec2f c(targetTruth->canonicalUv.at(x, y, 0), targetTruth->canonicalUv.at(x, y, 1));
              const Vec2f s = sourceTruth->distortion.apply(c);
              const float tx = s.x() * float(d.width()), ty = (1.0f - s.y()) * float(d.height());
              err.at(x, y) = std::hypot(float(x) + 0.5f + d.at(x, y, 0) - tx, float(y) + 0.5f + d.at(x, y, 1) - ty);
            }
          }
          const Status st = image::saveImage(*errorMapPath, err);
          if (!st.ok()) std::cerr << "error map: " << st.error().message() << "\n";
        }
      }
    }
    const auto& t = row.timings;
    std::printf("%-8s %5d^2  %7.2f s  (prewarp %.2f, flow inputs %.2f, flow %.2f, warps %.2f, confidence %.2f)  "
                "warp error mean %.3f p99 %.2f texels\n",
                m.c_str(), row.size, row.seconds, t.prewarp, t.flowInputs, t.flow, t.warp, t.confidence, row.meanTexels,
                row.p99Texels);
    if (row.meanMm >= 0) std::printf("         vertex error mean %.4f p99 %.3f max %.2f mm\n", row.meanMm, row.p99Mm, row.maxMm);
    std::fflush(stdout);
    rows.push_back(row);
  }
  if (jsonPath) {
    nlohmann::json j = {{"version", 1}, {"source", sourceDir.string()}, {"target", targetDir.string()}, {"rows", nlohmann::json::array()}};
    for (const Row& r : rows) {
      j["rows"].push_back({{"mode", r.mode}, {"size", r.size}, {"seconds", r.seconds},
                           {"prewarp", r.timings.prewarp}, {"flowInputs", r.timings.flowInputs}, {"flow", r.timings.flow},
                           {"warp", r.timings.warp}, {"confidence", r.timings.confidence},
                           {"warpMeanTexels", r.meanTexels}, {"warpP99Texels", r.p99Texels},
                           {"meanMm", r.meanMm}, {"p99Mm", r.p99Mm}, {"maxMm", r.maxMm}});
    }
    const Status s = writeTextAtomic(*jsonPath, j.dump(2) + "\n");
    if (!s.ok()) {
      std::cerr << "ira_bench_correspond: " << s.error().message() << "\n";
      return 1;
    }
  }
  return 0;
}
