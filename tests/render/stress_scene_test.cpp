// Scene keys of the stress-driven detail (docs/scene-format.md, docs/stress.md): material
// stress_maps / stress_compression_range / stress_stretch_range / stress_blend /
// stress_parallax_scale / stress_dead_zone; parse, defaults, errors and the save -> load round trip.
#include <gtest/gtest.h>

#include "ira/render/scene.h"
#include "test_data.h"

namespace ira::render {
namespace {

TEST(StressScene, DefaultsValuesAndRoundTrip) {
  SceneLoadOptions noFiles;
  noFiles.checkFiles = false;
  auto scene = parseScene(R"({"version": 1,
    "materials": [{"name": "face", "type": "skin", "stress_maps": "stress", "stress_compression_range": 0.1,
                   "stress_blend": false, "stress_parallax_scale": 0,
                   "stress_dead_zone": 0.0137},
                  {"name": "plain"}]})",
                          "/tmp/stress.json", noFiles);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  const SceneMaterial& face = scene->materials[0];
  EXPECT_EQ(face.stressMaps, std::filesystem::path("/tmp/stress"));
  EXPECT_FLOAT_EQ(face.stressCompressionRange, 0.1f);
  EXPECT_FLOAT_EQ(face.stressStretchRange, 0.15f);  // default
  EXPECT_FALSE(face.stressBlend);
  EXPECT_FLOAT_EQ(face.stressParallaxScale, 0.0f);
  EXPECT_FLOAT_EQ(face.stressDeadZone, 0.0137f);
  EXPECT_FLOAT_EQ(scene->materials[1].stressDeadZone, 0.0f);  // default
  EXPECT_TRUE(scene->materials[1].stressMaps.empty());
  EXPECT_TRUE(scene->materials[1].stressBlend);

  const std::filesystem::path path = ira::test::scratchDir() / "stress_scene.json";
  ASSERT_TRUE(saveScene(path, *scene));
  auto again = loadScene(path, noFiles);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->materials, scene->materials);
}

TEST(StressScene, BadValuesNameTheKey) {
  SceneLoadOptions noFiles;
  noFiles.checkFiles = false;
  const struct {
    const char* text;
    const char* field;
  } cases[] = {
      {R"({"version": 1, "materials": [{"name": "m", "stress_compression_range": 0}]})",
       "materials[0].stress_compression_range"},
      {R"({"version": 1, "materials": [{"name": "m", "stress_stretch_range": -1}]})",
       "materials[0].stress_stretch_range"},
      {R"({"version": 1, "materials": [{"name": "m", "stress_parallax_scale": -2}]})",
       "materials[0].stress_parallax_scale"},
      {R"({"version": 1, "materials": [{"name": "m", "stress_blend": 3}]})", "materials[0].stress_blend"},
      {R"({"version": 1, "materials": [{"name": "m", "stress_dead_zone": -0.01}]})",
       "materials[0].stress_dead_zone"},
      {R"({"version": 1, "materials": [{"name": "m", "stress_compression_range": 0.1, "stress_dead_zone": 0.12}]})",
       "materials[0].stress_dead_zone"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    auto scene = parseScene(c.text, "/tmp/bad.json", noFiles);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().field(), c.field) << scene.error().message();
  }
}

}  // namespace
}  // namespace ira::render
