#include "ira/capture/synthetic_capture.h"

#include "capture_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <random>

#include "ira/capture/capture_camera.h"
#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/project_regions.h"
#include "ira/capture/static_poses.h"
#include "ira/core/cancel.h"
#include "ira/core/log.h"
#include "ira/core/timer.h"
#include "ira/face/arkit_mapping.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/face_regions.h"
#include "ira/face/performance_pose.h"
#include "ira/face/skin_maps.h"
#include "ira/image/color.h"
#include "ira/image/image_io.h"
#include "ira/mesh/obj_io.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/vulkan_context.h"
#include "ira/video/image_sequence.h"
#include "ira/video/video_writer.h"

namespace ira::capture {
namespace fs = std::filesystem;

namespace {

using SubMesh = PartMesh;

// Performance pose at fractional frame t (clamped), expressions and eyes interpolated linearly,
// head from the interpolated angles times headScale.
void poseAt(const face::Performance& perf, const face::MappedPerformance& mapped, double t, const Vec3f& pivot,
            float headScale, face::RigPose& pose) {
  const int last = perf.frameCount() - 1;
  t = std::clamp(t, 0.0, double(last));
  const int i0 = std::min(int(std::floor(t)), last);
  const int i1 = std::min(i0 + 1, last);
  const float a = float(t - i0);
  face::RigPose p1;
  face::poseFromPerformance(perf, mapped, i0, pivot, pose);
  face::poseFromPerformance(perf, mapped, i1, pivot, p1);
  for (std::size_t k = 0; k < pose.expressionWeights.size(); ++k) {
    pose.expressionWeights[k] += a * (p1.expressionWeights[k] - pose.expressionWeights[k]);
  }
  pose.leftEyeYaw += a * (p1.leftEyeYaw - pose.leftEyeYaw);
  pose.leftEyePitch += a * (p1.leftEyePitch - pose.leftEyePitch);
  pose.rightEyeYaw += a * (p1.rightEyeYaw - pose.rightEyeYaw);
  pose.rightEyePitch += a * (p1.rightEyePitch - pose.rightEyePitch);
  Vec3f angles;
  for (int k = 0; k < 3; ++k) angles[k] = (1 - a) * perf.head(i0, k) + a * perf.head(i1, k);
  angles *= headScale;
  pose.head = face::headTransform(angles[0], angles[1], angles[2], pivot);
}

image::Image toRgbWithNoise(const image::Image& rgba, float sigma, std::mt19937& rng) {
  image::Image out(rgba.width(), rgba.height(), 3);
  std::normal_distribution<float> noise(0.0f, sigma);
  for (int y = 0; y < rgba.height(); ++y) {
    for (int x = 0; x < rgba.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        float v = rgba.at(x, y, c);
        if (sigma > 0) v = image::srgbToLinear(std::clamp(image::linearToSrgb(v) + noise(rng), 0.0f, 1.0f));
        out.at(x, y, c) = v;
      }
    }
  }
  return out;
}

Status validate(const SyntheticCaptureParams& p, const face::Performance& perf) {
  auto bad = [](const char* field, const std::string& what) { return Error::invalidInput(what).atField(field); };
  if (p.views < 1 || p.views > 7) return bad("views", "expected 1..7, got " + std::to_string(p.views));
  if (p.width < 16 || p.height < 16 || p.width % 2 != 0 || p.height % 2 != 0) {
    return bad("size", "expected even width and height >= 16, got " + std::to_string(p.width) + "x" +
                           std::to_string(p.height));
  }
  if (p.firstFrame < 0 || p.firstFrame >= perf.frameCount()) {
    return bad("frames", "first frame " + std::to_string(p.firstFrame) + " outside the performance's 0.." +
                             std::to_string(perf.frameCount() - 1));
  }
  if (p.frameCount == 0 || (p.frameCount > 0 && p.firstFrame + p.frameCount > perf.frameCount())) {
    return bad("frames", "range " + std::to_string(p.firstFrame) + ":" + std::to_string(p.firstFrame + p.frameCount) +
                             " is empty or past the performance's " + std::to_string(perf.frameCount()) + " frames");
  }
  if (!(p.noiseSigma >= 0)) return bad("noise", "expected >= 0");
  if (!(p.syncJitterFrames >= 0 && p.syncJitterFrames < 1)) return bad("sync_jitter", "expected in [0, 1) frames");
  if (p.skinMapSize < 64) return bad("skin_map_size", "expected >= 64");
  if (!(p.verticalFovDegrees > 1 && p.verticalFovDegrees < 120)) return bad("fov", "expected in (1, 120) degrees");
  return {};
}

}  // namespace

