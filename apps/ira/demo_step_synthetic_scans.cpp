// Demo step 6: synthetic expression scans with ground truth, in per-scan UV layouts, and the real
// Lee Perry-Smith maps under a known distortion: the inputs the correspondence stage is measured on.

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/timer.h"
#include "ira/face/synthetic_scan.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "synth_scans.h"

namespace ira::cli {
namespace {

// canonical_uv.exr as a picture: (u, v, 0) inside the mask, black outside.
image::Image canonicalUvPicture(const std::filesystem::path& scanDir) {
  Expected<image::Image> uv = image::loadImage(scanDir / "canonical_uv.exr");
  if (!uv || uv->channels() < 2) return {};
  image::Image picture(uv->width(), uv->height(), 3);
  for (int y = 0; y < uv->height(); ++y) {
    for (int x = 0; x < uv->width(); ++x) {
      picture.at(x, y, 0) = uv->at(x, y, 0);
      picture.at(x, y, 1) = uv->at(x, y, 1);
    }
  }
  return picture;
}

}  // namespace

Status runSyntheticScansStep(const DemoContext& context, DemoStepRecord& record) {
  const std::string dir = record.id + "/";
  const std::filesystem::path ict = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  IRA_TRY_ASSIGN(const Subject subject, loadSubject(ict.empty() ? std::filesystem::path() : ict.parent_path().parent_path()));
  SynthScansJob job;
  job.size = context.full ? 2048 : 1024;
  job.expressions = {"neutral", subject.model.expressionIndex("mouthSmile_L") >= 0 ? "jawOpen=0.6,mouthSmile_L=0.5" : "jawOpen=0.6"};
  job.out = context.out / record.id;
  Timer timer;
  IRA_TRY_ASSIGN(SynthScansResult result, writeSynthScans(subject, job));
  const double seconds = timer.seconds();
  for (const std::filesystem::path& folder : result.folders) {
    const std::string sub = dir + folder.filename().string() + "/";
    record.images.emplace_back(sub + "albedo.png", folder.filename().string() + ": scan albedo in its own UV layout");
    record.images.emplace_back(sub + "normal.png", folder.filename().string() + ": world-space normals");
    const image::Image uv = canonicalUvPicture(folder);
    if (!uv.empty()) {
      IRA_TRY(image::saveImage(context.out / (sub + "canonical_uv.png"), uv, {.colorSpace = image::ColorSpace::kLinear}));
      record.images.emplace_back(sub + "canonical_uv.png", folder.filename().string() + ": ground truth, the canonical UV each texel shows (u red, v green)");
    }
    record.files.emplace_back(sub + "landmarks.json", "68 landmarks with pixel noise and their true positions");
  }
  const std::filesystem::path lpsAlbedo = context.asset("lee-perry-smith-head/away3d/head_diffuse.jpg");
  const std::filesystem::path lpsNormal = context.asset("lee-perry-smith-head/away3d/head_normals.jpg");
  if (!lpsAlbedo.empty() && !lpsNormal.empty()) {
    IRA_TRY_ASSIGN(image::Image albedo, image::loadImage(lpsAlbedo));
    IRA_TRY_ASSIGN(image::Image normal, image::loadImage(lpsNormal, {image::ColorSpace::kLinear}));
    face::SyntheticScanParams params;
    params.size = job.size;
    const face::SyntheticScan scan = face::distortRealScan(image::resize(albedo, job.size, job.size),
                                                           image::resize(normal, job.size, job.size), params);
    IRA_TRY(face::saveSyntheticScan(context.out / (dir + "lee-perry-smith"), scan));
    record.images.emplace_back(dir + "lee-perry-smith/albedo.png", "Lee Perry-Smith albedo under a known smooth distortion");
  }
  record.summary = "Synthetic scans of " + subject.description + ": the posed face and its expression skin maps "
                   "rasterised into a per-scan UV layout that differs from the canonical one by a smooth random "
                   "bijective distortion (as light-stage scans of different expressions do), with albedo, specular, "
                   "normal and position maps, landmarks with pixel noise, and the ground-truth map back to the "
                   "canonical UVs. The real Lee Perry-Smith maps get the same treatment.";
  record.numbers = {
      {"scans", std::to_string(result.folders.size()) + " at " + std::to_string(job.size) + " px"},
      {"time", fixed(seconds, 2, "s")},
      {"ground truth check: position.exr at each face vertex's scan UV",
       "mean " + fixed(result.meanErrorMm, 4, "mm") + ", max " + fixed(result.maxErrorMm, 3, "mm") + ", " +
           fixed(100.0 * result.within005mm, 1, "% within 0.05 mm")},
  };
  return {};
}

}  // namespace ira::cli
