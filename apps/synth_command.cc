// artis_synth: render synthetic assembly-task videos with exact ground truth.
#include <cctype>
#include <cstdio>
#include <string>

#include "app_util.h"
#include "artis/synth/synthetic_task.h"
#include "artis/util/check.h"
#include "commands.h"

namespace artis::apps {

int RunSynth(int argc, char** argv) {
  CLI::App app{
      "Render synthetic assembly-task videos (dataset format: <task>/<run>.mp4 "
      "+ <run>.csv, "
      "actions.txt, <run>.align.csv ground-truth alignment to run00)",
      "artis_synth"};
  synth::SyntheticTaskOptions o;
  std::string out_dir = "synthetic";
  std::string size;
  bool list_tasks = false;
  bool quiet = false;
  app.add_option(
         "--task", o.task, "Task: kallax, lack_side, lack_coffee, lack_tv")
      ->capture_default_str();
  app.add_option("--runs", o.runs, "Number of runs (run00 is the reference)")
      ->capture_default_str();
  app.add_option("--size",
                 size,
                 "Frame size WxH (even, up to 1920x1080; default 320x180)");
  app.add_option("--seed", o.seed, "Random seed")->capture_default_str();
  app.add_option("--out",
                 out_dir,
                 "Output folder; the task folder <out>/<task> is created")
      ->capture_default_str();
  app.add_option("--fps", o.fps, "Frames per second")->capture_default_str();
  app.add_option("--persons",
                 o.persons,
                 "Distinct persons (run i by person i % persons)")
      ->capture_default_str();
  app.add_option(
         "--min-step-frames", o.min_step_frames, "Shortest nominal step")
      ->capture_default_str();
  app.add_option("--max-step-frames", o.max_step_frames, "Longest nominal step")
      ->capture_default_str();
  app.add_option(
         "--min-gap-frames", o.min_gap_frames, "Shortest unlabelled idle gap")
      ->capture_default_str();
  app.add_option(
         "--max-gap-frames", o.max_gap_frames, "Longest unlabelled idle gap")
      ->capture_default_str();
  app.add_option("--noise", o.noise, "Largest sensor noise std (grey levels)")
      ->capture_default_str();
  app.add_option("--codec", o.codec, "FourCC: mp4v (.mp4) or MJPG (.avi)")
      ->capture_default_str();
  app.add_flag(
      "--random-orders", o.random_orders, "Draw macro orders at random");
  app.add_flag("--list-tasks",
               list_tasks,
               "List the tasks, their actions and macro orders");
  app.add_flag(
      "-q,--quiet",
      quiet,
      "No progress and no informational lines (errors still go to stderr)");
  AddConfigFileOption(&app);
  AddVersionFlag(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ParseErrorExit(app, e);
  }

  return RunGuarded("artis_synth", [&]() {
    if (list_tasks) {
      for (const auto& name : synth::SyntheticTaskNames()) {
        const synth::TaskSpec t = synth::GetTaskSpec(name);
        std::printf("%s: %s\n", t.name.c_str(), t.description.c_str());
        for (const auto& a : t.actions) {
          std::printf("  action %-20s (%s)\n",
                      a.name.c_str(),
                      synth::MotionName(a.motion));
        }
        for (size_t k = 0; k < t.macro_orders.size(); ++k) {
          std::printf("  order %zu:", k);
          for (int s : t.macro_orders[k])
            std::printf(" [%s]", t.steps[s].label.c_str());
          std::printf("\n");
        }
      }
      return 0;
    }
    if (!size.empty()) {
      const auto x = size.find_first_of("xX");
      ARTIS_THROW_CHECK(x != std::string::npos,
                        "--size must be WxH, got \"" << size << "\"");
      // Whole-string integers: "320x180abc" or "320x" are errors.
      auto whole_int = [&](const std::string& text, int* value) {
        size_t used = 0;
        try {
          *value = std::stoi(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (text.empty() || used != text.size() ||
            !std::isdigit(static_cast<unsigned char>(text[0]))) {
          throw std::invalid_argument(
              "--size must be WxH with integers, got \"" + size + "\"");
        }
      };
      whole_int(size.substr(0, x), &o.width);
      whole_int(size.substr(x + 1), &o.height);
    }
    CheckFolderCreatable("--out", out_dir);
    const synth::SyntheticDataset ds =
        synth::GenerateTaskDataset(o, out_dir, !quiet);
    if (!quiet) std::printf("%s", ds.Report().c_str());
    return 0;
  });
}

}  // namespace artis::apps
