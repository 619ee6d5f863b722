#pragma once

// Shared by the command-line apps: error handling and option plumbing only.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace artis::apps {

/// Runs `body` and turns every exception into a one-line message on stderr
/// ("<app>: error: ...") and a non-zero exit code: 2 for bad input or options,
/// 3 for I/O errors, 1 otherwise. CLI11 parse errors print its own message.
int RunGuarded(const std::string& app_name, const std::function<int()>& body);

/// Adds `--config FILE` to `app`: a JSON (.json) or YAML-like flat "key: value"
/// file (.yaml/.yml) whose keys are long option names (without "--"); values
/// from the file apply where the flag is not given on the command line.
void AddConfigFileOption(CLI::App* app);

/// Adds `--list-methods` to `app` (for --help) and returns true when argv
/// holds it, after printing every matcher, one a line: name, then a one-line
/// description (the app then exits with 0 without parsing the rest).
bool HandleListMethods(CLI::App* app, int argc, char** argv);

}  // namespace artis::apps