Expected<SyntheticCaptureResult> makeSyntheticCapture(render::VulkanContext* ctx, const face::FaceModel& model,
                                                      const face::Performance& performance, const fs::path& folder,
                                                      const SyntheticCaptureParams& params,
                                                      const std::function<void(int, int)>& onFrame) {
  IRA_TRY(validate(params, performance));
  const bool gpu = params.renderer == CaptureRenderer::kVulkan;
  if (gpu && ctx == nullptr) return Error::invalidInput("the Vulkan renderer needs a VulkanContext").atField("renderer");
  const face::GeometryPart* facePart = model.part("Face");
  if (facePart == nullptr || model.landmarks68.size() != 68) {
    return Error::invalidInput("the face model needs a \"Face\" part and 68 landmarks");
  }
  const int frames = params.frameCount > 0 ? params.frameCount : performance.frameCount() - params.firstFrame;
  const int w = params.width, h = params.height;
  const double fps = performance.fps;

  // Rig, mapping, and the scene (parts, skin maps, lights, renderer).
  const face::BlendshapeRig rig(model);
  IRA_TRY_ASSIGN(const face::MappedPerformance mapped,
                 face::mapToRig(performance, face::defaultIctMapping(), model.expressionNames));
  const Vec3f pivot = face::headPivot(model);
  IRA_TRY_ASSIGN(const std::unique_ptr<detail::CaptureScene> scene,
                 detail::CaptureScene::create(ctx, model, w, h, params.lighting, params.renderer, params.skinMapSize,
                                              params.seed));
  const face::FaceRegions& regions = scene->regions();

  // Cameras on an arc around the face.
  const AlignedBox3f faceBox = scene->faceBox();
  const render::Camera front = render::Camera::framing(faceBox, Vec3f::UnitZ(), params.verticalFovDegrees, params.fill);
  std::vector<render::Camera> renderCameras;
  Capture capture;
  capture.folder = fs::absolute(folder).lexically_normal();
  capture.description = "synthetic capture: " + std::to_string(params.views) + " views, " + std::to_string(w) + "x" +
                        std::to_string(h) + ", performance frames " + std::to_string(params.firstFrame) + ":" +
                        std::to_string(params.firstFrame + frames) +
                        (params.lighting == CaptureLighting::kEven ? ", even lighting" : ", uncontrolled lighting");
  capture.fps = fps;
  capture.frameCount = frames;
  capture.primaryCamera = params.views / 2;
  std::mt19937 rng(params.seed);
  std::uniform_real_distribution<float> jitter(-params.syncJitterFrames, params.syncJitterFrames);
  for (int v = 0; v < params.views; ++v) {
    const float yaw = float((v - 0.5 * (params.views - 1)) * params.viewSpacingDegrees * kPi / 180.0);
    render::Camera cam = front;
    const Vec3f centre = faceBox.center();
    cam.position = centre + Eigen::AngleAxisf(yaw, Vec3f::UnitY()) * (front.position - centre);
    cam.target = centre;
    renderCameras.push_back(cam);
    CaptureView view;
    view.camera = cameraFromRender(cam, w, h, "cam" + std::to_string(v));
    view.timeOffsetSeconds = v == capture.primaryCamera || params.syncJitterFrames == 0 ? 0.0 : jitter(rng) / fps;
    if (params.video) {
      view.video = capture.folder / (view.camera.name + ".mp4");
    } else {
      view.frames = capture.folder / view.camera.name / "frame_%04d.png";
    }
    capture.views.push_back(std::move(view));
  }
  const float headScale = params.lighting == CaptureLighting::kUncontrolled ? params.uncontrolledHeadScale : 1.0f;
  std::mt19937 noiseRng(params.seed + 1);
  SyntheticCaptureResult result;
  auto renderView = [&](int v, const std::vector<Vec3f>& posed) -> Expected<image::Image> {
    ++result.imagesRendered;
    IRA_TRY_ASSIGN(const image::Image out,
                   scene->render(posed, renderCameras[std::size_t(v)], capture.views[std::size_t(v)].camera));
    return toRgbWithNoise(out, params.noiseSigma, noiseRng);
  };

  // Static poses: head at rest, eyes forward.
  capture.statics = params.statics.empty() ? defaultStaticPoses() : params.statics;
  const std::size_t vertexCount = model.vertexCount();
  GroundTruth truth;
  truth.folder = capture.folder / "truth";
  truth.fps = fps;
  truth.frameCount = frames;
  truth.vertexCount = int(vertexCount);
  truth.shapeNames = model.expressionNames;
  truth.staticWeights = Eigen::MatrixXf::Zero(Eigen::Index(capture.statics.size()), Eigen::Index(truth.shapeNames.size()));
  std::vector<float> staticPositions;
  std::vector<Vec3f> positions;
  std::vector<Vec3f> neutralPositions;
  for (std::size_t s = 0; s < capture.statics.size(); ++s) {
    StaticPose& pose = capture.statics[s];
    face::RigPose rigPose;
    rigPose.expressionWeights.assign(model.expressions.size(), 0.0f);
    for (const auto& [name, weight] : pose.weights) {
      const int k = model.expressionIndex(name);
      if (k < 0) {
        return Error::invalidInput("static pose '" + pose.name + "': the model has no expression '" + name + "'")
            .atField("static_poses[" + std::to_string(s) + "].weights");
      }
      rigPose.expressionWeights[std::size_t(k)] = weight;
      truth.staticWeights(Eigen::Index(s), k) = weight;
    }
    rig.evaluate(rigPose, positions);
    if (s == 0) neutralPositions = positions;
    for (const Vec3f& p : positions) staticPositions.insert(staticPositions.end(), p.data(), p.data() + 3);
    truth.staticNames.push_back(pose.name);
    pose.images.clear();
    for (int v = 0; v < params.views; ++v) {
      IRA_TRY_ASSIGN(const image::Image img, renderView(v, positions));
      const fs::path file = capture.folder / "static" / pose.name / (capture.views[std::size_t(v)].camera.name + ".png");
      IRA_TRY(image::saveImage(file, img));
      pose.images.push_back(file);
    }
  }

  // Region maps of the neutral pose, occluded by everything drawn.
  {
    const SubMesh all = extractParts(model, syntheticCaptureParts());
    std::vector<Vec3f> subPositions(all.vertices.size());
    Eigen::MatrixXf subWeights(Eigen::Index(all.vertices.size()), face::kFaceRegionCount);
    for (std::size_t i = 0; i < all.vertices.size(); ++i) {
      subPositions[i] = neutralPositions[all.vertices[i]];
      subWeights.row(Eigen::Index(i)) = regions.weights.row(all.vertices[i]);
    }
    for (int v = 0; v < params.views; ++v) {
      const image::Image map = projectRegions(all.mesh, subPositions, subWeights, capture.views[std::size_t(v)].camera);
      const fs::path file = capture.folder / "regions" / (capture.views[std::size_t(v)].camera.name + ".exr");
      IRA_TRY(image::saveImage(file, map));
      capture.regionMaps.push_back(file);
    }
  }

  // The performance.
  std::vector<std::optional<video::VideoWriter>> writers(std::size_t(params.views));
  if (params.video) {
    video::VideoWriterOptions options;
    options.crf = 12;
    options.preset = "veryfast";
    for (int v = 0; v < params.views; ++v) {
      IRA_TRY_ASSIGN(video::VideoWriter writer, video::VideoWriter::open(capture.views[std::size_t(v)].video, w, h, fps, options));
      writers[std::size_t(v)].emplace(std::move(writer));
    }
  }
  std::vector<float> truthPositions;
  if (params.writeTruthPositions) truthPositions.reserve(std::size_t(frames) * vertexCount * 3);
  truth.weights.resize(frames, Eigen::Index(truth.shapeNames.size()));
  const Timer timer;
  face::RigPose pose;
  for (int f = 0; f < frames; ++f) {
    if (cancelRequested()) return Error::cancelled();
    const double t = params.firstFrame + f;
    poseAt(performance, mapped, t, pivot, headScale, pose);
    rig.evaluate(pose, positions);
    if (params.writeTruthPositions) {
      for (const Vec3f& p : positions) truthPositions.insert(truthPositions.end(), p.data(), p.data() + 3);
    }
    for (std::size_t k = 0; k < pose.expressionWeights.size(); ++k) truth.weights(f, Eigen::Index(k)) = pose.expressionWeights[k];
    truth.head.push_back(pose.head);
    for (int v = 0; v < params.views; ++v) {
      const double offsetFrames = capture.views[std::size_t(v)].timeOffsetSeconds * fps;
      std::vector<Vec3f> shiftedPositions;
      if (offsetFrames != 0.0) {
        face::RigPose shifted;
        poseAt(performance, mapped, t + offsetFrames, pivot, headScale, shifted);
        rig.evaluate(shifted, shiftedPositions);
      }
      IRA_TRY_ASSIGN(const image::Image img, renderView(v, offsetFrames != 0.0 ? shiftedPositions : positions));
      if (params.video) {
        IRA_TRY(writers[std::size_t(v)]->write(img));
      } else {
        IRA_TRY_ASSIGN(const fs::path file, video::sequenceFramePath(capture.views[std::size_t(v)].frames, f));
        IRA_TRY(image::saveImage(file, img));
      }
    }
    if (f == 0 && gpu) {
      const std::string passes = scene->gpuPassTimes();
      logInfo("synthetic capture: one view renders in {:.1f} ms wall (GPU ms per pass:{})",
              1e3 * timer.seconds() / params.views, passes);
    }
    if (onFrame) onFrame(f + 1, frames);
  }
  result.renderSeconds = timer.seconds();
  for (auto& writer : writers) {
    if (writer) IRA_TRY(writer->finish());
  }

  // Ground truth and the manifest.
  if (params.writeTruthPositions) {
    IRA_TRY(saveGroundTruth(truth, truthPositions, staticPositions));
    IRA_TRY(mesh::writeObj(truth.folder / "neutral.obj", model.neutral));
    capture.groundTruth = truth.folder / "truth.json";
  }
  IRA_TRY(saveCapture(capture));
  result.capture = std::move(capture);
  logInfo("synthetic capture: {} views x {} frames + {} static poses in {:.1f} s -> {}", params.views, frames,
          result.capture.statics.size(), result.renderSeconds, result.capture.folder.string());
  return result;
}

}  // namespace ira::capture
