#include "render_post_options.h"

#include "ira/render/passes/bloom_pass.h"
#include "ira/render/passes/dof_pass.h"
#include "ira/render/passes/grain_pass.h"
#include "ira/render/passes/post_order.h"
#include "ira/render/passes/smaa_pass.h"

namespace ira::cli {
namespace {

Status applyOverrides(render::PassGraph& graph, const PostCliOptions& options, float focusCm) {
  auto* smaa = dynamic_cast<render::SmaaPass*>(graph.find("smaa"));
  if (!options.aa.empty() && smaa) {
    if (options.aa == "none") {
      smaa->setEnabled(false);
    } else if (options.aa == "smaa" || options.aa == "t2x") {
      smaa->setEnabled(true);
      smaa->params().mode = options.aa == "t2x" ? render::SmaaMode::kT2x : render::SmaaMode::k1x;
    } else {
      return Error::invalidInput("--aa '" + options.aa + "': expected none, smaa or t2x");
    }
  }
  if (auto* dof = dynamic_cast<render::DofPass*>(graph.find("dof")); dof && options.dofFStop > 0) {
    dof->setEnabled(true);
    dof->params().fStop = options.dofFStop;
    dof->params().focusDistanceCm = options.focusCm > 0.0f ? options.focusCm : focusCm;
  }
  if (auto* bloom = dynamic_cast<render::BloomPass*>(graph.find("bloom")); bloom && options.bloom >= 0) {
    bloom->setEnabled(options.bloom > 0.0f);
    bloom->params().intensity = options.bloom;
  }
  if (auto* grain = dynamic_cast<render::GrainPass*>(graph.find("grain")); grain && options.grain >= 0) {
    grain->setEnabled(options.grain > 0.0f);
    grain->params().intensity = options.grain;
  }
  if (options.toneMapOrder != 0) {
    if (options.toneMapOrder < 1 || options.toneMapOrder > 3) {
      return Error::invalidInput("--tonemap-order: expected 1, 2 or 3");
    }
    render::setToneMapOrder(graph, render::ToneMapOrder(options.toneMapOrder));
  }
  return {};
}

}  // namespace

void addPostOptions(CLI::App& cmd, PostCliOptions& options) {
  cmd.add_option("--aa", options.aa, "Antialiasing: none, smaa (SMAA 1x) or t2x (SMAA T2x; "
                                      "render >= 2 frames for a converged still)");
  cmd.add_option("--dof-fstop", options.dofFStop, "Depth of field with this f-number (> 0)");
  cmd.add_option("--focus-cm", options.focusCm, "Depth-of-field focus distance (cm)");
  cmd.add_option("--tonemap-order", options.toneMapOrder,
                 "Tone-map placement 1, 2 or 3 (notes' options; default 3)");
  cmd.add_option("--bloom", options.bloom, "Bloom intensity (0 = off)");
  cmd.add_option("--grain", options.grain, "Film grain intensity (0 = off)");
}

Status applyScenePost(render::PassGraph& graph, const render::Scene& scene,
                      const PostCliOptions& options, int frameCount) {
  const render::RenderPasses& passes = scene.settings.passes;
  graph.setEnabled("smaa", passes.smaa);
  graph.setEnabled("bloom", passes.bloom);
  graph.setEnabled("grain", passes.grain);
  const render::PostSettings& post = scene.settings.post;
  if (auto* smaa = dynamic_cast<render::SmaaPass*>(graph.find("smaa"))) {
    const bool t2x = post.aa == render::PostAa::kT2x || (post.aa == render::PostAa::kAuto && frameCount > 1);
    smaa->params().mode = t2x ? render::SmaaMode::kT2x : render::SmaaMode::k1x;
    smaa->params().edges = render::SmaaEdgeMode(int(post.edges));
    smaa->params().diagonalDetection = post.smaaDiagonals;  // [POST] diagonals
  }
  if (auto* bloom = dynamic_cast<render::BloomPass*>(graph.find("bloom"))) {
    bloom->params() = {post.bloomThreshold, post.bloomSigmaPx, post.bloomIntensity};
  }
  if (auto* grain = dynamic_cast<render::GrainPass*>(graph.find("grain"))) {
    grain->params().intensity = post.grainIntensity;
  }
  if (auto* dof = dynamic_cast<render::DofPass*>(graph.find("dof"))) {
    dof->setEnabled(passes.dof);
    dof->params().focalLengthMm = scene.camera.focalLengthMm;
    dof->params().sensorHeightMm = scene.camera.sensorHeightMm;
    dof->params().fStop = scene.camera.fStop;
    dof->params().focusDistanceCm = scene.camera.focusDistance();
    dof->params().maxRadiusPx = post.dofMaxRadiusPx;
  }
  render::setToneMapOrder(graph, render::ToneMapOrder(int(scene.settings.toneMapPlacement)));
  return applyOverrides(graph, options, scene.camera.focusDistance());
}

Status applyPostOptions(render::PassGraph& graph, const PostCliOptions& options,
                        float focusDefaultCm) {
  return applyOverrides(graph, options, focusDefaultCm);
}

}  // namespace ira::cli
