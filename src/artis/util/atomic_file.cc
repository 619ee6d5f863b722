#include "artis/util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <system_error>

#include "artis/util/check.h"

namespace artis {
namespace fs = std::filesystem;

void WriteFileAtomically(
    const fs::path& path,
    const std::function<void(const fs::path& tmp)>& write) {
  static std::atomic<int> counter{0};
  const fs::path dir =
      path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw IoError("Cannot write " + path.string() + ": folder " + dir.string() +
                  " does not exist");
  }
  const fs::path tmp =
      dir / ("." + path.filename().string() + ".tmp." +
             std::to_string(::getpid()) + "." + std::to_string(counter++));
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("Cannot write " + path.string() + ": rename failed");
  }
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
