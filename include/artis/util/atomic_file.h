#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace artis {

/// Writes a file atomically: `write` is called with a temporary path in the
/// same directory (".NAME.tmp.PID.N", see TemporaryPathFor); when it returns
/// without throwing, the temporary file is renamed onto `path`. On any
/// exception the temporary file is removed and the exception propagates, so a
/// partial file never appears under `path`. While `write` runs the temporary
/// file is registered with ScopedTemporaryFile (removed on SIGINT/SIGTERM), and
/// stale temporary files of dead processes in the folder are swept first
/// (RemoveStaleTemporaryFiles).
void WriteFileAtomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& tmp)>& write);

/// Atomically writes `content` to `path` (text or binary).
void WriteStringAtomically(const std::filesystem::path& path,
                           const std::string& content);

/// Reads a whole file; throws IoError naming the path when it cannot.
std::string ReadFileToString(const std::filesystem::path& path);

/// A fresh temporary path beside `path`: ".NAME.tmp.PID.N" in the same folder
/// (so that the final rename stays on one file system). Throws IoError when the
/// folder does not exist.
std::filesystem::path TemporaryPathFor(const std::filesystem::path& path);

/// Registers a temporary file for removal when the process is stopped by
/// SIGINT or SIGTERM while the object lives (at most 64 at once; more are
/// still removed on exceptions, only not on signals). The first object
/// installs the signal handlers, which unlink every registered file and then
/// let the signal take its default action (exit status 128 + signal, e.g. 130
/// for Ctrl-C). Where the program had installed a handler of its own for a
/// signal, that handler is left in charge and nothing is removed on that
/// signal (the program stops gracefully and its destructors clean up).
/// Destruction removes the file unless Release() was called.
class ScopedTemporaryFile {
 public:
  explicit ScopedTemporaryFile(std::filesystem::path path);
  ~ScopedTemporaryFile();
  ScopedTemporaryFile(const ScopedTemporaryFile&) = delete;
  ScopedTemporaryFile& operator=(const ScopedTemporaryFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Stops tracking the file (it was renamed into place): neither the
  /// destructor nor a signal removes it.
  void Release();

 private:
  std::filesystem::path path_;
  int slot_ = -1;
  bool released_ = false;
};

/// Removes the temporary files ".NAME.tmp.PID.N" in `dir` whose process PID no
/// longer exists (kill(PID, 0) fails with ESRCH): leftovers of a run that was
/// killed (SIGKILL, power loss). Files of live processes, including this one,
/// are kept. Returns the number removed. Each folder is swept at most once per
/// process unless `force`.
int RemoveStaleTemporaryFiles(const std::filesystem::path& dir,
                              bool force = false);

}  // namespace artis
