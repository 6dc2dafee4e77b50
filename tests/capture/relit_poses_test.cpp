// Head poses of the relit statics: the transforms.json reader (head_transforms.h) and relit.json
// version 2 (the heads each key frame was drawn with) with the version-1 fallback (relit_statics.h).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/capture/head_transforms.h"
#include "ira/capture/relit_statics.h"
#include "test_data.h"

namespace ira::capture {
namespace {
namespace fs = std::filesystem;

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

Affine3f pose(float angle, const Vec3f& axis, const Vec3f& t) {
  Affine3f h = Affine3f::Identity();
  h.linear() = Eigen::AngleAxisf(angle, axis.normalized()).toRotationMatrix();
  h.translation() = t;
  return h;
}

// The JSON entry `ira capture solve` writes for one frame (cmd_capture_solve.cpp).
std::string entry(int frame, const Affine3f& h) {
  const Mat3f& R = h.linear();
  const Vec3f& t = h.translation();
  char b[512];
  std::snprintf(b, sizeof(b), R"({"frame": %d, "R": [[%.9g, %.9g, %.9g], [%.9g, %.9g, %.9g], [%.9g, %.9g, %.9g]], "t": [%.9g, %.9g, %.9g]})",
                frame, R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2), t.x(), t.y(), t.z());
  return b;
}

TEST(HeadTransforms, ReadsASolvesTransformsInFrameOrder) {
  const Affine3f h0 = pose(0.1f, Vec3f(0, 1, 0), Vec3f(1, 2, 3));
  const Affine3f h1 = pose(-0.2f, Vec3f(1, 1, 0), Vec3f(-4, 0.5f, 7));
  const Affine3f h2 = pose(0.3f, Vec3f(0, 0.2f, 1), Vec3f(0, 0, -2));
  // Entries out of order: the result is indexed by "frame", not by position.
  const fs::path file = test::scratchDir() / "head_transforms" / "good.json";
  writeText(file, "[" + entry(2, h2) + ", " + entry(0, h0) + ", " + entry(1, h1) + "]");
  auto heads = readHeadTransforms(file);
  ASSERT_TRUE(heads) << heads.error().message();
  ASSERT_EQ(heads->size(), 3u);
  EXPECT_TRUE((*heads)[0].matrix().isApprox(h0.matrix(), 1e-6f));
  EXPECT_TRUE((*heads)[1].matrix().isApprox(h1.matrix(), 1e-6f));
  EXPECT_TRUE((*heads)[2].matrix().isApprox(h2.matrix(), 1e-6f));
  // world = R p + t
  const Vec3f p(1, -2, 0.5f);
  EXPECT_LT(((*heads)[1] * p - (h1.linear() * p + h1.translation())).norm(), 1e-5f);
}

// Each bad file must fail with an error that names the file and the offending field.
void expectError(const std::string& name, const std::string& text, const std::string& field) {
  const fs::path file = test::scratchDir() / "head_transforms" / (name + ".json");
  writeText(file, text);
  auto heads = readHeadTransforms(file);
  ASSERT_FALSE(heads) << name;
  const std::string message = heads.error().message();
  EXPECT_NE(message.find(file.filename().string()), std::string::npos) << name << ": " << message;
  EXPECT_NE(message.find(field), std::string::npos) << name << ": expected field " << field << " in: " << message;
}

TEST(HeadTransforms, BadFilesNameTheField) {
  const std::string good0 = entry(0, Affine3f::Identity());
  expectError("string_in_R", "[" + good0 + R"(, {"frame": 1, "R": [[1, 0, 0], [0, 1, 0], ["x", 0, 1]], "t": [0, 0, 0]}])",
              "[1].R[2][0]");
  expectError("missing_t", R"([{"frame": 0, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}])", "[0].t");
  expectError("short_t", R"([{"frame": 0, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0]}])", "[0].t");
  expectError("not_rotation", R"([{"frame": 0, "R": [[2, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}])", "[0].R");
  expectError("reflection", R"([{"frame": 0, "R": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}])", "[0].R");
  expectError("unknown_key", R"([{"frame": 0, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0], "s": 1}])", "[0].s");
  expectError("duplicate_frame", "[" + good0 + ", " + good0 + "]", "[1].frame");
  expectError("frame_out_of_range", "[" + entry(5, Affine3f::Identity()) + "]", "[0].frame");
  expectError("frame_not_integer", R"([{"frame": 0.5, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}])",
              "[0].frame");
  // Whole-file errors name the file.
  for (const char* text : {"{}", "[]", "[{"}) {
    const fs::path file = test::scratchDir() / "head_transforms" / "whole.json";
    writeText(file, text);
    auto heads = readHeadTransforms(file);
    ASSERT_FALSE(heads) << text;
    EXPECT_NE(heads.error().message().find("whole.json"), std::string::npos) << heads.error().message();
  }
  EXPECT_FALSE(readHeadTransforms(test::scratchDir() / "head_transforms" / "absent.json"));
}

RelitStatics sampleRelit(const fs::path& folder) {
  RelitStatics r;
  r.folder = folder;
  r.frameStride = 5;
  r.frameCount = 12;
  r.poseNames = {"neutral", "smile"};
  r.viewNames = {"cam0", "cam1", "cam2"};
  r.renderedViews = {0, 2};
  r.frames = {0, 5, 10};
  r.headSource = "/some/solve/transforms.json";
  for (int i = 0; i < 3; ++i) r.heads.push_back(pose(0.05f * float(i + 1), Vec3f(0.2f, 1, 0), Vec3f(float(i), -1, 2)));
  return r;
}

TEST(RelitStaticsJson, Version2RoundTripKeepsTheHeadsOfEveryKeyFrame) {
  const fs::path folder = test::scratchDir() / "relit_v2" / "static_relit";
  fs::create_directories(folder);
  const RelitStatics r = sampleRelit(folder);
  ASSERT_TRUE(saveRelitStatics(r));
  auto back = loadRelitStatics(folder);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->version, kRelitStaticsVersion);
  EXPECT_EQ(back->version, 2);
  EXPECT_EQ(back->frames, r.frames);
  EXPECT_EQ(back->poseNames, r.poseNames);
  EXPECT_EQ(back->renderedViews, r.renderedViews);
  EXPECT_EQ(back->headSource, r.headSource);
  ASSERT_EQ(back->heads.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(back->heads[i].matrix().isApprox(r.heads[i].matrix(), 1e-6f)) << i;
  // keyHead: the head of the nearest key frame (frame 7 -> key 5, frame 8 -> key 10, 11 -> 10).
  ASSERT_NE(back->keyHead(7), nullptr);
  EXPECT_TRUE(back->keyHead(7)->matrix().isApprox(r.heads[1].matrix(), 1e-6f));
  EXPECT_TRUE(back->keyHead(8)->matrix().isApprox(r.heads[2].matrix(), 1e-6f));
  EXPECT_TRUE(back->keyHead(11)->matrix().isApprox(r.heads[2].matrix(), 1e-6f));
  EXPECT_FALSE(back->keyHead(2)->matrix().isApprox(r.heads[1].matrix(), 1e-3f));
}

TEST(RelitStaticsJson, Version1LoadsAsTruthHeads) {
  const fs::path folder = test::scratchDir() / "relit_v1" / "static_relit";
  writeText(folder / "relit.json", R"({"version": 1, "frame_stride": 5, "frame_count": 12, "frames": [0, 5, 10],
    "poses": ["neutral", "smile"], "views": ["cam0", "cam1"], "rendered_views": [0, 1]})");
  auto v1 = loadRelitStatics(folder / "relit.json");
  ASSERT_TRUE(v1) << v1.error().message();
  EXPECT_EQ(v1->version, 1);
  EXPECT_EQ(v1->headSource, "truth");
  EXPECT_TRUE(v1->heads.empty());
  EXPECT_EQ(v1->keyHead(5), nullptr);  // the solve then takes the truth's head of the key frame
  EXPECT_EQ(v1->keyFrame(7), 5);
  // Version-2 keys are not allowed in a version-1 file, and version 3 is unknown.
  writeText(folder / "relit.json", R"({"version": 1, "frame_stride": 5, "frame_count": 12, "frames": [0],
    "poses": ["neutral"], "views": ["cam0"], "rendered_views": [0], "head_source": "truth"})");
  auto mixed = loadRelitStatics(folder);
  ASSERT_FALSE(mixed);
  EXPECT_NE(mixed.error().message().find("head_source"), std::string::npos) << mixed.error().message();
  writeText(folder / "relit.json", R"({"version": 3})");
  auto v3 = loadRelitStatics(folder);
  ASSERT_FALSE(v3);
  EXPECT_NE(v3.error().message().find("version"), std::string::npos) << v3.error().message();
}

