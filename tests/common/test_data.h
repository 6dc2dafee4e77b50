#pragma once
// Where tests find ../shared/data and where they save what they produce (images, meshes) so that
// a person can look at them.

#include <filesystem>
#include <string_view>

namespace ira::test {

// $IRA_DATA when set, else the configured IRA_DATA_DIR (../shared/data). Data tests never skip:
// a missing folder fails the test (DESIGN.md section 5).
std::filesystem::path dataDir();

// dataDir() / relative; records a test failure naming the path when it does not exist.
std::filesystem::path dataPath(std::string_view relative);

// build/<preset>/test-output/<group>/, created on first use.
std::filesystem::path outputDir(std::string_view group);

// The source tree's root (for files committed beside the tests, e.g. tests/mesh/corpus).
std::filesystem::path sourceDir();

// A fresh empty scratch folder for one test: test-output/scratch/<suite>.<test>/. Removed when the
// test program ends if the test passed (kept when it failed, or always with IRA_KEEP_SCRATCH=1).
std::filesystem::path scratchDir();

}  // namespace ira::test
