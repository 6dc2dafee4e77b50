// `ira info` and `ira convert` on the shared data.

#include <gtest/gtest.h>

#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {

TEST(IraCliData, InfoOnTheIctNeutralMeshGivesItsCounts) {
  const auto path = test::dataPath("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  test::CommandResult r = test::runIra("info --json '" + path.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"vertices\":26719"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"uvs\":28911"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"quads\":25836"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"triangles\":548"), std::string::npos) << r.output;
}

TEST(IraCliData, InfoOnTheLeePerrySmithAlbedo) {
  const auto path = test::dataPath("lee-perry-smith-head/away3d/head_diffuse.jpg");
  test::CommandResult r = test::runIra("info --json '" + path.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"width\":2048"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"channels\":3"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ira

namespace ira {
namespace {

TEST(IraCliData, FacePoseWritesFramesAndResumes) {
  const auto csv = test::dataPath("performances/speech_8s.csv");
  const auto out = test::scratchDir() / "pose";
  const std::string args = "face pose --data '" + test::dataDir().string() + "' --performance '" + csv.string() +
                           "' --frames 10:13 --out '" + out.string() + "'";
  test::CommandResult r = test::runIra(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "frame_00010.obj"));
  EXPECT_TRUE(std::filesystem::exists(out / "frame_00012.obj"));
  EXPECT_FALSE(std::filesystem::exists(out / "frame_00013.obj"));
  EXPECT_TRUE(std::filesystem::exists(out / "performance.glb"));
  EXPECT_NE(r.output.find("TongueOut"), std::string::npos) << "unmapped ARKit names are reported: " << r.output;
  test::CommandResult again = test::runIra(args);
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("3 kept"), std::string::npos) << again.output;
}

TEST(IraCliData, FacePoseRejectsABadFrameRange) {
  const auto csv = test::dataPath("performances/speech_8s.csv");
  test::CommandResult r = test::runIra("face pose --data '" + test::dataDir().string() + "' --performance '" +
                                       csv.string() + "' --frames 9:x --out '" + test::scratchDir().string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("--frames"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ira

namespace ira {
namespace {

TEST(IraCliData, FlowEvalOnMiddleburyPrintsEveryRequestedMethod) {
  const auto dir = test::dataPath("middlebury");
  test::CommandResult r = test::runIra("flow eval '" + dir.string() + "' --method dis-variational dis-medium --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* part : {"\"RubberWhale\"", "\"Hydrangea\"", "\"dis-variational\"", "\"dis-medium\"", "\"epe\""}) {
    EXPECT_NE(r.output.find(part), std::string::npos) << part << " missing from " << r.output;
  }
}

}  // namespace
}  // namespace ira
