// The caustics bake's files (eye_caustics_io.h): a written bake reads back texel for texel, and
// damaged sets are refused with the file named.
#include "ira/bake/eye_caustics_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_data.h"

namespace ira::bake {
namespace {

EyeCausticsVolume smallBake() {
  EyeCausticsParams params;
  params.size = 8;
  params.inclinations = 3;
  params.photonsPerSide = 24;
  params.azimuths = 8;
  return bakeEyeCaustics(params);
}

TEST(EyeCausticsIo, WrittenBakeReadsBackExactly) {
  const EyeCausticsVolume volume = smallBake();
  const auto atlas = ira::test::scratchDir() / "eye_caustics_io" / "left.exr";
  std::filesystem::create_directories(atlas.parent_path());
  ASSERT_TRUE(writeEyeCaustics(atlas, volume));
  EXPECT_TRUE(std::filesystem::exists(causticsAmbientPath(atlas)));
  EXPECT_EQ(causticsMetadataPath(atlas).filename(), "left.json");
  auto read = readEyeCaustics(atlas);
  ASSERT_TRUE(read) << read.error().message();
  ASSERT_EQ(read->slices.size(), volume.slices.size());
  EXPECT_EQ(read->size, volume.size);
  EXPECT_FLOAT_EQ(read->limbusRadius, volume.limbusRadius);
  ASSERT_EQ(read->inclinations.size(), volume.inclinations.size());
  EXPECT_FLOAT_EQ(read->inclinations.back(), volume.inclinations.back());
  double maxDiff = 0.0, maxValue = 0.0;
  for (std::size_t k = 0; k < volume.slices.size(); ++k) {
    for (int y = 0; y < volume.size; ++y) {
      for (int x = 0; x < volume.size; ++x) {
        maxDiff = std::max(maxDiff, double(std::abs(read->slices[k].at(x, y, 0) -
                                                    volume.slices[k].at(x, y, 0))));
        maxValue = std::max(maxValue, double(volume.slices[k].at(x, y, 0)));
      }
    }
  }
  for (int y = 0; y < volume.size; ++y) {
    for (int x = 0; x < volume.size; ++x) {
      maxDiff = std::max(maxDiff, double(std::abs(read->ambient.at(x, y, 0) -
                                                  volume.ambient.at(x, y, 0))));
    }
  }
  EXPECT_GT(maxValue, 0.5);     // a real bake, not zeros
  EXPECT_EQ(maxDiff, 0.0);      // 32-bit float EXR
}

TEST(EyeCausticsIo, RefusesWrongPathsAndDamagedSets) {
  const EyeCausticsVolume volume = smallBake();
  const auto dir = ira::test::scratchDir() / "eye_caustics_io_bad";
  std::filesystem::create_directories(dir);
  EXPECT_FALSE(writeEyeCaustics(dir / "atlas.png", volume));
  EXPECT_FALSE(writeEyeCaustics(dir / "empty.exr", EyeCausticsVolume{}));
  EXPECT_FALSE(readEyeCaustics(dir / "missing.exr"));
  ASSERT_TRUE(writeEyeCaustics(dir / "a.exr", volume));
  {
    std::ofstream meta(causticsMetadataPath(dir / "a.exr"));
    meta << R"({"format": "ira-eye-caustics", "version": 1, "size": 8, "slices": 4,
               "limbus_radius_cm": 0.59, "inclinations_rad": [0, 0.5, 1.0, 1.5]})";
  }
  auto read = readEyeCaustics(dir / "a.exr");
  ASSERT_FALSE(read);  // 4 slices claimed, 3 stored
  EXPECT_NE(read.error().message().find("a.exr"), std::string::npos) << read.error().message();
}

}  // namespace
}  // namespace ira::bake
