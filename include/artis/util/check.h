#pragma once

// Two tiers of error handling, after COLMAP's util/logging.h:
//  * ARTIS_CHECK_OPTION_* — for user configuration inside an Options::Check():
//    appends "<field> = <value> violates <rule>" to the optional message and
//    returns false from the enclosing function.
//  * ARTIS_THROW_CHECK_* — for API misuse and bad data: throws
//    std::invalid_argument (Python: ValueError) with the same kind of message.
// Library code never aborts.

#include <sstream>
#include <stdexcept>
#include <string>

namespace artis {

/// Raised when a file cannot be read or written, or its content is malformed.
/// The message names the file and, where it applies, the line and field.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {

template <typename T>
std::string ToDisplayString(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
inline std::string ToDisplayString(const std::string& value) {
  return "\"" + value + "\"";
}
inline std::string ToDisplayString(const char* value) {
  return "\"" + std::string(value) + "\"";
}
inline std::string ToDisplayString(bool value) {
  return value ? "true" : "false";
}

/// Appends a message to *why (if given); always returns false.
inline bool OptionFailed(std::string* why, const std::string& message) {
  if (why != nullptr) {
    if (!why->empty()) *why += "; ";
    *why += message;
  }
  return false;
}

}  // namespace internal

/// Throws std::invalid_argument naming the options struct when Check() fails.
template <typename Options>
void ThrowIfInvalid(const Options& options, const std::string& name) {
  std::string why;
  if (!options.Check(&why)) {
    throw std::invalid_argument("Invalid " + name + ": " + why);
  }
}

}  // namespace artis

#define ARTIS_INTERNAL_CHECK_OP(why, val, op, bound)                          \
  do {                                                                        \
    if (!((val)op(bound))) {                                                  \
      return ::artis::internal::OptionFailed(                                 \
          why,                                                                \
          std::string(#val) + " = " +                                         \
              ::artis::internal::ToDisplayString(val) + " must be " #op " " + \
              ::artis::internal::ToDisplayString(bound));                     \
    }                                                                         \
  } while (false)

// Use inside `bool Check(std::string* why) const`.
#define ARTIS_CHECK_OPTION_GT(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, >, bound)
#define ARTIS_CHECK_OPTION_GE(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, >=, bound)
#define ARTIS_CHECK_OPTION_LT(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, <, bound)
#define ARTIS_CHECK_OPTION_LE(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, <=, bound)
#define ARTIS_CHECK_OPTION_EQ(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, ==, bound)
#define ARTIS_CHECK_OPTION_NE(val, bound) \
  ARTIS_INTERNAL_CHECK_OP(why, val, !=, bound)
// Generic form: ARTIS_CHECK_OPTION(cond, field, "rule in words").
#define ARTIS_CHECK_OPTION(cond, val, rule)                            \
  do {                                                                 \
    if (!(cond)) {                                                     \
      return ::artis::internal::OptionFailed(                          \
          why,                                                         \
          std::string(#val) + " = " +                                  \
              ::artis::internal::ToDisplayString(val) + " " + (rule)); \
    }                                                                  \
  } while (false)

#define ARTIS_THROW_CHECK(cond, message)                                       \
  do {                                                                         \
    if (!(cond)) {                                                             \
      std::ostringstream artis_check_stream_;                                  \
      artis_check_stream_ << message; /* NOLINT(bugprone-macro-parentheses) */ \
      throw std::invalid_argument(artis_check_stream_.str());                  \
    }                                                                          \
  } while (false)

#define ARTIS_INTERNAL_THROW_OP(a, op, b) \
  ARTIS_THROW_CHECK(                      \
      (a)op(b),                           \
      "Check failed: " #a " " #op " " #b " (" << (a) << " vs. " << (b) << ")")
#define ARTIS_THROW_CHECK_EQ(a, b) ARTIS_INTERNAL_THROW_OP(a, ==, b)
#define ARTIS_THROW_CHECK_NE(a, b) ARTIS_INTERNAL_THROW_OP(a, !=, b)
#define ARTIS_THROW_CHECK_GT(a, b) ARTIS_INTERNAL_THROW_OP(a, >, b)
#define ARTIS_THROW_CHECK_GE(a, b) ARTIS_INTERNAL_THROW_OP(a, >=, b)
#define ARTIS_THROW_CHECK_LT(a, b) ARTIS_INTERNAL_THROW_OP(a, <, b)
#define ARTIS_THROW_CHECK_LE(a, b) ARTIS_INTERNAL_THROW_OP(a, <=, b)
