// `ira capture relight CAPTURE [--poses truth|PATH/transforms.json] [--graph GRAPH]`: renders the relit, posed
// statics of a synthetic capture (relit_statics.h, course notes lines 683-689: "For every 5th
// performance frame, we compute a relighted rendering of each static scan with roughly similar
// rigid head motion") into CAPTURE/static_relit/, posed with the truth's head transforms or with
// a solve's estimate (the transforms.json of `ira capture solve`, head_transforms.h). The
// automatic pipeline without ground truth: `ira capture solve G --no-relit --out A`, then
// `ira capture relight CAPTURE --poses A/transforms.json`, then `ira capture solve G --out B`.
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "data_locator.h"
#include "ira/capture/capture_folder.h"
#include "ira/capture/capture_frames.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/head_transforms.h"
#include "ira/capture/relit_statics.h"
#include "ira/capture/solve_problem.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/log.h"
#include "ira/core/progress.h"
#include "ira/core/timer.h"
#include "ira/face/ict_facekit.h"
#include "ira/image/image_io.h"
#include "ira/render/vk/vulkan_context.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

// Mean |difference| over the head (display units) above which the statics drawn at rest do not
// match the capture's own (runRelight's scene check). Measured on sp60 (camera noise 0.004):
// same scene 0.0045, another --seed 0.0070, --skin-map-size 256 instead of 512 0.0055 (both below
// this check's resolution), another --lighting 0.21, another --renderer 0.33.
constexpr double kSceneCheckLimit = 0.05;

struct RelightOptions {
  fs::path capture;
  std::string poses = "truth";  // "truth" or a transforms.json path
  int stride = 5;
  std::string views;            // comma-separated camera indices; empty = all
  std::string renderer = "cpu";
  std::string lighting = "auto";
  int skinMapSize = 512;
  std::uint32_t seed = 1;
  std::optional<fs::path> data, ict;
  std::optional<fs::path> graph;  // --graph: only the statics that graph's static edges use
};

