// `ira capture relight` (apps/ira/cmd_capture_relight.cpp) on a tiny synthetic capture: with the
// truth's heads relit.json (version 2) records exactly the truth's head of every key frame; with a
// transforms.json of identity heads the relit neutral reproduces the capture's own static scan at
// rest (same scene, same renderer), while the truth-posed one does not; the scene check warns for
// another lighting; with --graph only the statics the graph's edges use are drawn (relit.json
// rendered_pairs), enough for `ira capture solve` (both static flow directions cached), which
// names a pair missing from them; other forward-backward thresholds reuse the cached flows; a bad transforms.json and a non-synthetic capture
// are errors that name the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/image/image_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

double meanAbsDifference(const image::Image& a, const image::Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  double sum = 0;
  int n = 0;
  for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
    for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
      for (int c = 0; c < 3; ++c) {
        sum += std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c)));
        ++n;
      }
    }
  }
  return sum / std::max(1, n);
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(CaptureRelightCommand, PosesFromTruthOrTransformsAndErrors) {
  const fs::path dir = test::scratchDir() / "capture_relight_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string q = "'" + dir.string() + "/";
  const std::string csv = test::dataPath("performances/speech_8s.csv").string();
  test::CommandResult synth = test::runIra("synth capture --performance '" + csv +
                                           "' --views 2 --size 96x54 --frames 100:107 --renderer cpu --png "
                                           "--skin-map-size 64 --out " + q + "cap'");
  ASSERT_EQ(synth.exitCode, 0) << synth.output;

  // Truth heads: relit.json v2 with the truth's head of key frames 0 and 5.
  test::CommandResult truthRun = test::runIra("capture relight " + q + "cap' --skin-map-size 64 --views 1");
  ASSERT_EQ(truthRun.exitCode, 0) << truthRun.output;
  EXPECT_NE(truthRun.output.find("relit statics"), std::string::npos) << truthRun.output;  // progress
  EXPECT_NE(truthRun.output.find("scene check"), std::string::npos) << truthRun.output;
  EXPECT_EQ(truthRun.output.find("probably not"), std::string::npos) << truthRun.output;  // the capture's scene
  const nlohmann::json relit = readJson(dir / "cap" / "static_relit" / "relit.json");
  const nlohmann::json truth = readJson(dir / "cap" / "truth" / "truth.json");
  EXPECT_EQ(relit["version"], 2);
  EXPECT_EQ(relit["head_source"], "truth");
  ASSERT_EQ(relit["frames"], nlohmann::json::array({0, 5}));
  ASSERT_EQ(relit["head_transforms"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const int frame = relit["frames"][std::size_t(i)];
    for (std::size_t k = 0; k < 12; ++k) {
      EXPECT_NEAR(double(relit["head_transforms"][std::size_t(i)][k]), double(truth["head_transforms"][std::size_t(frame)][k]),
                  1e-6)
          << "key frame " << frame << " element " << k;
    }
  }
  EXPECT_EQ(relit["rendered_views"], nlohmann::json::array({1}));
  auto truthPosed = image::loadImage(dir / "cap" / "static_relit" / "neutral" / "cam1_00005.png");
  ASSERT_TRUE(truthPosed) << truthPosed.error().message();
  auto atRest = image::loadImage(dir / "cap" / "static" / "neutral" / "cam1.png");
  ASSERT_TRUE(atRest) << atRest.error().message();

  // Identity heads from a transforms.json (the solve's format): the relit neutral is the static at rest.
  std::ostringstream identity;
  identity << "[";
  for (int f = 0; f < 7; ++f) {
    identity << (f ? ", " : "") << R"({"frame": )" << f << R"(, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]})";
  }
  identity << "]";
  ASSERT_TRUE(writeTextAtomic(dir / "identity.json", identity.str()));
  test::CommandResult idRun =
      test::runIra("capture relight " + q + "cap' --skin-map-size 64 --views 1 --poses " + q + "identity.json'");
  ASSERT_EQ(idRun.exitCode, 0) << idRun.output;
  EXPECT_NE(idRun.output.find("head poses against the truth"), std::string::npos) << idRun.output;
  const nlohmann::json relitId = readJson(dir / "cap" / "static_relit" / "relit.json");
  EXPECT_NE(std::string(relitId["head_source"]).find("identity.json"), std::string::npos);
  auto idPosed = image::loadImage(dir / "cap" / "static_relit" / "neutral" / "cam1_00005.png");
  ASSERT_TRUE(idPosed) << idPosed.error().message();
  const double restDiff = meanAbsDifference(*idPosed, *atRest);
  const double truthDiff = meanAbsDifference(*truthPosed, *atRest);
  std::printf("relit neutral vs static at rest: identity heads %.5f, truth heads %.5f (mean |difference|)\n", restDiff,
              truthDiff);
  EXPECT_LT(restDiff, 0.01) << "identity-posed relit neutral vs the static at rest";
  EXPECT_GT(truthDiff, 4.0 * restDiff + 0.002) << "the truth-posed one must differ (the head moved)";

  // Another lighting than the capture's: the scene check warns (the render still runs).
  test::CommandResult wrongScene =
      test::runIra("capture relight " + q + "cap' --skin-map-size 64 --views 1 --stride 10 --lighting uncontrolled");
  EXPECT_EQ(wrongScene.exitCode, 0) << wrongScene.output;
  EXPECT_NE(wrongScene.output.find("probably not"), std::string::npos) << wrongScene.output;

  // --graph: only the (pose, key frame) statics the graph's static edges use.
  test::CommandResult graph = test::runIra("capture graph " + q + "cap' --out " + q + "graph' --full");
  ASSERT_EQ(graph.exitCode, 0) << graph.output;
  const nlohmann::json graphJson = readJson(dir / "graph" / "graph.json");
  std::set<std::pair<int, int>> expected;
  for (const nlohmann::json& e : graphJson["static_edges"]) {
    const int frame = e["frame"];
    expected.insert({int(e["pose_index"]), frame < 3 ? 0 : 5});  // key frames 0 and 5 of frames 0-6
  }
  ASSERT_FALSE(expected.empty());
  test::CommandResult edgesOnly =
      test::runIra("capture relight " + q + "cap' --skin-map-size 64 --views 1 --graph " + q + "graph'");
  ASSERT_EQ(edgesOnly.exitCode, 0) << edgesOnly.output;
  EXPECT_NE(edgesOnly.output.find("(" + std::to_string(expected.size()) + " of them drawn)"), std::string::npos)
      << edgesOnly.output;
  const nlohmann::json relitEdges = readJson(dir / "cap" / "static_relit" / "relit.json");
  std::set<std::pair<int, int>> drawn;
  for (const nlohmann::json& pair : relitEdges["rendered_pairs"]) drawn.insert({int(pair[0]), int(pair[1])});
  EXPECT_EQ(drawn, expected);

  // The solve on those statics, with the backward static flows as f_qp (--static-flows both, the
  // default): it reports the setting and caches both directions; a pair missing from
  // rendered_pairs is named.
  test::CommandResult solve = test::runIra("capture solve " + q + "graph' --out " + q + "solve' --views 1 --no-gltf "
                                           "--outer 2 --tween-outer 1");
  ASSERT_EQ(solve.exitCode, 0) << solve.output;
  EXPECT_NE(solve.output.find("dis-variational flows"), std::string::npos) << solve.output;
  const nlohmann::json report = readJson(dir / "solve" / "report.json");
  EXPECT_EQ(report["params"]["static_flows"], "both");
  int forward = 0, backward = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "graph" / "flows" / "relit")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().parent_path().parent_path().filename() != "dis-variational+fb") continue;
    if (name.size() > 9 && name.substr(name.size() - 9) == "_back.flo") ++backward;
    else if (entry.path().extension() == ".flo") ++forward;
  }
  EXPECT_EQ(forward, int(graphJson["static_edges"].size())) << "one forward flow per static edge (view 1)";
  EXPECT_EQ(backward, forward);

  // Other forward-backward thresholds (--static-flow-consistency) reuse the cached flows and write
  // their own confidences, which the tighter thresholds make no larger anywhere (same NCC, smaller
  // soft consistency) and smaller somewhere.
  fs::path relitFlows;
  std::map<fs::path, fs::file_time_type> flowTimes;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "graph" / "flows" / "relit")) {
    if (entry.path().extension() != ".flo") continue;
    flowTimes[entry.path()] = fs::last_write_time(entry.path());
    relitFlows = entry.path().parent_path();
  }
  ASSERT_FALSE(relitFlows.empty());
  test::CommandResult tight = test::runIra("capture solve " + q + "graph' --out " + q + "solve_tight' --views 1 --no-gltf "
                                           "--outer 1 --tween-outer 1 --static-flow-consistency 0.002,0.1");
  ASSERT_EQ(tight.exitCode, 0) << tight.output;
  for (const auto& [file, time] : flowTimes) EXPECT_EQ(fs::last_write_time(file), time) << file << " was recomputed";
  int tightFiles = 0, lowered = 0, raised = 0;
  for (const auto& entry : fs::directory_iterator(relitFlows)) {
    const std::string name = entry.path().filename().string();
    const std::string tag = "_conf_fb0.002_0.1.exr";
    if (name.size() <= tag.size() || name.substr(name.size() - tag.size()) != tag) continue;
    ++tightFiles;
    auto tighter = image::loadImage(entry.path());
    auto loose = image::loadImage(relitFlows / (name.substr(0, name.size() - tag.size()) + "_conf.exr"));
    ASSERT_TRUE(tighter && loose) << name;
    ASSERT_EQ(tighter->width(), loose->width());
    for (int y = 0; y < loose->height(); ++y) {
      for (int x = 0; x < loose->width(); ++x) {
        lowered += tighter->at(x, y, 0) < loose->at(x, y, 0) - 1e-4f ? 1 : 0;
        raised += tighter->at(x, y, 0) > loose->at(x, y, 0) + 1e-4f ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(tightFiles, 2 * forward) << "a forward and a backward confidence per static edge";
  EXPECT_GT(lowered, 0);
  EXPECT_EQ(raised, 0);
  test::CommandResult badConsistency =
      test::runIra("capture solve " + q + "graph' --out " + q + "solve_bad' --views 1 --static-flow-consistency 0.01");
  EXPECT_NE(badConsistency.exitCode, 0);
  EXPECT_NE(badConsistency.output.find("--static-flow-consistency"), std::string::npos) << badConsistency.output;

  nlohmann::json pruned = relitEdges;
  pruned["rendered_pairs"].erase(0);
  ASSERT_TRUE(writeTextAtomic(dir / "cap" / "static_relit" / "relit.json", pruned.dump(1)));
  test::CommandResult missing = test::runIra("capture solve " + q + "graph' --out " + q + "solve2' --views 1 --no-gltf");
  EXPECT_NE(missing.exitCode, 0) << missing.output;
  EXPECT_NE(missing.output.find("relit statics have no image of pose"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("relit.json"), std::string::npos) << missing.output;

  // Errors: a bad transforms.json names the field; too few frames; a non-synthetic capture.
  ASSERT_TRUE(writeTextAtomic(dir / "bad.json", R"([{"frame": 0, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, "x", 0]}])"));
  test::CommandResult bad = test::runIra("capture relight " + q + "cap' --poses " + q + "bad.json'");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("[0].t[1]"), std::string::npos) << bad.output;
  ASSERT_TRUE(writeTextAtomic(dir / "short.json", R"([{"frame": 0, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}])"));
  test::CommandResult shortRun = test::runIra("capture relight " + q + "cap' --poses " + q + "short.json'");
  EXPECT_NE(shortRun.exitCode, 0);
  EXPECT_NE(shortRun.output.find("short.json"), std::string::npos) << shortRun.output;
  nlohmann::json cap = readJson(dir / "cap" / "capture.json");
  cap["description"] = "studio capture, 2 views";
  ASSERT_TRUE(writeTextAtomic(dir / "cap" / "capture.json", cap.dump(1)));
  test::CommandResult real = test::runIra("capture relight " + q + "cap'");
  EXPECT_NE(real.exitCode, 0);
  EXPECT_NE(real.output.find("not a synthetic capture"), std::string::npos) << real.output;
  EXPECT_NE(real.output.find("description"), std::string::npos) << real.output;
}

}  // namespace
}  // namespace ira
