#pragma once
// `ira render` options of the post effects (issue 7, docs/post.md): --aa, --dof-fstop,
// --focus-cm, --tonemap-order, --bloom, --grain; and how a scene's settings turn the post
// passes on (settings.passes.{smaa,dof,bloom,grain}, settings.tone_map_placement, the camera's
// lens for DoF).

#include <string>

#include <CLI/CLI.hpp>

#include "ira/core/error.h"
#include "ira/render/pass_graph.h"
#include "ira/render/scene.h"

namespace ira::cli {

struct PostCliOptions {
  std::string aa;           // none | smaa | t2x; empty: the scene's passes.smaa (smaa) or none
  float dofFStop = 0.0f;    // > 0 turns DoF on with this f-number (mesh/ICT: 50 mm lens)
  float focusCm = 0.0f;     // DoF focus distance; 0: the scene camera's, or the target distance
  int toneMapOrder = 0;     // 1, 2, 3; 0: the scene's (3 without a scene)
  float bloom = -1.0f;      // bloom intensity (> 0 turns bloom on, 0 off); < 0: the scene's
  float grain = -1.0f;      // grain intensity (> 0 on, 0 off); < 0: the scene's
};

void addPostOptions(CLI::App& cmd, PostCliOptions& options);

// Scene path: the scene's settings, then the command-line overrides. `frameCount`: how many
// frames this run renders (post.aa "auto" picks T2x when > 1). Errors: a bad --aa.
Status applyScenePost(render::PassGraph& graph, const render::Scene& scene,
                      const PostCliOptions& options, int frameCount);
// Mesh / ICT path: only the command-line options (all post effects off by default);
// `focusDefaultCm` is the camera's distance to its target.
Status applyPostOptions(render::PassGraph& graph, const PostCliOptions& options,
                        float focusDefaultCm);

}  // namespace ira::cli
