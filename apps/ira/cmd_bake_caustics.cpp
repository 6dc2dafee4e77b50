#include "cmd_bake_caustics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ira/bake/eye_caustics.h"
#include "ira/bake/eye_caustics_io.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/face/eye_geometry.h"
#include "ira/face/eye_maps.h"
#include "ira/face/ict_facekit.h"

namespace ira::cli {
namespace {

struct CausticsOptions {
  std::string eye = "left";
  int slices = 16;
  int photons = 400;
  float maxInclinationDeg = 90.0f;
  float corneaRadius = -1.0f;  // < 0: measured / the analytic default
  float limbusRadius = -1.0f;
  float irisDepth = -1.0f;
  float pupilRadius = -1.0f;
  float corneaIndex = 1.376f;
};

CausticsOptions& options() {
  static CausticsOptions o;
  return o;
}

}  // namespace

void addBakeCausticsOptions(CLI::App& bake) {
  CausticsOptions& o = options();
  bake.add_option("--eye", o.eye, "caustics: the ICT eye measured, left or right (default left)")
      ->check(CLI::IsMember({"left", "right"}));
  bake.add_option("--slices", o.slices, "caustics: light inclinations K (default 16)")
      ->check(CLI::Range(2, 256));
  bake.add_option("--photons", o.photons, "caustics: photons per side of each slice's grid (default 400)")
      ->check(CLI::Range(1, 4096));
  bake.add_option("--max-inclination", o.maxInclinationDeg,
                  "caustics: the last slice's light inclination, degrees (default 90)")
      ->check(CLI::Range(1.0f, 179.0f));
  bake.add_option("--cornea-radius", o.corneaRadius, "caustics: cornea radius of curvature, cm");
  bake.add_option("--limbus-radius", o.limbusRadius, "caustics: limbus (visible iris) radius, cm");
  bake.add_option("--iris-depth", o.irisDepth, "caustics: iris plane below the cornea apex, cm");
  bake.add_option("--pupil-radius", o.pupilRadius, "caustics: pupil radius, cm");
  bake.add_option("--cornea-index", o.corneaIndex, "caustics: refractive index (default 1.376)")
      ->check(CLI::Range(1.0f, 3.0f));
}

Status runBakeCaustics(const std::filesystem::path& source, const std::filesystem::path& out,
                       const std::string& size) {
  const CausticsOptions& o = options();
  bake::EyeCausticsParams params;
  params.size = 64;
  if (!size.empty()) {
    std::istringstream in(size);
    if (!(in >> params.size) || !in.eof() || params.size < 2 || params.size > 1024) {
      return Error::invalidInput("--size '" + size + "': caustics maps are N x N, 2..1024")
          .atField("--size");
    }
  }
  params.inclinations = o.slices;
  params.photonsPerSide = o.photons;
  params.maxInclination = o.maxInclinationDeg * float(kPi) / 180.0f;
  if (out.extension() != ".exr") {
    return Error::invalidInput("caustics: --out must be an .exr file (the atlas)").atField("--out");
  }
  Progress progress("bake caustics", 3, "steps");  // eye measured, baked, written
  bake::AnalyticEye& eye = params.eye;
  if (source != "analytic") {
    face::IctLoadOptions load;
    load.identities = false;
    IRA_TRY_ASSIGN(const face::FaceModel kit, face::loadIctFaceKit(source, load));
    IRA_TRY_ASSIGN(const face::EyeGeometry g,
                   face::measureEyeGeometry(kit, kit.neutral.positions, o.eye == "left"));
    eye.corneaRadius = g.corneaRadius;
    eye.limbusRadius = g.limbusRadius;
    eye.irisDepth = g.apex - g.irisPlane;
    eye.pupilRadius = face::IrisMapParams{}.pupilFraction * g.limbusRadius;
    logInfo("bake caustics: {} eye of {}: cornea radius {:.3f} cm, limbus {:.3f} cm, iris {:.3f} "
            "cm below the apex", o.eye, source.string(), eye.corneaRadius, eye.limbusRadius,
            eye.irisDepth);
  }
  if (o.corneaRadius > 0.0f) eye.corneaRadius = o.corneaRadius;
  if (o.limbusRadius > 0.0f) eye.limbusRadius = o.limbusRadius;
  if (o.irisDepth > 0.0f) eye.irisDepth = o.irisDepth;
  if (o.pupilRadius >= 0.0f) eye.pupilRadius = o.pupilRadius;
  eye.corneaIndex = o.corneaIndex;
  if (!(eye.limbusRadius > 0.0f && eye.limbusRadius < eye.corneaRadius)) {
    return Error::invalidInput("caustics: need 0 < limbus radius < cornea radius").atField("--limbus-radius");
  }
  eye.irisDepth = std::max(eye.irisDepth, eye.capHeight());  // a flat iris at the limbus at least
  if (!(eye.pupilRadius >= 0.0f && eye.pupilRadius < eye.limbusRadius)) {
    return Error::invalidInput("caustics: need 0 <= pupil radius < limbus radius").atField("--pupil-radius");
  }
  progress.advance();
  const bake::EyeCausticsVolume volume = bake::bakeEyeCaustics(params);
  progress.advance();
  double worst = 0.0;
  for (const bake::EyeCausticsFlux& f : volume.flux) {
    if (f.entered <= 0.0) continue;
    const double booked = f.reflected + f.iris + f.wall + f.escaped + f.lost;
    worst = std::max(worst, std::abs(booked - f.entered) / f.entered);
  }
  IRA_TRY(bake::writeEyeCaustics(out, volume));
  progress.advance();
  progress.finish();
  logInfo("wrote {} ({} slices of {}^2, 0..{:.0f} degrees), {}, {}; bake {:.2f} s, flux booked "
          "to {:.2g}", out.string(), volume.slices.size(), volume.size, o.maxInclinationDeg,
          bake::causticsAmbientPath(out).filename().string(),
          bake::causticsMetadataPath(out).filename().string(), volume.seconds, worst);
  return {};
}

}  // namespace ira::cli
