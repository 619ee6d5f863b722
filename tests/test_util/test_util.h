#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace artis::test {

/// Absolute path of a file below the project root (e.g. "data/demo/...").
std::string SourcePath(const std::string& relative);

/// Absolute path below `../shared/` beside the project root, or nullopt when
/// that folder (or the file) is absent, as in a user's fresh clone.
std::optional<std::string> SharedPath(const std::string& relative);

/// A fresh, empty temporary folder for one test (removed at exit).
std::string TempDir();

}  // namespace artis::test

/// Skips the current test with a message when ../shared/<relative> is absent;
/// otherwise binds `var` to its absolute path.
#define ARTIS_REQUIRE_SHARED(var, relative)                           \
  const auto var##_opt = ::artis::test::SharedPath(relative);         \
  if (!var##_opt)                                                     \
    GTEST_SKIP() << "../shared/" << (relative) << " is absent; skip"; \
  const std::string var = *var##_opt
