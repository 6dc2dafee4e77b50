// `ira-view correspond`, scripted under xvfb-run on real ICT-FaceKit synthetic scans: the window
// opens with validation on, Update solves (high NCC confidence, small |warped - target|), the
// screenshot has the window's size with the source pane drawn, and
// the saved session holds every landmark pair. A missing scan folder is refused by name. Skips
// when xvfb-run, the ira-view binary or the ICT data is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/image/image_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 900, kHeight = 600;

fs::path viewerPath() { return fs::path(IRA_EXECUTABLE).parent_path() / "ira-view"; }

class ViewerCorrespondTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (runShell("command -v xvfb-run").exitCode != 0) GTEST_SKIP() << "xvfb-run is not installed";
    if (!fs::exists(viewerPath())) GTEST_SKIP() << "ira-view is not built at " << viewerPath();
    if (!fs::exists(dataPath("ict-facekit"))) GTEST_SKIP() << "no ICT-FaceKit data";
    dir_ = scratchDir() / "viewer_correspond";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  CommandResult viewer(const std::string& arguments) const {
    return runShell("cd '" + dir_.string() + "' && XDG_RUNTIME_DIR=/tmp xvfb-run -a -s '-screen 0 " +
                    std::to_string(kWidth) + "x" + std::to_string(kHeight) + "x24' '" + viewerPath().string() +
                    "' correspond " + arguments);
  }

  fs::path dir_;
};

// The value printed after `label` on the `update:` line, or -1.
double printed(const std::string& output, const std::string& label) {
  const std::regex pattern(label + " ([0-9.eE+-]+)");
  std::smatch m;
  return std::regex_search(output, m, pattern) ? std::stod(m[1].str()) : -1.0;
}

TEST_F(ViewerCorrespondTest, ScriptedSessionUpdatesAndSaves) {
  const CommandResult synth = runIra("synth scans --data '" + dataDir().string() +
                                     "' --expressions neutral jawOpen=0.6 --size 256 --out scans",
                                     dir_.string());
  ASSERT_EQ(synth.exitCode, 0) << synth.output;

  const fs::path shot = dir_ / "correspond.png";
  const CommandResult run = viewer("scans/jawOpen0.6 scans/neutral --session session.json --update --size " +
                                   std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                   " --preview-size 256 --screenshot correspond.png --frames 2 --save-session "
                                   "--validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("validation: 0 renderer messages, 0 viewer messages"), std::string::npos) << run.output;

  // The solved warp explains the target: NCC of the warped source against the neutral target.
  const double confidence = printed(run.output, "mean confidence");
  EXPECT_GT(confidence, 0.6) << run.output;
  const double difference = printed(run.output, "mean \\|difference\\|");
  ASSERT_GE(difference, 0.0) << run.output;
  EXPECT_LT(difference, 0.03) << run.output;

  auto image = image::loadImage(shot);
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width(), kWidth);
  EXPECT_EQ(image->height(), kHeight);
  // The source pane (upper middle of the window, right of the 340 px panel) shows skin.
  const float* skin = image->pixel(340 + (kWidth - 340) / 4, kHeight / 4);
  EXPECT_GT(skin[0], 0.4f);
  EXPECT_GT(skin[0], skin[2]);
  const fs::path out = outputDir("viewer");
  fs::create_directories(out);
  fs::copy_file(shot, out / "correspond_tool.png", fs::copy_options::overwrite_existing);

  std::ifstream in(dir_ / "session.json");
  const nlohmann::json session = nlohmann::json::parse(in);
  const nlohmann::json truth = nlohmann::json::parse(std::ifstream(dir_ / "scans/jawOpen0.6/landmarks.json"));
  EXPECT_EQ(session.at("source_landmarks").at("landmarks").size(), truth.at("landmarks").size());
  EXPECT_EQ(session.at("target_landmarks").at("landmarks").size(), truth.at("landmarks").size());
  EXPECT_EQ(session.at("settings").at("preview_size").get<int>(), 256);
}

TEST_F(ViewerCorrespondTest, MissingScanFolderIsNamed) {
  const CommandResult run = viewer("'" + (dir_ / "absent").string() + "' '" + (dir_ / "absent2").string() +
                                   "' --screenshot x.png");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("absent"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("albedo.exr"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace ira::test
