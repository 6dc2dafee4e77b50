#include "ira/capture/solve_problem.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "ira/capture/capture_frames.h"
#include "ira/capture/edge_flows.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/relit_statics.h"
#include "ira/capture/surface_raster.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_consistency.h"
#include "ira/flow/flow_in_rect.h"
#include "ira/flow/flow_confidence.h"
#include "ira/image/image_io.h"
#include "ira/image/sampling.h"
#include "ira/flow/compute_flow.h"

namespace ira::capture {
namespace fs = std::filesystem;

namespace {

std::string frameName(int frame) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%05d", frame);
  return buffer;
}

Expected<image::Image> loadConfidence(const fs::path& file) {
  IRA_TRY_ASSIGN(image::Image img, image::loadImage(file));
  if (img.channels() == 1) return img;
  image::Image one(img.width(), img.height(), 1);
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) one.at(x, y) = img.at(x, y, 0);
  }
  return one;
}

// World position / normal / coverage images of a mesh posed at `positions`, seen by camera.
ScanView rasterScan(const mesh::Mesh& mesh, const std::vector<Vec3f>& positions, const CaptureCamera& camera) {
  const SurfaceRaster raster = rasterizeSurface(mesh, positions, camera);
  ScanView view;
  view.position = image::Image(raster.width, raster.height, 3, 0.0f);
  view.normal = image::Image(raster.width, raster.height, 3, 0.0f);
  view.covered = image::Image(raster.width, raster.height, 1, 0.0f);
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      if (!raster.covered(x, y)) continue;
      const std::size_t at = std::size_t(y) * raster.width + x;
      const auto& tri = raster.triangle[at];
      const Vec3f& b = raster.barycentric[at];
      const Vec3f a0 = positions[tri[0]], a1 = positions[tri[1]], a2 = positions[tri[2]];
      const Vec3f p = b[0] * a0 + b[1] * a1 + b[2] * a2;
      Vec3f n = (a1 - a0).cross(a2 - a0);
      if (n.norm() < 1e-12f) continue;
      n.normalize();
      const Vec3d toCamera = camera.centre() - p.cast<double>();
      if (n.cast<double>().dot(toCamera) < 0) n = -n;  // face the camera
      for (int c = 0; c < 3; ++c) {
        view.position.at(x, y, c) = p[c];
        view.normal.at(x, y, c) = n[c];
      }
      view.covered.at(x, y) = 1.0f;
    }
  }
  return view;
}

