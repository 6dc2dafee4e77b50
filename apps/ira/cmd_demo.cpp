// `ira demo`: runs every stage the pipeline has so far on the shared data (or the built-in
// subject) and writes <out>/index.html showing what each step produced. Steps that completed in an
// earlier run are kept (resume after Ctrl-C); --force redoes them.

#include <algorithm>
#include <cmath>

#include "commands.h"
#include "data_locator.h"
#include "demo_step.h"
#include "demo_steps.h"
#include "ira/core/cancel.h"
#include "ira/core/log.h"
#include "ira/core/timer.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

struct DemoOptions {
  std::optional<fs::path> data;
  fs::path out = "out/demo";
  bool full = false;
  bool force = false;
};

Status runDemo(const DemoOptions& o) {
  const DataLocation location = locateData(o.data);
  if (location.how == "--data (missing)") {
    return Error::notFound("data folder does not exist").inFile(location.root);
  }
  DemoContext context;
  context.out = o.out;
  context.full = o.full;
  context.dataRoot = location.root;
  context.assets = demoAssets(location.root);

  const bool anyAsset = std::any_of(context.assets.begin(), context.assets.end(),
                                    [](const Asset& a) { return a.present; });
  std::string dataDescription;
  if (location.root.empty()) {
    dataDescription = "No shared data found (--data, $IRA_DATA, ../shared/data): using the built-in synthetic subject.";
  } else if (!anyAsset) {
    dataDescription = "Data folder " + location.root.string() + " (from " + location.how +
                      ") holds none of the demo's assets: using the built-in synthetic subject.";
  } else {
    dataDescription = "Data: " + location.root.string() + " (from " + location.how + ").";
  }
  logInfo("ira demo: {}", dataDescription);
  for (const Asset& a : context.assets) {
    logInfo("  {} {}: {}", a.present ? "[x]" : "[ ]", a.name,
            a.present ? (location.root / a.relative).string() : "missing, using the built-in subject");
  }

  std::vector<DemoStepRecord> records;
  for (const DemoStep& step : demoSteps()) {
    if (cancelRequested()) return Error::cancelled("demo interrupted; rerun to resume");
    if (!o.force) {
      if (std::optional<DemoStepRecord> done = loadCompletedStep(o.out, step.id)) {
        logInfo("[{}] already done in an earlier run; kept (use --force to redo)", step.id);
        records.push_back(*done);
        continue;
      }
    }
    logInfo("[{}] {}", step.id, step.title);
    Timer timer;
    DemoStepRecord record;
    record.id = step.id;
    record.title = step.title;
    fs::create_directories(o.out / step.id);
    IRA_TRY(step.run(context, record));
    record.seconds = std::round(timer.seconds() * 100.0) / 100.0;
    IRA_TRY(saveCompletedStep(o.out, record));
    logInfo("[{}] done in {:.2f} s", step.id, record.seconds);
    records.push_back(std::move(record));
  }
  IRA_TRY(writeDemoIndex(o.out, records, dataDescription));
  logInfo("ira demo: open {}", (o.out / "index.html").string());
  return {};
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  static DemoOptions o;
  CLI::App* cmd = app.add_subcommand(
      "demo", "Run the whole pipeline on the shared data (or the built-in subject); writes out/demo/index.html");
  cmd->add_option("--data", o.data, "Data folder (default: $IRA_DATA, then ../shared/data)");
  cmd->add_option("--out", o.out, "Output folder")->capture_default_str();
  cmd->add_flag("--full", o.full, "Full quality (larger previews and maps); slower");
  cmd->add_flag("--force", o.force, "Redo steps that completed in an earlier run");
  cmd->callback([] {
    Status status = runDemo(o);
    exitCode() = status ? 0 : reportError("demo", status.error());
  });
}

}  // namespace ira::cli
