#pragma once
// Landmarks clicked (or detected) on a scan's diffuse texture, and their pairing between a source
// scan and the target (neutral) scan: the initialisation of Vuvuzela's correspondence.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483: "The user clicks corresponding
// points in the source and target scans ... The placement of the correspondence points doesn't
// have to be exact—the points are used only as an initialization"; "we mark some points as
// 'pinned' and those points are rasterized into small black dots at runtime".
//
// Coordinates: image positions in pixels, pixel centres at integer + 0.5, y down (image/sampling.h).

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/core/error.h"
#include "ira/core/math.h"

namespace ira::correspond {

struct Landmark {
  int id = 0;                    // identifies the same facial point across scans (Multi-PIE index)
  Vec2f pixel = Vec2f::Zero();   // image position, pixels (centres at integer + 0.5, y down)
  bool pinned = false;           // rasterised as a small black dot in both diffuse textures
};

// Corresponding positions, index i of source and target is one pair. All three vectors have the
// same length (>= 3 from pairLandmarks).
struct LandmarkPairs {
  std::vector<Vec2f> source;  // pixels in the source scan's image
  std::vector<Vec2f> target;  // pixels in the target scan's image
  std::vector<bool> pinned;   // pinned in either scan
  std::vector<int> ids;       // the landmark id of each pair (pairLandmarks fills it; may be empty)
};

// Reads the "landmarks" array of a scan's landmarks.json (face/synthetic_scan.h ON-DISK FORMAT):
// {"version": 1, "image_size": [W, H], "landmarks": [{"index": i, "pixel": [x, y],
//  "true_pixel": [x, y], "pinned": bool (optional, default false)}, ...], ...}.
// id = "index", pixel = "pixel" (the noisy, user-like position; "true_pixel" is ignored).
// Errors (naming the file and the field, e.g. "landmarks[3].pixel"): missing file, syntax
// error, version other than 1, missing or mistyped members, non-finite coordinates, duplicate ids.
Expected<std::vector<Landmark>> readLandmarksJson(const std::filesystem::path& path);

// The same from a parsed JSON object (e.g. inside an ira-view correspond session); errors name
// the field but no file.
Expected<std::vector<Landmark>> landmarksFromJson(const nlohmann::json& root);

// {"version": 1, "image_size": [W, H], "landmarks": [{"index": id, "pixel": [x, y], "pinned": b}]}:
// the format readLandmarksJson / landmarksFromJson read back (no "true_pixel": user points).
nlohmann::json landmarksToJson(const std::vector<Landmark>& landmarks, int width, int height);

// landmarksToJson written atomically (core/atomic_file.h). Errors: the write's.
Status writeLandmarksJson(const std::filesystem::path& path, const std::vector<Landmark>& landmarks, int width, int height);

// Pairs by id: one pair for every id present in both lists, in increasing id order; pinned =
// source.pinned || target.pinned. Errors: duplicate ids in a list; fewer than 3 common ids
// (a triangulation needs 3).
Expected<LandmarkPairs> pairLandmarks(const std::vector<Landmark>& source, const std::vector<Landmark>& target);

}  // namespace ira::correspond
