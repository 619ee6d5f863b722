#include "app_util.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "artis/deep/cnn_frame_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"
#include "artis/util/check.h"
#include "artis/util/nearest.h"
#include "artis/util/options_cli.h"
#include "artis/util/options_yaml.h"
#include "artis/util/string.h"
#include "artis/util/version.h"

namespace artis::apps {
namespace {

std::string JsonScalarToString(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

// Nested JSON objects become dotted keys: {"fhdof": {"search": {"ds": 12}}}
// sets --fhdof.search.ds.
void Flatten(const nlohmann::json& j,
             const std::string& prefix,
             std::vector<CLI::ConfigItem>* items) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name =
        prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      Flatten(*it, name, items);
      continue;
    }
    CLI::ConfigItem item;
    item.name = name;
    if (it->is_array()) {
      for (const auto& v : *it) item.inputs.push_back(JsonScalarToString(v));
    } else {
      item.inputs.push_back(JsonScalarToString(*it));
    }
    items->push_back(item);
  }
}

// Nested YAML maps become dotted keys; sequences several inputs. `lines`
// gets each item's line (1-based).
void FlattenYaml(const YAML::Node& node,
                 const std::string& prefix,
                 std::vector<CLI::ConfigItem>* items,
                 std::vector<int>* lines) {
  for (const auto& kv : node) {
    const std::string name = prefix.empty()
                                 ? kv.first.as<std::string>()
                                 : prefix + "." + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      FlattenYaml(kv.second, name, items, lines);
      continue;
    }
    CLI::ConfigItem item;
    item.name = name;
    if (kv.second.IsSequence()) {
      for (const auto& v : kv.second)
        item.inputs.push_back(v.as<std::string>());
    } else if (!kv.second.IsNull()) {
      item.inputs.push_back(kv.second.as<std::string>());
    }
    items->push_back(item);
    lines->push_back(kv.first.Mark().line + 1);
  }
}

// CLI11 config reader for JSON objects and flat YAML ("key: value") files.
// Unknown keys are errors naming the file, the key and the nearest valid key
// (--matcher-json rejects unknown keys too); syntax errors name the file and
// line.
class JsonYamlConfig : public CLI::Config {
 public:
  explicit JsonYamlConfig(const CLI::App* app) : app_(app) {}

  std::string to_config(const CLI::App* app,
                        bool default_also,
                        bool,
                        std::string) const override {
    nlohmann::json j = nlohmann::json::object();
    for (const CLI::Option* opt : app->get_options()) {
      if (opt->get_lnames().empty() || !opt->get_configurable()) continue;
      const std::string name = opt->get_lnames()[0];
      if (name == "config" || name == "print-config") continue;
      if (opt->count() > 0) {
        const auto& r = opt->results();
        if (r.size() > 1) {
          nlohmann::json a = nlohmann::json::array();
          for (const auto& x : r) a.push_back(TypedValue(x));
          j[name] = a;
        } else {
          j[name] = TypedValue(r.empty() ? "" : r.front());
        }
      } else if (default_also && !opt->get_default_str().empty()) {
        j[name] = TypedValue(opt->get_default_str());
      }
    }
    // Values may hold any bytes (a YAML config is not checked for UTF-8);
    // replace invalid UTF-8 instead of throwing (found by fuzz_config).
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
           "\n";
  }

  // A JSON scalar as the text a flag takes.
  static std::string ScalarText(const nlohmann::json& v) {
    return JsonScalarToString(v);
  }

  // "12" -> 12, "true" -> true, other text stays a string.
  static nlohmann::json TypedValue(const std::string& text) {
    if (text == "true") return true;
    if (text == "false") return false;
    try {
      const nlohmann::json v = nlohmann::json::parse(text);
      if (v.is_number()) return v;
    } catch (const nlohmann::json::exception&) {
    }
    return text;
  }

