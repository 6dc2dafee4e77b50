#pragma once
// The user-editable table that maps ARKit blendshape names to a rig's shapes, and applying it to
// a performance (DESIGN.md section 3).
//
// File format (JSON, docs/formats.md "ARKit mapping"), e.g. libs/face/data/arkit_to_ict.json:
//   {"version": 1,
//    "map": {"BrowInnerUp": ["browInnerUp_L", "browInnerUp_R"],
//            "JawOpen": [{"shape": "jawOpen", "scale": 1.0}],
//            "TongueOut": []}}
// Each entry is a list of targets, each a rig shape name (scale 1) or {"shape", "scale"}; a
// single string is accepted for a single target. An empty list marks a name as deliberately
// unmapped.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "ira/core/error.h"
#include "ira/face/performance.h"

namespace ira::face {

// One rig shape driven by an ARKit weight: rig weight += scale * arkit weight.
struct ArkitTarget {
  std::string shape;
  float scale = 1.0f;
  bool operator==(const ArkitTarget&) const = default;
};

// ARKit name (exact case, e.g. "EyeBlinkLeft") -> targets, in the table's order.
struct ArkitMapping {
  std::map<std::string, std::vector<ArkitTarget>> map;
  bool operator==(const ArkitMapping&) const = default;
};

// The built-in table from the 52 ARKit names to ICT-FaceKit expression names (eyeBlink_L, ...):
// one-to-one where ICT has the shape, BrowInnerUp -> browInnerUp_L and browInnerUp_R,
// CheekPuff -> cheekPuff_L and cheekPuff_R, TongueOut -> [] (ICT has no tongue shape).
// Identical to the shipped libs/face/data/arkit_to_ict.json (a test checks this).
ArkitMapping defaultIctMapping();

// Path of the shipped editable copy of that table, libs/face/data/arkit_to_ict.json in the
// source tree this library was built from (a starting point for users' own tables). The file
// may be absent when the library runs away from its source tree.
std::filesystem::path defaultIctMappingFile();

// Reads a mapping file. Errors name the file and key: a syntax error (with line), a missing or
// unsupported "version" (must be 1), unknown top-level keys, "map.JawOpen[0].scale: expected a
// number", a target without "shape", an empty shape name, a non-finite scale.
Expected<ArkitMapping> loadArkitMapping(const std::filesystem::path& path);

// Parses mapping JSON text; `source` names it in errors.
Expected<ArkitMapping> parseArkitMapping(std::string_view text, const std::string& source = "<string>");

// Writes the mapping in the format above (targets with scale 1 as plain names), atomically.
Status saveArkitMapping(const std::filesystem::path& path, const ArkitMapping& mapping);

// A performance's weights re-expressed on a rig's shapes, with what could not be mapped.
struct MappedPerformance {
  // #frames × #rigShapes: per rig shape the sum of scale * ARKit weight over all sources,
  // clamped to [0, 1]. Column j is rigShapeNames[j].
  Eigen::MatrixXf weights;
  std::vector<std::string> rigShapeNames;
  // Performance shape names with no entry or an empty entry in the mapping (their motion is
  // lost), in performance column order, each once.
  std::vector<std::string> unmappedShapes;
  // Mapping targets (of shapes present in the performance) that the rig does not have, sorted,
  // each once.
  std::vector<std::string> missingTargets;
};

// Applies mapping to perf. Each unmapped shape and each missing target is listed once in the
// result and named in one logWarn line per kind; nothing is dropped silently.
// Errors (kInvalidInput): duplicate names in rigShapeNames.
Expected<MappedPerformance> mapToRig(const Performance& perf, const ArkitMapping& mapping,
                                     const std::vector<std::string>& rigShapeNames);

}  // namespace ira::face
