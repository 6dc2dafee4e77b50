// Demo step 7: optical flow on Middlebury (every method against ground truth), or, without the
// data, on the synthetic scans' albedo moved by a known sub-pixel shift.

#include <cmath>

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/flow/evaluate_flow.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_color.h"
#include "ira/flow/flow_metrics.h"
#include "ira/image/image_io.h"
#include "ira/image/warp.h"

namespace ira::cli {

Status runFlowStep(const DemoContext& context, DemoStepRecord& record) {
  const std::string dir = record.id + "/";
  const flow::FlowMethod methods[] = {flow::FlowMethod::kDisMedium, flow::FlowMethod::kDisVariational,
                                      flow::FlowMethod::kDeepFlow, flow::FlowMethod::kIra};
  image::Image a, b, truth;
  const std::filesystem::path middlebury = context.dataRoot / "middlebury" / "RubberWhale";
  std::error_code ec;
  if (!context.dataRoot.empty() && std::filesystem::exists(middlebury / "flow10.flo", ec)) {
    IRA_TRY_ASSIGN(a, image::loadImage(middlebury / "frame10.png"));
    IRA_TRY_ASSIGN(b, image::loadImage(middlebury / "frame11.png"));
    IRA_TRY_ASSIGN(truth, flow::readFlo(middlebury / "flow10.flo"));
    record.summary = "Dense flow on Middlebury RubberWhale (frame10 -> frame11) by OpenCV's DIS and DeepFlow and by "
                     "Ira's multichannel variational refinement, scored against the ground truth.";
  } else {
    // The synthetic scan's albedo, moved by a smooth known field: b(p) = a(p - t(p)).
    IRA_TRY_ASSIGN(a, image::loadImage(context.out / "06-synthetic-scans" / "neutral" / "albedo.exr"));
    truth = image::Image(a.width(), a.height(), 2);
    image::Image back(a.width(), a.height(), 2);
    for (int y = 0; y < a.height(); ++y) {
      for (int x = 0; x < a.width(); ++x) {
        const float u = 2.0f + 1.5f * std::sin(6.28f * y / a.height());
        const float v = -1.0f + std::cos(6.28f * x / a.width());
        truth.at(x, y, 0) = u;
        truth.at(x, y, 1) = v;
        back.at(x, y, 0) = -u;
        back.at(x, y, 1) = -v;
      }
    }
    b = image::warpImage(a, back).image;
    record.summary = "No Middlebury data: dense flow between the synthetic neutral scan's albedo and a copy moved by a "
                     "known smooth field, scored against that field.";
  }
  IRA_TRY(image::saveImage(context.out / (dir + "truth.png"), flow::flowToColor(truth, {.maxFlow = 0})));
  record.images.emplace_back(dir + "truth.png", "ground truth (Middlebury colour coding)");
  for (flow::FlowMethod method : methods) {
    IRA_TRY_ASSIGN(const flow::FlowEvaluation run, flow::evaluateFlow(a, b, truth, method));
    const flow::FlowError& error = run.error;
    const double seconds = run.seconds;
    const std::string name = flow::flowMethodName(method);
    IRA_TRY(image::saveImage(context.out / (dir + name + ".png"), flow::flowToColor(run.flow, {.maxFlow = 0})));
    record.images.emplace_back(dir + name + ".png", name);
    record.numbers.emplace_back(name, "EPE " + fixed(error.meanEpe, 3, "px") + ", AE " + fixed(error.meanAngularDeg, 2, "deg") +
                                          ", " + fixed(seconds, 2, "s"));
  }
  return {};
}

}  // namespace ira::cli
