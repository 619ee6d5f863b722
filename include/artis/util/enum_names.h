#pragma once

// One name table per enum, declared next to the enum, and the generic
// conversions every config reader, flag, binding and file writer uses:
//
//   enum class ZScore { kColumn, kRow, kNone };
//   inline constexpr util::EnumName<ZScore> kZScoreNames[] = {
//       {ZScore::kColumn, "column"}, {ZScore::kRow, "row"},
//       {ZScore::kNone, "none"}};
//   constexpr util::EnumNameTable<ZScore> EnumNames(ZScore) {
//     return kZScoreNames;
//   }
//
//   util::EnumToString(ZScore::kRow)              -> "row"
//   util::EnumFromString<ZScore>("row", "zscore")  -> ZScore::kRow
//
// EnumNames() is found by argument-dependent lookup, so the table lives in
// the enum's own namespace. An entry marked as an alias (a second spelling,
// e.g. "centered") is accepted when reading and never written.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "artis/util/nearest.h"

namespace artis::util {

template <class E>
struct EnumName {
  E value;
  const char* name;
  /// A second spelling: read, never written nor listed.
  bool alias = false;
};

/// A view of a constexpr array of EnumName.
template <class E>
class EnumNameTable {
 public:
  template <size_t N>
  constexpr EnumNameTable(const EnumName<E> (&names)[N])  // NOLINT: implicit
      : begin_(names), size_(N) {}
  constexpr const EnumName<E>* begin() const { return begin_; }
  constexpr const EnumName<E>* end() const { return begin_ + size_; }

 private:
  const EnumName<E>* begin_;
  size_t size_;
};

template <class E, class = void>
struct HasEnumNames : std::false_type {};
template <class E>
struct HasEnumNames<E, std::void_t<decltype(EnumNames(std::declval<E>()))>>
    : std::true_type {};

/// The names of `E` (aliases left out), in table order.
template <class E>
std::vector<std::string> EnumNameVector() {
  std::vector<std::string> out;
  for (const auto& n : EnumNames(E{}))
    if (!n.alias) out.emplace_back(n.name);
  return out;
}

/// "a, b, c" (or joined by `sep`).
template <class E>
std::string EnumNameList(const std::string& sep = ", ") {
  std::string s;
  for (const auto& n : EnumNameVector<E>()) s += (s.empty() ? "" : sep) + n;
  return s;
}

/// The name of `value`; throws std::invalid_argument for a value outside the
/// table (a cast integer).
template <class E>
std::string EnumToString(E value) {
  for (const auto& n : EnumNames(E{}))
    if (n.value == value && !n.alias) return n.name;
  throw std::invalid_argument(
      "enum value " +
      std::to_string(static_cast<long long>(
          static_cast<std::underlying_type_t<E>>(value))) +
      " has no name (valid: " + EnumNameList<E>() + ")");
}

/// True and `*value` set when `name` is a name (or alias) of E.
template <class E>
bool EnumFromString(const std::string& name, E* value) {
  for (const auto& n : EnumNames(E{})) {
    if (name == n.name) {
      *value = n.value;
      return true;
    }
  }
  return false;
}

/// The value named `name`; throws std::invalid_argument naming `what` (e.g.
/// "z-scoring"), the name, the valid names and the nearest one.
template <class E>
E EnumFromString(const std::string& name, const std::string& what) {
  E value{};
  if (EnumFromString(name, &value)) return value;
  throw std::invalid_argument("unknown " + what + " \"" + name +
                              "\" (valid: " + EnumNameList<E>() + ")" +
                              DidYouMean(name, EnumNameVector<E>()));
}

}  // namespace artis::util