// Rotation angle (deg) of a * b^-1 and the mean distance (mm) of `points` (head coordinates, cm)
// posed by a and by b.
std::pair<double, double> poseDifference(const Affine3f& a, const Affine3f& b, const std::vector<Vec3f>& points) {
  const Mat3d dR = a.linear().cast<double>() * b.linear().cast<double>().transpose();
  const double angle = std::acos(std::clamp((dR.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
  double sum = 0;
  for (const Vec3f& p : points) sum += 10.0 * double((a * p - b * p).norm());
  return {angle, sum / double(std::max<std::size_t>(1, points.size()))};
}

Status runRelight(const RelightOptions& o) {
  IRA_TRY_ASSIGN(const capture::Capture cap, capture::loadCapture(o.capture));
  const fs::path captureJson = cap.folder / "capture.json";
  // Only synthetic captures can be relit: their scans are the rig's static poses and their scene is
  // known (capture_scene). A real capture would need the scans' geometry and reflectance maps and
  // a light probe of the performance's environment, which Ira has no reader for.
  if (cap.description.rfind("synthetic capture", 0) != 0) {
    return Error::invalidInput("not a synthetic capture (its description does not start with 'synthetic capture'): "
                               "relighting needs the static scans' geometry and reflectance maps and a light probe "
                               "of the performance's lighting, which a real capture folder does not provide")
        .inFile(captureJson)
        .atField("description");
  }
  for (const capture::StaticPose& p : cap.statics) {
    if (p.weights.empty() && p.name != "neutral") {
      return Error::invalidInput("static pose '" + p.name + "' has no expression weights (a synthetic capture's "
                                 "statics are rig poses)").inFile(captureJson).atField("static_poses");
    }
  }
  capture::SyntheticCaptureParams cp;
  if (o.lighting == "auto") {
    cp.lighting = cap.description.find("uncontrolled lighting") != std::string::npos ? capture::CaptureLighting::kUncontrolled
                                                                                     : capture::CaptureLighting::kEven;
  } else if (o.lighting == "even") {
    cp.lighting = capture::CaptureLighting::kEven;
  } else if (o.lighting == "uncontrolled") {
    cp.lighting = capture::CaptureLighting::kUncontrolled;
  } else {
    return Error::invalidInput("expected auto, even or uncontrolled, got '" + o.lighting + "'").atField("--lighting");
  }
  if (o.renderer == "cpu") {
    cp.renderer = capture::CaptureRenderer::kCpu;
  } else if (o.renderer == "vulkan") {
    cp.renderer = capture::CaptureRenderer::kVulkan;
  } else {
    return Error::invalidInput("expected cpu or vulkan, got '" + o.renderer + "'").atField("--renderer");
  }
  cp.skinMapSize = o.skinMapSize;
  cp.seed = o.seed;
  if (!cap.views.empty()) {
    cp.width = cap.views[0].camera.width;
    cp.height = cap.views[0].camera.height;
  }
  cp.views = cap.viewCount();

  capture::RelitStaticsParams rp;
  rp.frameStride = o.stride;
  if (!o.views.empty()) {
    std::stringstream ss(o.views);
    for (std::string v; std::getline(ss, v, ',');) {
      try {
        rp.views.push_back(std::stoi(v));
      } catch (const std::exception&) {
        return Error::invalidInput("expected view indices like 2,3, got '" + o.views + "'").atField("--views");
      }
    }
  }
  // --graph: only the (pose, key frame) statics the graph's static edges use (a tenth of all with
  // the 30-pose set; the solve needs no others, the graph construction needs all).
  std::size_t imagesPerView = cap.statics.size() * std::size_t((cap.frameCount + std::max(1, o.stride) - 1) / std::max(1, o.stride));
  if (o.graph) {
    const fs::path graphJson = fs::is_directory(*o.graph) ? *o.graph / "graph.json" : *o.graph;
    IRA_TRY_ASSIGN(const capture::FlowGraph graph, capture::loadFlowGraph(graphJson));
    if (fs::weakly_canonical(graph.capture) != fs::weakly_canonical(cap.folder)) {
      return Error::invalidInput("the graph is of another capture (" + graph.capture.string() + ")").inFile(graphJson);
    }
    rp.pairs = capture::relitPairsOfGraph(graph);
    capture::RelitStatics grid;
    grid.frameStride = std::max(1, o.stride);
    grid.frameCount = cap.frameCount;
    std::set<std::pair<int, int>> unique;
    for (const auto& [pose, frame] : rp.pairs) unique.insert({pose, grid.keyFrame(frame)});
    imagesPerView = unique.size();
  }
  capture::GroundTruth truth;
  bool haveTruth = false;
  if (!cap.groundTruth.empty()) {
    auto t = capture::loadGroundTruth(cap.groundTruth);
    if (t) {
      truth = std::move(*t);
      haveTruth = true;
    } else if (o.poses == "truth") {
      return t.error();
    }
  }
  if (o.poses == "truth") {
    if (!haveTruth) {
      return Error::invalidInput("--poses truth needs the capture's ground truth (truth/truth.json); pass a solve's "
                                 "transforms.json instead").inFile(captureJson).atField("ground_truth");
    }
    rp.headSource = "truth";
  } else {
    IRA_TRY_ASSIGN(rp.heads, capture::readHeadTransforms(o.poses));
    if (int(rp.heads.size()) < cap.frameCount) {
      return Error::invalidInput("has " + std::to_string(rp.heads.size()) + " frames, the capture " +
                                 std::to_string(cap.frameCount)).inFile(o.poses);
    }
    rp.headSource = fs::absolute(o.poses).lexically_normal().string();
  }

  face::IctLoadOptions load;
  load.identities = false;
  IRA_TRY_ASSIGN(const face::FaceModel model, face::loadIctFaceKit(ictFolder(o.ict, o.data), load));
  std::unique_ptr<render::VulkanContext> ctx;
  if (cp.renderer == capture::CaptureRenderer::kVulkan) {
    IRA_TRY_ASSIGN(ctx, render::VulkanContext::create());
  }
  // Scene check: the scene parameters are not in capture.json, so draw the statics once at rest in
  // one view and compare them with the capture's own static images (the same scene gives the same
  // pixels up to the capture's camera noise).
  {
    capture::RelitStaticsParams check;
    check.frameStride = std::max(1, cap.frameCount);
    check.views = {rp.views.empty() ? cap.primaryCamera : rp.views.front()};
    check.heads.assign(1, Affine3f::Identity());
    check.headSource = "scene check (identity)";
    IRA_TRY_ASSIGN(const capture::RelitStatics atRest, capture::renderRelitStatics(ctx.get(), model, cap, truth, cp, check));
    double worst = 0;
    for (int s = 0; s < int(cap.statics.size()); ++s) {
      IRA_TRY_ASSIGN(const image::Image a, image::loadImage(atRest.image(s, check.views[0], 0)));
      IRA_TRY_ASSIGN(const image::Image b, capture::loadStaticImage(cap, s, check.views[0]));
      if (a.width() != b.width() || a.height() != b.height()) return Error::invalidInput("static image size differs from the camera's");
      // Over the foreground (either image brighter than 0.02 in a channel; the background is black).
      double sum = 0;
      long count = 0;
      for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
          double d = 0, peak = 0;
          for (int c = 0; c < 3; ++c) {
            const double va = a.at(x, y, std::min(c, a.channels() - 1)), vb = b.at(x, y, std::min(c, b.channels() - 1));
            d += std::abs(va - vb);
            peak = std::max({peak, va, vb});
          }
          if (peak > 0.02) {
            sum += d / 3.0;
            ++count;
          }
        }
      }
      worst = std::max(worst, sum / double(std::max(1L, count)));
    }
    std::printf("scene check: statics drawn at rest vs the capture's static images, mean |difference| %.4f over the "
                "head (worst pose)\n", worst);
    if (worst > kSceneCheckLimit) {
      logWarn("ira capture relight: the statics drawn at rest differ from the capture's (mean |difference| {:.4f} > {}): "
              "--renderer or --lighting are probably not the ones the capture was made with",
              worst, kSceneCheckLimit);
    }
  }
  const std::size_t keys = std::size_t((cap.frameCount + std::max(1, o.stride) - 1) / std::max(1, o.stride));
  const std::size_t views = rp.views.empty() ? std::size_t(cap.viewCount()) : rp.views.size();
  std::printf("relight %s: %zu static poses x %zu key frames (%zu of them drawn) x %zu views, heads from %s, %s renderer, "
              "%s lighting\n",
              cap.folder.string().c_str(), cap.statics.size(), keys, imagesPerView, views, rp.headSource.c_str(),
              o.renderer.c_str(), cp.lighting == capture::CaptureLighting::kEven ? "even" : "uncontrolled");
  Progress progress("relit statics", imagesPerView * views, "images");
  const Timer timer;
  IRA_TRY_ASSIGN(const capture::RelitStatics relit,
                 capture::renderRelitStatics(ctx.get(), model, cap, truth, cp, rp, [&](int, int) { progress.advance(); }));
  progress.finish();
  std::printf("wrote %s (%zu images, %.1f s)\n", (relit.folder / "relit.json").string().c_str(), imagesPerView * views,
              timer.seconds());
  if (haveTruth && !rp.heads.empty()) {
    // How far the given poses are from the truth (synthetic captures only), over the face region
    // the solve's errors are measured on (SolveMesh::evaluation, as ira_bench_capture_solve_drift).
    const capture::SolveMesh mesh = capture::makeSolveMesh(model);
    std::vector<Vec3f> facePoints;
    for (std::uint32_t i : mesh.evaluation) facePoints.push_back(mesh.artist[i].cast<float>());
    double maxAngle = 0, maxOffset = 0, sumAngle = 0, sumOffset = 0;
    for (std::size_t i = 0; i < relit.frames.size(); ++i) {
      const int k = relit.frames[i];
      if (k >= int(truth.head.size())) continue;
      const auto [angle, offset] = poseDifference(relit.heads[i], truth.head[std::size_t(k)], facePoints);
      maxAngle = std::max(maxAngle, angle);
      maxOffset = std::max(maxOffset, offset);
      sumAngle += angle;
      sumOffset += offset;
    }
    const double n = double(std::max<std::size_t>(1, relit.frames.size()));
    std::printf("head poses against the truth (face region): rotation mean %.3f deg (max %.3f), offset mean %.3f mm "
                "(max %.3f)\n",
                sumAngle / n, maxAngle, sumOffset / n, maxOffset);
  }
  return {};
}

}  // namespace