TEST(RelitStaticsJson, Version2BadHeadsNameTheField) {
  const fs::path folder = test::scratchDir() / "relit_v2_bad" / "static_relit";
  fs::create_directories(folder);
  ASSERT_TRUE(saveRelitStatics(sampleRelit(folder)));
  std::string text;
  {
    std::ifstream in(folder / "relit.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // One row short: head_transforms must have one row per frame.
  const std::string shortText = [&] {
    std::string t = text;
    const auto at = t.find("\"frames\": [");
    EXPECT_NE(at, std::string::npos);
    t.insert(at + 11, "15, ");  // a fourth key frame, still three rows
    return t;
  }();
  writeText(folder / "relit.json", shortText);
  auto bad = loadRelitStatics(folder);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("frames"), std::string::npos) << bad.error().message();
  // frame 15 is outside frame_count 12 -> names frames[0]; with frame_count 20 it is the rows.
  std::string longer = shortText;
  const auto fc = longer.find("\"frame_count\": 12");
  ASSERT_NE(fc, std::string::npos);
  longer.replace(fc, 17, "\"frame_count\": 20");
  writeText(folder / "relit.json", longer);
  auto rows = loadRelitStatics(folder);
  ASSERT_FALSE(rows);
  EXPECT_NE(rows.error().message().find("head_transforms"), std::string::npos) << rows.error().message();
  // A missing head_transforms in a version-2 file is named.
  const auto ht = text.find("\"head_transforms\"");
  ASSERT_NE(ht, std::string::npos);
  std::string renamed = text;
  renamed.replace(ht, 17, "\"head_transformz\"");
  writeText(folder / "relit.json", renamed);
  auto missing = loadRelitStatics(folder);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message().find("head_transform"), std::string::npos) << missing.error().message();
}

