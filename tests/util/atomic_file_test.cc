#include "artis/util/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReadsBack) {
  const fs::path p = fs::path(test::TempDir()) / "a.txt";
  WriteStringAtomically(p, "hello\n");
  EXPECT_EQ(ReadFileToString(p), "hello\n");
  WriteStringAtomically(p, "bye");
  EXPECT_EQ(ReadFileToString(p), "bye");
}

TEST(AtomicFile, FailedWriteLeavesNoFileAndNoTemporary) {
  const fs::path dir = test::TempDir();
  const fs::path p = dir / "b.bin";
  EXPECT_THROW(
      WriteFileAtomically(p,
                          [](const fs::path& tmp) {
                            WriteStringAtomically(tmp, "partial");
                            throw std::runtime_error("writer failed half-way");
                          }),
      std::runtime_error);
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicFile, FailedWriteKeepsPreviousContent) {
  const fs::path p = fs::path(test::TempDir()) / "c.txt";
  WriteStringAtomically(p, "complete");
  EXPECT_THROW(
      WriteFileAtomically(p, [](const fs::path&) { throw IoError("boom"); }),
      IoError);
  EXPECT_EQ(ReadFileToString(p), "complete");
}

TEST(AtomicFile, MissingFolderAndMissingFileAreIoErrors) {
  EXPECT_THROW(WriteStringAtomically("/nonexistent-folder-artis/x.txt", "x"),
               IoError);
  try {
    ReadFileToString("/nonexistent-artis-file.txt");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-artis-file.txt"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace artis
