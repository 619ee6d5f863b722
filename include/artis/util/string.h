#pragma once

#include <string>

namespace artis {

/// `s` without leading and trailing white space (space, tab, CR, LF).
inline std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace artis
