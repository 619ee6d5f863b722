#pragma once

// JSON of any options struct with a Visit (options_visit.h): nested objects
// along the dotted paths ({"search": {"ds": 10}}), enums by name, infinite
// floats as "inf" / "-inf". Reading is strict: an unknown key, a wrongly
// typed value or an unknown enum name throws std::invalid_argument naming
// `what` (the file or the options), the key and the nearest valid key. A
// dotted key ("search.ds": 12) is accepted in place of the nesting.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "artis/util/nearest.h"
#include "artis/util/options_visit.h"

namespace artis::util {

/// The nested JSON of every option of `options`.
template <class T>
nlohmann::json OptionsToJson(const T& options) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& leaf : OptionLeaves<T>()) {
    std::string pointer = "/" + leaf.path;
    for (char& c : pointer) c = c == '.' ? '/' : c;
    j[nlohmann::json::json_pointer(pointer)] = leaf.get(options);
  }
  return j;
}

/// The flat JSON of every option: {"search.ds": 10, ...}.
template <class T>
nlohmann::json OptionsToFlatJson(const T& options) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& leaf : OptionLeaves<T>()) j[leaf.path] = leaf.get(options);
  return j;
}

/// The leaf at `path`; throws std::invalid_argument "<what>: unknown key
/// 'path' (did you mean 'x'?)" when there is none.
template <class T>
const OptionLeaf<T>& GetOptionLeaf(const std::string& path,
                                   const std::string& what) {
  const OptionLeaf<T>* leaf = FindOptionLeaf<T>(path);
  if (leaf == nullptr) {
    throw std::invalid_argument(what + ": unknown key '" + path + "'" +
                                DidYouMean(path, OptionPaths<T>()));
  }
  return *leaf;
}

/// Sets the leaf `path` from a JSON value; throws std::invalid_argument
/// "<what>: unknown key 'path' (did you mean 'x'?)" or "<what>: path =
/// value: expected ...".
template <class T>
void SetOptionJson(const std::string& path,
                   const nlohmann::json& value,
                   T* options,
                   const std::string& what) {
  const OptionLeaf<T>& leaf = GetOptionLeaf<T>(path, what);
  try {
    leaf.set(options, value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        what + ": " + path + " = " +
        value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
        ": " + e.what());
  }
}

/// Sets the leaf `path` from text as a flag gives it ("12", "square", "inf",
/// "1,2").
template <class T>
void SetOptionText(const std::string& path,
                   const std::string& text,
                   T* options,
                   const std::string& what) {
  const OptionLeaf<T>& leaf = GetOptionLeaf<T>(path, what);
  SetOptionJson(path, OptionTextToJson(leaf.kind, text), options, what);
}

namespace internal {

template <class T>
bool IsOptionGroup(const std::string& path) {
  for (const auto& leaf : OptionLeaves<T>())
    if (leaf.path.rfind(path + ".", 0) == 0) return true;
  return false;
}

template <class T>
void ApplyOptionsObject(const nlohmann::json& j,
                        const std::string& prefix,
                        T* options,
                        const std::string& what) {
  if (!j.is_object()) {
    throw std::invalid_argument(
        what + (prefix.empty() ? "" : ": key '" + prefix + "'") +
        " must be an object, got " +
        j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path =
        prefix.empty() ? it.key() : prefix + "." + it.key();
    if (FindOptionLeaf<T>(path) != nullptr) {
      SetOptionJson(path, *it, options, what);
    } else if (it->is_object() && IsOptionGroup<T>(path)) {
      ApplyOptionsObject(*it, path, options, what);
    } else {
      SetOptionJson(path, *it, options, what);  // throws: unknown key
    }
  }
}

}  // namespace internal

/// Applies a JSON object (complete or partial, nested or dotted) onto
/// `options`; on error `options` is unchanged.
template <class T>
void ApplyOptionsJson(const nlohmann::json& j,
                      T* options,
                      const std::string& what) {
  T updated = *options;
  internal::ApplyOptionsObject(j, "", &updated, what);
  *options = updated;
}

/// Same from JSON text; invalid JSON is an error naming `what`.
template <class T>
void ApplyOptionsJsonText(const std::string& text,
                          T* options,
                          const std::string& what) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.empty() ? std::string("{}") : text);
  } catch (const nlohmann::json::exception& e) {  // incl. 8e888
    throw std::invalid_argument(what + " is not valid JSON: " + e.what());
  }
  ApplyOptionsJson(j, options, what);
}

}  // namespace artis::util
