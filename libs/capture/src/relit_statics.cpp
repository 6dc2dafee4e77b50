#include "ira/capture/relit_statics.h"

#include <algorithm>
#include <cstdio>

#include "capture_scene.h"
#include "ira/core/atomic_file.h"
#include "ira/core/cancel.h"
#include "ira/face/blendshape_rig.h"
#include "ira/image/image_io.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;

int RelitStatics::keyFrame(int frame) const {
  const int stride = std::max(1, frameStride);
  const int last = std::max(0, (frameCount - 1) / stride) * stride;
  const int k = ((std::max(frame, 0) + stride / 2 - (stride % 2 == 0 ? 1 : 0)) / stride) * stride;
  return std::clamp(k, 0, last);
}

fs::path RelitStatics::image(int pose, int view, int frame) const {
  char name[32];
  std::snprintf(name, sizeof(name), "_%05d.png", keyFrame(frame));
  return folder / poseNames[std::size_t(pose)] / (viewNames[std::size_t(view)] + name);
}

Expected<RelitStatics> renderRelitStatics(render::VulkanContext* ctx, const face::FaceModel& model,
                                          const Capture& capture, const GroundTruth& truth,
                                          const SyntheticCaptureParams& captureParams,
                                          const RelitStaticsParams& params) {
  if (params.frameStride < 1) return Error::invalidInput("expected >= 1").atField("frame_stride");
  if (truth.frameCount < capture.frameCount || int(truth.head.size()) < capture.frameCount) {
    return Error::invalidInput("relit statics need the capture's ground truth head transforms for every frame");
  }
  if (capture.views.empty()) return Error::invalidInput("capture has no cameras");
  const CaptureCamera& first = capture.views[0].camera;
  IRA_TRY_ASSIGN(const std::unique_ptr<detail::CaptureScene> scene,
                 detail::CaptureScene::create(ctx, model, first.width, first.height, captureParams.lighting,
                                              captureParams.renderer, captureParams.skinMapSize, captureParams.seed));
  const AlignedBox3f box = scene->faceBox();
  const float radius = 0.5f * box.diagonal().norm();
  std::vector<render::Camera> renderCameras;
  for (const CaptureView& v : capture.views) {
    if (v.camera.width != first.width || v.camera.height != first.height) {
      return Error::invalidInput("relit statics need all cameras of one size");
    }
    const float depth = float((v.camera.centre() - box.center().cast<double>()).norm());
    renderCameras.push_back(detail::renderCameraFrom(v.camera, depth, 2.0f * radius));
  }
  RelitStatics out;
  out.folder = capture.folder / "static_relit";
  out.frameStride = params.frameStride;
  out.frameCount = capture.frameCount;
  for (const StaticPose& p : capture.statics) out.poseNames.push_back(p.name);
  for (const CaptureView& v : capture.views) out.viewNames.push_back(v.camera.name);
  out.renderedViews = params.views;
  if (out.renderedViews.empty()) {
    for (int v = 0; v < capture.viewCount(); ++v) out.renderedViews.push_back(v);
  }
  for (int v : out.renderedViews) {
    if (v < 0 || v >= capture.viewCount()) return Error::invalidInput("no camera " + std::to_string(v)).atField("views");
  }
  const face::BlendshapeRig rig(model);
  std::vector<Vec3f> positions;
  std::vector<int> frames;
  for (int k = 0; k < capture.frameCount; k += params.frameStride) frames.push_back(k);
  for (std::size_t s = 0; s < capture.statics.size(); ++s) {
    face::RigPose pose;
    pose.expressionWeights.assign(model.expressions.size(), 0.0f);
    for (const auto& [name, weight] : capture.statics[s].weights) {
      const int k = model.expressionIndex(name);
      if (k < 0) {
        return Error::invalidInput("static pose '" + capture.statics[s].name + "': the model has no expression '" +
                                   name + "'");
      }
      pose.expressionWeights[std::size_t(k)] = weight;
    }
    for (int k : frames) {
      if (cancelRequested()) return Error::cancelled();
      pose.head = truth.head[std::size_t(k)];
      rig.evaluate(pose, positions);
      for (const int vi : out.renderedViews) {
        const std::size_t v = std::size_t(vi);
        IRA_TRY_ASSIGN(image::Image img, scene->render(positions, renderCameras[v], capture.views[v].camera));
        if (img.channels() > 3) {
          image::Image rgb(img.width(), img.height(), 3);
          for (int y = 0; y < img.height(); ++y) {
            for (int x = 0; x < img.width(); ++x) {
              for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = img.at(x, y, c);
            }
          }
          img = std::move(rgb);
        }
        IRA_TRY(image::saveImage(out.image(int(s), int(v), k), img));
      }
    }
  }
  Json root;
  root["version"] = kRelitStaticsVersion;
  root["frame_stride"] = out.frameStride;
  root["frame_count"] = out.frameCount;
  root["frames"] = frames;
  root["poses"] = out.poseNames;
  root["views"] = out.viewNames;
  root["rendered_views"] = out.renderedViews;
  IRA_TRY(writeTextAtomic(out.folder / "relit.json", root.dump(1) + "\n"));
  return out;
}

Expected<RelitStatics> loadRelitStatics(const fs::path& folderOrJson) {
  const fs::path file = fs::is_directory(folderOrJson) ? folderOrJson / "relit.json" : folderOrJson;
  IRA_TRY_ASSIGN(const std::string text, readTextFile(file));
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    return Error::invalidInput(std::string("JSON syntax error: ") + e.what()).inFile(file);
  }
  Fields f{file};
  IRA_TRY(f.checkKeys(root, "", {"version", "frame_stride", "frame_count", "frames", "poses", "views", "rendered_views"}));
  IRA_TRY_ASSIGN(const Json* version, f.require(root, "", "version"));
  IRA_TRY_ASSIGN(const int v, f.integer(*version, "version", 0));
  if (v != kRelitStaticsVersion) return f.bad("version", "expected " + std::to_string(kRelitStaticsVersion));
  RelitStatics out;
  out.folder = fs::absolute(file).parent_path().lexically_normal();
  IRA_TRY_ASSIGN(const Json* stride, f.require(root, "", "frame_stride"));
  IRA_TRY_ASSIGN(out.frameStride, f.integer(*stride, "frame_stride", 1));
  IRA_TRY_ASSIGN(const Json* count, f.require(root, "", "frame_count"));
  IRA_TRY_ASSIGN(out.frameCount, f.integer(*count, "frame_count", 1));
  for (const char* key : {"poses", "views"}) {
    IRA_TRY_ASSIGN(const Json* list, f.require(root, "", key));
    IRA_TRY(f.array(*list, key));
    for (std::size_t i = 0; i < list->size(); ++i) {
      IRA_TRY_ASSIGN(std::string name, f.string((*list)[i], Fields::index(key, i)));
      (std::string(key) == "poses" ? out.poseNames : out.viewNames).push_back(std::move(name));
    }
  }
  IRA_TRY_ASSIGN(const Json* rendered, f.require(root, "", "rendered_views"));
  IRA_TRY(f.array(*rendered, "rendered_views"));
  for (std::size_t i = 0; i < rendered->size(); ++i) {
    IRA_TRY_ASSIGN(const int rv, f.integer((*rendered)[i], Fields::index("rendered_views", i), 0));
    if (rv >= int(out.viewNames.size())) return f.bad(Fields::index("rendered_views", i), "no such view");
    out.renderedViews.push_back(rv);
  }
  return out;
}

}  // namespace ira::capture
