#pragma once

// Typed getters for the feature methods' JSON options (private to the
// features module): each names the option and the value it got, prefixed with
// `what` ("option", "hofmbh option", ...).

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "artis/util/check.h"

namespace artis::features::internal {

/// An integer (a float with an integral value is accepted).
inline int GetInt(const nlohmann::json& v,
                  const std::string& key,
                  const char* what = "option") {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.get<int>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (d == static_cast<double>(static_cast<int>(d)))
      return static_cast<int>(d);
  }
  throw std::invalid_argument(std::string(what) + " \"" + key +
                              "\" must be an integer, got " + v.dump());
}

inline double GetDouble(const nlohmann::json& v,
                        const std::string& key,
                        const char* what = "option") {
  ARTIS_THROW_CHECK(
      v.is_number(),
      what << " \"" << key << "\" must be a number, got " << v.dump());
  return v.get<double>();
}

inline bool GetBool(const nlohmann::json& v,
                    const std::string& key,
                    const char* what = "option") {
  ARTIS_THROW_CHECK(
      v.is_boolean(),
      what << " \"" << key << "\" must be true or false, got " << v.dump());
  return v.get<bool>();
}

inline std::string GetString(const nlohmann::json& v,
                             const std::string& key,
                             const char* what = "option") {
  ARTIS_THROW_CHECK(
      v.is_string(),
      what << " \"" << key << "\" must be a string, got " << v.dump());
  return v.get<std::string>();
}

}  // namespace artis::features::internal
