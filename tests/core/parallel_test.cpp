#include "ira/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace ira {
namespace {

TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
  std::vector<std::atomic<int>> visits(10007);
  parallelFor(0, visits.size(), [&](std::size_t i) { visits[i].fetch_add(1); });
  for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << i;
}

TEST(ParallelFor, EmptyAndReversedRangesDoNothing) {
  int calls = 0;
  parallelFor(5, 5, [&](std::size_t) { ++calls; });
  parallelFor(7, 3, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelForRange, ChunksAreDisjointAndCoverTheRange) {
  std::vector<std::atomic<int>> visits(100000);
  parallelForRange(0, visits.size(), [&](std::size_t b, std::size_t e) {
    ASSERT_LT(b, e);
    for (std::size_t i = b; i < e; ++i) visits[i].fetch_add(1);
  }, 1000);
  long total = 0;
  for (auto& v : visits) total += v.load();
  EXPECT_EQ(total, 100000);
  for (auto& v : visits) ASSERT_EQ(v.load(), 1);
}

TEST(ParallelFor, ExceptionsReachTheCaller) {
  EXPECT_THROW(parallelFor(0, 100, [](std::size_t i) {
                 if (i == 42) throw std::runtime_error("bad index");
               }),
               std::runtime_error);
}

TEST(WorkerLimit, LimitsAndRestores) {
  const int before = workerCount();
  setWorkerLimit(1);
  EXPECT_EQ(workerCount(), 1);
  setWorkerLimit(0);
  EXPECT_EQ(workerCount(), before);
}

}  // namespace
}  // namespace ira
