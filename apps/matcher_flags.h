#pragma once

// One flag per matcher option, generated from
// matching::DescribeMatcherOptions: --fhdof.search.ds, --tpdf.pooling.window,
// ... with their defaults in --help. A config file (--config) uses the same
// names as keys, flat ("fhdof.search.ds: 12") or nested JSON.
#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "artis/matching/matcher_options_json.h"

namespace artis::apps {

class MatcherFlags {
 public:
  /// Adds the flags of every option except `method` (the apps add --method
  /// themselves). `methods` limits them to those matchers' groups.
  void Add(CLI::App* app,
           const std::vector<std::string>& methods = {
               "fhdof", "seqslam", "tpdf", "track"});
  /// After parsing: applies the flags that were given onto `options`.
  void Apply();

  matching::MatcherOptions options;

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<CLI::Option*> flags_;
};

}  // namespace artis::apps
