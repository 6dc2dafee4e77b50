#include "ira/face/ict_facekit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_data.h"

namespace ira::face {
namespace {

TEST(IctFaceKit, MissingFolderIsNotFound) {
  const auto dir = test::scratchDir();
  const auto result = loadIctFaceKit(dir / "nowhere");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code(), ErrorCode::kNotFound);
  EXPECT_NE(result.error().message().find("FaceXModel"), std::string::npos);
}

TEST(IctFaceKit, MissingNeutralIsNotFound) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "FaceXModel");
  const auto result = loadIctFaceKit(dir);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code(), ErrorCode::kNotFound);
  EXPECT_NE(result.error().message().find("generic_neutral_mesh.obj"), std::string::npos);
}

TEST(IctFaceKit, WrongTopologyIsRejected) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "FaceXModel");
  std::ofstream(dir / "FaceXModel/generic_neutral_mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const auto result = loadIctFaceKit(dir);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(result.error().message().find("26719"), std::string::npos) << result.error().message();
}

}  // namespace
}  // namespace ira::face
