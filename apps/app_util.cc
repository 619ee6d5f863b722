#include "app_util.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "artis/deep/cnn_frame_features.h"
#include "artis/matching/matcher.h"
#include "artis/util/check.h"
#include "artis/util/string.h"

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

// CLI11 config reader for JSON objects and flat YAML ("key: value") files.
class JsonYamlConfig : public CLI::Config {
 public:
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
    return j.dump(2) + "\n";
  }

  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    std::stringstream ss;
    ss << input.rdbuf();
    const std::string text = ss.str();
    std::vector<CLI::ConfigItem> items;
    const std::string first = Trim(text).substr(0, 1);
    if (first == "{") {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text);
      } catch (const nlohmann::json::parse_error& e) {
        throw CLI::ConversionError("config file is not valid JSON: " +
                                   std::string(e.what()));
      }
      if (!j.is_object()) {
        throw CLI::ConversionError("config file must hold a JSON object");
      }
      Flatten(j, "", &items);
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
        throw CLI::ConversionError("config line " + std::to_string(lineno) +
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
      items.push_back(item);
    }
    return items;
  }
};

}  // namespace

int RunGuarded(const std::string& app_name, const std::function<int()>& body) {
  try {
    // The "cnn" frame features live in the deep module, above features.
    deep::RegisterCnnFrameFeatures();
    return body();
  } catch (const CLI::ParseError& e) {
    // Only reached when a command rethrows parse errors; normally CLI11_PARSE
    // handles them.
    std::fprintf(stderr, "%s: error: %s\n", app_name.c_str(), e.what());
    return e.get_exit_code() == 0 ? 0 : 2;
  } catch (const IoError& e) {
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

void AddConfigFileOption(CLI::App* app) {
  app->config_formatter(std::make_shared<JsonYamlConfig>());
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
