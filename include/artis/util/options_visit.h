#pragma once

// Every options struct describes itself once, next to its fields:
//
//   struct SearchOptions {
//     int ds = 10;
//     Placement placement = Placement::kCentred;   // enum with EnumNames()
//     ContrastOptions enhancement;                 // has its own Visit
//
//     template <class V>
//     static void Visit(V& v) {
//       v.Field("ds", &SearchOptions::ds, "trajectory length (paper: 10)");
//       v.Field("placement", &SearchOptions::placement, "centred or trailing");
//       v.Nested("enhancement", &SearchOptions::enhancement);
//     }
//   };
//
// The visitor sees names, documentation and member pointers only, never an
// instance, so the same description serves instances (OptionLeaves below:
// JSON, YAML, flags, --help, feature-file attributes, the docs table) and
// classes (the Python bindings' py::class_ attributes). A field may also be
// reached through an accessor (util::Member for a field of a member,
// util::Element for an array element) where the public name is flat.
// Defaults are the struct's own: a default-constructed instance.
//
// Field types: bool, int, uint64_t, float, double, std::string, enums with a
// name table (enum_names.h), and std::vector / std::array of int, float, double
// or std::string.

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "artis/util/enum_names.h"
#include "artis/util/options_access.h"

namespace artis::util {

/// The field type an accessor reaches in a T.
template <class T, class A>
using FieldType = std::remove_cv_t<
    std::remove_reference_t<std::invoke_result_t<const A&, const T&>>>;

enum class OptionKind {
  kBool,
  kInt,
  kFloat,
  kString,
  kEnum,
  kIntList,
  kFloatList,
  kStringList
};

/// Conversion of one field type to and from JSON. FromJson throws
/// std::invalid_argument with what was expected ("an integer", ...).
template <class F, class = void>
struct OptionCodec;

inline nlohmann::json FloatToJson(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}
inline double FloatFromJson(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "inf" || s == "+inf")
      return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw std::invalid_argument("expected a number");
}

