#pragma once

// Command-line flags of any options struct with a Visit (options_visit.h):
// one flag per leaf, named "--<prefix><dotted path>" ("--fhdof.search.ds"),
// its help the field's documentation with the type and the default, parsed
// with the same strict rules as JSON (options_json.h). A config file read by
// CLI11 (--config) goes through the same flags, and each flag carries a
// validator named kOptionValidatorName that a config reader can run first to
// name the file in its errors.

#include <CLI/CLI.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "artis/util/options_json.h"

namespace artis::util {

inline constexpr const char* kOptionValidatorName = "artis-option";

/// One flag added by AddOptionFlags.
struct OptionFlag {
  /// Dotted path inside the struct ("search.ds").
  std::string path;
  CLI::Option* option;
};

/// Adds a flag per leaf of `*options` (which must outlive the parse); a given
/// flag sets its field during the parse. Returns the flags in Visit order.
/// `skip` leaves out the leaves whose path starts with one of its entries
/// (a whole path, or a group ending in '.'); `aliases` gives a leaf further
/// names ({"start_frame", "--start-frame"}, {"out_dir", "--out,-o"}), which
/// the flag and config files accept beside its dotted name.
template <class T>
std::vector<OptionFlag> AddOptionFlags(
    CLI::App* app,
    T* options,
    const std::string& prefix,
    const std::string& group,
    const std::vector<std::string>& skip = {},
    const std::map<std::string, std::string>& aliases = {}) {
  std::vector<OptionFlag> flags;
  for (const auto& leaf : OptionLeaves<T>()) {
    bool skipped = false;
    for (const auto& s : skip) {
      skipped |= s.back() == '.' ? leaf.path.rfind(s, 0) == 0 : leaf.path == s;
    }
    if (skipped) continue;
    const std::string name = "--" + prefix + leaf.path;
    const std::string path = leaf.path;
    const auto alias = aliases.find(leaf.path);
    CLI::Option* opt = app->add_option_function<std::string>(
        alias == aliases.end() ? name : name + "," + alias->second,
        [options, path, name](const std::string& text) {
          SetOptionText(path, text, options, name);
        },
        leaf.doc);
    opt->default_str(OptionJsonToText(leaf.get(*options)))
        ->type_name(OptionTypeName(leaf))
        ->group(group)
        ->check(CLI::Validator(
            [options, path, name](std::string& text) -> std::string {
              T copy = *options;
              try {
                SetOptionText(path, text, &copy, name);
              } catch (const std::invalid_argument& e) {
                return e.what();
              }
              return "";
            },
            "",
            kOptionValidatorName));
    flags.push_back({leaf.path, opt});
  }
  return flags;
}

/// The JSON object of the flags that were given (count() > 0), with their
/// parsed values read back from `options`: {"bins": 12}.
template <class T>
nlohmann::json GivenOptionsJson(const std::vector<OptionFlag>& flags,
                                const T& options) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : flags) {
    if (f.option->count() == 0) continue;
    j[f.path] = FindOptionLeaf<T>(f.path)->get(options);
  }
  return j;
}

}  // namespace artis::util
