#include "test_data.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace ira::test {
namespace fs = std::filesystem;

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
  return dir;
}

}  // namespace ira::test