template <>
struct OptionCodec<bool> {
  static constexpr OptionKind kKind = OptionKind::kBool;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(bool v) { return v; }
  static void FromJson(const nlohmann::json& j, bool* v) {
    if (!j.is_boolean()) throw std::invalid_argument("expected true or false");
    *v = j.get<bool>();
  }
};
template <>
struct OptionCodec<int> {
  static constexpr OptionKind kKind = OptionKind::kInt;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(int v) { return v; }
  static void FromJson(const nlohmann::json& j, int* v) {
    // A float with an integral value in range is accepted (2.0).
    if (j.is_number()) {
      const double d = j.get<double>();
      if (d == std::floor(d) && d >= std::numeric_limits<int>::min() &&
          d <= std::numeric_limits<int>::max()) {
        *v = static_cast<int>(d);
        return;
      }
    }
    throw std::invalid_argument("expected an integer");
  }
};
template <>
struct OptionCodec<uint64_t> {
  static constexpr OptionKind kKind = OptionKind::kInt;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(uint64_t v) { return v; }
  static void FromJson(const nlohmann::json& j, uint64_t* v) {
    if (j.is_number_unsigned()) {
      *v = j.get<uint64_t>();
      return;
    }
    if (j.is_number()) {
      const double d = j.get<double>();
      if (d == std::floor(d) && d >= 0 && d < 9007199254740992.0) {
        *v = static_cast<uint64_t>(d);
        return;
      }
    }
    throw std::invalid_argument("expected a non-negative integer");
  }
};
template <>
struct OptionCodec<double> {
  static constexpr OptionKind kKind = OptionKind::kFloat;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(double v) { return FloatToJson(v); }
  static void FromJson(const nlohmann::json& j, double* v) {
    *v = FloatFromJson(j);
  }
};
template <>
struct OptionCodec<float> {
  static constexpr OptionKind kKind = OptionKind::kFloat;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(float v) { return FloatToJson(v); }
  static void FromJson(const nlohmann::json& j, float* v) {
    *v = static_cast<float>(FloatFromJson(j));
  }
};
template <>
struct OptionCodec<std::string> {
  static constexpr OptionKind kKind = OptionKind::kString;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(const std::string& v) { return v; }
  static void FromJson(const nlohmann::json& j, std::string* v) {
    if (!j.is_string()) throw std::invalid_argument("expected a string");
    *v = j.get<std::string>();
  }
};
template <class E>
struct OptionCodec<E, std::enable_if_t<HasEnumNames<E>::value>> {
  static constexpr OptionKind kKind = OptionKind::kEnum;
  static std::vector<std::string> Choices() { return EnumNameVector<E>(); }
  static nlohmann::json ToJson(E v) { return EnumToString(v); }
  static void FromJson(const nlohmann::json& j, E* v) {
    if (j.is_string() && EnumFromString(j.get<std::string>(), v)) return;
    throw std::invalid_argument(
        "expected one of " + EnumNameList<E>("|") +
        (j.is_string() ? DidYouMean(j.get<std::string>(), Choices()) : ""));
  }
};
template <class F>
struct ListKind;
template <>
struct ListKind<int> {
  static constexpr OptionKind kKind = OptionKind::kIntList;
  static constexpr const char* kWhat = "a list of integers";
};
template <>
struct ListKind<float> {
  static constexpr OptionKind kKind = OptionKind::kFloatList;
  static constexpr const char* kWhat = "a list of numbers";
};
template <>
struct ListKind<double> : ListKind<float> {};
template <>
struct ListKind<std::string> {
  static constexpr OptionKind kKind = OptionKind::kStringList;
  static constexpr const char* kWhat = "a list of strings";
};
template <class F>
struct OptionCodec<std::vector<F>, std::void_t<decltype(ListKind<F>::kKind)>> {
  static constexpr OptionKind kKind = ListKind<F>::kKind;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(const std::vector<F>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : v) a.push_back(OptionCodec<F>::ToJson(x));
    return a;
  }
  static void FromJson(const nlohmann::json& j, std::vector<F>* v) {
    if (!j.is_array())
      throw std::invalid_argument(std::string("expected ") +
                                  ListKind<F>::kWhat);
    std::vector<F> out(j.size());
    try {
      for (size_t i = 0; i < j.size(); ++i)
        OptionCodec<F>::FromJson(j[i], &out[i]);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(std::string("expected ") +
                                  ListKind<F>::kWhat);
    }
    *v = std::move(out);
  }
};
template <class F, size_t N>
struct OptionCodec<std::array<F, N>,
                   std::void_t<decltype(ListKind<F>::kKind)>> {
  static constexpr OptionKind kKind = ListKind<F>::kKind;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(const std::array<F, N>& v) {
    return OptionCodec<std::vector<F>>::ToJson({v.begin(), v.end()});
  }
  static void FromJson(const nlohmann::json& j, std::array<F, N>* v) {
    std::vector<F> out;
    OptionCodec<std::vector<F>>::FromJson(j, &out);
    if (out.size() != N) {
      throw std::invalid_argument("expected " + std::to_string(N) + " values");
    }
    for (size_t i = 0; i < N; ++i) (*v)[i] = out[i];
  }
};

/// One leaf option of a T, reached from the root by a dotted path.
template <class T>
struct OptionLeaf {
  /// Dotted path, e.g. "search.ds".
  std::string path;
  std::string doc;
  OptionKind kind;
  /// Names of an enum field (empty otherwise).
  std::vector<std::string> choices;
  std::function<nlohmann::json(const T&)> get;
  /// Throws std::invalid_argument with what was expected.
  std::function<void(T*, const nlohmann::json&)> set;
};

template <class T>
const std::vector<OptionLeaf<T>>& OptionLeaves();

/// The visitor that lists the leaves of a T (OptionLeaves()).
template <class T>
class OptionLeafCollector {
 public:
  explicit OptionLeafCollector(std::vector<OptionLeaf<T>>* out) : out_(out) {}

  template <class A>
  void Field(const std::string& name, A access, const std::string& doc) {
    using F = FieldType<T, A>;
    using Codec = OptionCodec<F>;
    OptionLeaf<T> leaf;
    leaf.path = name;
    leaf.doc = doc;
    leaf.kind = Codec::kKind;
    leaf.choices = Codec::Choices();
    leaf.get = [access](const T& o) {
      return Codec::ToJson(std::invoke(access, o));
    };
    leaf.set = [access](T* o, const nlohmann::json& v) {
      Codec::FromJson(v, &std::invoke(access, *o));
    };
    out_->push_back(std::move(leaf));
  }

