#include "ira/capture/relit_statics.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "capture_scene.h"
#include "ira/core/atomic_file.h"
#include "ira/core/cancel.h"
#include "ira/core/check.h"
#include "ira/face/blendshape_rig.h"
#include "ira/image/image_io.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;
using detail::parseJson;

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

const Affine3f* RelitStatics::keyHead(int frame) const {
  const int key = keyFrame(frame);
  for (std::size_t i = 0; i < frames.size() && i < heads.size(); ++i) {
    if (frames[i] == key) return &heads[i];
  }
  return nullptr;
}

bool RelitStatics::hasImage(int pose, int frame) const {
  if (renderedPairs.empty()) return true;
  return std::binary_search(renderedPairs.begin(), renderedPairs.end(), std::pair<int, int>{pose, keyFrame(frame)});
}

std::vector<std::pair<int, int>> relitPairsOfGraph(const FlowGraph& graph) {
  std::vector<std::pair<int, int>> pairs;
  for (const StaticEdge& e : graph.staticEdges) pairs.push_back({e.pose, e.frame});
  return pairs;
}

namespace {

// 64-bit FNV-1a of a text, as 16 hex digits (RelitStatics::contentHash).
std::string fnv1aHex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[24];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

Json headRow(const Affine3f& h) {
  Json row = Json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) row.push_back(h.matrix()(r, c));
  }
  return row;
}

}  // namespace

Expected<RelitStatics> renderRelitStatics(render::VulkanContext* ctx, const face::FaceModel& model,
                                          const Capture& capture, const GroundTruth& truth,
                                          const SyntheticCaptureParams& captureParams,
                                          const RelitStaticsParams& params,
                                          const std::function<void(int, int)>& onImage) {
  if (params.frameStride < 1) return Error::invalidInput("expected >= 1").atField("frame_stride");
  std::vector<int> frames;
  for (int k = 0; k < capture.frameCount; k += params.frameStride) frames.push_back(k);
  const bool given = !params.heads.empty();
  const std::vector<Affine3f>& heads = given ? params.heads : truth.head;
  if (frames.empty()) return Error::invalidInput("capture has no frames");
  if (int(heads.size()) <= frames.back()) {
    return given ? Error::invalidInput("relit statics need a head transform for key frame " + std::to_string(frames.back()) +
                                       ", got " + std::to_string(heads.size()) + " transforms").atField("heads")
                 : Error::invalidInput("relit statics need the capture's ground truth head transforms up to frame " +
                                       std::to_string(frames.back()) + " (or given heads)");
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
  out.frames = frames;
  out.headSource = !params.headSource.empty() ? params.headSource : given ? "given" : "truth";
  for (int k : frames) out.heads.push_back(heads[std::size_t(k)]);
  for (const auto& [pose, frame] : params.pairs) {
    if (pose < 0 || pose >= int(capture.statics.size()) || frame < 0 || frame >= capture.frameCount) {
      return Error::invalidInput("no static pose " + std::to_string(pose) + " or frame " + std::to_string(frame) +
                                 " in the capture").atField("pairs");
    }
    out.renderedPairs.push_back({pose, out.keyFrame(frame)});
  }
  std::sort(out.renderedPairs.begin(), out.renderedPairs.end());
  out.renderedPairs.erase(std::unique(out.renderedPairs.begin(), out.renderedPairs.end()), out.renderedPairs.end());
  if (out.renderedViews.empty()) {
    for (int v = 0; v < capture.viewCount(); ++v) out.renderedViews.push_back(v);
  }
  for (int v : out.renderedViews) {
    if (v < 0 || v >= capture.viewCount()) return Error::invalidInput("no camera " + std::to_string(v)).atField("views");
  }
  // The old relit.json goes first: images of an interrupted render must not pass for the old set.
  std::error_code ec;
  fs::remove(out.folder / "relit.json", ec);
  const face::BlendshapeRig rig(model);
  std::vector<Vec3f> positions;
  const int total = int((out.renderedPairs.empty() ? capture.statics.size() * frames.size() : out.renderedPairs.size()) *
                        out.renderedViews.size());
  int done = 0;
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
      if (!out.hasImage(int(s), k)) continue;
      if (cancelRequested()) return Error::cancelled();
      pose.head = heads[std::size_t(k)];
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
        if (onImage) onImage(++done, total);
      }
    }
  }
  IRA_TRY(saveRelitStatics(out));
  return out;
}