TEST(RelitStaticsJson, RenderedPairsRoundTripAndNameBadEntries) {
  const fs::path folder = test::scratchDir() / "relit_pairs" / "static_relit";
  fs::create_directories(folder);
  RelitStatics r = sampleRelit(folder);
  r.renderedPairs = {{0, 0}, {1, 5}};
  ASSERT_TRUE(saveRelitStatics(r));
  auto back = loadRelitStatics(folder);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->renderedPairs, r.renderedPairs);
  // hasImage looks up the frame's key frame: frames 6 and 7 -> key 5, 8 -> key 10.
  EXPECT_TRUE(back->hasImage(1, 6));
  EXPECT_TRUE(back->hasImage(1, 7));
  EXPECT_FALSE(back->hasImage(1, 8));
  EXPECT_FALSE(back->hasImage(0, 5));
  EXPECT_TRUE(back->hasImage(0, 2));
  // Without rendered_pairs every pose at every key frame is there.
  ASSERT_TRUE(saveRelitStatics(sampleRelit(folder)));
  auto all = loadRelitStatics(folder);
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->renderedPairs.empty());
  EXPECT_TRUE(all->hasImage(0, 5) && all->hasImage(1, 11));
  // A key frame not in "frames", a pose out of range and a short entry are named.
  r.renderedPairs = {{1, 5}};
  ASSERT_TRUE(saveRelitStatics(r));
  nlohmann::json root;
  {
    std::ifstream in(folder / "relit.json");
    root = nlohmann::json::parse(in);
  }
  for (const char* bad : {"[[1, 6]]", "[[2, 5]]", "[[1]]"}) {
    nlohmann::json t = root;
    t["rendered_pairs"] = nlohmann::json::parse(bad);
    writeText(folder / "relit.json", t.dump());
    auto e = loadRelitStatics(folder);
    ASSERT_FALSE(e) << bad;
    EXPECT_NE(e.error().message().find("rendered_pairs[0]"), std::string::npos) << e.error().message();
  }
}

}  // namespace
}  // namespace ira::capture