// Section 6: the static edges' flows from the relit, posed static of each frame's key frame (see
// SolveLoadOptions::relitStatics). Every used view needs relit images (an edge has one source pose
// for all its views). The source pose is the head transform relit.json (version 2) records for
// the key frame; a version-1 relit.json (no transforms) means the truth's head of the key frame.
Status useRelitStatics(SolveInput& in, const fs::path& graphDir, const SolveLoadOptions& options) {
  if (!options.relitStatics || in.statics.empty()) return {};
  const fs::path relitJson = in.capture.folder / "static_relit" / "relit.json";
  std::error_code ec;
  if (!fs::exists(relitJson, ec)) return {};
  IRA_TRY_ASSIGN(const RelitStatics relit, loadRelitStatics(relitJson));
  std::vector<Affine3f> truthHeads;
  if (relit.heads.empty()) {
    if (in.capture.groundTruth.empty()) {
      return Error::invalidInput("relit.json version 1 records no head transforms (drawn with the truth's heads) and "
                                 "the capture has no ground truth: re-render with `ira capture relight`").inFile(relitJson);
    }
    IRA_TRY_ASSIGN(const GroundTruth truth, loadGroundTruth(in.capture.groundTruth));
    truthHeads = truth.head;
  }
  // The cache is keyed by the relit.json text: a re-render with other heads, views or stride gets
  // a fresh folder instead of reusing flows from the old images.
  const fs::path cacheRoot = options.relitCacheDir.empty() ? graphDir / "flows" / "relit" : options.relitCacheDir;
  using Directions = SolveLoadOptions::StaticFlowDirections;
  const bool consistency = options.staticFlowDirections != Directions::kForward;
  const bool bothWays = options.staticFlowDirections == Directions::kBoth;
  const fs::path cache = cacheRoot / relit.contentHash /
                         (std::string(flow::flowMethodName(options.staticFlow)) + (consistency ? "+fb" : "") +
                          (options.staticFlowsInHeadRegion ? "+head" : ""));
  // Confidence files of other consistency thresholds than Sundaram et al.'s are named apart.
  const flow::ConsistencyParams defaultConsistency;
  std::string confidenceTag;
  if (consistency && (options.staticFlowConsistency.relative != defaultConsistency.relative ||
                      options.staticFlowConsistency.absolute != defaultConsistency.absolute)) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "_fb%g_%g", double(options.staticFlowConsistency.relative),
                  double(options.staticFlowConsistency.absolute));
    confidenceTag = buffer;
  }
  EdgeFlowParams flowParams;
  flowParams.flow.backend.method = options.staticFlow;
  for (SolveEdge& edge : in.statics) {
    const int key = relit.keyFrame(edge.q);
    Affine3f head;
    if (const Affine3f* h = relit.keyHead(edge.q)) {
      head = *h;
    } else if (relit.heads.empty() && key >= 0 && key < int(truthHeads.size())) {
      head = truthHeads[std::size_t(key)];
    } else {
      return Error::invalidInput("relit statics have no head transform for key frame " + std::to_string(key)).inFile(relitJson);
    }
    if (!relit.hasImage(edge.p, edge.q)) {
      return Error::invalidInput("relit statics have no image of pose '" + in.graph.poseNames[std::size_t(edge.p)] +
                                 "' for key frame " + std::to_string(key) +
                                 " (rendered for another graph's edges: re-render with `ira capture relight --graph`)")
          .inFile(relitJson);
    }
    edge.posedSource = true;
    edge.sourceR = head.linear().cast<double>();
    edge.sourceT = head.translation().cast<double>();
  }
  if (!options.computeRelitFlows) return {};
  std::vector<Status> status(in.viewIndices.size());
  parallelFor(0, in.viewIndices.size(), [&](std::size_t k) {
    status[k] = [&]() -> Status {
      const int view = in.viewIndices[k];
      const bool rendered = std::find(relit.renderedViews.begin(), relit.renderedViews.end(), view) != relit.renderedViews.end();
      if (!rendered) {
        return Error::invalidInput("relit statics have no images for view " + in.cameras[k].name +
                                   " (render them for every used view)").inFile(relitJson);
      }
      const CaptureView& cv = in.capture.views[std::size_t(view)];
      const double offset = cv.timeOffsetSeconds * in.capture.fps;
      const fs::path dir = cache / in.cameras[k].name;
      fs::create_directories(dir);
      IRA_TRY_ASSIGN(CaptureFrames video, CaptureFrames::open(in.capture, view));
      for (SolveEdge& edge : in.statics) {
        const std::string stem = "static_" + in.graph.poseNames[std::size_t(edge.p)] + "_" + frameName(edge.q);
        const fs::path file = dir / (stem + ".flo"), confFile = dir / (stem + "_conf" + confidenceTag + ".exr");
        const fs::path backFile = dir / (stem + "_back.flo"), backConfFile = dir / (stem + "_back_conf" + confidenceTag + ".exr");
        SolveEdgeView& ev = edge.views[k];
        // Flows and confidences are cached apart: other consistency thresholds reuse the flows.
        // The images are read only when a flow or a confidence has to be computed.
        const bool flowsCached = fs::exists(file, ec) && (!consistency || fs::exists(backFile, ec));
        // A confidence is only reused with the flow it was computed from.
        const bool confidenceCached =
            flowsCached && fs::exists(confFile, ec) && (!consistency || fs::exists(backConfFile, ec));
        image::Image frame, source;
        if (!flowsCached || !confidenceCached) {
          IRA_TRY_ASSIGN(frame, video.frame(edge.q));
          IRA_TRY_ASSIGN(source, image::loadImage(relit.image(edge.p, view, edge.q)));
        }
        image::Image f, back;
        if (flowsCached) {
          IRA_TRY_ASSIGN(f, flow::readFlo(file));
          if (bothWays || (consistency && !confidenceCached)) {
            IRA_TRY_ASSIGN(back, flow::readFlo(backFile));
          }
        } else {
          const bool synchronise = offset != 0.0 && std::size_t(edge.q) < in.temporal.size() + 1 && !in.temporal.empty();
          const int t = std::min(edge.q, int(in.temporal.size()) - 1);
          auto computeOne = [&](const image::Image& a, const image::Image& b) -> Expected<image::Image> {
            if (!options.staticFlowsInHeadRegion) return flow::computeFlow(a, b, flowParams.flow);
            const image::PixelRect region =
                headRegion(in.mesh.artist, edge.sourceR, edge.sourceT, in.cameras[k], options.headRegion);
            return flow::computeFlowInRect(a, b, flowParams.flow, region);
          };
          IRA_TRY_ASSIGN(f, computeOne(source, frame));
          if (synchronise) f = synchronizeFlow(f, in.temporal[std::size_t(t)].views[k].flow, offset);
          if (consistency) {
            // Frame -> static, synchronised by the inverse rule (the frame's pixel moves first).
            IRA_TRY_ASSIGN(back, computeOne(frame, source));
            if (synchronise) back = synchronizeReverseFlow(back, in.temporal[std::size_t(t)].views[k].flow, offset);
            IRA_TRY(flow::writeFlo(backFile, back));
          }
          IRA_TRY(flow::writeFlo(file, f));
        }
        if (confidenceCached) {
          IRA_TRY_ASSIGN(ev.confidence, loadConfidence(confFile));
          if (bothWays) {
            IRA_TRY_ASSIGN(ev.reverseConfidence, loadConfidence(backConfFile));
          }
        } else {
          ev.confidence = flow::nccConfidence(source, frame, f, flowParams.confidence);
          if (consistency) {
            image::Image backConfidence = flow::nccConfidence(frame, source, back, flowParams.confidence);
            const flow::ConsistencyResult forward = flow::forwardBackwardConsistency(f, back, options.staticFlowConsistency);
            const flow::ConsistencyResult backward = flow::forwardBackwardConsistency(back, f, options.staticFlowConsistency);
            for (int y = 0; y < ev.confidence.height(); ++y) {
              for (int x = 0; x < ev.confidence.width(); ++x) ev.confidence.at(x, y) *= forward.soft.at(x, y);
            }
            for (int y = 0; y < backConfidence.height(); ++y) {
              for (int x = 0; x < backConfidence.width(); ++x) backConfidence.at(x, y) *= backward.soft.at(x, y);
            }
            IRA_TRY(image::saveImage(backConfFile, backConfidence));
            if (bothWays) ev.reverseConfidence = std::move(backConfidence);
          }
          IRA_TRY(image::saveImage(confFile, ev.confidence));
        }
        ev.flow = std::move(f);
        if (bothWays) ev.reverseFlow = std::move(back);
      }
      return {};
    }();
  });
  for (const Status& st : status) IRA_TRY(st);
  return {};
}

}  // namespace

