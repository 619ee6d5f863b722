// Fuzz target: the --config reader of the apps (apps/app_util.cc: a JSON
// object, nested objects as dotted keys, or the hand-written flat YAML
// "key: value" reader; the first non-blank character picks which). The
// input is read as the config file of a CLI11 app with options of every kind
// the apps use (string, int, double, flag, list, dotted names). Bad files
// must give a CLI11 ParseError (the apps turn it into exit code 2) or
// std::invalid_argument / IoError; an accepted file must also write back
// (--config's to_config) without failing.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/util/check.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = artis::fuzz::WriteInput("config.yaml", data, size);
  CLI::App app("fuzz");
  std::string method = "fhdof", out;
  int ds = 10;
  double fps = 0.0;
  bool json = false;
  std::vector<std::string> methods;
  app.add_option("--method", method);
  app.add_option("--out", out);
  app.add_option("--fhdof.search.ds", ds)->check(CLI::Range(1, 1000));
  app.add_option("--fps", fps);
  app.add_flag("--json", json);
  app.add_option("--methods", methods)->delimiter(',');
  artis::apps::AddConfigFileOption(&app);
  std::string arg0 = "fuzz", arg1 = "--config", arg2 = path;
  char* argv[] = {arg0.data(), arg1.data(), arg2.data()};
  try {
    app.parse(3, argv);
    (void)app.config_to_str(/*default_also=*/true, /*write_description=*/false);
  } catch (const CLI::ParseError&) {
  } catch (const std::invalid_argument&) {
  } catch (const artis::IoError&) {
  }
  return 0;
}
