#pragma once

// YAML (yaml-cpp) for options structs with a Visit and for the apps' config
// files: a YAML document becomes the JSON that options_json.h reads strictly
// (unknown keys, wrong types and bad enum names are errors naming `what`, the
// key and the nearest valid key). YAML scalars are untyped: each is read by
// the type of the field it lands on ("12" for an int, "inf" for a float).

#include <yaml-cpp/yaml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "artis/util/options_json.h"

namespace artis::util {

/// A YAML node as JSON: maps as objects, sequences as arrays, scalars as
/// strings, null as null.
inline nlohmann::json YamlToJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& kv : node)
        j[kv.first.as<std::string>()] = YamlToJson(kv.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& x : node) j.push_back(YamlToJson(x));
      return j;
    }
    case YAML::NodeType::Scalar:
      return node.as<std::string>();
    default:
      return nullptr;
  }
}

/// Parses YAML text; a syntax error names `what` and the line.
inline YAML::Node ParseYaml(const std::string& text, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(what + " line " +
                                std::to_string(e.mark.line + 1) +
                                ": not valid YAML: " + e.msg);
  }
}

namespace internal {

// Text scalars (from YAML) read by the kind of their field.
template <class T>
nlohmann::json TypeYamlScalars(const nlohmann::json& j,
                               const std::string& prefix) {
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path =
        prefix.empty() ? it.key() : prefix + "." + it.key();
    const OptionLeaf<T>* leaf = FindOptionLeaf<T>(path);
    if (leaf != nullptr && (it->is_string() || it->is_array())) {
      out[it.key()] = OptionTextToJson(leaf->kind, OptionJsonToText(*it));
    } else if (it->is_object()) {
      out[it.key()] = TypeYamlScalars<T>(*it, path);
    } else {
      out[it.key()] = *it;
    }
  }
  return out;
}

}  // namespace internal

/// Applies a YAML mapping (nested or dotted keys) onto `options`.
template <class T>
void ApplyOptionsYaml(const std::string& text,
                      T* options,
                      const std::string& what) {
  const YAML::Node node = ParseYaml(text, what);
  nlohmann::json j = YamlToJson(node);
  if (j.is_null()) j = nlohmann::json::object();
  ApplyOptionsJson(internal::TypeYamlScalars<T>(j, ""), options, what);
}

/// The YAML of every option (nested, block style).
template <class T>
std::string OptionsToYaml(const T& options) {
  YAML::Emitter out;
  std::function<void(const nlohmann::json&)> emit =
      [&](const nlohmann::json& j) {
        if (j.is_object()) {
          out << YAML::BeginMap;
          for (auto it = j.begin(); it != j.end(); ++it) {
            out << YAML::Key << it.key() << YAML::Value;
            emit(*it);
          }
          out << YAML::EndMap;
        } else if (j.is_array()) {
          out << YAML::Flow << YAML::BeginSeq;
          for (const auto& x : j) emit(x);
          out << YAML::EndSeq;
        } else {
          out << OptionJsonToText(j);
        }
      };
  emit(OptionsToJson(options));
  return std::string(out.c_str()) + "\n";
}

}  // namespace artis::util
