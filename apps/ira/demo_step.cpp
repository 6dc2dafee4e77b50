#include "demo_step.h"

#include <optional>
#include <sstream>

#include "ira/core/atomic_file.h"
#include "ira/core/json_config.h"
#include "ira/core/version.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

nlohmann::json pairsToJson(const std::vector<std::pair<std::string, std::string>>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [a, b] : pairs) out.push_back({a, b});
  return out;
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

nlohmann::json DemoStepRecord::toJson() const {
  return {{"version", 1},         {"id", id},
          {"title", title},       {"summary", summary},
          {"images", pairsToJson(images)}, {"files", pairsToJson(files)},
          {"numbers", pairsToJson(numbers)}, {"seconds", seconds}};
}

Expected<DemoStepRecord> DemoStepRecord::fromJson(const nlohmann::json& json, const std::string& source) {
  JsonConfig cfg(json, source);
  DemoStepRecord r;
  IRA_TRY_ASSIGN(r.id, cfg.get<std::string>("id"));
  IRA_TRY_ASSIGN(r.title, cfg.get<std::string>("title"));
  IRA_TRY_ASSIGN(r.summary, cfg.get<std::string>("summary"));
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  IRA_TRY_ASSIGN(r.images, cfg.get<Pairs>("images"));
  IRA_TRY_ASSIGN(r.files, cfg.get<Pairs>("files"));
  IRA_TRY_ASSIGN(r.numbers, cfg.get<Pairs>("numbers"));
  IRA_TRY_ASSIGN(r.seconds, cfg.get<double>("seconds"));
  return r;
}

std::optional<DemoStepRecord> loadCompletedStep(const fs::path& outDir, const std::string& id) {
  const fs::path path = outDir / id / "step.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  Expected<JsonConfig> cfg = JsonConfig::load(path);
  if (!cfg) return std::nullopt;
  Expected<DemoStepRecord> record = DemoStepRecord::fromJson(cfg->json(), path.string());
  if (!record) return std::nullopt;
  // Every file the step claims must still be there, else the step is redone.
  for (const auto& entry : record->images) {
    if (!fs::exists(outDir / entry.first, ec)) return std::nullopt;
  }
  for (const auto& entry : record->files) {
    if (!fs::exists(outDir / entry.first, ec)) return std::nullopt;
  }
  return *record;
}

Status saveCompletedStep(const fs::path& outDir, const DemoStepRecord& record) {
  return writeTextAtomic(outDir / record.id / "step.json", record.toJson().dump(2) + "\n");
}

Status writeDemoIndex(const fs::path& outDir, const std::vector<DemoStepRecord>& records,
                      const std::string& dataDescription) {
  std::ostringstream html;
  html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       << "<title>Ira demo</title>\n<style>\n"
       << "body{font-family:system-ui,sans-serif;background:#111;color:#ddd;max-width:1200px;margin:2em auto;padding:0 1em}\n"
       << "h1{font-weight:400}h2{border-bottom:1px solid #444;font-weight:400;margin-top:2em}\n"
       << "figure{display:inline-block;margin:0.5em;vertical-align:top}figcaption{font-size:0.85em;color:#aaa;max-width:384px}\n"
       << "img{max-width:384px;border:1px solid #333}table{border-collapse:collapse}td{padding:2px 12px 2px 0}\n"
       << "a{color:#8cf}.t{color:#888;font-size:0.85em}\n</style></head><body>\n"
       << "<h1>Ira " << versionString() << " &mdash; the Digital Ira pipeline</h1>\n"
       << "<p>" << escapeHtml(dataDescription) << "</p>\n";
  for (const DemoStepRecord& r : records) {
    html << "<h2>" << escapeHtml(r.title) << "</h2>\n<p>" << escapeHtml(r.summary)
         << " <span class=\"t\">(" << r.seconds << " s)</span></p>\n";
    for (const auto& [path, caption] : r.images) {
      html << "<figure><a href=\"" << escapeHtml(path) << "\"><img src=\"" << escapeHtml(path)
           << "\" alt=\"" << escapeHtml(caption) << "\"></a><figcaption>" << escapeHtml(caption)
           << "</figcaption></figure>\n";
    }
    if (!r.numbers.empty()) {
      html << "<table>\n";
      for (const auto& [name, value] : r.numbers) {
        html << "<tr><td>" << escapeHtml(name) << "</td><td>" << escapeHtml(value) << "</td></tr>\n";
      }
      html << "</table>\n";
    }
    if (!r.files.empty()) {
      html << "<ul>\n";
      for (const auto& [path, what] : r.files) {
        html << "<li><a href=\"" << escapeHtml(path) << "\">" << escapeHtml(path) << "</a> &mdash; "
             << escapeHtml(what) << "</li>\n";
      }
      html << "</ul>\n";
    }
  }
  html << "</body></html>\n";
  return writeTextAtomic(outDir / "index.html", html.str());
}

}  // namespace ira::cli
