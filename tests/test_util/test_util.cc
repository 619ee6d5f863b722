#include "test_util/test_util.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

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
  // ARTIS_NO_SHARED=1 behaves as a clone without ../shared (the sanitizer runs
  // of scripts/run_tests.sh use it: the real-data cases run in the main build).
  if (const char* off = std::getenv("ARTIS_NO_SHARED");
      off && *off && std::string(off) != "0")
    return std::nullopt;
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

std::vector<int> ReadAlignment(const std::string& path) {
  std::ifstream in(path);
  std::vector<int> out;
  std::string line;
  if (!in || !std::getline(in, line) || line.rfind("frame,ref_frame", 0) != 0) {
    ADD_FAILURE() << path << ": missing or without the header frame,ref_frame";
    return out;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream row(line);
    int frame = 0, ref = 0;
    char comma = 0;
    if (!(row >> frame >> comma >> ref) || comma != ',' ||
        frame != static_cast<int>(out.size())) {
      ADD_FAILURE() << path << ": bad row '" << line << "'";
      return out;
    }
    out.push_back(ref);
  }
  return out;
}

}  // namespace artis::test
