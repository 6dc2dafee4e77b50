#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <vector>

namespace ira::test {
namespace fs = std::filesystem;

namespace {

// Removes the scratch folders of passed tests when the test program ends, so that a whole ctest
// run (one process per test) holds at most the failed tests' scratch on disk: CI machines can be
// short of disk. At the program's end rather than the test's, because a test binary run by hand
// runs many tests in one process and a fixture may keep using the folder of the test that first
// filled its cache. A failed test's folder stays for inspection; IRA_KEEP_SCRATCH=1 keeps all.
class ScratchCleaner final : public ::testing::EmptyTestEventListener {
 public:
  void onScratch(const fs::path& dir) { current_ = dir; }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (!current_.empty()) (info.result()->Passed() ? passed_ : failed_).push_back(current_);
    current_.clear();
  }

  void OnTestProgramEnd(const ::testing::UnitTest&) override {
    if (const char* keep = std::getenv("IRA_KEEP_SCRATCH"); keep != nullptr && *keep == '1') return;
    for (const fs::path& dir : passed_) {
      if (std::find(failed_.begin(), failed_.end(), dir) != failed_.end()) continue;
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  }

 private:
  fs::path current_;
  std::vector<fs::path> passed_, failed_;
};

// Registered before main() (gtest owns it afterwards): this file is linked into every test
// binary that calls scratchDir().
ScratchCleaner& scratchCleaner() {
  static ScratchCleaner* cleaner = [] {
    auto* c = new ScratchCleaner;
    ::testing::UnitTest::GetInstance()->listeners().Append(c);
    return c;
  }();
  return *cleaner;
}
[[maybe_unused]] const bool kScratchCleanerRegistered = (scratchCleaner(), true);

}  // namespace

fs::path dataDir() {
  if (const char* env = std::getenv("IRA_DATA"); env != nullptr && *env != '\0') return env;
  return IRA_DEFAULT_DATA_DIR;
}

fs::path dataPath(std::string_view relative) {
  fs::path path = dataDir() / fs::path(relative);
  if (!fs::exists(path)) {
    ADD_FAILURE() << "shared data file missing: " << path
                  << " (set IRA_DATA or place the shared data at " << IRA_DEFAULT_DATA_DIR << ")";
  }
  return path;
}

fs::path sourceDir() { return IRA_SOURCE_DIR; }

fs::path outputDir(std::string_view group) {
  fs::path dir = fs::path(IRA_TEST_OUTPUT_DIR) / fs::path(group);
  fs::create_directories(dir);
  return dir;
}

fs::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unknown";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  fs::path dir = fs::path(IRA_TEST_OUTPUT_DIR) / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  scratchCleaner().onScratch(dir);
  return dir;
}

}  // namespace ira::test
