#pragma once
// Shared by the libFuzzer targets: the readers under test take file names,
// so each input is written to a file in a private temporary folder first.

#include <cstddef>
#include <cstdint>
#include <string>

namespace artis::fuzz {

/// The process's own scratch folder (created on first use, removed at exit).
const std::string& ScratchDir();

/// Writes `size` bytes to ScratchDir()/name (replacing it); returns the path.
std::string WriteInput(const std::string& name,
                       const uint8_t* data,
                       size_t size);

}  // namespace artis::fuzz
