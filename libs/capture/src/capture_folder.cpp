#include "ira/capture/capture_folder.h"

#include <set>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "ira/face/face_regions.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;
using detail::parseJson;

int Capture::staticIndex(const std::string& name) const {
  for (std::size_t i = 0; i < statics.size(); ++i) {
    if (statics[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

bool isRegionName(const std::string& name) {
  for (const char* r : face::faceRegionNames()) {
    if (name == r) return true;
  }
  return false;
}

Expected<CaptureView> parseView(const Fields& f, const Json& j, const std::string& field, const fs::path& root) {
  IRA_TRY(f.checkKeys(j, field, {"name", "width", "height", "fx", "fy", "cx", "cy", "distortion", "R", "t",
                                 "time_offset_s", "video", "frames"}));
  CaptureView view;
  CaptureCamera& c = view.camera;
  IRA_TRY_ASSIGN(const Json* name, f.require(j, field, "name"));
  IRA_TRY_ASSIGN(c.name, f.string(*name, Fields::key(field, "name")));
  if (c.name.empty()) return f.bad(Fields::key(field, "name"), "expected a non-empty name");
  IRA_TRY_ASSIGN(const Json* w, f.require(j, field, "width"));
  IRA_TRY_ASSIGN(c.width, f.integer(*w, Fields::key(field, "width"), 1));
  IRA_TRY_ASSIGN(const Json* h, f.require(j, field, "height"));
  IRA_TRY_ASSIGN(c.height, f.integer(*h, Fields::key(field, "height"), 1));
  double* intrinsics[] = {&c.fx, &c.fy};
  const char* intrinsicNames[] = {"fx", "fy"};
  for (int i = 0; i < 2; ++i) {
    IRA_TRY_ASSIGN(const Json* v, f.require(j, field, intrinsicNames[i]));
    IRA_TRY_ASSIGN(*intrinsics[i], f.positive(*v, Fields::key(field, intrinsicNames[i])));
  }
  IRA_TRY_ASSIGN(const Json* cx, f.require(j, field, "cx"));
  IRA_TRY_ASSIGN(c.cx, f.number(*cx, Fields::key(field, "cx")));
  IRA_TRY_ASSIGN(const Json* cy, f.require(j, field, "cy"));
  IRA_TRY_ASSIGN(c.cy, f.number(*cy, Fields::key(field, "cy")));
  if (auto it = j.find("distortion"); it != j.end()) {
    const std::string df = Fields::key(field, "distortion");
    IRA_TRY(f.array(*it, df, 5));
    for (std::size_t i = 0; i < 5; ++i) {
      IRA_TRY_ASSIGN(c.distortion[i], f.number((*it)[i], Fields::index(df, i)));
    }
  }
  IRA_TRY_ASSIGN(const Json* r, f.require(j, field, "R"));
  const std::string rf = Fields::key(field, "R");
  IRA_TRY(f.array(*r, rf, 3));
  for (std::size_t i = 0; i < 3; ++i) {
    IRA_TRY(f.array((*r)[i], Fields::index(rf, i), 3));
    for (std::size_t k = 0; k < 3; ++k) {
      IRA_TRY_ASSIGN(c.R(Eigen::Index(i), Eigen::Index(k)), f.number((*r)[i][k], Fields::index(Fields::index(rf, i), k)));
    }
  }
  const double orthoError = (c.R * c.R.transpose() - Mat3d::Identity()).cwiseAbs().maxCoeff();
  if (orthoError > 1e-4 || c.R.determinant() < 0) {
    return f.bad(rf, "expected a rotation matrix (orthonormal, determinant +1); |R R^T - I| = " +
                         std::to_string(orthoError) + ", det = " + std::to_string(c.R.determinant()));
  }
  IRA_TRY_ASSIGN(const Json* t, f.require(j, field, "t"));
  const std::string tf = Fields::key(field, "t");
  IRA_TRY(f.array(*t, tf, 3));
  for (std::size_t i = 0; i < 3; ++i) {
    IRA_TRY_ASSIGN(c.t[Eigen::Index(i)], f.number((*t)[i], Fields::index(tf, i)));
  }
  if (auto it = j.find("time_offset_s"); it != j.end()) {
    IRA_TRY_ASSIGN(view.timeOffsetSeconds, f.number(*it, Fields::key(field, "time_offset_s")));
  }
  const bool hasVideo = j.contains("video");
  const bool hasFrames = j.contains("frames");
  if (hasVideo == hasFrames) {
    return f.bad(field, "expected exactly one of \"video\" (an MP4 file) or \"frames\" (an image-sequence pattern)");
  }
  if (hasVideo) {
    IRA_TRY_ASSIGN(const std::string video, f.string(j["video"], Fields::key(field, "video")));
    view.video = (root / video).lexically_normal();
  } else {
    IRA_TRY_ASSIGN(const std::string frames, f.string(j["frames"], Fields::key(field, "frames")));
    view.frames = (root / frames).lexically_normal();
  }
  return view;
}

Expected<StaticPose> parseStatic(const Fields& f, const Json& j, const std::string& field, const fs::path& root,
                                 std::size_t cameras) {
  IRA_TRY(f.checkKeys(j, field, {"name", "weights", "frame_stride", "key_regions", "images"}));
  StaticPose pose;
  IRA_TRY_ASSIGN(const Json* name, f.require(j, field, "name"));
  IRA_TRY_ASSIGN(pose.name, f.string(*name, Fields::key(field, "name")));
  if (pose.name.empty()) return f.bad(Fields::key(field, "name"), "expected a non-empty name");
  if (auto it = j.find("weights"); it != j.end()) {
    const std::string wf = Fields::key(field, "weights");
    if (!it->is_object()) return f.bad(wf, "expected an object {shape: weight}, got " + Fields::typeName(*it));
    for (const auto& [k, v] : it->items()) {
      IRA_TRY_ASSIGN(const double w, f.number(v, Fields::key(wf, k)));
      pose.weights[k] = static_cast<float>(w);
    }
  }
  if (auto it = j.find("frame_stride"); it != j.end()) {
    IRA_TRY_ASSIGN(pose.frameStride, f.integer(*it, Fields::key(field, "frame_stride"), 1));
  }
  if (auto it = j.find("key_regions"); it != j.end()) {
    const std::string kf = Fields::key(field, "key_regions");
    IRA_TRY(f.array(*it, kf));
    for (std::size_t i = 0; i < it->size(); ++i) {
      IRA_TRY_ASSIGN(std::string region, f.string((*it)[i], Fields::index(kf, i)));
      if (!isRegionName(region)) {
        return f.bad(Fields::index(kf, i), "expected a facial region name (forehead, brow_L, ..., jaw_R), got '" +
                                               region + "'");
      }
      pose.keyRegions.push_back(std::move(region));
    }
  }
  IRA_TRY_ASSIGN(const Json* images, f.require(j, field, "images"));
  const std::string imf = Fields::key(field, "images");
  IRA_TRY(f.array(*images, imf));
  if (images->size() != cameras) {
    return f.bad(imf, "expected one image per camera (" + std::to_string(cameras) + "), got " +
                          std::to_string(images->size()));
  }
  for (std::size_t i = 0; i < images->size(); ++i) {
    IRA_TRY_ASSIGN(const std::string image, f.string((*images)[i], Fields::index(imf, i)));
    pose.images.push_back((root / image).lexically_normal());
  }
  return pose;
}

Status checkExists(const Fields& f, const fs::path& path, const std::string& field) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    return Error::notFound("file does not exist: " + path.string()).inFile(f.file).atField(field);
  }
  return {};
}

std::string relativeString(const fs::path& path, const fs::path& root) {
  const fs::path rel = path.lexically_relative(root);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return path.generic_string();
}

}  // namespace

Expected<Capture> loadCapture(const fs::path& folderOrJson, bool checkFiles) {
  std::error_code ec;
  const fs::path file = fs::is_directory(folderOrJson, ec) ? folderOrJson / "capture.json" : folderOrJson;
  IRA_TRY_ASSIGN(const std::string text, readTextFile(file));
  IRA_TRY_ASSIGN(const Json root, parseJson(text, file));
  Fields f{file};
  IRA_TRY(f.checkKeys(root, "", {"version", "description", "fps", "frame_count", "primary_camera", "cameras",
                                 "static_poses", "region_maps", "ground_truth"}));
  Capture capture;
  capture.folder = fs::absolute(file).parent_path().lexically_normal();
  const fs::path& base = capture.folder;
  IRA_TRY_ASSIGN(const Json* version, f.require(root, "", "version"));
  IRA_TRY_ASSIGN(const int v, f.integer(*version, "version", 0));
  if (v != kCaptureVersion) {
    return f.bad("version", "expected " + std::to_string(kCaptureVersion) + ", got " + std::to_string(v));
  }
  if (auto it = root.find("description"); it != root.end()) {
    IRA_TRY_ASSIGN(capture.description, f.string(*it, "description"));
  }
  IRA_TRY_ASSIGN(const Json* fps, f.require(root, "", "fps"));
  IRA_TRY_ASSIGN(capture.fps, f.positive(*fps, "fps"));
  IRA_TRY_ASSIGN(const Json* frames, f.require(root, "", "frame_count"));
  IRA_TRY_ASSIGN(capture.frameCount, f.integer(*frames, "frame_count", 1));
  IRA_TRY_ASSIGN(const Json* cameras, f.require(root, "", "cameras"));
  IRA_TRY(f.array(*cameras, "cameras"));
  if (cameras->empty()) return f.bad("cameras", "expected at least one camera");
  std::set<std::string> names;
  for (std::size_t i = 0; i < cameras->size(); ++i) {
    const std::string field = Fields::index("cameras", i);
    IRA_TRY_ASSIGN(CaptureView view, parseView(f, (*cameras)[i], field, base));
    if (!names.insert(view.camera.name).second) {
      return f.bad(Fields::key(field, "name"), "duplicate camera name '" + view.camera.name + "'");
    }
    if (checkFiles) {
      if (!view.video.empty()) IRA_TRY(checkExists(f, view.video, Fields::key(field, "video")));
      if (!view.frames.empty()) IRA_TRY(checkExists(f, view.frames.parent_path(), Fields::key(field, "frames")));
    }
    capture.views.push_back(std::move(view));
  }
  if (auto it = root.find("primary_camera"); it != root.end()) {
    IRA_TRY_ASSIGN(capture.primaryCamera, f.integer(*it, "primary_camera", 0));
    if (capture.primaryCamera >= capture.viewCount()) {
      return f.bad("primary_camera", "expected a camera index < " + std::to_string(capture.viewCount()) + ", got " +
                                         std::to_string(capture.primaryCamera));
    }
  }
  IRA_TRY_ASSIGN(const Json* statics, f.require(root, "", "static_poses"));
  IRA_TRY(f.array(*statics, "static_poses"));
  if (statics->empty()) return f.bad("static_poses", "expected at least one static pose (the neutral scan first)");
  names.clear();
  for (std::size_t i = 0; i < statics->size(); ++i) {
    const std::string field = Fields::index("static_poses", i);
    IRA_TRY_ASSIGN(StaticPose pose, parseStatic(f, (*statics)[i], field, base, capture.views.size()));
    if (!names.insert(pose.name).second) {
      return f.bad(Fields::key(field, "name"), "duplicate static pose name '" + pose.name + "'");
    }
    if (checkFiles) {
      for (std::size_t k = 0; k < pose.images.size(); ++k) {
        IRA_TRY(checkExists(f, pose.images[k], Fields::index(Fields::key(field, "images"), k)));
      }
    }
    capture.statics.push_back(std::move(pose));
  }
  IRA_TRY_ASSIGN(const Json* regions, f.require(root, "", "region_maps"));
  IRA_TRY(f.array(*regions, "region_maps"));
  if (regions->size() != capture.views.size()) {
    return f.bad("region_maps", "expected one region map per camera (" + std::to_string(capture.views.size()) +
                                    "), got " + std::to_string(regions->size()));
  }
  for (std::size_t i = 0; i < regions->size(); ++i) {
    IRA_TRY_ASSIGN(const std::string path, f.string((*regions)[i], Fields::index("region_maps", i)));
    capture.regionMaps.push_back((base / path).lexically_normal());
    if (checkFiles) IRA_TRY(checkExists(f, capture.regionMaps.back(), Fields::index("region_maps", i)));
  }
  if (auto it = root.find("ground_truth"); it != root.end()) {
    IRA_TRY_ASSIGN(const std::string path, f.string(*it, "ground_truth"));
    capture.groundTruth = (base / path).lexically_normal();
    if (checkFiles) IRA_TRY(checkExists(f, capture.groundTruth, "ground_truth"));
  }
  return capture;
}

Status saveCapture(const Capture& capture) {
  IRA_CHECK(!capture.folder.empty(), "saveCapture: capture.folder must be set");
  const fs::path& base = capture.folder;
  Json root;
  root["version"] = kCaptureVersion;
  if (!capture.description.empty()) root["description"] = capture.description;
  root["fps"] = capture.fps;
  root["frame_count"] = capture.frameCount;
  root["primary_camera"] = capture.primaryCamera;
  Json cameras = Json::array();
  for (const CaptureView& view : capture.views) {
    const CaptureCamera& c = view.camera;
    Json j;
    j["name"] = c.name;
    j["width"] = c.width;
    j["height"] = c.height;
    j["fx"] = c.fx;
    j["fy"] = c.fy;
    j["cx"] = c.cx;
    j["cy"] = c.cy;
    j["distortion"] = c.distortion;
    Json r = Json::array();
    for (int i = 0; i < 3; ++i) r.push_back({c.R(i, 0), c.R(i, 1), c.R(i, 2)});
    j["R"] = r;
    j["t"] = {c.t.x(), c.t.y(), c.t.z()};
    j["time_offset_s"] = view.timeOffsetSeconds;
    if (!view.video.empty()) j["video"] = relativeString(view.video, base);
    if (!view.frames.empty()) j["frames"] = relativeString(view.frames, base);
    cameras.push_back(std::move(j));
  }
  root["cameras"] = std::move(cameras);
  Json statics = Json::array();
  for (const StaticPose& pose : capture.statics) {
    Json j;
    j["name"] = pose.name;
    Json w = Json::object();
    for (const auto& [k, v] : pose.weights) w[k] = v;
    j["weights"] = std::move(w);
    j["frame_stride"] = pose.frameStride;
    j["key_regions"] = pose.keyRegions;
    Json images = Json::array();
    for (const fs::path& p : pose.images) images.push_back(relativeString(p, base));
    j["images"] = std::move(images);
    statics.push_back(std::move(j));
  }
  root["static_poses"] = std::move(statics);
  Json regions = Json::array();
  for (const fs::path& p : capture.regionMaps) regions.push_back(relativeString(p, base));
  root["region_maps"] = std::move(regions);
  if (!capture.groundTruth.empty()) root["ground_truth"] = relativeString(capture.groundTruth, base);
  return writeTextAtomic(base / "capture.json", root.dump(2) + "\n");
}

}  // namespace ira::capture
