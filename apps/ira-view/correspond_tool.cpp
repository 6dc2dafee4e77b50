#include "correspond_tool.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/core/timer.h"
#include "ira/correspond/blendshape_export.h"
#include "ira/correspond/correspond_preview.h"
#include "ira/correspond/scan_io.h"
#include "ira/image/sampling.h"
#include "ira/image/warp.h"
#include "ira/mesh/obj_io.h"

namespace ira::view {
namespace fs = std::filesystem;

namespace {

const char* viewName(CorrespondView v) {
  switch (v) {
    case CorrespondView::kDifference: return "difference";
    case CorrespondView::kConfidence: return "confidence";
    default: return "blend";
  }
}

fs::path resolve(const fs::path& base, const fs::path& p) { return p.is_absolute() ? p : base / p; }

}  // namespace

Expected<CorrespondSession> loadCorrespondSession(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::notFound("cannot open the session file").inFile(path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    return Error::invalidInput(std::string("JSON syntax error: ") + e.what()).inFile(path);
  }
  if (!j.is_object() || j.value("version", 0) != 1) {
    return Error::unsupported("expected a session object with version 1").inFile(path).atField("version");
  }
  const fs::path base = path.parent_path();
  CorrespondSession s;
  for (const char* key : {"source", "target"}) {
    if (!j.contains(key) || !j[key].is_string()) return Error::invalidInput("expected a scan folder").inFile(path).atField(key);
  }
  s.source = resolve(base, j["source"].get<std::string>());
  s.target = resolve(base, j["target"].get<std::string>());
  if (j.contains("mesh") && j["mesh"].is_string()) s.mesh = resolve(base, j["mesh"].get<std::string>());
  for (const char* key : {"source_landmarks", "target_landmarks"}) {
    if (!j.contains(key)) continue;
    Expected<std::vector<correspond::Landmark>> marks = correspond::landmarksFromJson(j[key]);
    if (!marks) {
      Error e = marks.error();
      return e.inFile(path).atField(std::string(key) + "." + e.field());
    }
    (std::string(key) == "source_landmarks" ? s.sourceMarks : s.targetMarks) = std::move(*marks);
  }
  if (j.contains("settings")) {
    const nlohmann::json& st = j["settings"];
    if (!st.is_object()) return Error::invalidInput("expected an object").inFile(path).atField("settings");
    try {
      s.settings.previewSize = st.value("preview_size", s.settings.previewSize);
      s.settings.blend = std::clamp(st.value("blend", s.settings.blend), 0.0f, 1.0f);
      s.settings.differenceGain = st.value("difference_gain", s.settings.differenceGain);
      s.settings.fullSolve = st.value("full_solve", s.settings.fullSolve);
      const std::string view = st.value("view", std::string("blend"));
      if (view == "difference") s.settings.view = CorrespondView::kDifference;
      else if (view == "confidence") s.settings.view = CorrespondView::kConfidence;
      else if (view == "blend") s.settings.view = CorrespondView::kBlend;
      else return Error::invalidInput("expected blend, difference or confidence").inFile(path).atField("settings.view");
    } catch (const nlohmann::json::exception& e) {
      return Error::invalidInput(std::string("mistyped setting: ") + e.what()).inFile(path).atField("settings");
    }
    if (s.settings.previewSize < 0 || s.settings.previewSize > 8192) {
      return Error::invalidInput("expected 0..8192").inFile(path).atField("settings.preview_size");
    }
  }
  return s;
}

Status saveCorrespondSession(const fs::path& path, const CorrespondSession& s, int width, int height) {
  nlohmann::json j = {{"version", 1},
                      {"source", fs::absolute(s.source).lexically_normal().string()},
                      {"target", fs::absolute(s.target).lexically_normal().string()},
                      {"mesh", s.mesh ? nlohmann::json(fs::absolute(*s.mesh).lexically_normal().string()) : nlohmann::json()},
                      {"source_landmarks", correspond::landmarksToJson(s.sourceMarks, width, height)},
                      {"target_landmarks", correspond::landmarksToJson(s.targetMarks, width, height)},
                      {"settings",
                       {{"preview_size", s.settings.previewSize},
                        {"blend", s.settings.blend},
                        {"view", viewName(s.settings.view)},
                        {"difference_gain", s.settings.differenceGain},
                        {"full_solve", s.settings.fullSolve}}}};
  return writeTextAtomic(path, j.dump(2) + "\n");
}

Expected<CorrespondTool> CorrespondTool::load(CorrespondSession session) {
  CorrespondTool t;
  IRA_TRY_ASSIGN(t.full_.source, correspond::loadScan(session.source));
  IRA_TRY_ASSIGN(t.full_.target, correspond::loadScan(session.target));
  if (t.full_.source.albedo.width() != t.full_.target.albedo.width() ||
      t.full_.source.albedo.height() != t.full_.target.albedo.height() ||
      t.full_.source.albedo.channels() != t.full_.target.albedo.channels()) {
    return Error::invalidInput("source and target albedo differ in size or channels").inFile(session.source / "albedo.exr");
  }
  const int size = session.settings.previewSize;
  if (size > 0 && (size != t.width() || size != t.height())) {
    t.preview_.source = correspond::resizeScan(t.full_.source, size);
    t.preview_.target = correspond::resizeScan(t.full_.target, size);
  } else {
    t.preview_ = t.full_;
  }
  std::error_code ec;
  if (!session.mesh && fs::exists(session.target / "mesh_in_scan_layout.obj", ec)) {
    session.mesh = session.target / "mesh_in_scan_layout.obj";
  }
  if (session.mesh) {
    IRA_TRY_ASSIGN(t.mesh_, mesh::readObj(*session.mesh));
    if (!t.mesh_.hasUvs()) return Error::invalidInput("the preview mesh needs UVs in the target layout").inFile(*session.mesh);
    t.offsets_.assign(t.mesh_.positions.size(), Vec3f::Zero());
  }
  for (bool src : {true, false}) {
    auto& marks = src ? session.sourceMarks : session.targetMarks;
    const fs::path file = (src ? session.source : session.target) / "landmarks.json";
    if (marks.empty() && fs::exists(file, ec)) {
      IRA_TRY_ASSIGN(marks, correspond::readLandmarksJson(file));
    }
  }
  t.session_ = std::move(session);
  return t;
}

int CorrespondTool::addPair(bool inSource, const Vec2f& pixel) {
  int id = 0;
  for (const auto* list : {&session_.sourceMarks, &session_.targetMarks}) {
    for (const correspond::Landmark& l : *list) id = std::max(id, l.id + 1);
  }
  const Vec2f p = pixel.cwiseMax(Vec2f::Zero()).cwiseMin(Vec2f(float(width()), float(height())));
  session_.sourceMarks.push_back({id, p, false});
  session_.targetMarks.push_back({id, p, false});
  (void)inSource;  // same relative position in both scans (they share the size)
  return id;
}

void CorrespondTool::movePoint(bool inSource, int id, const Vec2f& pixel) {
  for (correspond::Landmark& l : inSource ? session_.sourceMarks : session_.targetMarks) {
    if (l.id == id) l.pixel = pixel.cwiseMax(Vec2f::Zero()).cwiseMin(Vec2f(float(width()), float(height())));
  }
}

void CorrespondTool::deletePair(int id) {
  for (auto* list : {&session_.sourceMarks, &session_.targetMarks}) {
    list->erase(std::remove_if(list->begin(), list->end(), [id](const correspond::Landmark& l) { return l.id == id; }),
                list->end());
  }
}

void CorrespondTool::togglePin(int id) {
  bool pinned = false;
  for (const auto* list : {&session_.sourceMarks, &session_.targetMarks}) {
    for (const correspond::Landmark& l : *list) pinned = pinned || (l.id == id && l.pinned);
  }
  for (auto* list : {&session_.sourceMarks, &session_.targetMarks}) {
    for (correspond::Landmark& l : *list) {
      if (l.id == id) l.pinned = !pinned;
    }
  }
}

int CorrespondTool::pick(bool inSource, const Vec2f& pixel, float radius) const {
  int best = -1;
  float bestD = radius;
  for (const correspond::Landmark& l : marks(inSource)) {
    const float d = (l.pixel - pixel).norm();
    if (d <= bestD) {
      bestD = d;
      best = l.id;
    }
  }
  return best;
}

Status CorrespondTool::update() {
  const Timer timer;
  IRA_TRY_ASSIGN(correspond::LandmarkPairs pairs, correspond::pairLandmarks(session_.sourceMarks, session_.targetMarks));
  const int size = preview_.target.albedo.width();
  pairs = correspond::scaleLandmarkPairs(pairs, width(), size);
  const correspond::CorrespondParams params =
      session_.settings.fullSolve ? correspond::CorrespondParams{} : correspond::previewCorrespondParams();
  std::vector<Vec2f> pins;
  for (std::size_t i = 0; i < pairs.target.size(); ++i) {
    if (pairs.pinned[i]) pins.push_back(pairs.target[i]);
  }
  if (targetInput_.empty() || pins != targetInputPins_ || targetInputFull_ != session_.settings.fullSolve) {
    targetInput_ = correspond::prepareTargetFlowInput(preview_.target, pairs, params);
    targetInputPins_ = pins;
    targetInputFull_ = session_.settings.fullSolve;
  }
  IRA_TRY_ASSIGN(result_, correspond::correspondScans(preview_.source, preview_.target, pairs, params, targetInput_));

  // Statistics over the target's valid texels.
  double conf = 0.0, diff = 0.0;
  std::size_t n = 0;
  const image::Image& mask = preview_.target.mask;
  const int c = result_.difference.channels();
  for (std::size_t i = 0; i < result_.difference.pixelCount(); ++i) {
    if (!mask.empty() && mask.data()[i] < 0.5f) continue;
    conf += result_.confidence.empty() ? 0.0 : result_.confidence.data()[i];
    for (int k = 0; k < c; ++k) diff += result_.difference.data()[i * std::size_t(c) + std::size_t(k)] / c;
    ++n;
  }
  meanConfidence_ = n ? conf / double(n) : 0.0;
  meanDifference_ = n ? diff / double(n) : 0.0;

  // 3D geometry blend: the warped source positions looked up at the mesh's UVs, relative to the
  // target's (blendshape_export.h), where both scans are valid.
  if (!mesh_.positions.empty() && !preview_.source.position.empty() && !preview_.target.position.empty()) {
    const image::Image warpedPosition = image::warpImage(preview_.source.position, result_.displacement).image;
    IRA_TRY_ASSIGN(const correspond::ExportedShape shape,
                   correspond::exportBlendshape(mesh_, preview_.target.position, warpedPosition, "preview"));
    std::vector<std::uint8_t> valid(mesh_.positions.size(), 1);
    for (std::size_t k = 0; k < mesh_.cornerPosition.size(); ++k) {
      const std::uint32_t uv = mesh_.cornerUv[k];
      if (uv == mesh::kNoIndex) continue;
      // Every texel of the bilinear footprint the lookup reads must be valid in both scans: a
      // footprint that straddles a mask border mixes in positions of no surface.
      const Vec2f t = mesh_.uvs[uv];
      const int x0 = int(std::floor(t.x() * float(size) - 0.5f));
      const int y0 = int(std::floor((1.0f - t.y()) * float(size) - 0.5f));
      bool ok = true;
      for (int dy = 0; dy < 2 && ok; ++dy) {
        for (int dx = 0; dx < 2 && ok; ++dx) {
          const int x = std::clamp(x0 + dx, 0, size - 1), y = std::clamp(y0 + dy, 0, size - 1);
          ok = (mask.empty() || mask.at(x, y) >= 0.5f) && result_.warped.mask.at(x, y) >= 0.5f;
        }
      }
      if (!ok) valid[mesh_.cornerPosition[k]] = 0;
    }
    std::fill(offsets_.begin(), offsets_.end(), Vec3f::Zero());
    for (std::size_t i = 0; i < shape.delta.vertices.size(); ++i) {
      const std::uint32_t v = shape.delta.vertices[i];
      if (valid[v]) offsets_[v] = shape.delta.offsets[i];
    }
  }
  solved_ = true;
  ++solveCount_;
  lastSeconds_ = timer.seconds();
  return {};
}

image::Image CorrespondTool::resultImage() const {
  const image::Image& target = preview_.target.albedo;
  if (!solved_) return target;
  const int w = target.width(), h = target.height(), c = target.channels();
  image::Image out(w, h, 3);
  const CorrespondSettings& s = session_.settings;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < 3; ++k) {
        const int kk = std::min(k, c - 1);
        float v = 0.0f;
        if (s.view == CorrespondView::kConfidence) {
          v = result_.confidence.empty() ? 0.0f : result_.confidence.at(x, y);
        } else if (s.view == CorrespondView::kDifference) {
          v = std::min(1.0f, result_.difference.at(x, y, kk) * s.differenceGain);
        } else {
          const float a = target.at(x, y, kk);
          const float b = result_.warped.mask.at(x, y) >= 0.5f ? result_.warped.albedo.at(x, y, kk) : a;
          v = a + s.blend * (b - a);
        }
        out.at(x, y, k) = v;
      }
    }
  }
  return out;
}

std::vector<Vec3f> CorrespondTool::blendedPositions(float t) const {
  std::vector<Vec3f> p = mesh_.positions;
  for (std::size_t i = 0; i < p.size() && i < offsets_.size(); ++i) p[i] += t * offsets_[i];
  return p;
}

}  // namespace ira::view
