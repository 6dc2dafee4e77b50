// Scene files' "settings.eyes" (ira/render/eye_settings.h): parsed, validated, written back, and
// applied to the eyes pass.
#include "ira/render/eye_settings.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ira/render/scene.h"

namespace ira::render {
namespace {

TEST(EyeSettings, ParsedFromTheSceneAndWrittenBack) {
  auto scene = parseScene(R"({"version": 1, "settings": {"eyes": {
      "refraction": "parallax", "iris_depth_cm": 0.25, "pupil_dilation": 1.4, "wetness": 0.9,
      "sclera_redness": 0.3, "vein_redness": 0.8, "sclera_tint": [0.9, 0.5, 0.5],
      "vein_tint": [0.7, 0.1, 0.1], "ssr": false, "caustics": false,
      "reflection_occlusion": false}}})",
                          "/tmp/eyes.json");
  ASSERT_TRUE(scene) << scene.error().message();
  const EyeSettings& e = scene->settings.eyes;
  EXPECT_EQ(e.refraction, EyeRefraction::kParallax);
  EXPECT_FLOAT_EQ(e.irisDepthCm, 0.25f);
  EXPECT_FLOAT_EQ(e.pupilDilation, 1.4f);
  EXPECT_FLOAT_EQ(e.wetness, 0.9f);
  EXPECT_FLOAT_EQ(e.veinRedness, 0.8f);
  EXPECT_FLOAT_EQ(e.scleraTint.y(), 0.5f);
  EXPECT_FALSE(e.ssr);
  EXPECT_FALSE(e.caustics);
  EXPECT_FALSE(e.reflectionOcclusion);
  EXPECT_TRUE(e.causticsAtlas.empty());
  // Written and read back: the same settings.
  auto again = parseScene(sceneToJson(*scene, "/tmp"), "/tmp/eyes2.json");
  ASSERT_TRUE(again) << again.error().message();
  EXPECT_TRUE(again->settings.eyes == e);
  // Defaults without the section.
  auto plain = parseScene(R"({"version": 1})", "/tmp/plain.json");
  ASSERT_TRUE(plain);
  EXPECT_TRUE(plain->settings.eyes == EyeSettings{});
  EXPECT_TRUE(plain->settings.eyes.ssr);
}

TEST(EyeSettings, BadValuesNameTheKey) {
  const char* cases[][2] = {
      {R"({"version": 1, "settings": {"eyes": {"refraction": "snell"}}})", "refraction"},
      {R"({"version": 1, "settings": {"eyes": {"wetness": 1.5}}})", "wetness"},
      {R"({"version": 1, "settings": {"eyes": {"vein_tint": [1, 0]}}})", "vein_tint"},
      {R"({"version": 1, "settings": {"eyes": {"wetnes": 0.5}}})", "wetnes"},
      {R"({"version": 1, "settings": {"eyes": {"caustics_atlas": "/no/such/atlas.exr"}}})",
       "caustics_atlas"},
  };
  for (const auto& [text, key] : cases) {
    auto scene = parseScene(text, "/tmp/bad_eyes.json");
    ASSERT_FALSE(scene) << text;
    EXPECT_NE(scene.error().message().find(key), std::string::npos) << scene.error().message();
  }
}

TEST(EyeSettings, AppliedToTheEyesPass) {
  EyePass pass;
  EyeSettings e;
  e.refraction = EyeRefraction::kNone;
  e.irisDepthCm = 0.2f;
  e.pupilDilation = 1.5f;
  e.wetness = 0.1f;
  e.scleraRedness = 0.4f;
  e.ssr = true;
  e.caustics = false;
  e.reflectionOcclusion = false;
  applyEyeSettings(e, pass, 1, 1.7f);
  const EyeParams& eye = pass.eye(1);
  EXPECT_EQ(eye.refraction, EyeRefraction::kNone);
  EXPECT_FLOAT_EQ(eye.irisPlane, 1.5f);  // apex 1.7 - depth 0.2
  EXPECT_FLOAT_EQ(eye.pupilScale, 1.5f);
  EXPECT_FLOAT_EQ(eye.wetness, 0.1f);
  EXPECT_FLOAT_EQ(eye.scleraRedness, 0.4f);
  EXPECT_FALSE(eye.caustics);
  EXPECT_FLOAT_EQ(eye.reflectionOcclusion, 0.0f);
  EXPECT_TRUE(pass.ssr().enabled);
  EXPECT_EQ(pass.eye(0).refraction, EyeRefraction::kPhysical);  // the other eye untouched
}

}  // namespace
}  // namespace ira::render
