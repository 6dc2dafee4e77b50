#pragma once
// `ira-view correspond`: the state of the interactive Vuvuzela tool, independent of the window:
// the two scans (full and preview resolution), the user's corresponding points, the last preview
// solve and the images the panes show. The window loop is correspond_app.h.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483: "The user clicks corresponding
// points in the source and target scans"; pinned points; the result checked by blending.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/correspond/correspond_scans.h"
#include "ira/correspond/landmarks.h"
#include "ira/mesh/mesh.h"

namespace ira::view {

// The view of the result pane.
enum class CorrespondView { kBlend = 0, kDifference = 1, kConfidence = 2 };

struct CorrespondSettings {
  int previewSize = 1024;   // texels: both scans resized to this for Update (0 = as stored)
  float blend = 1.0f;       // 0 = target, 1 = warped source (texture and 3D geometry)
  CorrespondView view = CorrespondView::kBlend;
  float differenceGain = 4.0f;  // difference view: |warped - target| x gain
  bool fullSolve = false;   // Update runs the full two-pass CorrespondParams instead of the preview
};

// A session file (JSON, version 1): {"version": 1, "source": DIR, "target": DIR, "mesh": OBJ or
// null, "source_landmarks": <landmarks.json object>, "target_landmarks": <landmarks.json object>,
// "settings": {"preview_size", "blend", "view": "blend"|"difference"|"confidence",
// "difference_gain", "full_solve"}}; the landmark objects are correspond::landmarksToJson's (the
// scans' landmarks.json format, pixels of the full-resolution scan). Relative paths are relative
// to the session file's folder.
struct CorrespondSession {
  std::filesystem::path source, target;
  std::optional<std::filesystem::path> mesh;  // artist mesh with UVs in the target layout
  std::vector<correspond::Landmark> sourceMarks, targetMarks;
  CorrespondSettings settings;
};

// Errors name the file and field.
Expected<CorrespondSession> loadCorrespondSession(const std::filesystem::path& path);
Status saveCorrespondSession(const std::filesystem::path& path, const CorrespondSession& session, int width, int height);

class CorrespondTool {
 public:
  // Loads both scans (correspond::loadScan), their preview copies and the mesh (default:
  // TARGET/mesh_in_scan_layout.obj when present). Landmarks: the session's, else each scan's
  // landmarks.json (absent: none).
  static Expected<CorrespondTool> load(CorrespondSession session);

  CorrespondSession& session() { return session_; }
  const CorrespondSession& session() const { return session_; }
  int width() const { return full_.target.albedo.width(); }    // full-resolution scan size
  int height() const { return full_.target.albedo.height(); }

  // Editing (pixel positions of the full-resolution scans). Ids pair points across the scans.
  // addPair puts a new id at `pixel` in the clicked scan and at the same relative position in the
  // other; returns the id.
  int addPair(bool inSource, const Vec2f& pixel);
  void movePoint(bool inSource, int id, const Vec2f& pixel);
  void deletePair(int id);
  void togglePin(int id);
  // The id of the point of that scan within `radius` pixels of `pixel`, or -1.
  int pick(bool inSource, const Vec2f& pixel, float radius) const;
  const std::vector<correspond::Landmark>& marks(bool inSource) const {
    return inSource ? session_.sourceMarks : session_.targetMarks;
  }

  // Runs the solve at the preview size (previewCorrespondParams, or the full params when
  // settings.fullSolve) with the current points; the target's flow input is cached between
  // Updates while the target's pinned points stay. Errors: fewer than 3 pairs, flow failures.
  Status update();
  bool solved() const { return solved_; }
  double lastSeconds() const { return lastSeconds_; }
  const correspond::CorrespondResult& result() const { return result_; }

  // Pane images (preview size, linear RGB): source albedo, target albedo, and the result pane for
  // the current view and blend (target albedo before the first Update).
  const image::Image& sourceImage() const { return preview_.source.albedo; }
  const image::Image& targetImage() const { return preview_.target.albedo; }
  image::Image resultImage() const;
  // Mean NCC confidence over the target mask and the mean |difference|, after an Update.
  double meanConfidence() const { return meanConfidence_; }
  double meanDifference() const { return meanDifference_; }

  // The 3D preview: the artist mesh (empty when none) and its per-vertex offsets towards the
  // source expression (looked up in the warped source position map; zero before an Update).
  const mesh::Mesh& mesh() const { return mesh_; }
  std::vector<Vec3f> blendedPositions(float t) const;
  std::uint64_t solveCount() const { return solveCount_; }

 private:
  struct Scans {
    correspond::ScanMaps source, target;
  };
  CorrespondSession session_;
  Scans full_, preview_;
  mesh::Mesh mesh_;
  std::vector<Vec3f> offsets_;  // per mesh vertex, cm
  correspond::CorrespondResult result_;
  image::Image targetInput_;
  std::vector<Vec2f> targetInputPins_;
  bool targetInputFull_ = false;
  bool solved_ = false;
  double lastSeconds_ = 0.0, meanConfidence_ = 0.0, meanDifference_ = 0.0;
  std::uint64_t solveCount_ = 0;
};

}  // namespace ira::view