SolveMesh makeSolveMesh(const face::FaceModel& model, double softRigidity) {
  const face::GeometryPart* facePart = model.part("Face");
  IRA_CHECK(facePart != nullptr, "makeSolveMesh: the model has no Face part");
  PartMesh part = extractParts(model, {"Face"});
  SolveMesh m;
  m.modelVertex = part.vertices;
  for (const Vec3f& p : part.mesh.positions) m.artist.push_back(p.cast<double>());
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t f = 0; f < part.mesh.faceCount(); ++f) {
    const std::uint32_t n = part.mesh.faceSize(f);
    std::vector<std::uint32_t> v(n);
    for (std::uint32_t k = 0; k < n; ++k) v[k] = part.mesh.cornerPosition[part.mesh.corner(f, k)];
    for (std::uint32_t k = 1; k + 1 < n; ++k) m.triangles.push_back({v[0], v[k], v[k + 1]});
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % n];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  for (const auto& [a, b] : edges) m.edges.push_back({a, b});
  // Rigid (skull-attached) vertices: the kit's rigid vertices, and the vertices that no expression
  // blendshape moves by more than kStillCm (forehead top, temples, nose bridge: the paper's "eye
  // sockets and temples"; the kit's own list has only ~24 vertices on the face).
  constexpr float kStillCm = 0.05f;
  std::vector<float> moved(model.vertexCount(), 0.0f);
  for (const face::SparseDelta& d : model.expressions) {
    for (std::size_t k = 0; k < d.size(); ++k) moved[d.vertices[k]] = std::max(moved[d.vertices[k]], d.offsets[k].norm());
  }
  std::vector<char> rigid(model.vertexCount(), 0);
  for (std::uint32_t v : model.rigidVertices) rigid[v] = 1;
  for (std::size_t v = 0; v < moved.size(); ++v) rigid[v] = rigid[v] || (moved[v] < kStillCm && !model.expressions.empty());
  const face::GeometryPart* narrow = model.part("Narrow face area");
  m.rigidity.resize(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::uint32_t v = m.modelVertex[i];
    m.rigidity[i] = rigid[v] ? 1.0 : softRigidity;
    if (narrow == nullptr || narrow->containsVertex(v)) m.evaluation.push_back(std::uint32_t(i));
  }
  m.topology = std::move(part.mesh);
  return m;
}