  /// The fields of a member that has its own Visit, under "name." (flat
  /// when `name` is empty).
  template <class A>
  void Nested(const std::string& name, A access, const std::string& = "") {
    using S = FieldType<T, A>;
    for (const auto& inner : OptionLeaves<S>()) {
      OptionLeaf<T> leaf;
      leaf.path = name.empty() ? inner.path : name + "." + inner.path;
      leaf.doc = inner.doc;
      leaf.kind = inner.kind;
      leaf.choices = inner.choices;
      leaf.get = [access, get = inner.get](const T& o) {
        return get(std::invoke(access, o));
      };
      leaf.set = [access, set = inner.set](T* o, const nlohmann::json& v) {
        set(&std::invoke(access, *o), v);
      };
      out_->push_back(std::move(leaf));
    }
  }

 private:
  std::vector<OptionLeaf<T>>* out_;
};

/// Every leaf of T in Visit order (built once; thread-safe).
template <class T>
const std::vector<OptionLeaf<T>>& OptionLeaves() {
  static const std::vector<OptionLeaf<T>>* leaves = [] {
    auto* v = new std::vector<OptionLeaf<T>>();
    OptionLeafCollector<T> collector(v);
    T::Visit(collector);
    return v;
  }();
  return *leaves;
}

/// The dotted paths of every leaf of T.
template <class T>
std::vector<std::string> OptionPaths() {
  std::vector<std::string> out;
  for (const auto& l : OptionLeaves<T>()) out.push_back(l.path);
  return out;
}

/// The leaf of T at `path`, or nullptr.
template <class T>
const OptionLeaf<T>* FindOptionLeaf(const std::string& path) {
  for (const auto& l : OptionLeaves<T>())
    if (l.path == path) return &l;
  return nullptr;
}

/// A short type name for help and docs: "int", "float", "bool", "string",
/// "a|b|c", "int list", ...
template <class T>
std::string OptionTypeName(const OptionLeaf<T>& leaf) {
  switch (leaf.kind) {
    case OptionKind::kBool:
      return "bool";
    case OptionKind::kInt:
      return "int";
    case OptionKind::kFloat:
      return "float";
    case OptionKind::kString:
      return "string";
    case OptionKind::kEnum: {
      std::string s;
      for (const auto& c : leaf.choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
    case OptionKind::kIntList:
      return "int list";
    case OptionKind::kFloatList:
      return "float list";
    case OptionKind::kStringList:
      return "string list";
  }
  return "?";
}

/// A value as text, as a flag takes it ("12", "true", "square", "1,2,3").
inline std::string OptionJsonToText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + OptionJsonToText(x);
    return s;
  }
  return v.dump();
}

/// Text from a flag or a YAML scalar as the JSON value of a field of `kind`:
/// numbers and true/false parsed, lists split at commas ("[1, 2]" or "1,2").
/// Text that does not parse stays a string, so that the field's own check
/// reports it.
inline nlohmann::json OptionTextToJson(OptionKind kind, const std::string& t) {
  auto scalar = [](OptionKind k, const std::string& s) -> nlohmann::json {
    if (k == OptionKind::kString || k == OptionKind::kEnum) return s;
    if (k == OptionKind::kBool) {
      if (s == "true" || s == "1" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "0" || s == "no" || s == "off") return false;
      return s;
    }
    nlohmann::json v;
    try {
      v = nlohmann::json::parse(s);
    } catch (const nlohmann::json::exception&) {  // incl. 8e888
      return s;
    }
    return v.is_number() ? v : nlohmann::json(s);
  };
  OptionKind element;
  switch (kind) {
    case OptionKind::kIntList:
      element = OptionKind::kInt;
      break;
    case OptionKind::kFloatList:
      element = OptionKind::kFloat;
      break;
    case OptionKind::kStringList:
      element = OptionKind::kString;
      break;
    default:
      return scalar(kind, t);
  }
  std::string s = t;
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  s = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  if (s.size() >= 2 && s.front() == '[' && s.back() == ']')
    s = s.substr(1, s.size() - 2);
  nlohmann::json a = nlohmann::json::array();
  size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const size_t comma = s.find(',', start);
    std::string item = s.substr(
        start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto ib = item.find_first_not_of(" \t\"'");
    const auto ie = item.find_last_not_of(" \t\"'");
    item = ib == std::string::npos ? "" : item.substr(ib, ie - ib + 1);
    a.push_back(scalar(element, item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return a;
}

}  // namespace artis::util
