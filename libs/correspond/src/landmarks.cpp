#include "ira/correspond/landmarks.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"

namespace ira::correspond {
namespace {

Expected<std::map<int, const Landmark*>> byId(const std::vector<Landmark>& list, const char* which) {
  std::map<int, const Landmark*> out;
  for (const Landmark& l : list) {
    if (!out.emplace(l.id, &l).second) {
      return Error::invalidInput(std::string("duplicate landmark id ") + std::to_string(l.id) + " in the " + which +
                                 " landmarks");
    }
  }
  return out;
}

}  // namespace

Expected<std::vector<Landmark>> landmarksFromJson(const nlohmann::json& root) {
  if (!root.is_object()) return Error::invalidInput("expected a JSON object at the top level");
  if (root.contains("version") && !(root["version"].is_number_integer() && root["version"].get<int>() == 1)) {
    return Error::unsupported("expected version 1, got " + root["version"].dump()).atField("version");
  }
  if (!root.contains("landmarks") || !root["landmarks"].is_array()) {
    return Error::invalidInput("expected an array of landmarks").atField("landmarks");
  }
  std::vector<Landmark> out;
  const nlohmann::json& list = root["landmarks"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "landmarks[" + std::to_string(i) + "]";
    const nlohmann::json& item = list[i];
    if (!item.is_object()) return Error::invalidInput("expected an object").atField(field);
    if (!item.contains("index") || !item["index"].is_number_integer()) {
      return Error::invalidInput("expected an integer").atField(field + ".index");
    }
    if (!item.contains("pixel") || !item["pixel"].is_array() || item["pixel"].size() != 2 ||
        !item["pixel"][0].is_number() || !item["pixel"][1].is_number()) {
      return Error::invalidInput("expected [x, y] (two numbers)").atField(field + ".pixel");
    }
    Landmark l;
    l.id = item["index"].get<int>();
    l.pixel = Vec2f(item["pixel"][0].get<float>(), item["pixel"][1].get<float>());
    if (!std::isfinite(l.pixel.x()) || !std::isfinite(l.pixel.y())) {
      return Error::invalidInput("expected finite coordinates").atField(field + ".pixel");
    }
    if (item.contains("pinned")) {
      if (!item["pinned"].is_boolean()) {
        return Error::invalidInput("expected a boolean").atField(field + ".pinned");
      }
      l.pinned = item["pinned"].get<bool>();
    }
    out.push_back(l);
  }
  auto ids = byId(out, "file's");
  if (!ids) return Error(ids.error()).atField("landmarks");
  return out;
}

Expected<std::vector<Landmark>> readLandmarksJson(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::notFound("cannot open the landmarks file").inFile(path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    return Error::invalidInput(std::string("JSON syntax error: ") + e.what()).inFile(path);
  }
  Expected<std::vector<Landmark>> out = landmarksFromJson(root);
  if (!out) return Error(out.error()).inFile(path);
  return out;
}

nlohmann::json landmarksToJson(const std::vector<Landmark>& landmarks, int width, int height) {
  nlohmann::json list = nlohmann::json::array();
  for (const Landmark& l : landmarks) {
    list.push_back({{"index", l.id}, {"pixel", {l.pixel.x(), l.pixel.y()}}, {"pinned", l.pinned}});
  }
  return {{"version", 1}, {"image_size", {width, height}}, {"landmarks", list}};
}

Status writeLandmarksJson(const std::filesystem::path& path, const std::vector<Landmark>& landmarks, int width, int height) {
  return writeTextAtomic(path, landmarksToJson(landmarks, width, height).dump(2) + "\n");
}

Expected<LandmarkPairs> pairLandmarks(const std::vector<Landmark>& source, const std::vector<Landmark>& target) {
  IRA_TRY_ASSIGN(auto src, byId(source, "source"));
  IRA_TRY_ASSIGN(auto dst, byId(target, "target"));
  LandmarkPairs pairs;
  for (const auto& [id, s] : src) {
    const auto it = dst.find(id);
    if (it == dst.end()) continue;
    pairs.source.push_back(s->pixel);
    pairs.target.push_back(it->second->pixel);
    pairs.pinned.push_back(s->pinned || it->second->pinned);
    pairs.ids.push_back(id);
  }
  if (pairs.source.size() < 3) {
    return Error::invalidInput("expected at least 3 landmark ids common to source and target, got " +
                               std::to_string(pairs.source.size()));
  }
  return pairs;
}

}  // namespace ira::correspond
