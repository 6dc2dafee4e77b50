#include "ira/correspond/landmarks.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_data.h"

namespace ira::correspond {
namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto dir = test::scratchDir() / "correspond_landmarks";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(ReadLandmarksJson, ReadsTheScanFormatUsingTheNoisyPixel) {
  const auto path = writeFile("ok.json", R"({"version": 1, "image_size": [64, 64], "landmarks": [
      {"index": 3, "pixel": [10.5, 11.25], "true_pixel": [10.0, 11.0]},
      {"index": 7, "pixel": [20, 30], "true_pixel": [21, 31], "pinned": true}],
      "distortion": {"seed": 1}})");
  auto l = readLandmarksJson(path);
  ASSERT_TRUE(l.ok()) << l.error().message();
  ASSERT_EQ(l->size(), 2u);
  EXPECT_EQ((*l)[0].id, 3);
  EXPECT_FLOAT_EQ((*l)[0].pixel.x(), 10.5f);
  EXPECT_FLOAT_EQ((*l)[0].pixel.y(), 11.25f);
  EXPECT_FALSE((*l)[0].pinned);
  EXPECT_TRUE((*l)[1].pinned);
}

TEST(ReadLandmarksJson, ErrorsNameTheFileAndField) {
  const auto path = writeFile("bad.json", R"({"version": 1, "landmarks": [{"index": 0, "pixel": [1, 2]},
      {"index": 1, "pixel": [1]}]})");
  auto l = readLandmarksJson(path);
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message().find("bad.json"), std::string::npos);
  EXPECT_NE(l.error().message().find("landmarks[1].pixel"), std::string::npos) << l.error().message();

  auto missing = readLandmarksJson(test::scratchDir() / "no-such-landmarks.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);

  auto syntax = readLandmarksJson(writeFile("syntax.json", "{\"landmarks\": [}"));
  ASSERT_FALSE(syntax.ok());
  auto dup = readLandmarksJson(writeFile("dup.json", R"({"landmarks": [{"index": 0, "pixel": [1, 2]},
      {"index": 0, "pixel": [3, 4]}]})"));
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error().message().find("duplicate"), std::string::npos);
}

TEST(PairLandmarks, PairsCommonIdsInIdOrder) {
  const std::vector<Landmark> src = {{5, {5, 5}, false}, {1, {1, 1}, true}, {2, {2, 2}, false}, {9, {9, 9}, false}};
  const std::vector<Landmark> dst = {{2, {20, 20}, false}, {1, {10, 10}, false}, {5, {50, 50}, true}, {4, {4, 4}, false}};
  auto p = pairLandmarks(src, dst);
  ASSERT_TRUE(p.ok()) << p.error().message();
  ASSERT_EQ(p->source.size(), 3u);
  EXPECT_EQ(p->source[0], Vec2f(1, 1));
  EXPECT_EQ(p->target[0], Vec2f(10, 10));
  EXPECT_EQ(p->target[2], Vec2f(50, 50));
  EXPECT_TRUE(p->pinned[0]);
  EXPECT_FALSE(p->pinned[1]);
  EXPECT_TRUE(p->pinned[2]);
}

TEST(PairLandmarks, FailsWithFewerThanThreePairs) {
  const std::vector<Landmark> src = {{1, {1, 1}, false}, {2, {2, 2}, false}, {3, {3, 3}, false}};
  const std::vector<Landmark> dst = {{1, {1, 1}, false}, {2, {2, 2}, false}};
  EXPECT_FALSE(pairLandmarks(src, dst).ok());
}

TEST(WriteLandmarksJson, RoundTripsIdsPixelsAndPins) {
  const std::vector<Landmark> marks = {{7, {12.25f, 3.5f}, true}, {2, {0.5f, 1023.75f}, false}};
  const auto path = writeFile("roundtrip.json", "");
  ASSERT_TRUE(writeLandmarksJson(path, marks, 1024, 512).ok());
  auto back = readLandmarksJson(path);
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[0].id, 7);
  EXPECT_EQ((*back)[0].pixel, Vec2f(12.25f, 3.5f));
  EXPECT_TRUE((*back)[0].pinned);
  EXPECT_EQ((*back)[1].pixel, Vec2f(0.5f, 1023.75f));
  EXPECT_FALSE((*back)[1].pinned);
  const nlohmann::json j = landmarksToJson(marks, 1024, 512);
  EXPECT_EQ(j["image_size"][1].get<int>(), 512);
  auto fromJson = landmarksFromJson(j);
  ASSERT_TRUE(fromJson.ok());
  EXPECT_EQ(fromJson->size(), 2u);
  EXPECT_FALSE(landmarksFromJson(nlohmann::json::array()).ok());
}

}  // namespace
}  // namespace ira::correspond
