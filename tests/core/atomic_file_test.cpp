#include "ira/core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_data.h"

namespace ira {
namespace {
namespace fs = std::filesystem;

std::size_t entriesIn(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReadsBack) {
  const fs::path dir = test::scratchDir();
  const fs::path file = dir / "sub" / "out.txt";
  ASSERT_TRUE(writeTextAtomic(file, "hello\nworld"));
  Expected<std::string> text = readTextFile(file);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "hello\nworld");
  EXPECT_EQ(entriesIn(file.parent_path()), 1u) << "no temporary file may remain";
}

TEST(AtomicFile, FailingWriterKeepsOldFileAndLeavesNoTemporary) {
  const fs::path dir = test::scratchDir();
  const fs::path file = dir / "out.txt";
  ASSERT_TRUE(writeTextAtomic(file, "old"));
  Status s = writeFileAtomic(file, [](const fs::path& tmp) -> Status {
    std::ofstream(tmp) << "half-writ";
    return Error::io("simulated failure");
  });
  EXPECT_FALSE(s);
  EXPECT_EQ(*readTextFile(file), "old");
  EXPECT_EQ(entriesIn(dir), 1u);
}

TEST(AtomicFile, ThrowingWriterLeavesNoTemporary) {
  const fs::path dir = test::scratchDir();
  const fs::path file = dir / "out.txt";
  EXPECT_THROW((void)writeFileAtomic(file,
                                     [](const fs::path& tmp) -> Status {
                                       std::ofstream(tmp) << "x";
                                       throw std::runtime_error("boom");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(entriesIn(dir), 0u);
}

TEST(AtomicFile, WriterThatWritesNothingIsAnError) {
  const fs::path dir = test::scratchDir();
  Status s = writeFileAtomic(dir / "x.bin", [](const fs::path&) -> Status { return {}; });
  EXPECT_FALSE(s);
  EXPECT_FALSE(fs::exists(dir / "x.bin"));
}

TEST(AtomicFile, UnwritableFolderIsAnErrorNamingThePath) {
  const fs::path dir = test::scratchDir();
  std::ofstream(dir / "plainfile") << "x";
  Status s = writeTextAtomic(dir / "plainfile" / "child.txt", "data");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message().find("child.txt"), std::string::npos) << s.error().message();
}

TEST(ReadTextFile, MissingFileAndFolderAreErrors) {
  const fs::path dir = test::scratchDir();
  Expected<std::string> missing = readTextFile(dir / "nope.txt");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  EXPECT_NE(missing.error().message().find("nope.txt"), std::string::npos);
  EXPECT_FALSE(readTextFile(dir));
}

}  // namespace
}  // namespace ira
