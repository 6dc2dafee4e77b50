#pragma once
// One step of `ira demo`: what it produced (files, images, numbers), saved as
// <out>/<step>/step.json when the step completes. A step whose step.json exists is skipped on the
// next run (resume after Ctrl-C or a failure); --force reruns everything. index.html is built from
// all step.json files, so a resumed run still shows every step.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/core/error.h"

namespace ira::cli {

struct DemoStepRecord {
  std::string id;       // folder name, e.g. "01-face"
  std::string title;    // "The face: ICT-FaceKit neutral mesh"
  std::string summary;  // one paragraph of what was done and on what data
  std::vector<std::pair<std::string, std::string>> images;  // (path relative to out, caption)
  std::vector<std::pair<std::string, std::string>> files;   // (path relative to out, what it is)
  std::vector<std::pair<std::string, std::string>> numbers; // (name, value with unit)
  double seconds = 0;

  nlohmann::json toJson() const;
  static Expected<DemoStepRecord> fromJson(const nlohmann::json& json, const std::string& source);
};

// Loads <outDir>/<id>/step.json when present.
std::optional<DemoStepRecord> loadCompletedStep(const std::filesystem::path& outDir, const std::string& id);

// Writes <outDir>/<record.id>/step.json atomically.
Status saveCompletedStep(const std::filesystem::path& outDir, const DemoStepRecord& record);

// Writes <outDir>/index.html showing every record in order (atomically).
Status writeDemoIndex(const std::filesystem::path& outDir, const std::vector<DemoStepRecord>& records,
                      const std::string& dataDescription);

}  // namespace ira::cli
