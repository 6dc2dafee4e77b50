#include "ira/face/arkit_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_data.h"

namespace ira::face {
namespace {
namespace fs = std::filesystem;

fs::path shippedTable() { return defaultIctMappingFile(); }

Performance makePerf(const std::vector<std::string>& names, const std::vector<float>& values) {
  Performance perf;
  perf.shapeNames = names;
  perf.weights.resize(1, static_cast<Eigen::Index>(names.size()));
  for (size_t i = 0; i < values.size(); ++i) perf.weights(0, static_cast<Eigen::Index>(i)) = values[i];
  perf.head = perf.leftEye = perf.rightEye = Eigen::MatrixXf::Zero(1, 3);
  return perf;
}

TEST(ArkitMapping, DefaultTableEqualsShippedJson) {
  ASSERT_TRUE(fs::exists(shippedTable())) << shippedTable();
  Expected<ArkitMapping> shipped = loadArkitMapping(shippedTable());
  ASSERT_TRUE(shipped) << shipped.error().message();
  EXPECT_TRUE(*shipped == defaultIctMapping());
}

TEST(ArkitMapping, DefaultTableCoversAllArkitNames) {
  const ArkitMapping m = defaultIctMapping();
  EXPECT_EQ(m.map.size(), 52u);
  for (const std::string& name : arkitShapeNames()) EXPECT_EQ(m.map.count(name), 1u) << name;
  EXPECT_EQ(m.map.at("EyeBlinkLeft"), (std::vector<ArkitTarget>{{"eyeBlink_L", 1.0f}}));
  EXPECT_EQ(m.map.at("MouthSmileLeft"), (std::vector<ArkitTarget>{{"mouthSmile_L", 1.0f}}));
  EXPECT_EQ(m.map.at("CheekSquintLeft"), (std::vector<ArkitTarget>{{"cheekSquint_L", 1.0f}}));
  EXPECT_EQ(m.map.at("JawOpen"), (std::vector<ArkitTarget>{{"jawOpen", 1.0f}}));
  EXPECT_EQ(m.map.at("JawLeft"), (std::vector<ArkitTarget>{{"jawLeft", 1.0f}}));
  EXPECT_TRUE(m.map.at("TongueOut").empty());
}

TEST(ArkitMapping, BrowInnerUpDrivesBothSides) {
  const Performance perf = makePerf({"BrowInnerUp", "JawOpen"}, {0.6f, 0.3f});
  Expected<MappedPerformance> mapped =
      mapToRig(perf, defaultIctMapping(), {"browInnerUp_L", "jawOpen", "browInnerUp_R", "eyeBlink_L"});
  ASSERT_TRUE(mapped) << mapped.error().message();
  ASSERT_EQ(mapped->weights.rows(), 1);
  ASSERT_EQ(mapped->weights.cols(), 4);
  EXPECT_FLOAT_EQ(mapped->weights(0, 0), 0.6f);
  EXPECT_FLOAT_EQ(mapped->weights(0, 1), 0.3f);
  EXPECT_FLOAT_EQ(mapped->weights(0, 2), 0.6f);
  EXPECT_FLOAT_EQ(mapped->weights(0, 3), 0.0f);
  EXPECT_TRUE(mapped->unmappedShapes.empty());
  EXPECT_TRUE(mapped->missingTargets.empty());
}

TEST(ArkitMapping, ContributionsSumWithScalesAndClamp) {
  ArkitMapping m;
  m.map["A"] = {{"x", 0.5f}, {"y", 2.0f}};
  m.map["B"] = {{"x", 1.0f}, {"y", -1.0f}};
  Expected<MappedPerformance> mapped = mapToRig(makePerf({"A", "B"}, {0.4f, 0.3f}), m, {"x", "y"});
  ASSERT_TRUE(mapped) << mapped.error().message();
  EXPECT_FLOAT_EQ(mapped->weights(0, 0), 0.5f);  // 0.2 + 0.3
  EXPECT_FLOAT_EQ(mapped->weights(0, 1), 0.5f);  // 0.8 - 0.3
  mapped = mapToRig(makePerf({"A", "B"}, {1.0f, 0.0f}), m, {"x", "y"});
  EXPECT_FLOAT_EQ(mapped->weights(0, 1), 1.0f);  // 2.0 clamped
  mapped = mapToRig(makePerf({"A", "B"}, {0.0f, 1.0f}), m, {"x", "y"});
  EXPECT_FLOAT_EQ(mapped->weights(0, 1), 0.0f);  // -1.0 clamped
}

TEST(ArkitMapping, UnmappedAndMissingAreReportedOnce) {
  ArkitMapping m;
  m.map["A"] = {{"gone", 1.0f}, {"x", 1.0f}};
  m.map["B"] = {{"gone", 1.0f}};
  m.map["Empty"] = {};
  const Performance perf = makePerf({"A", "B", "TongueOut", "Empty"}, {0.1f, 0.2f, 0.3f, 0.4f});
  Expected<MappedPerformance> mapped = mapToRig(perf, m, {"x"});
  ASSERT_TRUE(mapped) << mapped.error().message();
  EXPECT_EQ(mapped->unmappedShapes, (std::vector<std::string>{"TongueOut", "Empty"}));
  EXPECT_EQ(mapped->missingTargets, (std::vector<std::string>{"gone"}));
  EXPECT_FLOAT_EQ(mapped->weights(0, 0), 0.1f);
}

TEST(ArkitMapping, DuplicateRigNamesAreAnError) {
  Expected<MappedPerformance> mapped = mapToRig(makePerf({"JawOpen"}, {0.5f}), defaultIctMapping(), {"a", "a"});
  ASSERT_FALSE(mapped);
  EXPECT_NE(mapped.error().message().find("'a' appears twice"), std::string::npos);
}

TEST(ArkitMapping, ParsesStringsObjectsAndSingleNames) {
  Expected<ArkitMapping> m = parseArkitMapping(R"({"version": 1, "map": {
      "BrowInnerUp": ["browInnerUp_L", "browInnerUp_R"],
      "JawOpen": [{"shape": "jawOpen", "scale": 0.5}],
      "MouthClose": "mouthClose",
      "TongueOut": []}})");
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->map.at("BrowInnerUp"), (std::vector<ArkitTarget>{{"browInnerUp_L", 1.0f}, {"browInnerUp_R", 1.0f}}));
  EXPECT_EQ(m->map.at("JawOpen"), (std::vector<ArkitTarget>{{"jawOpen", 0.5f}}));
  EXPECT_EQ(m->map.at("MouthClose"), (std::vector<ArkitTarget>{{"mouthClose", 1.0f}}));
  EXPECT_TRUE(m->map.at("TongueOut").empty());
}

