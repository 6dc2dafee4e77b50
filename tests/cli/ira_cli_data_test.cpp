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
