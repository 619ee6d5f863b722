// Fuzz target: the matcher-options JSON (matching/matcher_options_json.h),
// what --matcher-json and result files hold. Bad JSON, unknown keys, wrong
// types and unknown enum names must throw std::invalid_argument. An
// accepted input must round-trip: MatcherOptionsToJson of the result,
// applied onto the defaults, gives the same JSON again.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "artis/matching/matcher_options_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  artis::matching::MatcherOptions options;
  try {
    artis::matching::ApplyMatcherOptionsJson(text, &options);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  std::string why;
  (void)options.Check(&why);  // any value may be out of range; no crash
  const std::string once = artis::matching::MatcherOptionsToJson(options);
  artis::matching::MatcherOptions again;
  artis::matching::ApplyMatcherOptionsJson(once, &again);  // must not throw
  if (artis::matching::MatcherOptionsToJson(again) != once) std::abort();
  for (const auto& info : artis::matching::DescribeMatcherOptions(options)) {
    artis::matching::MatcherOptions one;
    artis::matching::SetMatcherOption(info.path, info.value, &one);
  }
  return 0;
}
