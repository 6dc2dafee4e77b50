// `ira face info` and `ira face pose`: the ICT-FaceKit rig and ARKit-style performances.

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "data_locator.h"
#include "demo_format.h"
#include "ira/core/cancel.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/face/arkit_mapping.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/performance_animation.h"
#include "ira/face/performance_csv.h"
#include "ira/face/performance_pose.h"
#include "ira/face/resample.h"
#include "ira/mesh/obj_io.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct FaceOptions {
  std::optional<fs::path> data;
  std::optional<fs::path> ict;
  fs::path performance;
  std::optional<fs::path> mapping;
  std::string frames = "all";
  double fps = 0;
  fs::path out;
};

Expected<fs::path> ictFolder(const FaceOptions& o) {
  if (o.ict) return *o.ict;
  const DataLocation location = locateData(o.data);
  if (location.root.empty() || location.how == "--data (missing)") {
    return Error::notFound("no ICT-FaceKit folder: give --ict DIR, --data DIR or set $IRA_DATA");
  }
  return location.root / "ict-facekit";
}

// "A:B" (B exclusive), "A:" or "all" -> [begin, end) clamped to count.
Expected<std::pair<int, int>> parseFrames(const std::string& text, int count) {
  if (text == "all") return std::pair{0, count};
  const auto colon = text.find(':');
  if (colon == std::string::npos) return Error::invalidInput("expected FIRST:END, FIRST: or all, got '" + text + "'").atField("--frames");
  try {
    const int begin = colon == 0 ? 0 : std::stoi(text.substr(0, colon));
    const int end = colon + 1 >= text.size() ? count : std::stoi(text.substr(colon + 1));
    if (begin < 0 || end <= begin) return Error::invalidInput("empty or negative frame range '" + text + "'").atField("--frames");
    return std::pair{std::min(begin, count), std::min(end, count)};
  } catch (const std::exception&) {
    return Error::invalidInput("expected integers in FIRST:END, got '" + text + "'").atField("--frames");
  }
}

Status faceInfo(const FaceOptions& o) {
  IRA_TRY_ASSIGN(fs::path root, ictFolder(o));
  IRA_TRY_ASSIGN(face::FaceModel model, face::loadIctFaceKit(root));
  const face::BlendshapeRig rig(model);
  std::cout << root.string() << "\n"
            << "  neutral: " << withThousands(model.vertexCount()) << " vertices, "
            << withThousands(model.neutral.faceCount()) << " faces (cm)\n"
            << "  expressions: " << model.expressionNames.size() << "\n   ";
  for (const std::string& name : model.expressionNames) std::cout << " " << name;
  std::cout << "\n  identities: " << model.identityNames.size() << "\n"
            << "  landmarks: " << model.landmarks68.size() << " (Multi-PIE 68)\n"
            << "  rigid vertices: " << withThousands(model.rigidVertices.size()) << "\n"
            << "  eye centres (cm): left " << fixed(rig.leftEye().centre.x(), 3) << " " << fixed(rig.leftEye().centre.y(), 3)
            << " " << fixed(rig.leftEye().centre.z(), 3) << " r " << fixed(rig.leftEye().radius, 3)
            << ", right " << fixed(rig.rightEye().centre.x(), 3) << " " << fixed(rig.rightEye().centre.y(), 3) << " "
            << fixed(rig.rightEye().centre.z(), 3) << " r " << fixed(rig.rightEye().radius, 3) << "\n"
            << "  parts:\n";
  for (const face::GeometryPart& p : model.parts) {
    std::printf("    %-22s vertices [%u, %u)  faces [%u, %u)\n", p.name.c_str(), p.vertexBegin, p.vertexEnd,
                p.faceBegin, p.faceEnd);
  }
  return {};
}

Status facePose(const FaceOptions& o) {
  IRA_TRY_ASSIGN(fs::path root, ictFolder(o));
  IRA_TRY_ASSIGN(face::Performance performance, face::readPerformanceCsv(o.performance));
  if (o.fps > 0) performance = face::resample(performance, o.fps);
  face::ArkitMapping mapping = face::defaultIctMapping();
  if (o.mapping) {
    IRA_TRY_ASSIGN(mapping, face::loadArkitMapping(*o.mapping));
  }
  IRA_TRY_ASSIGN(auto range, parseFrames(o.frames, performance.frameCount()));
  IRA_TRY_ASSIGN(face::FaceModel model, face::loadIctFaceKit(root));
  const face::BlendshapeRig rig(model);
  IRA_TRY_ASSIGN(face::MappedPerformance mapped, face::mapToRig(performance, mapping, rig.shapeNames()));

  const Vec3f pivot = face::headPivot(model);

  mesh::Mesh frameMesh = model.neutral;
  face::RigPose pose;
  std::vector<Vec3f> positions;
  int written = 0;
  int kept = 0;
  Progress progress("pose", static_cast<std::size_t>(range.second - range.first), "frames");
  for (int f = range.first; f < range.second; ++f) {
    if (cancelRequested()) return Error::cancelled("interrupted after " + std::to_string(written) + " frames; rerun to resume");
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.obj", f);
    const fs::path path = o.out / name;
    std::error_code ec;
    if (fs::exists(path, ec)) {  // written atomically by an earlier run: complete
      ++kept;
      progress.advance();
      continue;
    }
    face::poseFromPerformance(performance, mapped, f, pivot, pose);
    rig.evaluate(pose, positions);
    frameMesh.positions = positions;
    IRA_TRY(mesh::writeObj(path, frameMesh));
    ++written;
    progress.advance();
  }
  progress.finish();
  const face::MorphAnimation animation = face::makePerformanceAnimation(model, performance, mapped, range.first, range.second);
  IRA_TRY(face::writeMorphAnimationGltf(o.out / "performance.glb", animation));
  logInfo("ira face pose: {} frames written to {} ({} kept from an earlier run), and performance.glb "
          "(morph targets + animation)", written, o.out.string(), kept);
  return {};
}

}  // namespace

void addFaceCommand(CLI::App& app) {
  static FaceOptions o;
  CLI::App* face = app.add_subcommand("face", "The face rig: ICT-FaceKit model and ARKit-style performances");
  face->require_subcommand(1);
  for (CLI::App* sub : {face->add_subcommand("info", "Expressions, identities, parts, landmarks of the ICT-FaceKit model"),
                        face->add_subcommand("pose", "Pose the rig through a performance CSV; writes one OBJ per frame and a glTF animation")}) {
    sub->add_option("--data", o.data, "Shared data folder (holds ict-facekit/)");
    sub->add_option("--ict", o.ict, "The ict-facekit folder itself");
  }
  CLI::App* info = face->get_subcommand("info");
  info->callback([] {
    Status s = faceInfo(o);
    exitCode() = s ? 0 : reportError("face info", s.error());
  });
  CLI::App* pose = face->get_subcommand("pose");
  pose->add_option("--performance", o.performance, "ARKit-style CSV (Live Link Face layout)")->required()->check(CLI::ExistingFile);
  pose->add_option("--mapping", o.mapping, "JSON table mapping ARKit names to rig shapes (default: libs/face/data/arkit_to_ict.json)");
  pose->add_option("--frames", o.frames, "FIRST:END (END exclusive), FIRST:, or all")->capture_default_str();
  pose->add_option("--fps", o.fps, "Resample the performance to this frame rate first");
  pose->add_option("--out", o.out, "Output folder for frame_NNNNN.obj")->required();
  pose->callback([] {
    Status s = facePose(o);
    exitCode() = s ? 0 : reportError("face pose", s.error());
  });
}

}  // namespace ira::cli
