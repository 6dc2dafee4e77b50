// Scene keys of the skin detail and occlusion (docs/scene-format.md, docs/skin.md): material
// bent_normal_map / microstructure_* / cavity_strength, settings.ssao and settings.skin; parse,
// defaults, errors, and the save -> load round trip.
#include <gtest/gtest.h>

#include "ira/render/scene.h"
#include "test_data.h"

namespace ira::render {
namespace {

TEST(SkinScene, DefaultsAndValuesOfTheSkinKeys) {
  SceneLoadOptions noFiles;
  noFiles.checkFiles = false;
  auto scene = parseScene(R"({"version": 1,
    "materials": [{"name": "skin", "type": "skin", "ao_map": "ao.exr", "bent_normal_map": "bent.exr",
                   "microstructure_frequency": 32, "cavity_strength": 0.5},
                  {"name": "plain"}],
    "settings": {"ssao": {"radius_cm": 2.5, "samples": 8, "blur_radius": 0},
                 "skin": {"ao_mode": "color_bleed", "color_bleed_strength": [0.3, 0.1, 0.1],
                          "specular_occlusion_power": 4, "bent_normals": false}}})",
                          "/tmp/skin.json", noFiles);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  const SceneMaterial& skin = scene->materials[0];
  EXPECT_EQ(skin.bentNormalMap, std::filesystem::path("/tmp/bent.exr"));
  EXPECT_FLOAT_EQ(skin.microstructureStrength, 0.5f);  // skin default
  EXPECT_FLOAT_EQ(skin.microstructureFrequency, 32.0f);
  EXPECT_FLOAT_EQ(skin.cavityStrength, 0.5f);
  EXPECT_FLOAT_EQ(scene->materials[1].microstructureStrength, 0.0f);  // not skin: off
  const RenderSettings& s = scene->settings;
  EXPECT_FLOAT_EQ(s.ssao.radiusCm, 2.5f);
  EXPECT_EQ(s.ssao.samples, 8);
  EXPECT_EQ(s.ssao.blurRadius, 0);
  EXPECT_FLOAT_EQ(s.ssao.intensity, SsaoParams{}.intensity);
  EXPECT_EQ(s.skin.aoMode, AoMode::kColorBleed);
  EXPECT_TRUE(s.skin.colorBleedStrength.isApprox(Vec3f(0.3f, 0.1f, 0.1f)));
  EXPECT_FLOAT_EQ(s.skin.specularOcclusionPower, 4.0f);
  EXPECT_FALSE(s.skin.bentNormals);
  EXPECT_TRUE(s.skin.cavityInFresnel);

  // Round trip through the writer.
  const std::filesystem::path path = ira::test::scratchDir() / "skin_scene.json";
  ASSERT_TRUE(saveScene(path, *scene));
  auto again = loadScene(path, noFiles);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->settings, scene->settings);
  EXPECT_EQ(again->materials, scene->materials);
}

TEST(SkinScene, BadValuesNameTheKey) {
  SceneLoadOptions noFiles;
  noFiles.checkFiles = false;
  const struct {
    const char* text;
    const char* field;
  } cases[] = {
      {R"({"version": 1, "settings": {"ssao": {"samples": 64}}})", "settings.ssao.samples"},
      {R"({"version": 1, "settings": {"ssao": {"radius": 1}}})", "settings.ssao.radius"},
      {R"({"version": 1, "settings": {"skin": {"ao_mode": "grey"}}})", "settings.skin.ao_mode"},
      {R"({"version": 1, "settings": {"skin": {"color_bleed_strength": [1, 0, 0]}}})",
       "settings.skin.color_bleed_strength[0]"},
      {R"({"version": 1, "materials": [{"name": "m", "cavity_strength": 2}]})",
       "materials[0].cavity_strength"},
      {R"({"version": 1, "settings": {"transmittance": {"samples": 3}}})",
       "settings.transmittance.samples"},
      {R"({"version": 1, "settings": {"transmittance": {"mode": "double"}}})",
       "settings.transmittance.mode"},
      {R"({"version": 1, "settings": {"skin": {"ambient_sss_bands": 3}}})",
       "settings.skin.ambient_sss_bands"},
      {R"({"version": 1, "materials": [{"name": "m", "ambient_sss_strength": -1}]})",
       "materials[0].ambient_sss_strength"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    auto scene = parseScene(c.text, "/tmp/bad.json", noFiles);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().field(), c.field) << scene.error().message();
  }
}

TEST(SkinScene, AmbientSssKeysParseAndRoundTrip) {
  SceneLoadOptions noFiles;
  noFiles.checkFiles = false;
  auto scene = parseScene(R"({"version": 1,
    "materials": [{"name": "baked", "type": "skin", "sh_transmittance": "bake", "ambient_sss_strength": 0.5},
                  {"name": "file", "type": "skin", "sh_transmittance": "head_sh4.csv"},
                  {"name": "none", "type": "skin"}],
    "settings": {"skin": {"ambient_sss": false, "ambient_sss_bands": 1, "ambient_sss_strength": 2},
                 "transmittance": {"mode": "single", "samples": 16}}})",
                          "/tmp/sh.json", noFiles);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_TRUE(scene->materials[0].bakeShTransmittance);
  EXPECT_TRUE(scene->materials[0].shTransmittanceFile.empty());
  EXPECT_FLOAT_EQ(scene->materials[0].ambientSssStrength, 0.5f);
  EXPECT_FALSE(scene->materials[1].bakeShTransmittance);
  EXPECT_EQ(scene->materials[1].shTransmittanceFile, std::filesystem::path("/tmp/head_sh4.csv"));
  EXPECT_FLOAT_EQ(scene->materials[1].ambientSssStrength, 1.0f);
  EXPECT_FALSE(scene->materials[2].bakeShTransmittance);
  EXPECT_TRUE(scene->materials[2].shTransmittanceFile.empty());
  EXPECT_FALSE(scene->settings.skin.ambientSss);
  EXPECT_EQ(scene->settings.skin.ambientSssBands, 1);
  EXPECT_FLOAT_EQ(scene->settings.skin.ambientSssStrength, 2.0f);
  EXPECT_EQ(scene->settings.transmittanceMode, shading::TransmittanceMode::kSingle);
  EXPECT_EQ(scene->settings.transmittanceSamples, 16);
  const std::filesystem::path path = ira::test::scratchDir() / "skin_sh_scene.json";
  ASSERT_TRUE(saveScene(path, *scene));
  auto again = loadScene(path, noFiles);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->settings, scene->settings);
  EXPECT_EQ(again->materials, scene->materials);
}

}  // namespace
}  // namespace ira::render