std::string loadError(const std::string& text) {
  Expected<ArkitMapping> m = parseArkitMapping(text, "map.json");
  EXPECT_FALSE(m) << text;
  return m ? std::string() : m.error().message();
}

TEST(ArkitMapping, LoadErrorsNameTheKey) {
  EXPECT_NE(loadError(R"({"map": {}})").find("map.json: 'version': required key is missing"), std::string::npos);
  EXPECT_NE(loadError(R"({"version": 2, "map": {}})").find("'version': unsupported version 2"), std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1})").find("'map': required key is missing"), std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": [1]})").find("'map': expected an object"), std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "mapp": {}})").find("mapp"), std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": [{"shape": "jawOpen", "scale": "big"}]}})")
                .find("'map.JawOpen[0].scale': expected a number, got a string"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": [{"scale": 1.0}]}})")
                .find("'map.JawOpen[0].shape': required key is missing"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": [{"shape": "j", "scal": 1.0}]}})")
                .find("'map.JawOpen[0].scal': unknown key"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": [3]}})").find("'map.JawOpen[0]': expected a shape name"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": [""]}})").find("'map.JawOpen[0]': empty shape name"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"version": 1, "map": {"JawOpen": )").find("map.json"), std::string::npos);
  EXPECT_FALSE(loadArkitMapping(test::scratchDir() / "missing.json"));
}

TEST(ArkitMapping, SaveLoadRoundTrip) {
  ArkitMapping m = defaultIctMapping();
  m.map["JawOpen"] = {{"jawOpen", 0.75f}, {"mouthClose", -0.25f}};
  const fs::path p = test::scratchDir() / "mapping.json";
  ASSERT_TRUE(saveArkitMapping(p, m));
  Expected<ArkitMapping> back = loadArkitMapping(p);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_TRUE(*back == m);
}

}  // namespace
}  // namespace ira::face
