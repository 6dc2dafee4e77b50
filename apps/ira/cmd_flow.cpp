// `ira flow A B --out F.flo` and `ira flow eval DIR`: dense optical flow and its Middlebury scores.

#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "ira/core/log.h"
#include "ira/core/timer.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/evaluate_flow.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_color.h"
#include "ira/flow/flow_confidence.h"
#include "ira/flow/flow_metrics.h"
#include "ira/image/image_io.h"
#include "report.h"

namespace ira::cli {
namespace fs = std::filesystem;

namespace {

Expected<flow::FlowMethod> methodByName(const std::string& name) {
  if (std::optional<flow::FlowMethod> m = flow::parseFlowMethod(name)) return *m;
  return Error::invalidInput("unknown flow method '" + name + "'; expected one of: " + flow::flowMethodNames())
      .atField("--method");
}

const flow::FlowMethod kAllMethods[] = {flow::FlowMethod::kDisUltrafast, flow::FlowMethod::kDisFast,
                                        flow::FlowMethod::kDisMedium,    flow::FlowMethod::kDisVariational,
                                        flow::FlowMethod::kDeepFlow,     flow::FlowMethod::kTvl1,
                                        flow::FlowMethod::kIra};

struct FlowOptions {
  fs::path a, b, out;
  std::string method = "dis-variational";
  std::optional<fs::path> confidence;
  std::optional<fs::path> color;
  bool data = false;
  fs::path evalDir;
  std::vector<std::string> evalMethods{"all"};
  bool json = false;
};

Status runFlow(const FlowOptions& o) {
  IRA_TRY_ASSIGN(flow::FlowMethod method, methodByName(o.method));
  const image::LoadOptions load{o.data ? image::ColorSpace::kLinear : image::ColorSpace::kAuto};
  IRA_TRY_ASSIGN(image::Image a, image::loadImage(o.a, load));
  IRA_TRY_ASSIGN(image::Image b, image::loadImage(o.b, load));
  flow::ComputeFlowParams params;
  params.backend.method = method;
  Timer timer;
  IRA_TRY_ASSIGN(image::Image field, flow::computeFlow(a, b, params));
  logInfo("{}: {} x {} flow in {:.3f} s", flow::flowMethodName(method), field.width(), field.height(), timer.seconds());
  IRA_TRY(flow::writeFlo(o.out, field));
  if (o.confidence) IRA_TRY(image::saveImage(*o.confidence, flow::nccConfidence(a, b, field)));
  if (o.color) IRA_TRY(image::saveImage(*o.color, flow::flowToColor(field)));
  return {};
}

// Sequences under dir: dir itself when it holds frame10.png, else its sub-folders that do.
std::vector<fs::path> middleburySequences(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (fs::exists(dir / "frame10.png", ec)) return {dir};
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "frame10.png", ec)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Status runFlowEval(const FlowOptions& o) {
  const std::vector<fs::path> sequences = middleburySequences(o.evalDir);
  if (sequences.empty()) {
    return Error::notFound("no Middlebury sequence (a folder with frame10.png, frame11.png, flow10.flo)").inFile(o.evalDir);
  }
  std::vector<flow::FlowMethod> methods;
  for (const std::string& name : o.evalMethods) {
    if (name == "all") {
      methods.assign(std::begin(kAllMethods), std::end(kAllMethods));
    } else {
      IRA_TRY_ASSIGN(flow::FlowMethod m, methodByName(name));
      methods.push_back(m);
    }
  }
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json) std::printf("%-14s %-16s %9s %9s %9s %9s\n", "sequence", "method", "EPE px", "AE deg", "p99 px", "time s");
  for (const fs::path& sequence : sequences) {
    IRA_TRY_ASSIGN(image::Image a, image::loadImage(sequence / "frame10.png"));
    IRA_TRY_ASSIGN(image::Image b, image::loadImage(sequence / "frame11.png"));
    IRA_TRY_ASSIGN(image::Image truth, flow::readFlo(sequence / "flow10.flo"));
    for (flow::FlowMethod method : methods) {
      IRA_TRY_ASSIGN(const flow::FlowEvaluation run, flow::evaluateFlow(a, b, truth, method));
      const flow::FlowError& error = run.error;
      const double seconds = run.seconds;
      const std::string name = sequence.filename().string();
      if (o.json) {
        rows.push_back({{"sequence", name}, {"method", flow::flowMethodName(method)}, {"epe", error.meanEpe},
                        {"angular_deg", error.meanAngularDeg}, {"p99_epe", error.p99Epe}, {"seconds", seconds}});
      } else {
        std::printf("%-14s %-16s %9.3f %9.3f %9.3f %9.3f\n", name.c_str(), flow::flowMethodName(method),
                    error.meanEpe, error.meanAngularDeg, error.p99Epe, seconds);
      }
    }
  }
  if (o.json) std::cout << rows.dump(2) << "\n";
  return {};
}

}  // namespace

void addFlowCommand(CLI::App& app) {
  static FlowOptions o;
  const std::string methods = flow::flowMethodNames();
  CLI::App* cmd = app.add_subcommand("flow", "Dense optical flow between two images (any channel count), and Middlebury evaluation");
  cmd->require_subcommand(0, 1);
  cmd->add_option("a", o.a, "First image (flow starts here)")->check(CLI::ExistingFile);
  cmd->add_option("b", o.b, "Second image")->check(CLI::ExistingFile);
  cmd->add_option("--out", o.out, "Flow output (.flo, Middlebury)");
  cmd->add_option("--method", o.method, "One of: " + methods)->capture_default_str();
  cmd->add_option("--confidence", o.confidence, "Also write the NCC confidence (EXR or PNG)");
  cmd->add_option("--color", o.color, "Also write the Middlebury colour coding (PNG)");
  cmd->add_flag("--data", o.data, "Images hold data: no sRGB decoding on load");
  cmd->callback([cmd] {
    if (!cmd->get_subcommands().empty()) return;
    if (o.a.empty() || o.b.empty() || o.out.empty()) {
      exitCode() = reportError("flow", Error::invalidInput("expected two images and --out FILE.flo (or `ira flow eval DIR`)"));
      return;
    }
    Status s = runFlow(o);
    exitCode() = s ? 0 : reportError("flow", s.error());
  });
  CLI::App* eval = cmd->add_subcommand("eval", "EPE and angular error of flow methods on Middlebury sequences");
  eval->add_option("dir", o.evalDir, "A Middlebury folder (frame10.png, frame11.png, flow10.flo) or a folder of them")->required();
  eval->add_option("--method", o.evalMethods, "Methods to run, or all")->capture_default_str();
  eval->add_flag("--json", o.json, "Print JSON rows");
  eval->callback([] {
    Status s = runFlowEval(o);
    exitCode() = s ? 0 : reportError("flow eval", s.error());
  });
}

}  // namespace ira::cli
