#include "artis/pipeline/evaluation_report.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artis/eval/baselines.h"
#include "artis/pipeline/alignment.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"
#include "artis/util/version.h"
#include "artis/vis/plots.h"
#include "internal.h"

namespace artis::pipeline {
namespace {

namespace fs = std::filesystem;
using internal::CsvField;
using internal::Fmt;

// A number of the on-line report as CSV text; empty when not run.
std::string OnlineField(const nlohmann::json& online, const char* name) {
  if (!online.is_object() || !online.contains(name) ||
      !online[name].is_number())
    return "";
  return Fmt(online[name].get<double>(), 4);
}

// The fixed-lag output's lag of a pair's on-line run (0: none).
int FixedLagOf(const nlohmann::json& online) {
  return online.is_object() ? online.value("fixed_lag", 0) : 0;
}

// Whether any pair / summary of the report has a fixed-lag output: only then
// do the tables get its columns (docs/EVALUATION.md, "Fixed lag"), so that a
// run without one writes the tables of before, byte for byte.
bool PairsHaveLag(const EvaluationReport& report) {
  for (const PairResult& r : report.pairs)
    if (FixedLagOf(internal::OnlineJson(r.online_json)) > 0) return true;
  return false;
}

bool SummariesHaveLag(const EvaluationReport& report) {
  for (const MethodSummary& s : report.summaries)
    if (s.fixed_lag > 0) return true;
  return false;
}

}  // namespace

EvaluationReport ReduceEvaluation(const EvaluationPlan& plan,
                                  const std::vector<PairResult>& results,
                                  const EvaluateOptions& options) {
  ARTIS_THROW_CHECK(results.size() == plan.pairs.size(),
                    "ReduceEvaluation: " << results.size() << " results for "
                                         << plan.pairs.size() << " pairs");
  EvaluationReport report;
  report.tasks = static_cast<int>(plan.tasks.size());
  report.pairs_total = static_cast<int>(plan.pairs.size());
  for (const PairResult& r : results)
    ++(r.reused ? report.pairs_reused : report.pairs_computed);

  size_t k = 0;
  for (const io::TaskDataset& task : plan.tasks) {
    const int n = static_cast<int>(task.runs.size());
    const auto pairs = PairsOf(n, options.pairs);
    std::vector<vis::PrCurve> curves;
    std::vector<PairResult> task_records;
    for (const std::string& method : options.methods) {
      std::vector<PairResult> method_records;
      for (size_t p = 0; p < pairs.size(); ++p, ++k) {
        ARTIS_THROW_CHECK(
            plan.pairs[k].method == method &&
                plan.pairs[k].task.dir == task.dir,
            "ReduceEvaluation: pair " << k << " out of plan order");
        method_records.push_back(results[k]);
      }
      std::vector<const PairResult*> ptrs;
      for (const auto& r : method_records) ptrs.push_back(&r);
      MethodSummary summary = SummarizePairs(task.name, method, ptrs);
      curves.push_back(vis::PrCurveFromSweep(
          method, summary.coverage.sweep, summary.coverage.at_fixed));
      report.summaries.push_back(std::move(summary));
      task_records.insert(
          task_records.end(), method_records.begin(), method_records.end());
    }
    // The trivial baselines on the same pairs (run lengths from the first
    // method's results), scored by the same code as the methods.
    std::vector<io::RunLabels> labels(n);
    std::vector<std::vector<int>> align(n);
    bool has_alignment = false;
    for (int i = 0; i < n; ++i) {
      labels[i] = task.LoadLabels(i);
      const std::string align_path =
          (fs::path(task.dir) / (task.runs[i].name + ".align.csv")).string();
      if (fs::exists(align_path)) align[i] = ReadAlignmentFile(align_path);
      if (i > 0 && !align[i].empty()) has_alignment = true;
    }
    for (const char* baseline :
         {eval::kLinearBaselineName, eval::kRandomBaselineName}) {
      const bool random = std::string(baseline) == eval::kRandomBaselineName;
      const std::vector<uint64_t> seeds =
          random ? options.random_baseline.Seeds() : std::vector<uint64_t>{0};
      std::vector<PairResult> baseline_records;
      for (size_t p = 0; p < pairs.size(); ++p) {
        const auto [i, j] = pairs[p];
        const PairResult& like = task_records[p];
        for (const uint64_t seed : seeds) {
          PairResult rec;
          rec.task = task.name;
          rec.method = baseline;
          rec.reference = like.reference;
          rec.observation = like.observation;
          rec.ref_frames = like.ref_frames;
          rec.obs_frames = like.obs_frames;
          rec.has_seed = random;
          rec.seed = seed;
          rec.matches =
              random
                  ? eval::RandomMatches(rec.ref_frames, rec.obs_frames, seed)
                  : eval::LinearTimeWarpMatches(rec.ref_frames, rec.obs_frames);
          rec.matched_frames = rec.obs_frames;
          const std::vector<int> truth = has_alignment
                                             ? ComposeAlignment(align[i],
                                                                i == 0,
                                                                align[j],
                                                                j == 0,
                                                                rec.ref_frames,
                                                                rec.obs_frames)
                                             : std::vector<int>();
          ScorePair(rec.matches,
                    labels[i],
                    labels[j],
                    task.actions,
                    truth,
                    options,
                    &rec);
          baseline_records.push_back(std::move(rec));
        }
      }
      std::vector<const PairResult*> ptrs;
      for (const auto& r : baseline_records) ptrs.push_back(&r);
      MethodSummary summary = SummarizePairs(task.name, baseline, ptrs);
      summary.baseline = true;
      curves.push_back(vis::PrCurveFromSweep(
          baseline, summary.coverage.sweep, summary.coverage.at_fixed));
      report.summaries.push_back(std::move(summary));
      task_records.insert(
          task_records.end(), baseline_records.begin(), baseline_records.end());
    }
    vis::PrPlotOptions pr;
    pr.title = task.name + ": class coverage P/R (" +
               PairModeToString(options.pairs) + " pairs)";
    fs::create_directories(fs::path(options.out_dir) / task.name);
    vis::WritePng(
        (fs::path(options.out_dir) / task.name / "pr_curves.png").string(),
        vis::RenderPrCurves(curves, pr));
    for (auto& r : task_records) r.matches.clear();  // Not reported.
    report.pairs.insert(
        report.pairs.end(), task_records.begin(), task_records.end());
  }

  const fs::path out(options.out_dir);
  WriteStringAtomically(out / "pairs.csv", PairsCsv(report));
  WriteStringAtomically(out / "summary.csv", SummaryCsv(report));
  WriteStringAtomically(out / "classes.csv", ClassesCsv(report));
  WriteStringAtomically(out / "summary.md", SummaryMarkdown(report, options));
  WriteStringAtomically(out / "summary.json", SummaryJson(report, options));
  return report;
}

std::string SummaryJson(const EvaluationReport& report,
                        const EvaluateOptions& options) {
  using nlohmann::json;
  json j;
  j["artis_version"] = Version();
  j["config"] = util::OptionsToJson(options);
  j["tasks"] = report.tasks;
  j["pairs_total"] = report.pairs_total;
  // summary.csv's rows, numbers as numbers (empty cells as null).
  std::istringstream csv(SummaryCsv(report));
  std::string line;
  std::vector<std::string> header;
  json rows = json::array();
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(l);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!l.empty() && l.back() == ',') cells.emplace_back();
    return cells;
  };
  while (std::getline(csv, line)) {
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const std::vector<std::string> cells = split(line);
    json row = json::object();
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) {
      const std::string& v = cells[c];
      json value = v;
      if (v.empty()) {
        value = nullptr;
      } else {
        try {
          size_t used = 0;
          const double x = std::stod(v, &used);
          if (used == v.size()) value = util::FloatToJson(x);
        } catch (const std::exception&) {
        }
      }
      row[header[c]] = value;
    }
    rows.push_back(row);
  }
  j["summary"] = rows;
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string PairsCsv(const EvaluationReport& report) {
  std::ostringstream csv;
  csv << "task,method,reference,observation,precision,recall,f1,tp,fp,fn,"
         "best_threshold,best_precision,best_recall,best_f1,frame_precision,"
         "frame_recall,frame_f1,mean_abs_frame_error,matched_frames,"
         "ref_frames,obs_frames,seconds,online_current_accuracy,"
         "online_anticipation_rate,online_mean_frames_early,seed,"
         "step_accuracy,tracked_accuracy,next_announced_rate,transitions,"
         "online_high_conf_share,online_high_conf_accuracy";
  const bool lag_columns = PairsHaveLag(report);
  if (lag_columns) {
    csv << ",fixed_lag,online_lagged_accuracy,online_lagged_causal_accuracy,"
           "online_lagged_high_conf_share,online_lagged_high_conf_accuracy";
  }
  csv << "\n";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const PairResult& rr : report.pairs) {
    const PairResult* r = &rr;
    const nlohmann::json online = internal::OnlineJson(r->online_json);
    const auto& f = r->coverage.at_fixed;
    const auto& b = r->coverage.best;
    csv << CsvField(r->task) << "," << CsvField(r->method) << ","
        << CsvField(r->reference) << "," << CsvField(r->observation) << ","
        << Fmt(f.precision, 4) << "," << Fmt(f.recall, 4) << "," << Fmt(f.f1, 4)
        << "," << f.tp << "," << f.fp << "," << f.fn << ","
        << Fmt(b.threshold, 2) << "," << Fmt(b.precision, 4) << ","
        << Fmt(b.recall, 4) << "," << Fmt(b.f1, 4) << ","
        << Fmt(r->frames.precision, 4) << "," << Fmt(r->frames.recall, 4) << ","
        << Fmt(r->frames.f1, 4) << ","
        << (r->frames.has_alignment ? Fmt(r->frames.mean_abs_frame_error, 2)
                                    : "")
        << "," << r->matched_frames << "," << r->ref_frames << ","
        << r->obs_frames << "," << Fmt(r->seconds, 4) << ","
        << OnlineField(online, "current_accuracy") << ","
        << OnlineField(online, "anticipation_rate") << ","
        << OnlineField(online, "mean_frames_early") << ","
        << (r->has_seed ? std::to_string(r->seed) : "") << ","
        << Fmt(r->steps.accuracy, 4) << ","
        << Fmt(r->tracked.labelled_frames > 0
                   ? double(r->tracked.correct_frames) /
                         r->tracked.labelled_frames
                   : nan,
               4)
        << ","
        << Fmt(r->tracked.num_transitions > 0
                   ? double(r->tracked.num_anticipated) /
                         r->tracked.num_transitions
                   : nan,
               4)
        << "," << r->tracked.num_transitions << ",";
    if (online.is_object() && online.contains("calibration")) {
      const eval::CalibrationResult c =
          internal::CalibrationFromJson(online.at("calibration"));
      csv << Fmt(c.high_share, 4) << "," << Fmt(c.high_accuracy, 4);
    } else {
      csv << ",";
    }
    if (lag_columns) {
      // Empty cells: no lagged output (no lag, a paper method, a baseline).
      if (FixedLagOf(online) > 0 && online.contains("lagged_calibration")) {
        const eval::CalibrationResult c =
            internal::CalibrationFromJson(online.at("lagged_calibration"));
        csv << "," << FixedLagOf(online) << ","
            << OnlineField(online, "lagged_accuracy") << ","
            << OnlineField(online, "lagged_causal_accuracy") << ","
            << Fmt(c.high_share, 4) << "," << Fmt(c.high_accuracy, 4);
      } else {
        csv << ",,,,,";
      }
    }
    csv << "\n";
  }
  return csv.str();
}

