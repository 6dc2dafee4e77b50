#pragma once
// [SKIN] `ira-view --set KEY=VALUE`: scripted panel edits, applied through the same objects the
// panel's widgets edit (skin_panel.h applySkinSetting, sss_panel.h applySssSetting), so that a
// screenshot run shows what toggling the widget shows. docs/viewer.md.

#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/render/renderer.h"

namespace ira::view {

// Applies every "KEY=VALUE" in order. Errors: no '=', unknown key, bad value (the first one).
Status applyViewerSettings(render::Renderer& renderer, const std::vector<std::string>& settings);

}  // namespace ira::view
