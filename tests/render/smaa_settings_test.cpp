// The scene key of SMAA's diagonal patterns (settings.post.smaa_diagonals, docs/post.md): default
// on, parsed, written back, type-checked.
#include <gtest/gtest.h>

#include "ira/render/passes/smaa_pass.h"
#include "ira/render/scene.h"

namespace ira::render {
namespace {

TEST(SmaaSettings, DiagonalPatternsSceneKey) {
  EXPECT_TRUE(SmaaParams{}.diagonalDetection);
  auto defaults = parseScene(R"({"version": 1})", "/tmp/smaa_default.json");
  ASSERT_TRUE(defaults.ok()) << defaults.error().message();
  EXPECT_TRUE(defaults->settings.post.smaaDiagonals);
  auto off = parseScene(R"({"version": 1, "settings": {"post": {"smaa_diagonals": false}}})",
                        "/tmp/smaa_off.json");
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->settings.post.smaaDiagonals);
  const std::string text = sceneToJson(*off, "/tmp");
  EXPECT_NE(text.find("\"smaa_diagonals\": false"), std::string::npos);
  auto again = parseScene(text, "/tmp/smaa_again.json");
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_FALSE(again->settings.post.smaaDiagonals);
  auto bad = parseScene(R"({"version": 1, "settings": {"post": {"smaa_diagonals": 3}}})",
                        "/tmp/smaa_bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("smaa_diagonals"), std::string::npos)
      << bad.error().message();
}

}  // namespace
}  // namespace ira::render
