// `ira capture transfer GRAPH_DIR --tracked DIR --out DIR`: detail transfer (notes 704-716,
// capture/detail_transfer.h) of a tracked performance: per-frame per-vertex weights of every
// static pose and per-frame albedo and displacement maps blended from the static poses' maps.
// The tracked positions are read in the ground-truth layout (capture/ground_truth.h: truth.json +
// positions.f32, F x V x 3 float32); without --tracked, the capture's own ground truth is used
// (a synthetic capture's "perfect tracking"). Static maps: the synthetic capture's procedural skin
// maps in each pose's expression variant (real scans' maps have no reader yet).
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "data_locator.h"
#include "ira/capture/detail_transfer.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/core/atomic_file.h"
#include "ira/core/progress.h"
#include "ira/face/ict_facekit.h"
#include "ira/image/image_io.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct TransferOptions {
  fs::path graph;
  std::optional<fs::path> tracked;
  fs::path out;
  std::optional<fs::path> data;
  bool allViews = false;
  float scale = 1.0f;
  int mapSize = 256;
  int seed = 1;
};

Status runTransfer(const TransferOptions& o) {
  IRA_TRY_ASSIGN(const capture::FlowGraph graph, capture::loadFlowGraph(fs::is_directory(o.graph) ? o.graph / "graph.json" : o.graph));
  IRA_TRY_ASSIGN(const capture::Capture cap, capture::loadCapture(graph.capture));
  fs::path truthFile = cap.groundTruth;
  if (o.tracked) truthFile = fs::is_directory(*o.tracked) ? *o.tracked / "truth.json" : *o.tracked;
  if (truthFile.empty()) return Error::invalidInput("the capture has no ground truth; give --tracked").atField("tracked");
  IRA_TRY_ASSIGN(const capture::GroundTruth tracked, capture::loadGroundTruth(truthFile));
  const DataLocation location = locateData(o.data);
  if (location.root.empty()) return Error::invalidInput("no data folder with ict-facekit/ found").atField("data");
  face::IctLoadOptions load;
  load.identities = false;
  IRA_TRY_ASSIGN(const face::FaceModel model, face::loadIctFaceKit(location.root / "ict-facekit", load));
  if (tracked.vertexCount != int(model.vertexCount())) {
    return Error::invalidInput("tracked positions have " + std::to_string(tracked.vertexCount) +
                               " vertices, the ICT-FaceKit mesh " + std::to_string(model.vertexCount()))
        .inFile(truthFile);
  }
  capture::DetailTransferParams params;
  if (o.allViews) {
    for (int v = 0; v < cap.viewCount(); ++v) params.views.push_back(v);
  }
  params.scale = o.scale;
  params.cacheDir = o.out / "flows";
  IRA_TRY_ASSIGN(capture::DetailTransfer transfer, capture::DetailTransfer::open(cap, params));
  IRA_TRY_ASSIGN(const std::vector<capture::DetailMaps> statics,
                 capture::syntheticStaticDetailMaps(model, cap, o.mapSize, std::uint32_t(o.seed)));
  const face::GeometryPart* facePart = model.part("Face");
  mesh::UvRasterParams rasterParams;
  rasterParams.faceBegin = facePart->faceBegin;
  rasterParams.faceEnd = facePart->faceEnd;
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(model.neutral, o.mapSize, o.mapSize, rasterParams);
  const capture::PartMesh occluder = capture::extractParts(model, capture::syntheticCaptureParts());
  const int frames = std::min(cap.frameCount, tracked.frameCount);
  Progress progress("detail transfer", std::size_t(frames), "frames");
  for (int f = 0; f < frames; ++f) {
    char name[64];
    std::snprintf(name, sizeof(name), "%05d", f);
    IRA_TRY_ASSIGN(const std::vector<Vec3f> positions, capture::readTruthPositions(tracked, f));
    IRA_TRY_ASSIGN(const capture::FrameDetailWeights w, transfer.frameWeights(f, positions, occluder));
    IRA_TRY(writeTextAtomic(o.out / "weights" / (std::string("frame_") + name + ".f32"),
                            std::string_view(reinterpret_cast<const char*>(w.weights.data()), w.weights.size() * sizeof(float))));
    const capture::DetailMaps maps = capture::blendDetailMaps(model.neutral, raster, w, statics);
    IRA_TRY(image::saveImage(o.out / "maps" / (std::string("albedo_") + name + ".exr"), maps.albedo));
    IRA_TRY(image::saveImage(o.out / "maps" / (std::string("displacement_") + name + ".exr"), maps.displacement));
    progress.advance();
  }
  progress.finish();
  nlohmann::json index = {{"version", 1},
                          {"capture", cap.folder.generic_string()},
                          {"tracked", truthFile.generic_string()},
                          {"frame_count", frames},
                          {"vertex_count", model.vertexCount()},
                          {"map_size", o.mapSize},
                          {"weights", "weights/frame_%05d.f32 (poses x vertices float32, pose-major, little-endian)"},
                          {"albedo", "maps/albedo_%05d.exr"},
                          {"displacement", "maps/displacement_%05d.exr (mm)"}};
  nlohmann::json poses = nlohmann::json::array();
  for (const capture::StaticPose& p : cap.statics) poses.push_back(p.name);
  index["poses"] = poses;
  IRA_TRY(writeTextAtomic(o.out / "transfer.json", index.dump(1) + "\n"));
  std::printf("wrote %d frames of weights and maps to %s\n", frames, o.out.string().c_str());
  return {};
}

}  // namespace

void addCaptureTransferCommand(CLI::App& capture) {
  static TransferOptions o;
  CLI::App* cmd = capture.add_subcommand("transfer", "Detail transfer: per-frame static-pose weights and blended maps");
  cmd->add_option("graph", o.graph, "Graph folder (graph.json) or file")->required();
  cmd->add_option("--tracked", o.tracked, "Tracked positions in the ground-truth layout (truth.json folder); "
                                          "default: the capture's ground truth");
  cmd->add_option("--out", o.out, "Output folder: transfer.json, weights/, maps/, flows/")->required();
  cmd->add_option("--data", o.data, "Shared data folder (uses ict-facekit/)");
  cmd->add_flag("--all-views", o.allViews, "Use every camera (default: the primary camera)");
  cmd->add_option("--scale", o.scale, "Flow resolution relative to the cameras")->check(CLI::Range(0.05, 1.0))->capture_default_str();
  cmd->add_option("--map-size", o.mapSize, "Size of the blended maps")->check(CLI::Range(16, 4096))->capture_default_str();
  cmd->add_option("--seed", o.seed, "The capture's seed (its skin maps)")->capture_default_str();
  cmd->callback([] {
    Status st = runTransfer(o);
    exitCode() = st ? 0 : reportError("capture transfer", st.error());
  });
}

}  // namespace ira::cli