Expected<SolveInput> loadSolveInput(const fs::path& graphDir, const face::FaceModel& model,
                                    const SolveLoadOptions& options) {
  SolveInput in;
  IRA_TRY_ASSIGN(in.graph, loadFlowGraph(graphDir / "graph.json"));
  IRA_TRY_ASSIGN(in.capture, loadCapture(in.graph.capture));
  in.viewIndices = options.views;
  if (in.viewIndices.empty()) {
    for (int v = 0; v < in.capture.viewCount(); ++v) in.viewIndices.push_back(v);
  }
  for (int v : in.viewIndices) {
    if (v < 0 || v >= in.capture.viewCount()) {
      return Error::invalidInput("view " + std::to_string(v) + " out of range (capture has " +
                                 std::to_string(in.capture.viewCount()) + ")").atField("--views");
    }
    in.cameras.push_back(in.capture.views[std::size_t(v)].camera);
  }
  in.mesh = makeSolveMesh(model);
  in.uncontrolled = in.capture.description.find("uncontrolled") != std::string::npos;
  const int frames = in.graph.frameCount;
  const std::size_t nv = in.viewIndices.size();
  const fs::path full = graphDir / "flows" / "full";

  in.temporal.resize(std::size_t(std::max(0, frames - 1)));
  for (int f = 0; f + 1 < frames; ++f) {
    in.temporal[std::size_t(f)].p = f;
    in.temporal[std::size_t(f)].q = f + 1;
    in.temporal[std::size_t(f)].views.resize(nv);
  }
  for (const StaticEdge& e : in.graph.staticEdges) {
    if (options.neutralOnly && e.pose != 0) continue;
    SolveEdge edge;
    edge.p = e.pose;
    edge.q = e.frame;
    edge.views.resize(nv);
    in.statics.push_back(std::move(edge));
  }
  // Flows, per view (temporal confidences need the frames, read in order).
  std::vector<Status> status(nv);
  parallelFor(0, nv, [&](std::size_t k) {
    status[k] = [&]() -> Status {
      const fs::path dir = full / in.cameras[k].name;
      IRA_TRY_ASSIGN(CaptureFrames video, CaptureFrames::open(in.capture, in.viewIndices[k]));
      image::Image previous;
      IRA_TRY_ASSIGN(previous, video.frame(0));
      for (int f = 0; f + 1 < frames; ++f) {
        IRA_TRY_ASSIGN(image::Image next, video.frame(f + 1));
        SolveEdgeView& ev = in.temporal[std::size_t(f)].views[k];
        IRA_TRY_ASSIGN(ev.flow, flow::readFlo(dir / ("temporal_" + frameName(f) + ".flo")));
        ev.confidence = flow::nccConfidence(previous, next, ev.flow);
        previous = std::move(next);
      }
      for (SolveEdge& edge : in.statics) {
        const std::string stem = "static_" + in.graph.poseNames[std::size_t(edge.p)] + "_" + frameName(edge.q);
        IRA_TRY_ASSIGN(edge.views[k].flow, flow::readFlo(dir / (stem + ".flo")));
        IRA_TRY_ASSIGN(edge.views[k].confidence, loadConfidence(dir / (stem + "_conf.exr")));
      }
      return {};
    }();
  });
  for (const Status& s : status) IRA_TRY(s);

  IRA_TRY(useRelitStatics(in, graphDir, options));

  in.scans.resize(in.capture.statics.size());
  if (options.scans && !in.capture.groundTruth.empty()) {
    IRA_TRY_ASSIGN(const GroundTruth truth, loadGroundTruth(in.capture.groundTruth));
    const PartMesh skin = extractParts(model, {"Face", "Head and Neck"});
    for (std::size_t s = 0; s < in.capture.statics.size() && s < truth.staticNames.size(); ++s) {
      IRA_TRY_ASSIGN(const std::vector<Vec3f> all, readStaticPositions(truth, int(s)));
      const std::vector<Vec3f> positions = skin.gather(all);
      in.scans[s].resize(nv);
      parallelFor(0, nv, [&](std::size_t k) { in.scans[s][k] = rasterScan(skin.mesh, positions, in.cameras[k]); });
    }
  }
  return in;
}

}  // namespace ira::capture
