#pragma once
// [SSS] The "Subsurface scattering" panel section: the notes' three profile parameters (wide
// RGB radius, narrow radius, RGB narrow/wide blend; notes 2584-2648) and the pass toggles of
// ira::render::SssPass (docs/sss.md).

#include <string_view>

#include "ira/core/error.h"
#include "ira/render/renderer.h"

namespace ira::view {

// Draws the section and edits the renderer's "sss" pass in place (nothing when it has none).
void drawSssPanel(render::Renderer& renderer);

// true: the section starts expanded (`--set panel.sss_open=true`, for screenshots).
bool& sssPanelOpen();

// The scripted form of the widgets (`ira-view --set sss.KEY=VALUE`), writing the same
// SssPass::params(): sss.enabled (bool), sss.wide_radius_mm (R,G,B), sss.narrow_radius (number),
// sss.narrow_strength (R,G,B), sss.samples (odd 3..33), sss.jitter (separable|jittered|hybrid).
// Errors: unknown key, bad value, no "sss" pass.
Status applySssSetting(render::Renderer& renderer, std::string_view key, std::string_view value);

}  // namespace ira::view
