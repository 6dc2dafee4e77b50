#include "ira/face/arkit_mapping.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "ira/core/json_config.h"
#include "ira/core/log.h"

namespace ira::face {
namespace {

struct DefaultRow {
  const char* arkit;
  const char* shape;  // nullptr: the ARKit name is listed but drives nothing
  float scale;
};

// The default ARKit -> ICT-FaceKit table. libs/face/data/arkit_to_ict.json holds the same table
// as an editable file; tests/face/arkit_mapping_test.cpp checks that they agree.
constexpr DefaultRow kDefaultIct[] = {
    {"EyeBlinkLeft", "eyeBlink_L", 1.0f},
    {"EyeLookDownLeft", "eyeLookDown_L", 1.0f},
    {"EyeLookInLeft", "eyeLookIn_L", 1.0f},
    {"EyeLookOutLeft", "eyeLookOut_L", 1.0f},
    {"EyeLookUpLeft", "eyeLookUp_L", 1.0f},
    {"EyeSquintLeft", "eyeSquint_L", 1.0f},
    {"EyeWideLeft", "eyeWide_L", 1.0f},
    {"EyeBlinkRight", "eyeBlink_R", 1.0f},
    {"EyeLookDownRight", "eyeLookDown_R", 1.0f},
    {"EyeLookInRight", "eyeLookIn_R", 1.0f},
    {"EyeLookOutRight", "eyeLookOut_R", 1.0f},
    {"EyeLookUpRight", "eyeLookUp_R", 1.0f},
    {"EyeSquintRight", "eyeSquint_R", 1.0f},
    {"EyeWideRight", "eyeWide_R", 1.0f},
    {"JawForward", "jawForward", 1.0f},
    {"JawRight", "jawRight", 1.0f},
    {"JawLeft", "jawLeft", 1.0f},
    {"JawOpen", "jawOpen", 1.0f},
    {"MouthClose", "mouthClose", 1.0f},
    {"MouthFunnel", "mouthFunnel", 1.0f},
    {"MouthPucker", "mouthPucker", 1.0f},
    {"MouthRight", "mouthRight", 1.0f},
    {"MouthLeft", "mouthLeft", 1.0f},
    {"MouthSmileLeft", "mouthSmile_L", 1.0f},
    {"MouthSmileRight", "mouthSmile_R", 1.0f},
    {"MouthFrownLeft", "mouthFrown_L", 1.0f},
    {"MouthFrownRight", "mouthFrown_R", 1.0f},
    {"MouthDimpleLeft", "mouthDimple_L", 1.0f},
    {"MouthDimpleRight", "mouthDimple_R", 1.0f},
    {"MouthStretchLeft", "mouthStretch_L", 1.0f},
    {"MouthStretchRight", "mouthStretch_R", 1.0f},
    {"MouthRollLower", "mouthRollLower", 1.0f},
    {"MouthRollUpper", "mouthRollUpper", 1.0f},
    {"MouthShrugLower", "mouthShrugLower", 1.0f},
    {"MouthShrugUpper", "mouthShrugUpper", 1.0f},
    {"MouthPressLeft", "mouthPress_L", 1.0f},
    {"MouthPressRight", "mouthPress_R", 1.0f},
    {"MouthLowerDownLeft", "mouthLowerDown_L", 1.0f},
    {"MouthLowerDownRight", "mouthLowerDown_R", 1.0f},
    {"MouthUpperUpLeft", "mouthUpperUp_L", 1.0f},
    {"MouthUpperUpRight", "mouthUpperUp_R", 1.0f},
    {"BrowDownLeft", "browDown_L", 1.0f},
    {"BrowDownRight", "browDown_R", 1.0f},
    {"BrowInnerUp", "browInnerUp_L", 1.0f},
    {"BrowInnerUp", "browInnerUp_R", 1.0f},
    {"BrowOuterUpLeft", "browOuterUp_L", 1.0f},
    {"BrowOuterUpRight", "browOuterUp_R", 1.0f},
    {"CheekPuff", "cheekPuff_L", 1.0f},
    {"CheekPuff", "cheekPuff_R", 1.0f},
    {"CheekSquintLeft", "cheekSquint_L", 1.0f},
    {"CheekSquintRight", "cheekSquint_R", 1.0f},
    {"NoseSneerLeft", "noseSneer_L", 1.0f},
    {"NoseSneerRight", "noseSneer_R", 1.0f},
    {"TongueOut", nullptr, 0.0f},  // ICT has no such shape: deliberately unmapped
};

const char* jsonTypeName(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

Error keyError(const std::string& source, const std::string& key, const std::string& what) {
  return Error::invalidInput(what).inFile(source).atField(key);
}

Expected<ArkitTarget> parseTarget(const nlohmann::json& v, const std::string& source, const std::string& key) {
  ArkitTarget target;
  if (v.is_string()) {
    target.shape = v.get<std::string>();
  } else if (v.is_object()) {
    for (const auto& [member, value] : v.items()) {
      if (member != "shape" && member != "scale") {
        return keyError(source, key + "." + member, "unknown key (expected 'shape' or 'scale')");
      }
    }
    auto shape = v.find("shape");
    if (shape == v.end()) return Error::notFound("required key is missing").inFile(source).atField(key + ".shape");
    if (!shape->is_string()) {
      return keyError(source, key + ".shape", std::string("expected a string, got ") + jsonTypeName(*shape));
    }
    target.shape = shape->get<std::string>();
    if (auto scale = v.find("scale"); scale != v.end()) {
      if (!scale->is_number()) {
        return keyError(source, key + ".scale", std::string("expected a number, got ") + jsonTypeName(*scale));
      }
      const double s = scale->get<double>();
      if (!std::isfinite(s)) return keyError(source, key + ".scale", "expected a finite number");
      target.scale = static_cast<float>(s);
    }
  } else {
    return keyError(source, key,
                    std::string("expected a shape name or {\"shape\", \"scale\"}, got ") + jsonTypeName(v));
  }
  if (target.shape.empty()) return keyError(source, key, "empty shape name");
  return target;
}

}  // namespace

ArkitMapping defaultIctMapping() {
  ArkitMapping mapping;
  for (const DefaultRow& row : kDefaultIct) {
    std::vector<ArkitTarget>& targets = mapping.map[row.arkit];
    if (row.shape != nullptr) targets.push_back({row.shape, row.scale});
  }
  return mapping;
}

std::filesystem::path defaultIctMappingFile() {
#ifdef IRA_FACE_DATA_DIR
  return std::filesystem::path(IRA_FACE_DATA_DIR) / "arkit_to_ict.json";
#else
  return "libs/face/data/arkit_to_ict.json";
#endif
}

Expected<ArkitMapping> parseArkitMapping(std::string_view text, const std::string& source) {
  IRA_TRY_ASSIGN(const JsonConfig cfg, JsonConfig::parse(text, source));
  if (!cfg.json().is_object()) {
    return Error::invalidInput(std::string("expected a JSON object, got ") + jsonTypeName(cfg.json())).inFile(source);
  }
  IRA_TRY(cfg.checkKeys({"version", "map"}));
  IRA_TRY_ASSIGN(const int version, cfg.get<int>("version"));
  if (version != 1) {
    return Error::unsupported("unsupported version " + std::to_string(version) + " (this build reads 1)")
        .inFile(source).atField("version");
  }
  if (!cfg.has("map")) return Error::notFound("required key is missing").inFile(source).atField("map");
  const nlohmann::json& map = cfg.json()["map"];
  if (!map.is_object()) {
    return keyError(source, "map", std::string("expected an object {ARKit name: targets}, got ") + jsonTypeName(map));
  }
  ArkitMapping mapping;
  for (const auto& [name, value] : map.items()) {
    const std::string key = "map." + name;
    if (name.empty()) return keyError(source, key, "empty ARKit name");
    std::vector<ArkitTarget>& targets = mapping.map[name];
    if (value.is_array()) {
      for (size_t i = 0; i < value.size(); ++i) {
        IRA_TRY_ASSIGN(ArkitTarget target, parseTarget(value[i], source, key + "[" + std::to_string(i) + "]"));
        targets.push_back(std::move(target));
      }
    } else {
      IRA_TRY_ASSIGN(ArkitTarget target, parseTarget(value, source, key));
      targets.push_back(std::move(target));
    }
  }
  return mapping;
}

Expected<ArkitMapping> loadArkitMapping(const std::filesystem::path& path) {
  IRA_TRY_ASSIGN(const std::string text, readTextFile(path));
  return parseArkitMapping(text, path.string());
}

Status saveArkitMapping(const std::filesystem::path& path, const ArkitMapping& mapping) {
  nlohmann::json map = nlohmann::json::object();
  for (const auto& [name, targets] : mapping.map) {
    nlohmann::json list = nlohmann::json::array();
    for (const ArkitTarget& t : targets) {
      if (t.scale == 1.0f) {
        list.push_back(t.shape);
      } else {
        list.push_back({{"shape", t.shape}, {"scale", t.scale}});
      }
    }
    map[name] = std::move(list);
  }
  const nlohmann::json doc = {{"version", 1}, {"map", std::move(map)}};
  return writeTextAtomic(path, doc.dump(2) + "\n");
}

Expected<MappedPerformance> mapToRig(const Performance& perf, const ArkitMapping& mapping,
                                     const std::vector<std::string>& rigShapeNames) {
  IRA_CHECK(perf.weights.cols() == static_cast<Eigen::Index>(perf.shapeNames.size()),
            "perf.weights must have one column per shape name");
  std::unordered_map<std::string, Eigen::Index> rigIndex;
  for (size_t k = 0; k < rigShapeNames.size(); ++k) {
    if (!rigIndex.emplace(rigShapeNames[k], static_cast<Eigen::Index>(k)).second) {
      return Error::invalidInput("rig shape '" + rigShapeNames[k] + "' appears twice").atField("rigShapeNames");
    }
  }
  MappedPerformance out;
  out.rigShapeNames = rigShapeNames;
  out.weights = Eigen::MatrixXf::Zero(perf.weights.rows(), static_cast<Eigen::Index>(rigShapeNames.size()));
  std::set<std::string> missing;
  std::set<std::string> seenUnmapped;
  for (size_t j = 0; j < perf.shapeNames.size(); ++j) {
    const std::string& name = perf.shapeNames[j];
    auto entry = mapping.map.find(name);
    if (entry == mapping.map.end() || entry->second.empty()) {
      if (seenUnmapped.insert(name).second) out.unmappedShapes.push_back(name);
      continue;
    }
    for (const ArkitTarget& target : entry->second) {
      auto it = rigIndex.find(target.shape);
      if (it == rigIndex.end()) {
        missing.insert(target.shape);
        continue;
      }
      out.weights.col(it->second) += target.scale * perf.weights.col(static_cast<Eigen::Index>(j));
    }
  }
  out.weights = out.weights.cwiseMax(0.0f).cwiseMin(1.0f);
  out.missingTargets.assign(missing.begin(), missing.end());
  auto join = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
  };
  if (!out.unmappedShapes.empty()) {
    logWarn("ARKit mapping: {} performance shape(s) drive no rig shape: {}", out.unmappedShapes.size(),
            join(out.unmappedShapes));
  }
  if (!out.missingTargets.empty()) {
    logWarn("ARKit mapping: {} target(s) are not shapes of the rig: {}", out.missingTargets.size(),
            join(out.missingTargets));
  }
  return out;
}

}  // namespace ira::face
