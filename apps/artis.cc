// `artis <command> [args]`: dispatches to the same functions as
// artis_<command>.
#include <cstdio>
#include <cstring>
#include <string>

#include "artis/util/version.h"
#include "commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* help;
};

const Command kCommands[] = {
#ifdef ARTIS_COMMAND_SYNTH
    {"synth",
     artis::apps::RunSynth,
     "render synthetic task videos with ground truth"},
#endif
#ifdef ARTIS_COMMAND_FEATURES
    {"features",
     artis::apps::RunFeatures,
     "extract per-frame features into HDF5"},
#endif
#ifdef ARTIS_COMMAND_MATCH
    {"match", artis::apps::RunMatch, "align an observation with a reference"},
#endif
#ifdef ARTIS_COMMAND_EVAL
    {"eval", artis::apps::RunEval, "evaluate matchers over task datasets"},
#endif
#ifdef ARTIS_COMMAND_ONLINE
    {"online",
     artis::apps::RunOnline,
     "on-line recognition of the current/next action"},
#endif
#ifdef ARTIS_COMMAND_HANDS
    {"hands", artis::apps::RunHands, "track hands (21 landmarks) in a video"},
#endif
};

void PrintUsage() {
  std::printf(
      "ARTiS %s\nusage: artis <command> [options]   (artis <command> "
      "--help)\n\ncommands:\n",
      artis::Version());
  for (const auto& c : kCommands) std::printf("  %-10s %s\n", c.name, c.help);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "--help") == 0) {
    PrintUsage();
    return argc < 2 ? 2 : 0;  // README: 2 = bad options
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::printf("%s\n", artis::Version());
    return 0;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "artis: unknown command '%s'\n", argv[1]);
  PrintUsage();
  return 2;
}
