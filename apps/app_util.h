#pragma once

// Shared by the command-line apps: error handling and option plumbing only.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace artis::apps {

/// Runs `body` and turns every exception into a one-line message on stderr
/// ("<app>: error: ...") and a non-zero exit code: 2 for bad input or options,
/// 3 for I/O errors, 1 otherwise. CLI11 parse errors print its own message.
int RunGuarded(const std::string& app_name, const std::function<int()>& body);

/// Adds `--version` to `app`: prints the library version
/// (artis/util/version.h) on stdout and exits 0, like `artis --version`.
void AddVersionFlag(CLI::App* app);

/// The exit code of a CLI11 parse error after printing it (app.exit): 0 for
/// --help and --version, 3 for a --config file that cannot be read (I/O),
/// 2 for every other parse error (bad options).
int ParseErrorExit(const CLI::App& app, const CLI::ParseError& error);

/// Adds `--config FILE` to `app`: a JSON object or a YAML mapping whose keys
/// are long option names (without "--"), nested or dotted; values from the
/// file apply where the flag is not given on the command line. Adds
/// `--print-config[=json|yaml]`, which prints the effective configuration
/// (what --config reads back to reproduce the run) and exits.
void AddConfigFileOption(CLI::App* app);

/// The flat JSON object of --print-config as YAML ("key: value" lines).
std::string ConfigJsonToYaml(const std::string& json_text);

/// An output of an app: the flag that names it and the path.
struct OutputPath {
  std::string flag;
  std::string path;
};

/// Refuses, before any work, outputs that would overwrite an input or each
/// other: throws std::invalid_argument (exit 2) naming the flag and both
/// paths when an output is the same file as an input (std::filesystem::
/// equivalent: same inode, so symlinks, hard links and relative spellings are
/// caught), as a clip that an input clip list (.txt) names, or as another
/// output (same resolved path). Empty paths are skipped.
void RefuseOutputsOverInputs(const std::vector<OutputPath>& outputs,
                             const std::vector<std::string>& inputs);

/// Throws std::invalid_argument when `out` is `dir` or lies inside it (after
/// resolving symlinks and relative paths): `what` names the folder, e.g.
/// "the dataset".
void RefuseOutputInside(const std::string& flag,
                        const std::string& out,
                        const std::string& dir,
                        const std::string& what);

/// Throws IoError (exit 3) when folder `dir` cannot be created because a part
/// of its path is an existing file.
void CheckFolderCreatable(const std::string& flag, const std::string& dir);

/// Adds `--list-methods` to `app` (for --help) and returns true when argv
/// holds it, after printing every matcher, one a line: name, then a one-line
/// description (the app then exits with 0 without parsing the rest).
bool HandleListMethods(CLI::App* app, int argc, char** argv);

}  // namespace artis::apps