std::string SummaryCsv(const EvaluationReport& report) {
  std::ostringstream sum;
  sum << "task,method,precision,recall,f1,pairs,baseline,frame_precision,"
         "frame_recall,frame_f1,step_accuracy,tracked_accuracy,"
         "next_announced_rate,transitions,online_current_accuracy,"
         "online_next_announced_rate,online_high_conf_share,"
         "online_high_conf_accuracy,online_ece";
  const bool lag_columns = SummariesHaveLag(report);
  if (lag_columns) {
    sum << ",fixed_lag,online_lagged_accuracy,online_lagged_causal_accuracy,"
           "online_lagged_high_conf_share,online_lagged_high_conf_accuracy,"
           "online_lagged_ece";
  }
  sum << "\n";
  for (const auto& s : report.summaries) {
    sum << CsvField(s.task) << "," << CsvField(s.method) << ","
        << Fmt(s.coverage.at_fixed.precision, 4) << ","
        << Fmt(s.coverage.at_fixed.recall, 4) << ","
        << Fmt(s.coverage.at_fixed.f1, 4) << "," << s.coverage.pairs << ","
        << (s.baseline ? 1 : 0) << "," << Fmt(s.frame_precision, 4) << ","
        << Fmt(s.frame_recall, 4) << "," << Fmt(s.frame_f1, 4) << ","
        << Fmt(s.steps.accuracy, 4) << "," << Fmt(s.tracked_accuracy, 4) << ","
        << Fmt(s.next_announced_rate, 4) << "," << s.transitions << ",";
    if (s.has_online) {
      const auto& c = s.online_calibration;
      sum << Fmt(s.online_current_accuracy, 4) << ","
          << Fmt(s.online_next_announced_rate, 4) << "," << Fmt(c.high_share, 4)
          << "," << Fmt(c.high_accuracy, 4) << ","
          << Fmt(c.expected_calibration_error, 4);
    } else {
      sum << ",,,,";
    }
    if (lag_columns) {
      // Empty cells: no lagged output (no lag, a paper method, a baseline).
      if (s.fixed_lag > 0) {
        const auto& c = s.online_lagged_calibration;
        sum << "," << s.fixed_lag << "," << Fmt(s.online_lagged_accuracy, 4)
            << "," << Fmt(s.online_lagged_causal_accuracy, 4) << ","
            << Fmt(c.high_share, 4) << "," << Fmt(c.high_accuracy, 4) << ","
            << Fmt(c.expected_calibration_error, 4);
      } else {
        sum << ",,,,,,";
      }
    }
    sum << "\n";
  }
  return sum.str();
}