Status saveRelitStatics(const RelitStatics& relit) {
  IRA_CHECK(relit.heads.size() == relit.frames.size(), "saveRelitStatics: one head transform per key frame");
  Json root;
  root["version"] = kRelitStaticsVersion;
  root["frame_stride"] = relit.frameStride;
  root["frame_count"] = relit.frameCount;
  root["frames"] = relit.frames;
  root["poses"] = relit.poseNames;
  root["views"] = relit.viewNames;
  root["rendered_views"] = relit.renderedViews;
  root["head_source"] = relit.headSource;
  Json rows = Json::array();
  for (const Affine3f& h : relit.heads) rows.push_back(headRow(h));
  root["head_transforms"] = std::move(rows);
  if (!relit.renderedPairs.empty()) {
    Json pairs = Json::array();
    for (const auto& [pose, key] : relit.renderedPairs) pairs.push_back({pose, key});
    root["rendered_pairs"] = std::move(pairs);
  }
  return writeTextAtomic(relit.folder / "relit.json", root.dump(1) + "\n");
}

Expected<RelitStatics> loadRelitStatics(const fs::path& folderOrJson) {
  const fs::path file = fs::is_directory(folderOrJson) ? folderOrJson / "relit.json" : folderOrJson;
  IRA_TRY_ASSIGN(const std::string text, readTextFile(file));
  IRA_TRY_ASSIGN(const Json root, parseJson(text, file));
  Fields f{file};
  IRA_TRY_ASSIGN(const Json* version, f.require(root, "", "version"));
  IRA_TRY_ASSIGN(const int v, f.integer(*version, "version", 0));
  if (v != 1 && v != kRelitStaticsVersion) return f.bad("version", "expected 1 or " + std::to_string(kRelitStaticsVersion));
  if (v == 1) {
    IRA_TRY(f.checkKeys(root, "", {"version", "frame_stride", "frame_count", "frames", "poses", "views", "rendered_views"}));
  } else {
    IRA_TRY(f.checkKeys(root, "", {"version", "frame_stride", "frame_count", "frames", "poses", "views", "rendered_views",
                                   "head_source", "head_transforms", "rendered_pairs"}));
  }
  RelitStatics out;
  out.version = v;
  out.contentHash = fnv1aHex(text);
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
  IRA_TRY_ASSIGN(const Json* frames, f.require(root, "", "frames"));
  IRA_TRY(f.array(*frames, "frames"));
  for (std::size_t i = 0; i < frames->size(); ++i) {
    IRA_TRY_ASSIGN(const int k, f.integer((*frames)[i], Fields::index("frames", i), 0));
    if (k >= out.frameCount) return f.bad(Fields::index("frames", i), "frame outside frame_count");
    out.frames.push_back(k);
  }
  if (v == 1) {
    out.headSource = "truth";
    return out;
  }
  IRA_TRY_ASSIGN(const Json* source, f.require(root, "", "head_source"));
  IRA_TRY_ASSIGN(out.headSource, f.string(*source, "head_source"));
  IRA_TRY_ASSIGN(const Json* heads, f.require(root, "", "head_transforms"));
  IRA_TRY(f.array(*heads, "head_transforms", out.frames.size()));
  if (heads->size() != out.frames.size()) return f.bad("head_transforms", "expected one row per frame");
  for (std::size_t r = 0; r < heads->size(); ++r) {
    const std::string field = Fields::index("head_transforms", r);
    IRA_TRY(f.array((*heads)[r], field, 12));
    Affine3f h = Affine3f::Identity();
    for (std::size_t i = 0; i < 12; ++i) {
      IRA_TRY_ASSIGN(const double m, f.number((*heads)[r][i], Fields::index(field, i)));
      h.matrix()(Eigen::Index(i / 4), Eigen::Index(i % 4)) = float(m);
    }
    out.heads.push_back(h);
  }
  if (const auto it = root.find("rendered_pairs"); it != root.end()) {
    IRA_TRY(f.array(*it, "rendered_pairs"));
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string field = Fields::index("rendered_pairs", i);
      IRA_TRY(f.array((*it)[i], field, 2));
      IRA_TRY_ASSIGN(const int pose, f.integer((*it)[i][0], Fields::index(field, 0), 0));
      IRA_TRY_ASSIGN(const int key, f.integer((*it)[i][1], Fields::index(field, 1), 0));
      if (pose >= int(out.poseNames.size())) return f.bad(Fields::index(field, 0), "no such pose");
      if (std::find(out.frames.begin(), out.frames.end(), key) == out.frames.end()) {
        return f.bad(Fields::index(field, 1), "not one of frames");
      }
      out.renderedPairs.push_back({pose, key});
    }
    std::sort(out.renderedPairs.begin(), out.renderedPairs.end());
  }
  return out;
}

}  // namespace ira::capture
