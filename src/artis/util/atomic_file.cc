#include "artis/util/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include "artis/util/check.h"

namespace artis {
namespace fs = std::filesystem;

namespace {

// Temporary files to unlink on SIGINT/SIGTERM. Fixed storage: the handler
// may only touch memory that needs no allocation or lock (async-signal-safe).
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
volatile sig_atomic_t g_used[kSlots];
std::mutex g_slots_mutex;  // guards slot allocation only (not the handler)

struct sigaction g_previous_int;
struct sigaction g_previous_term;

struct sigaction* PreviousFor(int sig) {
  return sig == SIGINT ? &g_previous_int : &g_previous_term;
}

extern "C" void RemoveTemporariesOnSignal(int sig) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i]) ::unlink(g_paths[i]);
  }
  // Default action: terminate with the signal (the shell reports 128+sig).
  ::sigaction(sig, PreviousFor(sig), nullptr);
  ::raise(sig);
}

void InstallHandlersOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction current;
      if (::sigaction(sig, nullptr, &current) != 0) continue;
      // A program that handles the signal itself (or ignores it) keeps its
      // handler.
      if (current.sa_handler != SIG_DFL || (current.sa_flags & SA_SIGINFO))
        continue;
      *PreviousFor(sig) = current;
      struct sigaction sa;
      std::memset(&sa, 0, sizeof(sa));
      sa.sa_handler = RemoveTemporariesOnSignal;
      sigemptyset(&sa.sa_mask);
      sigaddset(&sa.sa_mask, SIGINT);
      sigaddset(&sa.sa_mask, SIGTERM);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int RegisterSlot(const fs::path& path) {
  const std::string s = path.string();
  if (s.size() + 1 > kPathMax) return -1;
  InstallHandlersOnce();
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (!g_used[i]) {
      std::memcpy(g_paths[i], s.c_str(), s.size() + 1);
      g_used[i] = 1;
      return i;
    }
  }
  return -1;
}

void ReleaseSlot(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  g_used[slot] = 0;
}

// PID of a temporary-file name ".NAME.tmp.PID.N" or ".NAME.tmp.PID.N.EXT"
// (EXT: a short alphanumeric extension some writers need, e.g. FFmpeg's
// container choice), or -1.
long TemporaryFilePid(const std::string& name) {
  if (name.size() < 8 || name[0] != '.') return -1;
  const size_t tmp = name.rfind(".tmp.");
  if (tmp == std::string::npos || tmp == 0) return -1;
  std::vector<std::string> parts;
  std::string rest = name.substr(tmp + 5);
  for (size_t b = 0;;) {
    const size_t e = rest.find('.', b);
    parts.push_back(rest.substr(b, e == std::string::npos ? e : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) return -1;
  auto digits = [](const std::string& t, size_t max_len) {
    if (t.empty() || t.size() > max_len) return false;
    for (char c : t)
      if (c < '0' || c > '9') return false;
    return true;
  };
  if (!digits(parts[0], 9) || !digits(parts[1], 12)) return -1;
  if (parts.size() == 3) {
    const std::string& ext = parts[2];
    if (ext.empty() || ext.size() > 8) return -1;
    for (char c : ext)
      if (!std::isalnum(static_cast<unsigned char>(c))) return -1;
  }
  return std::stol(parts[0]);
}

}  // namespace

fs::path TemporaryPathFor(const fs::path& path) {
  static std::atomic<int> counter{0};
  const fs::path dir =
      path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw IoError(
        "Cannot write " + path.string() + ": folder " + dir.string() +
        (fs::exists(dir, ec) ? " is not a folder" : " does not exist"));
  }
  return dir / ("." + path.filename().string() + ".tmp." +
                std::to_string(::getpid()) + "." + std::to_string(counter++));
}

ScopedTemporaryFile::ScopedTemporaryFile(fs::path path)
    : path_(std::move(path)), slot_(RegisterSlot(path_)) {}

ScopedTemporaryFile::~ScopedTemporaryFile() {
  ReleaseSlot(slot_);
  if (!released_) {
    std::error_code ec;
    fs::remove(path_, ec);
  }
}

void ScopedTemporaryFile::Release() {
  ReleaseSlot(slot_);
  slot_ = -1;
  released_ = true;
}

int RemoveStaleTemporaryFiles(const fs::path& dir, bool force) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(dir.empty() ? "." : dir, ec);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(key.string()).second && !force) return 0;
  }
  int removed = 0;
  const long self = static_cast<long>(::getpid());
  for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end;
       !ec && it != end;
       it.increment(ec)) {
    const long pid = TemporaryFilePid(it->path().filename().string());
    if (pid <= 0 || pid == self) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    if (it->is_regular_file(rm) && fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

void WriteFileAtomically(
    const fs::path& path,
    const std::function<void(const fs::path& tmp)>& write) {
  const fs::path tmp_path = TemporaryPathFor(path);
  RemoveStaleTemporaryFiles(tmp_path.parent_path());
  ScopedTemporaryFile tmp(tmp_path);
  write(tmp.path());  // on an exception, ~ScopedTemporaryFile removes it
  std::error_code ec;
  fs::rename(tmp.path(), path, ec);
  if (ec) {
    throw IoError("Cannot write " + path.string() +
                  ": rename failed: " + ec.message());
  }
  tmp.Release();
}

void WriteStringAtomically(const fs::path& path, const std::string& content) {
  WriteFileAtomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw IoError("Cannot open " + tmp.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw IoError("Failed writing " + path.string());
  });
}

std::string ReadFileToString(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError("No such file: " + path.string());
  if (fs::is_directory(path, ec))
    throw IoError("Expected a file, got a folder: " + path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("Cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace artis
