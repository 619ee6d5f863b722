#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace artis {

/// Writes a file atomically: `write` is called with a temporary path in the
/// same directory; when it returns without throwing, the temporary file is
/// renamed onto `path`. On any exception the temporary file is removed and
/// the exception propagates, so a partial file never appears under `path`.
void WriteFileAtomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& tmp)>& write);

/// Atomically writes `content` to `path` (text or binary).
void WriteStringAtomically(const std::filesystem::path& path,
                           const std::string& content);

/// Reads a whole file; throws IoError naming the path when it cannot.
std::string ReadFileToString(const std::filesystem::path& path);

}  // namespace artis