  // A list given to a flag that takes one value becomes "a,b" (the text
  // form of list options).
  void JoinLists(std::vector<CLI::ConfigItem>* items) const {
    for (auto& item : *items) {
      if (item.inputs.size() < 2) continue;
      const CLI::Option* opt = app_->get_option_no_throw("--" + item.name);
      if (opt == nullptr || opt->get_items_expected_max() > 1) continue;
      std::string joined;
      for (const auto& x : item.inputs)
        joined += (joined.empty() ? "" : ",") + x;
      item.inputs = {joined};
    }
  }

  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    std::stringstream ss;
    ss << input.rdbuf();
    const std::string text = ss.str();
    std::vector<CLI::ConfigItem> items;
    const std::string file = ConfigFileName();
    const std::string first = Trim(text).substr(0, 1);
    if (first == "{" || first == "[") {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text);
      } catch (const nlohmann::json::exception& e) {
        // parse_error, and out_of_range for numbers such as 8e888.
        throw CLI::ConversionError(
            "config file " + file +
            " is not valid JSON: " + std::string(e.what()));
      }
      if (!j.is_object()) {
        throw CLI::ConversionError("config file " + file +
                                   " must hold a JSON object");
      }
      Flatten(j, "", &items);
      for (const auto& item : items) CheckKnown(file, item.name, "");
      JoinLists(&items);
      CheckValues(file, items);
      return items;
    }
    // YAML (yaml-cpp): nested maps become dotted keys, like JSON objects.
    YAML::Node root;
    std::vector<int> lines;
    try {
      root = util::ParseYaml(text, "config file " + file);
      if (root.IsNull()) return items;
      if (!root.IsMap()) {
        throw CLI::ConversionError("config file " + file +
                                   " must hold a YAML mapping");
      }
      FlattenYaml(root, "", &items, &lines);
    } catch (const std::invalid_argument& e) {
      throw CLI::ConversionError(e.what());
    } catch (const YAML::Exception& e) {  // e.g. a key that is a list
      throw CLI::ConversionError("config file " + file + " line " +
                                 std::to_string(e.mark.line + 1) + ": " +
                                 e.msg);
    }
    for (size_t i = 0; i < items.size(); ++i) {
      CheckKnown(file, items[i].name, " line " + std::to_string(lines[i]));
    }
    JoinLists(&items);
    CheckValues(file, items);
    return items;
  }

 private:
  std::string ConfigFileName() const {
    const CLI::Option* opt = app_->get_config_ptr();
    if (opt == nullptr || opt->count() == 0) return "(config)";
    return opt->results().back();
  }

  // Throws when `key` is no long option name of the app, or when its
  // options' own check (util::kOptionValidatorName) rejects the value.
  void CheckKnown(const std::string& file,
                  const std::string& key,
                  const std::string& where) const {
    const CLI::Option* opt = app_->get_option_no_throw("--" + key);
    if (opt == nullptr) {
      std::vector<std::string> names;
      for (const CLI::Option* o : app_->get_options()) {
        for (const auto& name : o->get_lnames()) {
          if (name != "config" && name != "help") names.push_back(name);
        }
      }
      throw CLI::ConversionError("config file " + file + where +
                                 ": unknown key '" + key + "'" +
                                 util::DidYouMean(key, names));
    }
  }

  // Runs the options check of every item's flag on its value.
  void CheckValues(const std::string& file,
                   const std::vector<CLI::ConfigItem>& items) const {
    for (const auto& item : items) {
      auto* opt =
          const_cast<CLI::Option*>(app_->get_option_no_throw("--" + item.name));
      if (opt == nullptr) continue;
      CLI::Validator* check = nullptr;
      try {
        check = opt->get_validator(util::kOptionValidatorName);
      } catch (const CLI::OptionNotFound&) {
        continue;
      }
      for (auto value : item.inputs) {
        const std::string error = (*check)(value);
        if (!error.empty()) {
          throw CLI::ConversionError("config file " + file + ": key '" +
                                     item.name + "': " + error);
        }
      }
    }
  }

  const CLI::App* app_;
};

}  // namespace

void AddVersionFlag(CLI::App* app) {
  app->set_version_flag(
      "--version", std::string(Version()), "Print the version and exit");
}

int ParseErrorExit(const CLI::App& app, const CLI::ParseError& error) {
  if (app.exit(error) == 0) return 0;
  return dynamic_cast<const CLI::FileError*>(&error) != nullptr ? 3 : 2;
}

int RunGuarded(const std::string& app_name, const std::function<int()>& body) {
  try {
    // The "cnn" frame features live in the deep module, above features.
    deep::RegisterCnnFrameFeatures();
    // The "hands" frame features (MediaPipe Hands) live in the hands module.
    hands::RegisterHandFrameFeatures();
    return body();
  } catch (const CLI::ParseError& e) {
    // Only reached when a command rethrows parse errors; normally CLI11_PARSE
    // handles them.
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return e.get_exit_code() == 0 ? 0 : 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return 3;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return 1;
  }
}

