#pragma once
// [EYES] The "Eyes" panel section (docs/eyes.md): every eye feature of the renderer's "eyes"
// and "transparency" passes, live, for both eyes at once — refraction mode (none / parallax /
// physical) and parallax scale, pupil dilation, wetness, tear-film bump, gloss, sclera wrap,
// sclera / vein redness and tints, caustics, reflection occlusion, screen-space reflections and
// their parameters, and the tear films' soft-particle and blur parameters.

#include <string_view>

#include "ira/core/error.h"
#include "ira/render/renderer.h"

namespace ira::view {

// true: the section starts expanded (`--set panel.eyes_open=true`, for screenshots).
bool& eyePanelOpen();

// Draws the section (nothing when the renderer has no eyes pass); edits both eyes' EyeParams,
// the eyes pass's SSR parameters and the transparency pass's parameters in place. The widgets
// show eye 0; an edit is copied to eye 1 (its geometry fields stay its own).
void drawEyePanel(render::Renderer& renderer);

// The scripted form of the widgets (`ira-view --set eyes.KEY=VALUE`), same objects. Keys:
// eyes.refraction (none|parallax|physical), eyes.{caustics,ssr} (bool), eyes.{parallax_scale,
// pupil_dilation,wetness,tear_strength,tear_frequency,gloss,wrap,sclera_redness,vein_redness,
// reflection_occlusion,ssr_strength,ssr_max_distance_cm,ssr_thickness_cm,film_softness_cm,
// film_opacity,film_blur_px} (number), eyes.ssr_steps (int), panel.eyes_open (bool).
// Errors: unknown key or bad value (Error::invalidInput), no eyes pass (Error::unsupported).
Status applyEyeSetting(render::Renderer& renderer, std::string_view key, std::string_view value);

}  // namespace ira::view
