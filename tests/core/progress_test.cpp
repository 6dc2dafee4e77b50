#include "ira/core/progress.h"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include "ira/core/parallel.h"

namespace ira {
namespace {

Progress::Options plainTo(std::ostream& out, double interval = 0.0) {
  Progress::Options o;
  o.out = &out;
  o.terminal = 0;
  o.lineInterval = interval;
  return o;
}

TEST(Progress, StatusLineShowsCountsRateAndEta) {
  std::ostringstream out;
  Progress p("flow", 100, "frames", plainTo(out));
  const std::string line = p.statusLine(25, 5.0);  // 5 frames/s, 75 left -> 15 s
  EXPECT_NE(line.find("25/100"), std::string::npos) << line;
  EXPECT_NE(line.find("25%"), std::string::npos) << line;
  EXPECT_NE(line.find("5.0 frames/s"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 00:15"), std::string::npos) << line;
  p.finish();
}

TEST(Progress, TerminalModeDrawsABar) {
  std::ostringstream out;
  Progress::Options o;
  o.out = &out;
  o.terminal = 1;
  Progress p("bake", 10, "tiles", o);
  const std::string line = p.statusLine(5, 1.0);
  EXPECT_NE(line.find("[############            ]"), std::string::npos) << line;
  p.finish();
  EXPECT_NE(out.str().find('\r'), std::string::npos);
}

TEST(Progress, UnknownTotalHasNoEta) {
  std::ostringstream out;
  Progress p("scan", 0, "files", plainTo(out));
  const std::string line = p.statusLine(7, 2.0);
  EXPECT_EQ(line.find("ETA"), std::string::npos) << line;
  EXPECT_NE(line.find("7 files"), std::string::npos) << line;
}

TEST(Progress, FinishPrintsOnceWithTheFinalCount) {
  std::ostringstream out;
  {
    Progress p("work", 1000, "items", plainTo(out, 1e9));
    parallelFor(0, 1000, [&](std::size_t) { p.advance(); });
    EXPECT_EQ(p.done(), 1000u);
    p.finish();
    p.finish();
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("1000/1000"), std::string::npos) << text;
  EXPECT_EQ(text.find("1000/1000"), text.rfind("1000/1000")) << "final line printed twice: " << text;
}

TEST(Progress, QuietPrintsNothing) {
  std::ostringstream out;
  Progress::Options o = plainTo(out);
  o.quiet = true;
  {
    Progress p("silent", 10, "items", o);
    for (int i = 0; i < 10; ++i) p.advance();
  }
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace ira
