#pragma once

// The options of a struct with a Visit (options_visit.h) that differ from
// its defaults.

#include <nlohmann/json.hpp>
#include <utility>

#include "artis/util/options_visit.h"

namespace artis::util {

/// The flat JSON of the options that differ from a default-constructed T
/// ({} when none does): what a method's options JSON needs to reproduce
/// `options`, and nothing that a later version's defaults would pin.
template <class T>
nlohmann::json ChangedOptionsJson(const T& options) {
  static const T defaults{};
  nlohmann::json j = nlohmann::json::object();
  for (const auto& leaf : OptionLeaves<T>()) {
    nlohmann::json v = leaf.get(options);
    if (v != leaf.get(defaults)) j[leaf.path] = std::move(v);
  }
  return j;
}

}  // namespace artis::util
