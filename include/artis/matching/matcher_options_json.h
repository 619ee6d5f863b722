#pragma once

// Every option of the matchers as data: a nested JSON object (what config
// files hold and what result files record), and a flat list of dotted paths
// ("fhdof.search.ds") with their values and one-line help (what the apps turn
// into flags). Enums are written by name ("square", "trailing"), infinite
// floats as the strings "inf" / "-inf".
//
//   {"method": "fhdof",
//    "fhdof":   {"difference": {...}, "enhancement": {...}, "search": {...}},
//    "seqslam": {"difference": {...}, "enhancement": {...}, "search": {...}},
//    "tpdf":    {"pooling": {...}, "similarity": {...}, "consistency": {...},
//                "anchor": "centre"}}

#include <string>
#include <vector>

#include "artis/matching/matcher.h"

namespace artis::matching {

/// The nested JSON of all options.
std::string MatcherOptionsToJson(const MatcherOptions& options, int indent = 2);

/// Applies a nested JSON object, complete or partial, onto `options`. Throws
/// std::invalid_argument naming the key path on unknown keys, wrongly typed
/// values and unknown enum names. A dotted key ("fhdof.search.ds": 12) is
/// accepted in place of the nesting.
void ApplyMatcherOptionsJson(const std::string& json, MatcherOptions* options);

/// One leaf option.
struct OptionInfo {
  /// Dotted path, e.g. "tpdf.pooling.window".
  std::string path;
  /// Current value as text (enum names, "true"/"false", numbers).
  std::string value;
  /// One line of help, with the allowed names for enums.
  std::string help;
};

/// Every leaf option of `options` with its current value.
std::vector<OptionInfo> DescribeMatcherOptions(const MatcherOptions& options);

/// Sets one leaf from text, as a flag gives it ("12", "true", "square",
/// "-inf"). Throws std::invalid_argument naming the path and value.
void SetMatcherOption(const std::string& path,
                      const std::string& value,
                      MatcherOptions* options);

}  // namespace artis::matching
