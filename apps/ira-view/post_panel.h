#pragma once
// [POST] The "Post effects" panel section (docs/post.md): antialiasing mode (SMAA 1x / T2x) and
// edge detection, depth of field lens, bloom, film grain and the tone-map placement. On/off of
// each pass stays in the passes list.

#include <string_view>

#include "ira/core/error.h"
#include "ira/render/renderer.h"

namespace ira::view {

// Draws the section and edits the renderer's smaa, dof, bloom and grain passes in place.
void drawPostPanel(render::Renderer& renderer);

// The scripted form of the widgets (`ira-view --set post.KEY=VALUE`), same objects. Keys:
// post.{smaa,dof,bloom,grain} (bool: the pass on/off, as in the passes list), post.aa (1x|t2x),
// post.edges (luma|color|depth), post.{corner_detection,diagonals,predication,search_texture,
// slow_pixel_weighting} (bool), post.history (bilinear|catmull-rom), post.{dof_fstop,dof_focus_cm,bloom_intensity,
// bloom_threshold,grain_intensity} (number), post.tonemap_order (1|2|3).
// Errors: unknown key or bad value (Error::invalidInput).
Status applyPostSetting(render::Renderer& renderer, std::string_view key, std::string_view value);

}  // namespace ira::view
