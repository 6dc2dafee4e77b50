#include "ira/correspond/scan_io.h"

#include <gtest/gtest.h>

#include "ira/image/image_io.h"
#include "test_data.h"

namespace ira::correspond {
namespace {

TEST(ScanIo, SavesAResultAndLoadsItBackAsAScan) {
  const int w = 16, h = 8;
  CorrespondResult r;
  r.displacement = image::Image(w, h, 2, 0.25f);
  r.prewarp = r.displacement;
  r.flow = image::Image(w, h, 2);
  r.warped.albedo = image::Image(w, h, 3, 0.5f);
  r.warped.normal = image::Image(w, h, 3, 0.0f);
  r.warped.position = image::Image(w, h, 3, 2.0f);
  r.warped.mask = image::Image(w, h, 1, 1.0f);
  r.warped.mask.at(3, 2) = 0.0f;
  r.difference = image::Image(w, h, 3, 0.1f);
  r.confidence = image::Image(w, h, 1, 0.9f);
  const auto dir = test::scratchDir() / "result";
  const Status s = saveCorrespondResult(dir, r);
  ASSERT_TRUE(s.ok()) << s.error().message();
  for (const char* f : {"displacement.exr", "albedo.exr", "albedo.png", "difference.png", "confidence.png", "mask.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "specular.exr"));  // empty maps are skipped

  auto scan = loadScan(dir);
  ASSERT_TRUE(scan.ok()) << scan.error().message();
  EXPECT_TRUE(scan->albedo.sameShape(r.warped.albedo));
  EXPECT_FLOAT_EQ(scan->albedo.at(1, 1, 2), 0.5f);
  EXPECT_FLOAT_EQ(scan->position.at(1, 1, 0), 2.0f);
  EXPECT_TRUE(scan->specular.empty());
  ASSERT_EQ(scan->mask.channels(), 1);
  EXPECT_EQ(scan->mask.at(3, 2), 0.0f);
  EXPECT_EQ(scan->mask.at(4, 2), 1.0f);
}

TEST(ScanIo, LoadScanErrorsNameTheFile) {
  const auto dir = test::scratchDir();
  auto missing = loadScan(dir / "nothing");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("albedo.exr"), std::string::npos);
  ASSERT_TRUE(image::saveImage(dir / "s" / "albedo.exr", image::Image(8, 8, 3, 0.5f)).ok());
  ASSERT_TRUE(image::saveImage(dir / "s" / "normal.exr", image::Image(4, 8, 3, 0.5f)).ok());
  auto wrong = loadScan(dir / "s");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message().find("normal.exr"), std::string::npos);
}

}  // namespace
}  // namespace ira::correspond
