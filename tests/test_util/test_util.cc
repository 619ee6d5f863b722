#include "test_util/test_util.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>

namespace artis::test {
namespace fs = std::filesystem;

namespace {
fs::path Root() {
  if (const char* env = std::getenv("ARTIS_SOURCE_DIR")) return env;
  return ARTIS_SOURCE_DIR_DEFAULT;
}

struct TempRoot {
  fs::path path;
  TempRoot() {
    path = fs::temp_directory_path() /
           ("artis_test_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempRoot() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

std::string SourcePath(const std::string& relative) {
  return (Root() / relative).string();
}

std::optional<std::string> SharedPath(const std::string& relative) {
  const fs::path p = Root().parent_path() / "shared" / relative;
  std::error_code ec;
  if (!fs::exists(p, ec)) return std::nullopt;
  return p.string();
}

std::string TempDir() {
  static TempRoot root;
  static int counter = 0;
  const fs::path p = root.path / std::to_string(counter++);
  fs::create_directories(p);
  return p.string();
}

}  // namespace artis::test
