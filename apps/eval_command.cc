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
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/pipeline/evaluate_dataset.h"
#include "artis/util/atomic_file.h"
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
    std::string methods = "fhdof,tpdf,seqslam";
    std::string pairs = "all";
    std::string seqslam_features, cnn_features;
    std::string matcher_json;
    bool no_progress = false, quiet = false;
    std::string area_mode = eval::AreaModeName(o.coverage.area_mode);

    app.add_option("DATASET", o.dataset, "Dataset root or one task folder")
        ->required();
    app.add_option("--out,-o", o.out_dir, "Output folder")->required();
    app.add_option("--methods",
                   methods,
                   "Comma-separated matchers: fhdof, tpdf, seqslam, track")
        ->capture_default_str();
    app.add_option(
           "--pairs", pairs, "all (every ordered pair) or first-as-reference")
        ->capture_default_str();
    app.add_option(
        "--cache", o.cache_dir, "Feature cache folder (default OUT/cache)");
    app.add_flag(
        "--online",
        o.online,
        "Also run each pair through the on-line recognizer and report its "
        "anticipation metrics (current-action accuracy, next action announced "
        "before each transition, frames early) in pairs.csv");
    app.add_option("--figures",
                   o.figures,
                   "Match plots per task and method (first N pairs; -1 = all)")
        ->capture_default_str();
    app.add_option(
           "--fixed-threshold",
           o.coverage.fixed_threshold,
           "Class-coverage threshold of summary.csv (hit: coverage > it)")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option(
           "--area-mode", area_mode, "class-union (paper) or segment-pairs")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option("--frame-tolerance",
                   o.frames.frame_tolerance,
                   "Frames within which an aligned match counts as close")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option("--random-seeds",
                   o.random_baseline.seeds,
                   "Seeds the random-alignment baseline is averaged over "
                   "(counts summed; seeds 1..N)")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option("--high-confidence",
                   o.calibration.high_confidence,
                   "On-line calibration: the share of frames reported with "
                   "at least this confidence, and how many of them are right")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option(
           "--count-unmatchable-frames",
           o.frames.count_unmatchable_frames,
           "Frame recall also counts frames of actions the reference lacks")
        ->capture_default_str()
        ->group("Evaluation");
    app.add_option("--seqslam-features",
                   seqslam_features,
                   "SeqSLAM descriptor options as a flat JSON object")
        ->group("Features");
    app.add_option(
           "--cnn-features",
           cnn_features,
           "CNN (TPDF) frame-feature options as a flat JSON object, applied "
           "after --cnn-preset/--cnn-model/--cnn-layer, e.g. "
           "{\"model_path\": \"efficientnet_lite0.onnx\"}")
        ->group("Features");
    app.add_option("--matcher-json",
                   matcher_json,
                   "Matcher options file (nested JSON as "
                   "matching/matcher_options_json.h); flags override it")
        ->group("Matcher");
    // Every FHDOF feature option (--features.fhdof.flow_width 0 = the paper's
    // full resolution, --feature-options JSON for FHDOF), the video source and
    // pipeline; every matcher option by its dotted path (--fhdof.search.ds).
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

    o.methods.clear();
    std::string item;
    for (size_t b = 0; b <= methods.size();) {
      const size_t e = std::min(methods.find(',', b), methods.size());
      item = methods.substr(b, e - b);
      if (!item.empty()) o.methods.push_back(item);
      b = e + 1;
    }
    o.pairs = pipeline::PairModeFromString(pairs);
    if (area_mode == "class-union") {
      o.coverage.area_mode = eval::AreaMode::kClassUnion;
    } else if (area_mode == "segment-pairs") {
      o.coverage.area_mode = eval::AreaMode::kSegmentPairs;
    } else {
      throw std::invalid_argument("--area-mode: unknown mode '" + area_mode +
                                  "' (class-union, segment-pairs)");
    }
    features.Apply();
    o.fhdof = features.options.fhdof;
    o.video = features.source;
    o.pipeline = features.pipeline;
    // SeqSLAM features: the --features.seqslam.* flags, then
    // --seqslam-features on top.
    {
      FeatureFlags seq = features;
      seq.options.method = "seqslam";
      seq.feature_options = seqslam_features.empty() ? "{}" : seqslam_features;
      seq.Apply();
      if (seq.options.method_options_json != "{}")
        o.feature_options_json["seqslam"] = seq.options.method_options_json;
    }
    // CNN features (TPDF): the --cnn-preset/--cnn-model/--cnn-layer flags,
    // then --cnn-features on top.
    {
      FeatureFlags cnn = features;
      cnn.options.method = "cnn";
      cnn.feature_options = "{}";
      cnn.Apply();
      nlohmann::json j = nlohmann::json::parse(cnn.options.method_options_json);
      if (!cnn_features.empty()) {
        nlohmann::json extra;
        try {
          extra = nlohmann::json::parse(cnn_features);
        } catch (const nlohmann::json::parse_error& e) {
          throw std::invalid_argument("--cnn-features: not valid JSON: " +
                                      std::string(e.what()));
        }
        if (!extra.is_object()) {
          throw std::invalid_argument("--cnn-features must be a JSON object");
        }
        j.update(extra);
      }
      o.feature_options_json["cnn"] = j.dump();
    }
    if (!matcher_json.empty()) {
      matching::ApplyMatcherOptionsJson(ReadFileToString(matcher_json),
                                        &matcher.options);
    }
    matcher.Apply();
    o.matcher = matcher.options;
    o.progress = !no_progress && !quiet;

    const pipeline::EvaluationReport report = pipeline::EvaluateDataset(o);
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
          "step accuracy %.3f  next announced %.3f\n",
          s.task.c_str(),
          s.method.c_str(),
          s.coverage.at_fixed.precision,
          s.coverage.at_fixed.recall,
          s.coverage.at_fixed.f1,
          s.coverage.pairs,
          s.frame_f1,
          s.steps.accuracy,
          s.next_announced_rate);
    }
    return 0;
  });
}

}  // namespace artis::apps
