#include "ira/core/log.h"

#include <gtest/gtest.h>

namespace ira {
namespace {

TEST(Log, VerbositySetsTheLoggerLevel) {
  setVerbosity(Verbosity::kQuiet);
  EXPECT_EQ(verbosity(), Verbosity::kQuiet);
  EXPECT_FALSE(logger().should_log(spdlog::level::info));
  EXPECT_TRUE(logger().should_log(spdlog::level::warn));
  setVerbosity(Verbosity::kVerbose);
  EXPECT_TRUE(logger().should_log(spdlog::level::debug));
  setVerbosity(Verbosity::kNormal);
  EXPECT_TRUE(logger().should_log(spdlog::level::info));
  EXPECT_FALSE(logger().should_log(spdlog::level::debug));
}

}  // namespace
}  // namespace ira
