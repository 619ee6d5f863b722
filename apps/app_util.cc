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

// Levenshtein distance (for "did you mean").
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min(
          {row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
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
      if (opt->count() > 0) {
        j[name] = opt->as<std::string>();
      } else if (default_also && !opt->get_default_str().empty()) {
        j[name] = opt->get_default_str();
      }
    }
    // Values may hold any bytes (a YAML config is not checked for UTF-8);
    // replace invalid UTF-8 instead of throwing (found by fuzz_config).
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
           "\n";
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
      return items;
    }
    std::istringstream lines(text);
    std::string line;
    int lineno = 0;
    while (std::getline(lines, line)) {
      ++lineno;
      const std::string t = Trim(line.substr(0, line.find('#')));
      if (t.empty() || t == "---") continue;
      const auto colon = t.find(':');
      if (colon == std::string::npos) {
        throw CLI::ConversionError("config file " + file + " line " +
                                   std::to_string(lineno) +
                                   ": expected 'key: value', got '" + t + "'");
      }
      CLI::ConfigItem item;
      item.name = Trim(t.substr(0, colon));
      std::string value = Trim(t.substr(colon + 1));
      if (value.size() >= 2 &&
          (value.front() == '"' || value.front() == '\'') &&
          value.back() == value.front()) {
        value = value.substr(1, value.size() - 2);
      }
      item.inputs.push_back(value);
      CheckKnown(file, item.name, " line " + std::to_string(lineno));
      items.push_back(item);
    }
    return items;
  }

 private:
  std::string ConfigFileName() const {
    const CLI::Option* opt = app_->get_config_ptr();
    if (opt == nullptr || opt->count() == 0) return "(config)";
    return opt->results().back();
  }

  // Throws when `key` is no long option name of the app.
  void CheckKnown(const std::string& file,
                  const std::string& key,
                  const std::string& where) const {
    if (app_->get_option_no_throw("--" + key) != nullptr) return;
    std::string best;
    size_t best_distance = std::string::npos;
    for (const CLI::Option* opt : app_->get_options()) {
      for (const auto& name : opt->get_lnames()) {
        if (name == "config" || name == "help") continue;
        const size_t d = EditDistance(key, name);
        if (d < best_distance) {
          best_distance = d;
          best = name;
        }
      }
    }
    throw CLI::ConversionError(
        "config file " + file + where + ": unknown key '" + key + "'" +
        (best.empty() ? "" : " (did you mean '" + best + "'?)"));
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
  app->set_config(
      "--config",
      "",
      "Read options from a JSON or YAML file (keys = long flag names)");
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