void addCaptureRelightCommand(CLI::App& capture) {
  static RelightOptions s;
  CLI::App* cmd = capture.add_subcommand(
      "relight", "Render a synthetic capture's relit statics posed by the truth or a solve's transforms.json");
  cmd->add_option("capture", s.capture, "Capture folder (capture.json) of `ira synth capture`")->required();
  cmd->add_option("--poses", s.poses, "Head poses: truth, or the transforms.json of `ira capture solve`")
      ->capture_default_str();
  cmd->add_option("--stride", s.stride, "Relit every N-th frame (notes: 5)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--views", s.views, "Camera indices to render, e.g. 2,3 (default all)");
  cmd->add_option("--renderer", s.renderer, "cpu | vulkan: the renderer the capture was made with")->capture_default_str();
  cmd->add_option("--lighting", s.lighting, "auto (from the capture's description) | even | uncontrolled")->capture_default_str();
  cmd->add_option("--skin-map-size", s.skinMapSize, "Procedural skin map size the capture was made with")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  cmd->add_option("--seed", s.seed, "Random seed the capture was made with (skin)")->capture_default_str();
  cmd->add_option("--graph", s.graph,
                  "Only the statics this flow graph's static edges use (enough for `ira capture solve`, not for "
                  "`ira capture graph`)");
  cmd->add_option("--data", s.data, "Shared data folder (uses ict-facekit/)");
  cmd->add_option("--ict", s.ict, "The ict-facekit folder");
  cmd->callback([] {
    Status st = runRelight(s);
    exitCode() = st ? 0 : reportError("capture relight", st.error());
  });
}

}  // namespace ira::cli
