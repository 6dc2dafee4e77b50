#include "ira/core/json_config.h"

#include <gtest/gtest.h>

#include <fstream>

#include "ira/core/atomic_file.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

const char* kScene = R"({
  "name": "ira",
  "exposure": 1.5,
  "frames": 240,
  "enabled": true,
  "lights": [ {"type": "point", "power": 800.0}, {"type": "spot", "power": "bright"} ],
  "camera": {"fov": 30, "position": [0, 10, 60]}
})";

TEST(JsonConfig, ReadsTypedValuesByDottedKeys) {
  Expected<JsonConfig> cfg = JsonConfig::parse(kScene, "scene.json");
  ASSERT_TRUE(cfg) << cfg.error().message();
  EXPECT_EQ(*cfg->get<std::string>("name"), "ira");
  EXPECT_DOUBLE_EQ(*cfg->get<double>("exposure"), 1.5);
  EXPECT_EQ(*cfg->get<int>("frames"), 240);
  EXPECT_TRUE(*cfg->get<bool>("enabled"));
  EXPECT_DOUBLE_EQ(*cfg->get<double>("lights[0].power"), 800.0);
  EXPECT_FLOAT_EQ(*cfg->get<float>("camera.fov"), 30.0f);
  EXPECT_EQ((*cfg->get<std::vector<double>>("camera.position"))[2], 60.0);
  EXPECT_EQ(*cfg->getOr<int>("missing", 7), 7);
  EXPECT_TRUE(cfg->has("camera.position"));
  EXPECT_FALSE(cfg->has("lights[5]"));
}

TEST(JsonConfig, WrongTypeNamesTheKeyAndExpectation) {
  Expected<JsonConfig> cfg = JsonConfig::parse(kScene, "scene.json");
  ASSERT_TRUE(cfg);
  Expected<double> power = cfg->get<double>("lights[1].power");
  ASSERT_FALSE(power);
  EXPECT_EQ(power.error().message(), "scene.json: 'lights[1].power': expected a number, got a string");
  Expected<int> fov = cfg->get<int>("enabled");
  ASSERT_FALSE(fov);
  EXPECT_NE(fov.error().message().find("expected an integer, got a boolean"), std::string::npos);
  Expected<unsigned> negative = JsonConfig::parse(R"({"n": -3})")->get<unsigned>("n");
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().message().find("non-negative"), std::string::npos);
  // A wrong type is an error even when a default is given.
  EXPECT_FALSE(cfg->getOr<double>("name", 1.0));
}

TEST(JsonConfig, MissingKeyIsNamed) {
  Expected<JsonConfig> cfg = JsonConfig::parse(kScene, "scene.json");
  Expected<double> v = cfg->get<double>("camera.near");
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().code(), ErrorCode::kNotFound);
  EXPECT_EQ(v.error().message(), "scene.json: 'camera.near': required key is missing");
}

TEST(JsonConfig, ChildKeepsTheFullKeyPathInErrors) {
  Expected<JsonConfig> cfg = JsonConfig::parse(kScene, "scene.json");
  Expected<JsonConfig> light = cfg->child("lights[1]");
  ASSERT_TRUE(light);
  Expected<double> p = light->get<double>("power");
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message().find("'lights[1].power'"), std::string::npos) << p.error().message();
  EXPECT_FALSE(cfg->child("name"));
}

TEST(JsonConfig, UnknownKeysAreReported) {
  Expected<JsonConfig> cfg = JsonConfig::parse(R"({"camera": {"fov": 30, "fvo": 2}})", "c.json");
  Expected<JsonConfig> camera = cfg->child("camera");
  Status s = camera->checkKeys({"fov", "position"});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message().find("'camera.fvo': unknown key"), std::string::npos) << s.error().message();
  EXPECT_TRUE(camera->checkKeys({"fov", "fvo"}));
}

// The bad-input corpus: each file must give an error naming the file (and the line for syntax).
TEST(JsonConfig, BadFilesGiveErrorsNamingFileAndLine) {
  const fs::path dir = test::scratchDir();
  struct Case {
    const char* name;
    std::string bytes;
    long line;  // expected error line, 0 = not checked
  };
  const std::vector<Case> cases = {
      {"truncated.json", "{\n  \"a\": 1,\n  \"b\": [1, 2", 3},
      {"garbled.json", "{\n  \"a\": 1,\n  \"b\" 2\n}\n", 3},
      {"empty.json", "", 1},
      {"binary.json", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), 1},
      {"trailing.json", "{\"a\": 1}\n}\n", 2},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(writeTextAtomic(dir / c.name, c.bytes));
    Expected<JsonConfig> cfg = JsonConfig::load(dir / c.name);
    ASSERT_FALSE(cfg) << c.name;
    const std::string message = cfg.error().message();
    EXPECT_NE(message.find(c.name), std::string::npos) << message;
    if (c.line > 0) {
      EXPECT_EQ(cfg.error().line(), c.line) << message;
    }
  }
  Expected<JsonConfig> missing = JsonConfig::load(dir / "absent.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace ira
