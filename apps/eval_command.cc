// artis_eval DATASET [--methods fhdof,tpdf,seqslam] [--pairs
// all|first-as-reference]
//            --out DIR [--cache DIR] [--figures N] [matcher and feature
//            options]
//
// Evaluates matchers on a dataset (one folder per task) as the paper does:
// features once per run (cached HDF5), every pair of runs of a task matched,
// class-coverage and frame-based metrics per pair (DIR/pairs.csv), the
// Table II analogue (DIR/summary.csv, DIR/summary.md), step accuracy,
// next-step announcements, per-class scores (DIR/classes.csv), P/R curves and
// Fig. 3-style match plots, always beside the two trivial baselines (linear
// time warp, random alignment). A rerun reuses cached features and finished
// pairs.
// A thin app: flags -> pipeline::EvaluateOptions -> pipeline::EvaluateDataset
// (see artis/pipeline/evaluate_dataset.h for the files and rules).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/pipeline/evaluate_dataset.h"
#include "artis/util/atomic_file.h"
#include "artis/util/options_cli.h"
#include "commands.h"
#include "feature_flags.h"
#include "matcher_flags.h"

namespace artis::apps {

int RunEval(int argc, char** argv) {
  return RunGuarded("artis_eval", [&]() -> int {
    CLI::App app{
        "Evaluate matchers on a dataset of task folders (class-coverage and "
        "frame-based P/R/F1, Table II analogue, P/R curves, match plots)",
        "artis_eval"};
    pipeline::EvaluateOptions o;
    std::string seqslam_features, cnn_features;
    std::string matcher_json;
    bool no_progress = false, quiet = false;

    app.add_option("DATASET", o.dataset, "Dataset root or one task folder")
        ->required();
    // Every option of the evaluation by its path (--eval.coverage.
    // fixed_threshold), from EvaluateOptions' description; the short names
    // of earlier versions stay. Features, video, pipeline and matcher: their
    // own flags below (--features.*, --video.*, --pipeline.*, --fhdof.*).
    const std::vector<util::OptionFlag> eval_flags = util::AddOptionFlags(
        &app,
        &o,
        "eval.",
        "Evaluation",
        {"dataset", "features.", "video.", "pipeline.", "matcher."},
        {{"out_dir", "--out,-o"},
         {"cache_dir", "--cache"},
         {"methods", "--methods"},
         {"pairs", "--pairs"},
         {"figures", "--figures"},
         {"coverage.fixed_threshold", "--fixed-threshold"},
         {"coverage.area_mode", "--area-mode"},
         {"frames.frame_tolerance", "--frame-tolerance"},
         {"frames.count_unmatchable_frames", "--count-unmatchable-frames"},
         {"random_baseline.seeds", "--random-seeds"},
         {"calibration.high_confidence", "--high-confidence"}});
    for (const auto& f : eval_flags)
      if (f.path == "out_dir") f.option->required();
    bool online_flag = false;
    app.add_flag(
        "--online",
        online_flag,
        "Also run each pair through the on-line recognizer and report its "
        "anticipation metrics (current-action accuracy, next action announced "
        "before each transition, frames early) in pairs.csv (= --eval.online "
        "true); with --track.fixed_lag L > 0 also the track method's lagged "
        "step (online_lagged_accuracy)");
    app.add_option("--seqslam-features",
                   seqslam_features,
                   "SeqSLAM descriptor options as a JSON object, over "
                   "--features.seqslam.*")
        ->group("Features");
    app.add_option("--cnn-features",
                   cnn_features,
                   "CNN (TPDF) frame-feature options as a JSON object, over "
                   "--cnn-preset and --features.cnn.*, e.g. "
                   "{\"model_path\": \"efficientnet_lite0.onnx\"}")
        ->group("Features");
    app.add_option("--matcher-json",
                   matcher_json,
                   "Matcher options file (nested JSON as "
                   "matching/matcher_options_json.h); flags override it")
        ->group("Matcher");
    // Every feature option (--features.fhdof.flow_width 0 = the paper's
    // full resolution), the video source and pipeline; every matcher option
    // by its dotted path (--fhdof.search.ds).
    FeatureFlags features;
    features.Add(&app);
    MatcherFlags matcher;
    matcher.Add(&app);
    app.add_flag("--no-progress", no_progress, "Do not print progress");
    app.add_flag(
        "-q,--quiet",
        quiet,
        "No progress and no informational lines (errors still go to stderr)");
    AddConfigFileOption(&app);
    AddVersionFlag(&app);
    if (HandleListMethods(&app, argc, argv)) return 0;
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return ParseErrorExit(app, e);
    }

    RefuseOutputInside("--out", o.out_dir, o.dataset, "the dataset");
    CheckFolderCreatable("--out", o.out_dir);
    if (!o.cache_dir.empty()) CheckFolderCreatable("--cache", o.cache_dir);

    // Each matcher's features take their options from the typed flags
    // (a stack's blocks too); a flat JSON for one method has no meaning
    // when several run.
    if (features.feature_options != "{}") {
      throw std::invalid_argument(
          "--feature-options = " + features.feature_options +
          ": artis_eval takes the typed --features.<method>.* flags (and "
          "--seqslam-features, --cnn-features), not --feature-options");
    }
    o.features = features.Typed();
    o.video = features.source;
    o.pipeline = features.pipeline;
    if (!seqslam_features.empty()) {
      util::ApplyOptionsJsonText(
          seqslam_features, &o.features.seqslam, "--seqslam-features");
    }
    if (!cnn_features.empty()) {
      util::ApplyOptionsJsonText(
          cnn_features, &o.features.cnn, "--cnn-features");
    }
    if (!matcher_json.empty()) {
      matching::ApplyMatcherOptionsJson(ReadFileToString(matcher_json),
                                        &matcher.options);
    }
    matcher.Apply();
    o.matcher = matcher.options;
    o.progress = o.progress && !no_progress && !quiet;
    o.online = o.online || online_flag;

    const pipeline::EvaluationReport report = pipeline::EvaluateDataset(o);
    // summary.json also records the run in this app's own form (what
    // --print-config prints; pass it back with --config), beside the
    // library's (EvaluateOptions' JSON, which Python reads back).
    const std::filesystem::path summary =
        std::filesystem::path(o.out_dir) / "summary.json";
    nlohmann::json s = nlohmann::json::parse(ReadFileToString(summary));
    s["command_config"] = nlohmann::json::parse(app.config_to_str(true, false));
    WriteStringAtomically(
        summary,
        s.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    if (quiet) return 0;
    std::printf(
        "artis_eval: %d task(s), %d pairs: computed %d, reused %d pairs -> "
        "%s/summary.md\n",
        report.tasks,
        report.pairs_total,
        report.pairs_computed,
        report.pairs_reused,
        o.out_dir.c_str());
    for (const auto& s : report.summaries) {
      std::printf(
          "  %-16s %-8s P %.3f  R %.3f  F1 %.3f  (%d pairs)  frame F1 %.3f  "
          "step accuracy %.3f  next announced %.3f",
          s.task.c_str(),
          s.method.c_str(),
          s.coverage.at_fixed.precision,
          s.coverage.at_fixed.recall,
          s.coverage.at_fixed.f1,
          s.coverage.pairs,
          s.frame_f1,
          s.steps.accuracy,
          s.next_announced_rate);
      // The fixed-lag output (--track.fixed_lag L > 0 with --online; only
      // then, so a run without one prints the lines of before).
      if (s.fixed_lag > 0) {
        std::printf("  on-line %.3f  lagged (L %d) %.3f",
                    s.online_current_accuracy,
                    s.fixed_lag,
                    s.online_lagged_accuracy);
      }
      std::printf("\n");
    }
    return 0;
  });
}

}  // namespace artis::apps
