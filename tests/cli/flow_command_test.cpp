// `ira flow A B --out F.flo` on a known translation, and its errors.

#include <gtest/gtest.h>

#include <cmath>

#include "ira/flow/flo_io.h"
#include "ira/image/image_io.h"
#include "run_ira.h"
#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

TEST(IraFlow, RecoversATranslationAndWritesFloColourAndConfidence) {
  const fs::path dir = test::scratchDir();
  image::Image a(80, 64, 3), b(80, 64, 3);
  auto pattern = [](float x, float y, int c) {
    return 0.5f + 0.25f * std::sin(0.37f * x + c) * std::cos(0.29f * y) + 0.1f * std::sin(0.13f * (x - y));
  };
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 80; ++x) {
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = pattern(x + 0.5f, y + 0.5f, c);
        b.at(x, y, c) = pattern(x + 0.5f - 1.5f, y + 0.5f + 0.5f, c);  // flow (1.5, -0.5)
      }
    }
  }
  ASSERT_TRUE(image::saveImage(dir / "a.exr", a));
  ASSERT_TRUE(image::saveImage(dir / "b.exr", b));
  for (const char* method : {"dis-variational", "ira"}) {
    test::CommandResult r = test::runIra("flow '" + (dir / "a.exr").string() + "' '" + (dir / "b.exr").string() +
                                         "' --method " + method + " --out '" + (dir / "f.flo").string() + "' --color '" +
                                         (dir / "f.png").string() + "' --confidence '" + (dir / "c.exr").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Expected<image::Image> flow = flow::readFlo(dir / "f.flo");
    ASSERT_TRUE(flow) << flow.error().message();
    EXPECT_NEAR(flow->at(40, 32, 0), 1.5f, 0.1f) << method;
    EXPECT_NEAR(flow->at(40, 32, 1), -0.5f, 0.1f) << method;
    EXPECT_TRUE(fs::exists(dir / "f.png"));
    Expected<image::Image> confidence = image::loadImage(dir / "c.exr");
    ASSERT_TRUE(confidence);
    EXPECT_GT(confidence->at(40, 32), 0.8f) << method;
  }
}

TEST(IraFlow, UnknownMethodAndMissingOutputAreErrors) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(image::saveImage(dir / "a.png", image::Image(8, 8, 1, 0.5f)));
  test::CommandResult r = test::runIra("flow '" + (dir / "a.png").string() + "' '" + (dir / "a.png").string() +
                                       "' --method magic --out '" + (dir / "f.flo").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("unknown flow method 'magic'"), std::string::npos) << r.output;
  r = test::runIra("flow '" + (dir / "a.png").string() + "' '" + (dir / "a.png").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "f.flo"));
}

}  // namespace
}  // namespace ira
