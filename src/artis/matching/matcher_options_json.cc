#include "artis/matching/matcher_options_json.h"

#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::matching {

std::string MatcherOptionsToJson(const MatcherOptions& options, int indent) {
  return util::OptionsToJson(options).dump(indent);
}

void ApplyMatcherOptionsJson(const std::string& text, MatcherOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr,
                    "ApplyMatcherOptionsJson: options is null");
  util::ApplyOptionsJsonText(text, options, "matcher options");
}

std::vector<OptionInfo> DescribeMatcherOptions(const MatcherOptions& options) {
  std::vector<OptionInfo> out;
  for (const auto& leaf : util::OptionLeaves<MatcherOptions>()) {
    std::string help = leaf.doc;
    if (!leaf.choices.empty()) help += " (" + util::OptionTypeName(leaf) + ")";
    out.push_back({leaf.path, util::OptionJsonToText(leaf.get(options)), help});
  }
  return out;
}

void SetMatcherOption(const std::string& path,
                      const std::string& value,
                      MatcherOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr, "SetMatcherOption: options is null");
  util::SetOptionText(path, value, options, "matcher options");
}

}  // namespace artis::matching
