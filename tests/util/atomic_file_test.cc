#include "artis/util/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

// A pid that surely no longer exists: a child that has exited and was reaped.
pid_t DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

void Touch(const fs::path& p) { std::ofstream(p) << "x"; }

TEST(AtomicFile, SweepRemovesTemporariesOfDeadProcessesOnly) {
  const fs::path dir = test::TempDir();
  const std::string dead = std::to_string(DeadPid());
  const std::string self = std::to_string(::getpid());
  Touch(dir / (".out.h5.tmp." + dead + ".0"));
  Touch(dir / (".labels.csv.tmp." + dead + ".12"));
  Touch(dir / (".mine.h5.tmp." + self + ".0"));  // in flight: kept
  Touch(dir / (".live.h5.tmp.1.0"));             // pid 1 lives: kept
  Touch(dir / ("out.h5.tmp." + dead + ".0"));    // not hidden: not ours
  Touch(dir / (".x.tmp." + dead + ".0.mp4"));    // writer's extension: ours
  Touch(dir / (".x.tmp." + dead + ".0.b.ak"));   // other pattern: kept
  EXPECT_EQ(RemoveStaleTemporaryFiles(dir, true), 3);
  EXPECT_FALSE(fs::exists(dir / (".x.tmp." + dead + ".0.mp4")));
  EXPECT_FALSE(fs::exists(dir / (".out.h5.tmp." + dead + ".0")));
  EXPECT_FALSE(fs::exists(dir / (".labels.csv.tmp." + dead + ".12")));
  EXPECT_TRUE(fs::exists(dir / (".mine.h5.tmp." + self + ".0")));
  EXPECT_TRUE(fs::exists(dir / ".live.h5.tmp.1.0"));
  EXPECT_TRUE(fs::exists(dir / ("out.h5.tmp." + dead + ".0")));
  EXPECT_TRUE(fs::exists(dir / (".x.tmp." + dead + ".0.b.ak")));
}

TEST(AtomicFile, WriteSweepsStaleTemporariesOfTheTargetFolder) {
  const fs::path dir = test::TempDir();
  const fs::path stale =
      dir / (".a.txt.tmp." + std::to_string(DeadPid()) + ".3");
  Touch(stale);
  WriteStringAtomically(dir / "a.txt", "ok");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(ReadFileToString(dir / "a.txt"), "ok");
}

// SIGTERM / SIGINT while a temporary file exists: the handler removes it and
// the process still dies of the signal (exit status 128 + signal in a shell).
void ExpectSignalRemovesTemporary(int sig) {
  const fs::path dir = test::TempDir();
  const fs::path target = dir / "big.h5";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      WriteFileAtomically(target, [&](const fs::path& tmp) {
        Touch(tmp);
        ::raise(sig);
        ::_exit(7);  // not reached: the signal terminates the process
      });
    } catch (...) {
    }
    ::_exit(8);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), sig);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir)) << "a temporary file was left behind";
}

TEST(AtomicFile, SigtermRemovesTheTemporaryFile) {
  ExpectSignalRemovesTemporary(SIGTERM);
}

TEST(AtomicFile, SigintRemovesTheTemporaryFile) {
  ExpectSignalRemovesTemporary(SIGINT);
}

TEST(AtomicFile, ScopedTemporaryFileRemovesUnlessReleased) {
  const fs::path dir = test::TempDir();
  {
    ScopedTemporaryFile t(dir / ".x.tmp");
    Touch(t.path());
  }
  EXPECT_FALSE(fs::exists(dir / ".x.tmp"));
  {
    ScopedTemporaryFile t(dir / ".y.tmp");
    Touch(t.path());
    t.Release();
  }
  EXPECT_TRUE(fs::exists(dir / ".y.tmp"));
}

TEST(AtomicFile, FolderThatIsAFileIsAnIoErrorSayingSo) {
  const fs::path dir = test::TempDir();
  Touch(dir / "file");
  try {
    WriteStringAtomically(dir / "file" / "x.txt", "x");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a folder"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace artis
