#pragma once

// The docs table of an options struct with a Visit (options_visit.h): one
// Markdown row per leaf with its flag, type, default and documentation
// (docs/OPTIONS.md is generated from it and checked by a test).

#include <string>
#include <vector>

#include "artis/util/options_visit.h"

namespace artis::util {

/// "| `--<prefix>path` | type | default | doc |" rows under a header,
/// leaving out the paths in `skip` (a whole path, or a group ending in '.',
/// as AddOptionFlags). With `as_flags` false the first column is the key
/// itself ("`<prefix>path`"), for options that are keys of a JSON only.
template <class T>
std::string OptionsMarkdownTable(const std::string& prefix,
                                 const std::vector<std::string>& skip = {},
                                 bool as_flags = true) {
  const T defaults;
  std::string s = "| flag / key | type | default | description |\n";
  s += "|---|---|---|---|\n";
  for (const auto& leaf : OptionLeaves<T>()) {
    bool skipped = false;
    for (const auto& k : skip) {
      skipped |= k.back() == '.' ? leaf.path.rfind(k, 0) == 0 : leaf.path == k;
    }
    if (skipped) continue;
    std::string doc = leaf.doc;
    std::string type = OptionTypeName(leaf);
    for (std::string* t : {&doc, &type}) {
      std::string escaped;
      for (char c : *t)
        escaped += c == '|' ? std::string("\\|") : std::string(1, c);
      *t = escaped;
    }
    s += "| `" + std::string(as_flags ? "--" : "") + prefix + leaf.path +
         "` | " + type + " | `" + OptionJsonToText(leaf.get(defaults)) +
         "` | " + doc + " |\n";
  }
  return s;
}

}  // namespace artis::util
