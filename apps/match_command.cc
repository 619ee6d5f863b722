// artis_match REFERENCE OBSERVATION --method fhdof|seqslam|tpdf [options]
//
// Aligns an observation run with a reference run frame by frame: features of
// both (videos, image folders, clip lists, or HDF5 feature files; cached with
// --cache), then the matcher. Writes obs_frame,ref_frame,score rows for the
// matched observation frames (--out), JSON for machines (--json), the matrix
// (--matrix F.h5) and a plot of the matrix with the matches (--plot F.png);
// with --ref-labels/--obs-labels the ground-truth areas are shaded and the
// paper's class-coverage and frame-based metrics printed.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app_util.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/features/feature_cache.h"
#include "artis/io/labels.h"
#include "artis/io/matrix_file.h"
#include "artis/matching/matcher.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/version.h"
#include "artis/vis/plots.h"
#include "commands.h"
#include "feature_flags.h"
#include "matcher_flags.h"

namespace artis::apps {
namespace {
namespace fs = std::filesystem;

// The action list: --actions, else actions.txt beside the reference labels,
// else the actions in order of first appearance in both label files.
std::vector<std::string> ResolveActions(const std::string& actions_path,
                                        const std::string& ref_labels,
                                        const std::string& obs_labels) {
  if (!actions_path.empty()) return io::ReadActionList(actions_path);
  const fs::path beside = fs::path(ref_labels).parent_path() / "actions.txt";
  if (fs::exists(beside)) return io::ReadActionList(beside.string());
  std::vector<std::string> actions;
  for (const auto& path : {ref_labels, obs_labels}) {
    for (const auto& s : io::ReadRunLabels(path).segments) {
      if (std::find(actions.begin(), actions.end(), s.action) ==
          actions.end()) {
        actions.push_back(s.action);
      }
    }
  }
  return actions;
}

// The matches as CSV, after a comment line that records what reproduces
// them: "# artis <version> config: <--print-config's JSON on one line>"
// (readers skip lines starting with '#').
std::string MatchesCsv(const Matches& matches, const nlohmann::json& config) {
  std::ostringstream out;
  out << "# artis " << Version() << " config: "
      << config.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
      << "\n";
  out << "obs_frame,ref_frame,score\n";
  out.precision(7);
  for (const Match& m : matches) {
    if (m.ref_frame == kNoMatch) continue;
    out << m.obs_frame << "," << m.ref_frame << "," << m.score << "\n";
  }
  return out.str();
}

nlohmann::json FiniteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

int RunMatch(int argc, char** argv) {
  return RunGuarded("artis_match", [&]() -> int {
    CLI::App app{
        "Align an observation run with a reference run (ARTiS: FHDOF, TPDF or "
        "the SeqSLAM "
        "baseline)",
        "artis_match"};
    std::string reference, observation, method = "fhdof", out, matrix_path,
                                        plot_path, cache;
    std::string ref_labels_path, obs_labels_path, actions_path;
    bool json = false, no_progress = false, quiet = false;
    FeatureFlags features;
    MatcherFlags matcher;
    app.add_option("REFERENCE",
                   reference,
                   "Reference run: video, image folder, clip list (.txt) or "
                   "HDF5 feature file")
        ->required();
    app.add_option("OBSERVATION", observation, "Observation run (same kinds)")
        ->required();
    std::vector<std::string> method_names;
    for (const auto m : matching::AllMatchMethods())
      method_names.push_back(matching::MatchMethodToString(m));
    app.add_option("--method",
                   method,
                   "Matcher: fhdof, seqslam, tpdf or track (recommended; "
                   "with --ref-labels it jumps to segment starts)")
        ->capture_default_str()
        ->check(CLI::IsMember(method_names));
    std::string feature_method;
    app.add_option("--feature-method",
                   feature_method,
                   "Per-frame features the matcher runs on (default: the "
                   "matcher's own: fhdof, seqslam, cnn for tpdf); e.g. "
                   "hofmbh or stack, or a feature file of that method");
    app.add_option(
        "--out,-o", out, "Write matches as CSV obs_frame,ref_frame,score");
    app.add_flag("--json", json, "Print the result as JSON on stdout");
    app.add_option("--matrix",
                   matrix_path,
                   "Write the (enhanced / thresholded) matrix as HDF5");
    app.add_option(
        "--plot", plot_path, "Draw the matrix with the matches as PNG");
    app.add_option("--cache",
                   cache,
                   "Folder for cached HDF5 features (reused across runs)");
    app.add_option("--ref-labels",
                   ref_labels_path,
                   "Reference labels CSV (action,start,end)");
    app.add_option("--obs-labels", obs_labels_path, "Observation labels CSV");
    app.add_option("--actions",
                   actions_path,
                   "actions.txt (default: beside the reference labels)");
    app.add_flag("--no-progress", no_progress, "Do not print progress");
    app.add_flag(
        "-q,--quiet",
        quiet,
        "No progress and no informational lines (errors still go to stderr)");
    features.Add(&app);
    matcher.Add(&app);
    AddConfigFileOption(&app);
    AddVersionFlag(&app);
    if (HandleListMethods(&app, argc, argv)) return 0;
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return ParseErrorExit(app, e);
    }
    if (quiet) no_progress = true;
    if (ref_labels_path.empty() != obs_labels_path.empty()) {
      throw std::invalid_argument("--ref-labels and --obs-labels go together");
    }
    RefuseOutputsOverInputs(
        {{"--out", out}, {"--matrix", matrix_path}, {"--plot", plot_path}},
        {reference,
         observation,
         ref_labels_path,
         obs_labels_path,
         actions_path,
         ref_labels_path.empty()
             ? std::string()
             : (fs::path(ref_labels_path).parent_path() / "actions.txt")
                   .string()});
    matcher.Apply();
    matcher.options.method = matching::MatchMethodFromString(method);
    // The feature flags apply to the method the matcher runs on (or
    // --feature-method): --features.stack.* and --features.hofmbh.* to the
    // track matcher's stack, --cnn-preset to tpdf's cnn.
    features.options.method =
        feature_method.empty()
            ? matching::FeatureMethodFor(matcher.options.method)
            : feature_method;
    features.Apply();
    artis::ThrowIfInvalid(matcher.options, "matcher options");
    // The hand methods' slots, where the features have them.
    if (matcher.options.method == matching::MatchMethod::kTrack)
      matching::ImputeBlocksFromFeatures(features.options,
                                         &matcher.options.track);

    // Labels are read (and validated) before the long work starts.
    io::RunLabels ref_labels, obs_labels;
    std::vector<std::string> actions;
    if (!ref_labels_path.empty()) {
      actions = ResolveActions(actions_path, ref_labels_path, obs_labels_path);
      ref_labels = io::ReadRunLabels(ref_labels_path, actions);
      obs_labels = io::ReadRunLabels(obs_labels_path, actions);
    }

    const auto cache_options = features.CacheOptions(cache, !no_progress);
    io::FeatureFileMeta ref_meta, obs_meta;
    const Descriptors ref = features::LoadOrExtractFeatures(
        reference, features.options, cache_options, &ref_meta);
    const Descriptors obs = features::LoadOrExtractFeatures(
        observation, features.options, cache_options, &obs_meta);
    if (!ref_labels_path.empty()) {
      // Labels past the end of the runs are an error, as in every loader.
      ref_labels = io::ReadRunLabels(
          ref_labels_path, actions, static_cast<int>(ref.rows()));
      obs_labels = io::ReadRunLabels(
          obs_labels_path, actions, static_cast<int>(obs.rows()));
    }

    // Runs shorter than the sequence window cannot match a single frame:
    // say so instead of writing an empty CSV.
    {
      const auto& mo = matcher.options;
      int window = 0;
      std::string flag;
      if (mo.method == matching::MatchMethod::kFhdof) {
        window = mo.fhdof.search.ds + 1;
        flag = "--fhdof.search.ds " + std::to_string(mo.fhdof.search.ds);
      } else if (mo.method == matching::MatchMethod::kSeqslam) {
        window = mo.seqslam.search.ds + 1;
        flag = "--seqslam.search.ds " + std::to_string(mo.seqslam.search.ds);
      } else if (mo.method == matching::MatchMethod::kTpdf) {
        window = mo.tpdf.pooling.window;
        flag = "--tpdf.pooling.window " + std::to_string(window);
      }
      for (const auto& [name, rows] :
           {std::pair<std::string, Eigen::Index>{"reference", ref.rows()},
            std::pair<std::string, Eigen::Index>{"observation", obs.rows()}}) {
        if (rows < window) {
          throw std::invalid_argument(
              "the " + name + " has " + std::to_string(rows) +
              " frames, fewer than the sequence window of " +
              std::to_string(window) + " frames (" + flag +
              "): no frame can be matched");
        }
      }
    }

    matching::MatchResult result;
    matching::MatchSequences(ref,
                             obs,
                             matcher.options,
                             ref_labels,
                             static_cast<int>(actions.size()),
                             &result);
    if (!no_progress)
      std::fprintf(stderr, "artis_match: %s\n", result.Report().c_str());

    nlohmann::json report;
    report["method"] = method;
    report["reference"] = {
        {"source", reference}, {"frames", ref.rows()}, {"fps", ref_meta.fps}};
    report["observation"] = {
        {"source", observation}, {"frames", obs.rows()}, {"fps", obs_meta.fps}};
    report["options"] =
        nlohmann::json::parse(matching::MatcherOptionsToJson(matcher.options));
    // What reproduces the run: the version and the effective configuration
    // (--print-config's JSON; pass it back with --config).
    report["artis_version"] = Version();
    report["config"] = nlohmann::json::parse(app.config_to_str(true, false));
    report["matched_frames"] = result.NumMatched();
    report["threshold"] = FiniteOrNull(result.threshold);
    nlohmann::json rows = nlohmann::json::array();
    for (const Match& m : result.matches) {
      rows.push_back({{"obs_frame", m.obs_frame},
                      {"ref_frame",
                       m.ref_frame == kNoMatch ? nlohmann::json(nullptr)
                                               : nlohmann::json(m.ref_frame)},
                      {"score", FiniteOrNull(m.score)},
                      {"ratio", FiniteOrNull(m.ratio)}});
    }
    report["matches"] = rows;

    if (!ref_labels_path.empty()) {
      const auto cov =
          eval::EvaluateClassCoverage(result.matches, ref_labels, obs_labels);
      const auto frames =
          eval::EvaluateFrames(result.matches, ref_labels, obs_labels);
      if (!quiet)
        std::fprintf(
            stderr, "%s\n%s\n", cov.Report().c_str(), frames.Report().c_str());
      auto counts = [](const eval::CoverageCounts& c) {
        return nlohmann::json{{"threshold", c.threshold},
                              {"tp", c.tp},
                              {"fp", c.fp},
                              {"fn", c.fn},
                              {"precision", c.precision},
                              {"recall", c.recall},
                              {"f1", c.f1}};
      };
      report["class_coverage"] = {{"fixed", counts(cov.at_fixed)},
                                  {"best", counts(cov.best)}};
      report["frames"] = {{"precision", frames.precision},
                          {"recall", frames.recall},
                          {"f1", frames.f1}};
    }

    if (!out.empty())
      WriteStringAtomically(out, MatchesCsv(result.matches, report["config"]));
    if (!matrix_path.empty()) {
      nlohmann::json attrs = {{"method", method},
                              {"rows", "reference"},
                              {"higher_is_better", result.higher_is_better},
                              {"ref_frame_offset", result.ref_frame_offset},
                              {"obs_frame_offset", result.obs_frame_offset},
                              {"frame_step", result.frame_step},
                              {"reference", reference},
                              {"observation", observation},
                              {"artis_version", Version()},
                              {"options", report["options"]},
                              {"config", report["config"]}};
      io::WriteMatrixFile(matrix_path, result.matrix, attrs.dump());
    }
    if (!plot_path.empty()) {
      vis::MatchPlotOptions plot;
      plot.matrix_is_similarity = result.higher_is_better;
      plot.title = method + ": " + fs::path(observation).filename().string() +
                   " vs " + fs::path(reference).filename().string();
      if (ref_labels_path.empty())
        plot.panels = vis::MatchPlotPanels::kCombined;
      const MatrixXf frames = matching::MatrixInFrames(
          result, static_cast<int>(ref.rows()), static_cast<int>(obs.rows()));
      vis::WritePng(plot_path,
                    vis::RenderMatchPlot(
                        frames, result.matches, ref_labels, obs_labels, plot));
    }
    if (json) {
      std::cout << report.dump() << std::endl;
    } else if (out.empty()) {
      std::cout << MatchesCsv(result.matches, report["config"]);
    }
    return 0;
  });
}

}  // namespace artis::apps