namespace {
namespace fs = std::filesystem;

bool IsTxt(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".txt";
}

// `input` and, for a clip list, every clip it names (recursively, bounded
// like VideoSource::Open); unreadable lists are left for the reader to
// report.
void AddInputFiles(const std::string& input,
                   int depth,
                   std::vector<std::string>* files) {
  files->push_back(input);
  std::error_code ec;
  if (depth >= io::kMaxClipListDepth || !fs::is_regular_file(input, ec) ||
      !IsTxt(input)) {
    return;
  }
  std::vector<std::string> clips;
  try {
    clips = io::ReadClipList(input);
  } catch (const std::exception&) {
    return;
  }
  for (const auto& c : clips) AddInputFiles(c, depth + 1, files);
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    return !ec && same;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ec && ca == cb;
}

}  // namespace

void RefuseOutputsOverInputs(const std::vector<OutputPath>& outputs,
                             const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    if (!in.empty()) AddInputFiles(in, 0, &files);
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const auto& in : files) {
      if (SameFile(out.path, in)) {
        throw std::invalid_argument(
            out.flag + " " + out.path + " is the input " + in +
            " (same file): refusing to overwrite an input");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (!outputs[j].path.empty() && SameFile(out.path, outputs[j].path)) {
        throw std::invalid_argument(out.flag + " " + out.path + " and " +
                                    outputs[j].flag + " " + outputs[j].path +
                                    " name the same file");
      }
    }
  }
}

void RefuseOutputInside(const std::string& flag,
                        const std::string& out,
                        const std::string& dir,
                        const std::string& what) {
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(fs::absolute(out, ec), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec || d.empty()) return;
  // Is d a prefix of o, component by component?
  auto oi = o.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++oi) {
    if (di->empty()) continue;  // trailing separator
    if (oi == o.end() || *oi != *di) return;
  }
  throw std::invalid_argument(flag + " " + out + " lies inside " + what + " " +
                              dir +
                              ": its files would be read back as input; "
                              "choose a folder outside it");
}

void CheckFolderCreatable(const std::string& flag, const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  while (!p.empty()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) {
        throw IoError(flag + " " + dir + ": cannot create the folder, " +
                      p.string() + " is a file");
      }
      return;
    }
    if (p == p.parent_path()) return;
    p = p.parent_path();
  }
}

void AddConfigFileOption(CLI::App* app) {
  app->config_formatter(std::make_shared<JsonYamlConfig>(app));
  app->set_config("--config",
                  "",
                  "Read options from a JSON or YAML file (keys = long flag "
                  "names, nested or dotted); unknown keys are errors");
  // --print-config[=json|yaml]: the effective configuration (every option,
  // given or default), which --config reads back to reproduce the run.
  auto format = std::make_shared<std::string>();
  CLI::Option* print = app->add_flag(
      "--print-config{json}",
      *format,
      "Print the effective configuration and exit: JSON (default) or YAML "
      "(--print-config=yaml); pass it back with --config");
  print->configurable(false)->check(CLI::IsMember({"json", "yaml"}));
  app->final_callback([app, print, format] {
    if (print->count() == 0) return;
    const std::string json = app->config_to_str(true, false);
    std::fputs(
        *format == "yaml" ? ConfigJsonToYaml(json).c_str() : json.c_str(),
        stdout);
    throw CLI::Success();
  });
}

std::string ConfigJsonToYaml(const std::string& json_text) {
  const nlohmann::json j = nlohmann::json::parse(json_text);
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out << YAML::Key << it.key() << YAML::Value;
    if (it->is_array()) {
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& x : *it) out << JsonYamlConfig::ScalarText(x);
      out << YAML::EndSeq;
    } else {
      out << JsonYamlConfig::ScalarText(*it);
    }
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

bool HandleListMethods(CLI::App* app, int argc, char** argv) {
  app->add_flag("--list-methods",
                "Print the methods, one a line (name, description), and exit");
  bool wanted = false;
  for (int i = 1; i < argc; ++i)
    wanted |= std::string(argv[i]) == "--list-methods";
  if (!wanted) return false;
  for (const auto method : matching::AllMatchMethods()) {
    std::printf("%s\t%s\n",
                matching::MatchMethodToString(method).c_str(),
                matching::MatchMethodDescription(method).c_str());
  }
  return true;
}

}  // namespace artis::apps
