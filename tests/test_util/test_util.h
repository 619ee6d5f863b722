#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace artis::test {

/// Absolute path of a file below the project root (e.g. "data/demo/...").
std::string SourcePath(const std::string& relative);

/// Absolute path below `../shared/` beside the project root, or nullopt when
/// that folder (or the file) is absent, as in a user's fresh clone, or when
/// the environment sets ARTIS_NO_SHARED (to anything but "" or "0").
std::optional<std::string> SharedPath(const std::string& relative);

/// A fresh, empty temporary folder for one test (removed at exit).
std::string TempDir();

/// Reads a ground-truth alignment `<run>.align.csv` (header `frame,ref_frame`,
/// one row a frame in order; ref_frame -1 = none). Fails the test (and
/// returns what was read) on a malformed file.
std::vector<int> ReadAlignment(const std::string& path);

}  // namespace artis::test

/// Skips the current test with a message when ../shared/<relative> is absent;
/// otherwise binds `var` to its absolute path.
#define ARTIS_REQUIRE_SHARED(var, relative)                           \
  const auto var##_opt = ::artis::test::SharedPath(relative);         \
  if (!var##_opt)                                                     \
    GTEST_SKIP() << "../shared/" << (relative) << " is absent; skip"; \
  const std::string var = *var##_opt