std::string ClassesCsv(const EvaluationReport& report) {
  std::ostringstream cls;
  cls << "task,method,action,pairs,support,predicted,correct,accuracy,"
         "precision,f1,coverage_areas,coverage_hits,mean_coverage\n";
  for (const auto& s : report.summaries) {
    for (const auto& c : s.classes) {
      cls << CsvField(s.task) << "," << CsvField(s.method) << ","
          << CsvField(c.action) << "," << c.pairs << "," << c.support << ","
          << c.predicted << "," << c.correct << "," << Fmt(c.accuracy, 4) << ","
          << Fmt(c.precision, 4) << "," << Fmt(c.f1, 4) << ","
          << c.coverage_areas << "," << c.coverage_hits << ","
          << Fmt(c.mean_coverage, 4) << "\n";
    }
  }
  return cls.str();
}

std::string SummaryMarkdown(const EvaluationReport& report,
                            const EvaluateOptions& options) {
  const std::vector<MethodSummary>& summaries = report.summaries;
  std::vector<std::string> methods = options.methods;
  methods.push_back(eval::kLinearBaselineName);
  methods.push_back(eval::kRandomBaselineName);
  std::vector<std::string> tasks;
  for (const auto& s : summaries) {
    if (std::find(tasks.begin(), tasks.end(), s.task) == tasks.end())
      tasks.push_back(s.task);
  }
  auto find = [&](const std::string& t,
                  const std::string& m) -> const MethodSummary* {
    for (const auto& s : summaries)
      if (s.task == t && s.method == m) return &s;
    return nullptr;
  };
  std::ostringstream md;
  auto header = [&](const std::string& first) {
    md << "| " << first << " |";
    for (const auto& m : methods)
      md << " " << m << " P | " << m << " R | " << m << " F1 |";
    md << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) md << "---:|---:|---:|";
    md << "\n";
  };
  md << "# artis_eval summary\n\n"
     << "Pairs: " << PairModeToString(options.pairs)
     << "; class-coverage counts pooled over pairs (micro-average). Beside "
        "the methods, the two trivial baselines: linear (the diagonal, "
        "linear time warp) and random (uniform random reference frame per "
        "observation frame; counts summed over "
     << options.random_baseline.seeds << " seeds from "
     << options.random_baseline.first_seed << ").\n\n";
  md << "## Class coverage at the fixed threshold "
     << Fmt(options.coverage.fixed_threshold, 2) << " (Table II analogue)\n\n";
  header("task (pairs)");
  for (const auto& t : tasks) {
    int pairs = 0;
    for (const auto& m : methods)
      if (const auto* s = find(t, m))
        pairs = std::max(pairs, s->coverage.pairs);
    md << "| " << t << " (" << pairs << ") |";
    for (const auto& m : methods) {
      const auto* s = find(t, m);
      if (!s) {
        md << " | | |";
        continue;
      }
      md << " " << Fmt(s->coverage.at_fixed.precision) << " | "
         << Fmt(s->coverage.at_fixed.recall) << " | "
         << Fmt(s->coverage.at_fixed.f1) << " |";
    }
    md << "\n";
  }
  md << "\n## Class coverage at the best threshold of the sweep "
        "(optimistic: chosen on the same data; threshold in brackets)\n\n";
  header("task");
  for (const auto& t : tasks) {
    md << "| " << t << " |";
    for (const auto& m : methods) {
      const auto* s = find(t, m);
      if (!s) {
        md << " | | |";
        continue;
      }
      md << " " << Fmt(s->coverage.best.precision) << " | "
         << Fmt(s->coverage.best.recall) << " | " << Fmt(s->coverage.best.f1)
         << " (" << Fmt(s->coverage.best.threshold, 2) << ") |";
    }
    md << "\n";
  }
  md << "\n## Frame-based evaluation (pooled; mean absolute frame error "
        "where the true alignment is known; mean matcher seconds per pair)\n\n"
     << "| task | method | precision | recall | F1 | mean abs frame error |"
        " seconds/pair |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const auto& t : tasks) {
    for (const auto& m : methods) {
      const auto* s = find(t, m);
      if (!s) continue;
      md << "| " << t << " | " << m << " | " << Fmt(s->frame_precision) << " | "
         << Fmt(s->frame_recall) << " | " << Fmt(s->frame_f1) << " | "
         << (s->has_alignment ? Fmt(s->mean_abs_frame_error, 1) : "n/a")
         << " | " << Fmt(s->mean_seconds, 3) << " |\n";
    }
  }
  bool any_online = false;
  for (const auto& s : summaries) any_online = any_online || s.has_online;
  md << "\n## Steps (pooled over pairs)\n\n"
        "Step accuracy: labelled observation frames whose matched reference "
        "frame carries their action (unmatched = wrong). Tracked: the "
        "matches through the on-line recognizer's action tracker "
        "(hysteresis); next announced: observation transitions a -> b whose "
        "next action on the frame before b starts was b.";
  if (any_online) {
    md << " On-line: the same pair run causally through the on-line "
          "recognizer (--online); conf >= "
       << Fmt(options.calibration.high_confidence, 2)
       << ": share of labelled frames reported with that confidence and the "
          "fraction of them whose current action is right; ECE: expected "
          "calibration error.";
  }
  md << "\n\n| task | method | step accuracy | tracked accuracy | next "
        "announced (transitions) |";
  if (any_online) {
    md << " on-line current accuracy | on-line next announced | conf >= "
       << Fmt(options.calibration.high_confidence, 2)
       << " share | right among them | ECE |";
  }
  md << "\n|---|---|---:|---:|---:|"
     << (any_online ? "---:|---:|---:|---:|---:|" : "") << "\n";
  for (const auto& t : tasks) {
    for (const auto& m : methods) {
      const auto* s = find(t, m);
      if (!s) continue;
      md << "| " << t << " | " << m << " | " << Fmt(s->steps.accuracy) << " | "
         << Fmt(s->tracked_accuracy) << " | " << Fmt(s->next_announced_rate)
         << " (" << s->transitions << ") |";
      if (any_online) {
        if (s->has_online) {
          const auto& c = s->online_calibration;
          md << " " << Fmt(s->online_current_accuracy) << " | "
             << Fmt(s->online_next_announced_rate) << " | " << Fmt(c.high_share)
             << " | " << (c.high_frames > 0 ? Fmt(c.high_accuracy) : "n/a")
             << " | " << Fmt(c.expected_calibration_error) << " |";
        } else {
          md << " – | – | – | – | – |";
        }
      }
      md << "\n";
    }
  }
  if (SummariesHaveLag(report)) {
    // Every method and baseline, so that the lagged step stands beside the
    // trivial baselines (which, off-line, have no lag: their step accuracy
    // is over the whole run, seen at once).
    md << "\n## Fixed-lag output (on-line, pooled over pairs)\n\n"
          "Lagged: the on-line step tracker's step of frame t - L, reported "
          "at frame t from its posterior smoothed over the L frames since "
          "(method track, track.fixed_lag L > 0; docs/ONLINE.md, \"Fixed "
          "lag\"), scored on the labelled frames that get one (all but the "
          "last L of each run); causal: the current step on the same "
          "frames. The paper's methods and the baselines have no lag (–); "
          "their off-line step accuracy, over every labelled frame, is the "
          "comparison. conf >= "
       << Fmt(options.calibration.high_confidence, 2)
       << " and ECE: of the lagged step's confidence (lagged_confidence: "
          "its smoothed probability times the factor of the frame's "
          "confidence).\n\n"
          "| task | method | step accuracy | on-line current accuracy | L | "
          "lagged accuracy | causal, same frames | conf >= "
       << Fmt(options.calibration.high_confidence, 2)
       << " share | right among them | ECE |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& t : tasks) {
      for (const auto& m : methods) {
        const auto* s = find(t, m);
        if (!s) continue;
        md << "| " << t << " | " << m << " | " << Fmt(s->steps.accuracy)
           << " | " << (s->has_online ? Fmt(s->online_current_accuracy) : "–")
           << " |";
        if (s->fixed_lag > 0) {
          const auto& c = s->online_lagged_calibration;
          md << " " << s->fixed_lag << " | " << Fmt(s->online_lagged_accuracy)
             << " | " << Fmt(s->online_lagged_causal_accuracy) << " | "
             << Fmt(c.high_share) << " | "
             << (c.high_frames > 0 ? Fmt(c.high_accuracy) : "n/a") << " | "
             << Fmt(c.expected_calibration_error) << " |\n";
        } else {
          md << " – | – | – | – | – | – |\n";
        }
      }
    }
  }
  md << "\n## Per class (pooled over pairs): frame accuracy / F1 / "
        "within-class areas hit at the fixed threshold\n";
  for (const auto& t : tasks) {
    std::vector<std::string> actions;
    for (const auto& m : methods) {
      if (const auto* s = find(t, m)) {
        for (const auto& c : s->classes)
          if (std::find(actions.begin(), actions.end(), c.action) ==
              actions.end())
            actions.push_back(c.action);
      }
    }
    md << "\n### " << t << "\n\n| action |";
    for (const auto& m : methods) md << " " << m << " |";
    md << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) md << "---:|";
    md << "\n";
    for (const auto& a : actions) {
      md << "| " << a << " |";
      for (const auto& m : methods) {
        const auto* s = find(t, m);
        const eval::PooledClassScore* c = nullptr;
        if (s) {
          for (const auto& x : s->classes)
            if (x.action == a) c = &x;
        }
        if (!c) {
          md << " |";
          continue;
        }
        md << " " << Fmt(c->accuracy, 2) << " / " << Fmt(c->f1, 2) << " / "
           << c->coverage_hits << " of " << c->coverage_areas << " |";
      }
      md << "\n";
    }
  }
  if (any_online) {
    md << "\n## Reliability of the on-line confidence (pooled; frames, "
          "fraction whose current action is right)\n\n| task | method |";
    const size_t bins = static_cast<size_t>(options.calibration.bins);
    for (size_t k = 0; k < bins; ++k) {
      md << " [" << Fmt(double(k) / bins, 1) << ", "
         << Fmt(double(k + 1) / bins, 1) << (k + 1 == bins ? "] |" : ") |");
    }
    md << "\n|---|---|";
    for (size_t k = 0; k < bins; ++k) md << "---:|";
    md << "\n";
    for (const auto& t : tasks) {
      for (const auto& m : methods) {
        const auto* s = find(t, m);
        if (!s || !s->has_online || s->online_calibration.bins.size() != bins)
          continue;
        md << "| " << t << " | " << m << " |";
        for (const auto& b : s->online_calibration.bins) {
          if (b.frames == 0) {
            md << " – |";
          } else {
            md << " " << b.frames << ": " << Fmt(b.accuracy, 2) << " |";
          }
        }
        md << "\n";
      }
    }
  }
  return md.str();
}

}  // namespace artis::pipeline
