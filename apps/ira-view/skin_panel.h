#pragma once
// [SKIN] The "Skin detail and occlusion" panel section: the ssao pass parameters and the per-frame
// skin switches (render::SkinSettings: SSAO / baked AO, AO variant, specular occlusion, variance
// to gloss, bent normals, cavity in Fresnel, one/two lobes, ambient SSS from SH) and the shadow
// pass's transmittance mode. docs/skin.md, docs/viewer.md.

#include <string_view>

#include "ira/core/error.h"
#include "ira/render/renderer.h"
#include "ira/render/skin_settings.h"

namespace ira::view {

// The viewer's skin switches (FrameInput::skin of every frame), edited by drawSkinPanel.
render::SkinSettings& viewerSkinSettings();

// true: the section starts expanded (`--set panel.skin_open=true`, for screenshots).
bool& skinPanelOpen();

// Draws the section; edits viewerSkinSettings() and the renderer's "ssao" and "shadows" passes
// in place.
void drawSkinPanel(render::Renderer& renderer);

// The scripted form of the panel's widgets (`ira-view --set skin.KEY=VALUE`): writes the same
// objects the widgets write. Keys: skin.{ssao,baked_ao,variance_to_gloss,bent_normals,
// cavity_in_fresnel,two_lobes,ambient_sss} (true/false/1/0), skin.{specular_occlusion_power,
// ao_saturation,ambient_sss_strength} (number), skin.ao_mode (regular|saturated|color_bleed),
// skin.ambient_sss_bands (1|2), ssao.enabled (bool), ssao.{radius_cm,intensity} (number),
// ssao.samples (int), transmittance.mode (off|single|multi), transmittance.samples (1..16),
// transmittance.strength (number), panel.skin_open (bool). Errors: unknown key or bad value (Error::invalidInput).
Status applySkinSetting(render::Renderer& renderer, std::string_view key, std::string_view value);

// "true"/"1"/"on" or "false"/"0"/"off". Errors: anything else.
Expected<bool> parseBoolSetting(std::string_view key, std::string_view value);
// A finite number. Errors: anything else.
Expected<float> parseNumberSetting(std::string_view key, std::string_view value);

}  // namespace ira::view
