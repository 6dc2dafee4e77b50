#include "ira/core/cancel.h"

#include <gtest/gtest.h>

#include <csignal>

namespace ira {
namespace {

TEST(Cancel, InterruptSignalSetsTheFlagWithoutEndingTheProcess) {
  installInterruptHandler();
  clearCancel();
  EXPECT_FALSE(cancelRequested());
  std::raise(SIGINT);
  EXPECT_TRUE(cancelRequested());
  clearCancel();
  EXPECT_FALSE(cancelRequested());
}

TEST(Cancel, RequestAndClear) {
  clearCancel();
  requestCancel();
  EXPECT_TRUE(cancelRequested());
  clearCancel();
}

}  // namespace
}  // namespace ira
