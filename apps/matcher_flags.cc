#include "matcher_flags.h"

#include <algorithm>
#include <stdexcept>

#include "artis/util/options_cli.h"

namespace artis::apps {

void MatcherFlags::Add(CLI::App* app, const std::vector<std::string>& methods) {
  const auto info = matching::DescribeMatcherOptions(options);
  values_.clear();
  flags_.clear();
  // Reserved up front: the flags bind to the strings in values_.
  values_.reserve(info.size());
  for (const auto& o : info) {
    const std::string group = o.path.substr(0, o.path.find('.'));
    if (o.path == "method") continue;
    if (std::find(methods.begin(), methods.end(), group) == methods.end())
      continue;
    values_.emplace_back(o.path, o.value);
    flags_.push_back(
        app->add_option("--" + o.path, values_.back().second, o.help)
            ->capture_default_str()
            ->group("Matcher: " + group)
            ->check(CLI::Validator(
                [this, path = o.path](std::string& text) -> std::string {
                  matching::MatcherOptions copy = options;
                  try {
                    matching::SetMatcherOption(path, text, &copy);
                  } catch (const std::invalid_argument& e) {
                    return e.what();
                  }
                  return "";
                },
                "",
                util::kOptionValidatorName)));
  }
}

void MatcherFlags::Apply() {
  for (size_t i = 0; i < values_.size(); ++i) {
    if (flags_[i]->count() > 0) {
      matching::SetMatcherOption(values_[i].first, values_[i].second, &options);
    }
  }
}

}  // namespace artis::apps
