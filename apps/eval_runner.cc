#include "eval_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "artis/deep/cnn_frame_features.h"
#include "artis/features/feature_cache.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/task_dataset.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/online/action_tracker.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/progress.h"
#include "artis/vis/plots.h"

namespace artis::apps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Bump when the per-pair JSON or the way results are computed changes.
constexpr int kPairFormat = 2;

uint64_t Fnv1a(const std::string& text, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string Hex(uint64_t v) {
  char buf[17];
  std::snprintf(
      buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string FileText(const std::string& path) {
  return fs::exists(path) ? ReadFileToString(path) : std::string();
}

json CountsToJson(const eval::CoverageCounts& c) {
  return {{"threshold", c.threshold},
          {"tp", c.tp},
          {"fp", c.fp},
          {"fn", c.fn},
          {"precision", c.precision},
          {"recall", c.recall},
          {"f1", c.f1}};
}

eval::CoverageCounts CountsFromJson(const json& j) {
  eval::CoverageCounts c;
  c.threshold = j.at("threshold").get<double>();
  c.tp = j.at("tp").get<int>();
  c.fp = j.at("fp").get<int>();
  c.fn = j.at("fn").get<int>();
  c.UpdateRatios();
  return c;
}

json FramesToJson(const eval::FrameEvaluationResult& f) {
  return {{"precision", f.precision},
          {"recall", f.recall},
          {"f1", f.f1},
          {"num_evaluated", f.num_evaluated},
          {"num_correct", f.num_correct},
          {"num_recall_frames", f.num_recall_frames},
          {"num_recalled_frames", f.num_recalled_frames},
          {"has_alignment", f.has_alignment},
          {"num_aligned", f.num_aligned},
          {"mean_abs_frame_error", f.mean_abs_frame_error},
          {"median_abs_frame_error", f.median_abs_frame_error},
          {"max_abs_frame_error", f.max_abs_frame_error},
          {"within_tolerance", f.within_tolerance}};
}

eval::FrameEvaluationResult FramesFromJson(const json& j) {
  eval::FrameEvaluationResult f;
  f.precision = j.at("precision").get<double>();
  f.recall = j.at("recall").get<double>();
  f.f1 = j.at("f1").get<double>();
  f.num_evaluated = j.at("num_evaluated").get<int>();
  f.num_correct = j.at("num_correct").get<int>();
  f.num_recall_frames = j.at("num_recall_frames").get<int>();
  f.num_recalled_frames = j.at("num_recalled_frames").get<int>();
  f.has_alignment = j.at("has_alignment").get<bool>();
  f.num_aligned = j.at("num_aligned").get<int>();
  f.mean_abs_frame_error = j.at("mean_abs_frame_error").get<double>();
  f.median_abs_frame_error = j.at("median_abs_frame_error").get<double>();
  f.max_abs_frame_error = j.at("max_abs_frame_error").get<int>();
  f.within_tolerance = j.at("within_tolerance").get<double>();
  return f;
}

// What the summary and pairs.csv need of one pair.
struct PairRecord {
  std::string task, method, reference, observation;
  eval::ClassCoverageResult coverage;  // sweep, at_fixed, best only
  eval::FrameEvaluationResult frames;
  int matched_frames = 0;
  int ref_frames = 0;
  int obs_frames = 0;
  double seconds = 0.0;
  Matches matches;
  /// On-line anticipation metrics (--online); null when not run. Holds
  /// "calibration" (CalibrationToJson) too.
  json online;
  /// The random baseline's seed (baselines are not stored).
  bool has_seed = false;
  uint64_t seed = 0;
  /// Step accuracy and per-class scores of the matches.
  eval::StepAccuracyResult steps;
  /// The matches through the action tracker (counts only).
  online::AnticipationReport tracked;
};

json StepsToJson(const eval::StepAccuracyResult& r) {
  json classes = json::array();
  for (const auto& c : r.classes) {
    classes.push_back({c.cls,
                       c.action,
                       c.in_reference,
                       c.in_observation,
                       c.support,
                       c.predicted,
                       c.correct,
                       c.has_coverage,
                       c.has_coverage ? c.coverage : 0.0,
                       c.coverage_hit});
  }
  return {{"labelled", r.labelled_frames},
          {"matched", r.matched_frames},
          {"unmatched", r.unmatched_frames},
          {"correct", r.correct_frames},
          {"classes", classes}};
}

eval::StepAccuracyResult StepsFromJson(const json& j) {
  eval::StepAccuracyResult r;
  r.labelled_frames = j.at("labelled").get<int>();
  r.matched_frames = j.at("matched").get<int>();
  r.unmatched_frames = j.at("unmatched").get<int>();
  r.correct_frames = j.at("correct").get<int>();
  r.accuracy = r.labelled_frames > 0
                   ? static_cast<double>(r.correct_frames) / r.labelled_frames
                   : 0.0;
  for (const auto& c : j.at("classes")) {
    eval::ClassStepScore s;
    s.cls = c.at(0).get<int>();
    s.action = c.at(1).get<std::string>();
    s.in_reference = c.at(2).get<bool>();
    s.in_observation = c.at(3).get<bool>();
    s.support = c.at(4).get<int>();
    s.predicted = c.at(5).get<int>();
    s.correct = c.at(6).get<int>();
    s.has_coverage = c.at(7).get<bool>();
    if (s.has_coverage) s.coverage = c.at(8).get<double>();
    s.coverage_hit = c.at(9).get<bool>();
    s.UpdateRatios();
    r.classes.push_back(s);
  }
  return r;
}

json TrackedToJson(const online::AnticipationReport& r) {
  return {{"labelled", r.labelled_frames},
          {"correct", r.correct_frames},
          {"transitions", r.num_transitions},
          {"anticipated", r.num_anticipated}};
}

online::AnticipationReport TrackedFromJson(const json& j) {
  online::AnticipationReport r;
  r.labelled_frames = j.at("labelled").get<int>();
  r.correct_frames = j.at("correct").get<int>();
  r.num_transitions = j.at("transitions").get<int>();
  r.num_anticipated = j.at("anticipated").get<int>();
  return r;
}

json CalibrationToJson(const eval::CalibrationResult& r) {
  json bins = json::array();
  for (const auto& b : r.bins)
    bins.push_back({b.lower, b.upper, b.frames, b.right, b.confidence_sum});
  return {{"high_confidence", r.high_confidence},
          {"frames", r.frames},
          {"right", r.right},
          {"high_frames", r.high_frames},
          {"high_right", r.high_right},
          {"bins", bins}};
}

eval::CalibrationResult CalibrationFromJson(const json& j) {
  eval::CalibrationResult r;
  r.high_confidence = j.at("high_confidence").get<double>();
  r.frames = j.at("frames").get<int>();
  r.right = j.at("right").get<int>();
  r.high_frames = j.at("high_frames").get<int>();
  r.high_right = j.at("high_right").get<int>();
  for (const auto& b : j.at("bins")) {
    eval::CalibrationBin bin;
    bin.lower = b.at(0).get<double>();
    bin.upper = b.at(1).get<double>();
    bin.frames = b.at(2).get<int>();
    bin.right = b.at(3).get<int>();
    bin.confidence_sum = b.at(4).get<double>();
    r.bins.push_back(bin);
  }
  r.UpdateRatios();
  return r;
}

json RecordToJson(const PairRecord& r, const std::string& key) {
  json sweep = json::array();
  for (const auto& c : r.coverage.sweep) sweep.push_back(CountsToJson(c));
  json matches = json::array();
  for (const Match& m : r.matches) {
    if (m.ref_frame != kNoMatch) matches.push_back({m.obs_frame, m.ref_frame});
  }
  return {{"format", kPairFormat},
          {"key", key},
          {"task", r.task},
          {"method", r.method},
          {"reference", r.reference},
          {"observation", r.observation},
          {"coverage",
           {{"fixed", CountsToJson(r.coverage.at_fixed)},
            {"best", CountsToJson(r.coverage.best)},
            {"sweep", sweep}}},
          {"frames", FramesToJson(r.frames)},
          {"matched_frames", r.matched_frames},
          {"ref_frames", r.ref_frames},
          {"obs_frames", r.obs_frames},
          {"seconds", r.seconds},
          {"online", r.online},
          {"steps", StepsToJson(r.steps)},
          {"tracked", TrackedToJson(r.tracked)},
          {"matches", matches}};
}

// Reads a stored pair; false when absent, unreadable, or of another key.
bool ReadRecord(const std::string& path,
                const std::string& key,
                PairRecord* r) {
  if (!fs::exists(path)) return false;
  try {
    const json j = json::parse(ReadFileToString(path));
    if (j.at("format").get<int>() != kPairFormat ||
        j.at("key").get<std::string>() != key) {
      return false;
    }
    const json& c = j.at("coverage");
    r->coverage.at_fixed = CountsFromJson(c.at("fixed"));
    r->coverage.best = CountsFromJson(c.at("best"));
    r->coverage.sweep.clear();
    for (const auto& s : c.at("sweep"))
      r->coverage.sweep.push_back(CountsFromJson(s));
    r->frames = FramesFromJson(j.at("frames"));
    r->matched_frames = j.at("matched_frames").get<int>();
    r->ref_frames = j.at("ref_frames").get<int>();
    r->obs_frames = j.at("obs_frames").get<int>();
    r->seconds = j.at("seconds").get<double>();
    r->online = j.value("online", json());
    r->steps = StepsFromJson(j.at("steps"));
    r->tracked = TrackedFromJson(j.at("tracked"));
    r->matches.clear();
    for (const auto& m : j.at("matches")) {
      Match match;
      match.obs_frame = m.at(0).get<int>();
      match.ref_frame = m.at(1).get<int>();
      r->matches.push_back(match);
    }
    return true;
  } catch (const std::exception&) {
    return false;  // Damaged or foreign file: recompute.
  }
}

// Scores one pair's matches by every metric: the one code path of methods
// and baselines alike. rec->ref_frames and rec->obs_frames must be set.
void ScoreMatches(const Matches& matches,
                  const io::RunLabels& ref_labels,
                  const io::RunLabels& obs_labels,
                  const std::vector<std::string>& actions,
                  const std::vector<int>& truth,
                  const DatasetEvaluationOptions& options,
                  PairRecord* rec) {
  const eval::ClassCoverageResult coverage = eval::EvaluateClassCoverage(
      matches, ref_labels, obs_labels, options.coverage);
  rec->coverage.sweep = coverage.sweep;
  rec->coverage.at_fixed = coverage.at_fixed;
  rec->coverage.best = coverage.best;
  rec->frames = eval::EvaluateFrames(
      matches, ref_labels, obs_labels, truth, options.frames);
  rec->steps = eval::EvaluateStepAccuracy(matches, ref_labels, obs_labels);
  eval::AddClassCoverage(
      coverage, options.coverage.fixed_threshold, &rec->steps);
  // The on-line recognizer's action tracker on the same matches (default
  // action options, every match announced).
  const std::vector<online::Estimate> estimates = online::TrackMatches(
      matches, rec->obs_frames, ref_labels, actions, rec->ref_frames);
  std::vector<std::string> current(estimates.size()), next(estimates.size());
  for (size_t f = 0; f < estimates.size(); ++f) {
    current[f] = estimates[f].action;
    next[f] = estimates[f].next_action;
  }
  rec->tracked = online::EvaluateAnticipation(obs_labels, current, next);
}

std::string Fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The per-method part of the matcher options (what a pair depends on).
std::string MatcherKeyJson(matching::MatcherOptions options,
                           const std::string& method) {
  options.method = matching::MatchMethodFromString(method);
  const json all = json::parse(matching::MatcherOptionsToJson(options, -1));
  return json{{"method", method}, {method, all.at(method)}}.dump();
}

std::string CoverageKeyJson(const eval::ClassCoverageOptions& c,
                            const eval::FrameEvaluationOptions& f) {
  return json{{"area_mode", eval::AreaModeName(c.area_mode)},
              {"fixed_threshold", c.fixed_threshold},
              {"sweep", c.sweep_thresholds},
              {"count_unmatchable_frames", f.count_unmatchable_frames},
              {"frame_tolerance", f.frame_tolerance}}
      .dump();
}

void RenderPairFigure(const std::string& path,
                      const MatrixXf& matrix,
                      bool higher_is_better,
                      const PairRecord& r,
                      const io::RunLabels& ref_labels,
                      const io::RunLabels& obs_labels,
                      const eval::ClassCoverageOptions& coverage) {
  vis::MatchPlotOptions plot;
  plot.area_mode = coverage.area_mode;
  plot.matrix_is_similarity = higher_is_better;
  std::ostringstream title;
  title << r.task << " " << r.method << ": ref " << r.reference << ", obs "
        << r.observation << "  P " << Fmt(r.coverage.at_fixed.precision, 2)
        << " R " << Fmt(r.coverage.at_fixed.recall, 2) << " F1 "
        << Fmt(r.coverage.at_fixed.f1, 2);
  plot.title = title.str();
  // The matrix is drawn where it is given in frame coordinates; otherwise
  // (a reused pair, whose matrix is not kept) a white background.
  const bool by_frame =
      matrix.rows() == r.ref_frames && matrix.cols() == r.obs_frames;
  const MatrixXf none;
  vis::WritePng(
      path,
      vis::RenderMatchPlot(
          by_frame ? matrix : none, r.matches, ref_labels, obs_labels, plot));
}

// A number of the on-line report as CSV text; empty when not run.
std::string OnlineField(const json& online, const char* name) {
  if (!online.is_object() || !online.contains(name) ||
      !online[name].is_number())
    return "";
  return Fmt(online[name].get<double>(), 4);
}

std::vector<std::pair<int, int>> PairsOf(int runs, PairMode mode) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < runs; ++i) {
    for (int j = 0; j < runs; ++j) {
      if (i == j) continue;
      if (mode == PairMode::kFirstAsReference && i != 0) continue;
      pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

MethodSummary Summarize(const std::string& task,
                        const std::string& method,
                        const std::vector<const PairRecord*>& records) {
  MethodSummary s;
  s.task = task;
  s.method = method;
  std::vector<eval::ClassCoverageResult> results;
  int64_t evaluated = 0, correct = 0, recall_frames = 0, recalled = 0;
  int64_t aligned = 0;
  double error_sum = 0.0, seconds = 0.0;
  for (const PairRecord* r : records) {
    results.push_back(r->coverage);
    evaluated += r->frames.num_evaluated;
    correct += r->frames.num_correct;
    recall_frames += r->frames.num_recall_frames;
    recalled += r->frames.num_recalled_frames;
    if (r->frames.has_alignment) {
      s.has_alignment = true;
      aligned += r->frames.num_aligned;
      error_sum += r->frames.mean_abs_frame_error * r->frames.num_aligned;
    }
    seconds += r->seconds;
  }
  s.coverage = eval::SummarizeClassCoverage(results);
  // The random baseline has one record per seed and pair: count pairs.
  {
    std::vector<std::pair<std::string, std::string>> distinct;
    for (const PairRecord* r : records)
      distinct.emplace_back(r->reference, r->observation);
    std::sort(distinct.begin(), distinct.end());
    s.coverage.pairs = static_cast<int>(
        std::unique(distinct.begin(), distinct.end()) - distinct.begin());
  }
  // Steps, the action tracker, the on-line run, per class.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<eval::StepAccuracyResult> steps;
  int64_t tracked_labelled = 0, tracked_correct = 0;
  int64_t online_labelled = 0, online_correct = 0, online_transitions = 0,
          online_anticipated = 0;
  for (const PairRecord* r : records) {
    steps.push_back(r->steps);
    s.steps.labelled_frames += r->steps.labelled_frames;
    s.steps.matched_frames += r->steps.matched_frames;
    s.steps.unmatched_frames += r->steps.unmatched_frames;
    s.steps.correct_frames += r->steps.correct_frames;
    tracked_labelled += r->tracked.labelled_frames;
    tracked_correct += r->tracked.correct_frames;
    s.transitions += r->tracked.num_transitions;
    s.anticipated += r->tracked.num_anticipated;
    if (r->online.is_object()) {
      s.has_online = true;
      online_labelled += r->online.value("labelled_frames", 0);
      online_correct += r->online.value("correct_frames", 0);
      online_transitions += r->online.value("num_transitions", 0);
      online_anticipated += r->online.value("num_anticipated", 0);
      if (r->online.contains("calibration"))
        s.online_calibration.Add(
            CalibrationFromJson(r->online.at("calibration")));
    }
  }
  s.steps.accuracy =
      s.steps.labelled_frames > 0
          ? double(s.steps.correct_frames) / s.steps.labelled_frames
          : nan;
  s.tracked_accuracy =
      tracked_labelled > 0 ? double(tracked_correct) / tracked_labelled : nan;
  s.next_announced_rate =
      s.transitions > 0 ? double(s.anticipated) / s.transitions : nan;
  s.online_current_accuracy =
      online_labelled > 0 ? double(online_correct) / online_labelled : nan;
  s.online_next_announced_rate =
      online_transitions > 0 ? double(online_anticipated) / online_transitions
                             : nan;
  s.classes = eval::PoolClassScores(steps);
  s.frame_precision = evaluated > 0 ? double(correct) / evaluated : 0.0;
  s.frame_recall = recall_frames > 0 ? double(recalled) / recall_frames : 0.0;
  const double pr = s.frame_precision + s.frame_recall;
  s.frame_f1 = pr > 0 ? 2 * s.frame_precision * s.frame_recall / pr : 0.0;
  s.mean_abs_frame_error = aligned > 0
                               ? error_sum / aligned
                               : std::numeric_limits<double>::quiet_NaN();
  s.mean_seconds = records.empty() ? 0.0 : seconds / records.size();
  return s;
}

std::string SummaryMarkdown(const std::vector<MethodSummary>& summaries,
                            const std::vector<std::string>& methods,
                            const DatasetEvaluationOptions& options) {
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

}  // namespace

PairMode PairModeFromString(const std::string& name) {
  if (name == "all") return PairMode::kAll;
  if (name == "first-as-reference") return PairMode::kFirstAsReference;
  throw std::invalid_argument("unknown pair mode '" + name +
                              "' (expected all or first-as-reference)");
}

std::string PairModeToString(PairMode mode) {
  return mode == PairMode::kAll ? "all" : "first-as-reference";
}

bool DatasetEvaluationOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!dataset.empty(), dataset, "must name a dataset folder");
  ARTIS_CHECK_OPTION(!out_dir.empty(), out_dir, "must name an output folder");
  ARTIS_CHECK_OPTION(!methods.empty(), methods.size(), "must be at least 1");
  for (const auto& m : methods) {
    const bool known =
        m == "fhdof" || m == "seqslam" || m == "tpdf" || m == "track";
    ARTIS_CHECK_OPTION(
        known, m, "is not a method (fhdof, seqslam, tpdf, track)");
    const int n =
        static_cast<int>(std::count(methods.begin(), methods.end(), m));
    ARTIS_CHECK_OPTION(n == 1, m, "is listed more than once");
  }
  ARTIS_CHECK_OPTION_GE(figures, -1);
  std::string sub;
  if (!random_baseline.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(random baseline options)");
  }
  if (!calibration.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(calibration options)");
  }
  if (!matcher.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(matcher options)");
  }
  if (!coverage.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(class-coverage options)");
  }
  if (!frames.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(frame-evaluation options)");
  }
  return true;
}

std::vector<int> ReadAlignmentFile(const std::string& path) {
  std::istringstream in(ReadFileToString(path));
  std::string line;
  std::vector<int> align;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.rfind("frame", 0) == 0) continue;
    if (line.empty() || line == "\r") continue;
    int frame = 0, ref = 0;
    char comma = 0;
    std::istringstream row(line);
    if (!(row >> frame >> comma >> ref) || comma != ',' || frame < 0 ||
        ref < -1) {
      throw IoError(path + ":" + std::to_string(lineno) +
                    ": expected 'frame,ref_frame', got '" + line + "'");
    }
    if (frame >= static_cast<int>(align.size())) align.resize(frame + 1, -1);
    align[frame] = ref;
  }
  return align;
}

std::vector<int> ComposeAlignment(const std::vector<int>& ref_to_run0,
                                  bool ref_is_run0,
                                  const std::vector<int>& obs_to_run0,
                                  bool obs_is_run0,
                                  int ref_frames,
                                  int obs_frames) {
  if ((ref_to_run0.empty() && !ref_is_run0) ||
      (obs_to_run0.empty() && !obs_is_run0)) {
    return {};
  }
  auto to_run0 = [](const std::vector<int>& a, bool is_run0, int n, int f) {
    if (a.empty() && is_run0) return f < n ? f : -1;
    return f < static_cast<int>(a.size()) ? a[f] : -1;
  };
  // Run-0 frame -> first reference frame showing it.
  int max0 = 0;
  for (int g = 0; g < ref_frames; ++g)
    max0 = std::max(max0, to_run0(ref_to_run0, ref_is_run0, ref_frames, g));
  for (int f = 0; f < obs_frames; ++f)
    max0 = std::max(max0, to_run0(obs_to_run0, obs_is_run0, obs_frames, f));
  std::vector<int> from_run0(max0 + 1, -1);
  for (int g = ref_frames - 1; g >= 0; --g) {
    const int r = to_run0(ref_to_run0, ref_is_run0, ref_frames, g);
    if (r >= 0) from_run0[r] = g;
  }
  std::vector<int> truth(obs_frames, -1);
  for (int f = 0; f < obs_frames; ++f) {
    const int r = to_run0(obs_to_run0, obs_is_run0, obs_frames, f);
    if (r >= 0) truth[f] = from_run0[r];
  }
  return truth;
}

DatasetEvaluationReport EvaluateDataset(
    const DatasetEvaluationOptions& options) {
  ThrowIfInvalid(options, "DatasetEvaluationOptions");
  const std::vector<io::TaskDataset> tasks = io::LoadDatasets(options.dataset);
  const std::string cache_dir =
      options.cache_dir.empty() ? (fs::path(options.out_dir) / "cache").string()
                                : options.cache_dir;
  fs::create_directories(options.out_dir);

  // Frame-feature options per method.
  std::map<std::string, features::ExtractorOptions> extractors;
  for (const auto& m : options.methods) {
    features::ExtractorOptions ext;
    ext.method = matching::FeatureMethodFor(matching::MatchMethodFromString(m));
    ext.fhdof = options.fhdof;
    // A stack's blocks may be cnn or hands features.
    if (ext.method == "cnn" || ext.method == "stack")
      deep::RegisterCnnFrameFeatures();
    if (ext.method == "hands" || ext.method == "stack")
      hands::RegisterHandFrameFeatures();
    const auto it = options.feature_options_json.find(ext.method);
    if (it != options.feature_options_json.end())
      features::ApplyOptionsJson(it->second, &ext);
    // Fail early on bad options (and unknown methods) before any work.
    features::FrameFeatureExtractor::Create(ext);
    extractors[m] = ext;
  }
  for (const auto& [method, json_text] : options.feature_options_json) {
    (void)json_text;
    const bool known = method == "seqslam" || method == "cnn";
    ARTIS_THROW_CHECK(known,
                      "feature options JSON given for '"
                          << method
                          << "'; only seqslam and cnn take them (FHDOF "
                             "options are DatasetEvaluationOptions::fhdof)");
  }
  features::FeatureCacheOptions cache;
  cache.cache_dir = cache_dir;
  cache.video = options.video;
  cache.pipeline = options.pipeline;
  cache.progress = options.progress;

  DatasetEvaluationReport report;
  report.tasks = static_cast<int>(tasks.size());
  for (const auto& t : tasks) {
    report.pairs_total += static_cast<int>(
        PairsOf(static_cast<int>(t.runs.size()), options.pairs).size() *
        options.methods.size());
  }
  Progress progress("artis_eval pairs", report.pairs_total, options.progress);
  const std::string coverage_key =
      CoverageKeyJson(options.coverage, options.frames);

  std::vector<std::unique_ptr<PairRecord>> records;
  int done = 0;
  for (const io::TaskDataset& task : tasks) {
    const int n = static_cast<int>(task.runs.size());
    ARTIS_THROW_CHECK(n >= 2,
                      "task " << task.dir << " has " << n
                              << " run(s); at least 2 are needed");
    const auto pairs = PairsOf(n, options.pairs);
    std::vector<io::RunLabels> labels(n);
    std::vector<std::vector<int>> align(n);
    std::vector<std::string> run_key(n);
    for (int i = 0; i < n; ++i) {
      labels[i] = task.LoadLabels(i);
      const std::string align_path =
          (fs::path(task.dir) / (task.runs[i].name + ".align.csv")).string();
      if (fs::exists(align_path)) align[i] = ReadAlignmentFile(align_path);
      run_key[i] =
          FileText(task.runs[i].labels_path) + "\n" + FileText(align_path);
    }
    const bool has_alignment = std::any_of(
        align.begin() + 1, align.end(), [](const std::vector<int>& a) {
          return !a.empty();
        });
    std::vector<vis::PrCurve> curves;
    std::vector<const PairRecord*> first_method_records;
    for (size_t mi = 0; mi < options.methods.size(); ++mi) {
      const std::string& method = options.methods[mi];
      const features::ExtractorOptions& ext = extractors.at(method);
      matching::MatcherOptions matcher = options.matcher;
      matcher.method = matching::MatchMethodFromString(method);
      const std::string matcher_key = MatcherKeyJson(options.matcher, method);
      const fs::path dir = fs::path(options.out_dir) / task.name / method;
      fs::create_directories(dir);
      std::vector<std::string> cache_path(n);
      for (int i = 0; i < n; ++i)
        cache_path[i] =
            features::FeatureCachePath(task.runs[i].video, ext, cache);
      std::map<int, Descriptors> features_of;
      auto features = [&](int i) -> const Descriptors& {
        auto it = features_of.find(i);
        if (it == features_of.end()) {
          it = features_of
                   .emplace(i,
                            features::LoadOrExtractFeatures(
                                task.runs[i].video, ext, cache))
                   .first;
          // Labels past the end of the run are an error, as in artis_match.
          task.LoadLabels(i, static_cast<int>(it->second.rows()));
        }
        return it->second;
      };
      std::vector<const PairRecord*> method_records;
      for (size_t p = 0; p < pairs.size(); ++p) {
        const auto [i, j] = pairs[p];
        auto rec = std::make_unique<PairRecord>();
        rec->task = task.name;
        rec->method = method;
        rec->reference = task.runs[i].name;
        rec->observation = task.runs[j].name;
        const std::string stem = rec->reference + "__" + rec->observation;
        const std::string json_path = (dir / (stem + ".json")).string();
        const std::string png_path = (dir / (stem + ".png")).string();
        const bool want_figure =
            options.figures < 0 || static_cast<int>(p) < options.figures;
        const std::string key = Hex(Fnv1a(
            std::to_string(kPairFormat) + "\n" + cache_path[i] + "\n" +
            cache_path[j] + "\n" + matcher_key + "\n" + coverage_key + "\n" +
            run_key[i] + "\n" + run_key[j] + "\n" + std::to_string(i == 0) +
            std::to_string(j == 0) + (options.online ? "\nonline" : "")));
        if (ReadRecord(json_path, key, rec.get())) {
          ++report.pairs_reused;
          if (want_figure && !fs::exists(png_path)) {
            RenderPairFigure(png_path,
                             MatrixXf(),
                             false,
                             *rec,
                             labels[i],
                             labels[j],
                             options.coverage);
          }
        } else {
          const Descriptors& ref = features(i);
          const Descriptors& obs = features(j);
          const auto t0 = std::chrono::steady_clock::now();
          matching::MatchResult result;
          matching::MatchSequences(ref,
                                   obs,
                                   matcher,
                                   labels[i],
                                   static_cast<int>(task.actions.size()),
                                   &result);
          rec->seconds = std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - t0)
                             .count();
          rec->matches = result.matches;
          rec->matched_frames = result.NumMatched();
          rec->ref_frames = static_cast<int>(ref.rows());
          rec->obs_frames = static_cast<int>(obs.rows());
          const std::vector<int> truth = has_alignment
                                             ? ComposeAlignment(align[i],
                                                                i == 0,
                                                                align[j],
                                                                j == 0,
                                                                rec->ref_frames,
                                                                rec->obs_frames)
                                             : std::vector<int>();
          ScoreMatches(result.matches,
                       labels[i],
                       labels[j],
                       task.actions,
                       truth,
                       options,
                       rec.get());
          if (options.online) {
            // The same pair frame by frame, causally, as a robot would see it.
            online::OnlineRecognizer recognizer(
                ref,
                labels[i],
                task.actions,
                online::OnlineOptionsFromMatcher(matcher));
            online::AnticipationEvaluator anticipation(labels[j]);
            std::vector<double> confidence;
            std::vector<std::string> current;
            for (Eigen::Index f = 0; f < obs.rows(); ++f) {
              const online::Estimate e = recognizer.Push(obs.row(f));
              anticipation.Add(e);
              confidence.push_back(e.confidence);
              current.push_back(e.action);
            }
            rec->online = json::parse(anticipation.Finish().ToJson());
            rec->online["calibration"] =
                CalibrationToJson(eval::EvaluateCalibration(
                    confidence,
                    eval::ActionCorrectness(current, labels[j]),
                    options.calibration));
          }
          if (want_figure) {
            // In frame coordinates (TPDF: pooled windows mapped to frames).
            RenderPairFigure(png_path,
                             matching::MatrixInFrames(
                                 result, rec->ref_frames, rec->obs_frames),
                             result.higher_is_better,
                             *rec,
                             labels[i],
                             labels[j],
                             options.coverage);
          }
          WriteStringAtomically(json_path, RecordToJson(*rec, key).dump(1));
          ++report.pairs_computed;
        }
        method_records.push_back(rec.get());
        records.push_back(std::move(rec));
        progress.Update(++done);
      }
      MethodSummary summary = Summarize(task.name, method, method_records);
      curves.push_back(vis::PrCurveFromSweep(
          method, summary.coverage.sweep, summary.coverage.at_fixed));
      report.summaries.push_back(std::move(summary));
      if (mi == 0) first_method_records = method_records;
    }
    // The trivial baselines on the same pairs (run lengths from the first
    // method's features), scored by the same code as the methods.
    for (const char* baseline :
         {eval::kLinearBaselineName, eval::kRandomBaselineName}) {
      const bool random = std::string(baseline) == eval::kRandomBaselineName;
      const std::vector<uint64_t> seeds =
          random ? options.random_baseline.Seeds() : std::vector<uint64_t>{0};
      std::vector<const PairRecord*> baseline_records;
      for (size_t p = 0; p < pairs.size(); ++p) {
        const auto [i, j] = pairs[p];
        const PairRecord& like = *first_method_records[p];
        for (const uint64_t seed : seeds) {
          auto rec = std::make_unique<PairRecord>();
          rec->task = task.name;
          rec->method = baseline;
          rec->reference = like.reference;
          rec->observation = like.observation;
          rec->ref_frames = like.ref_frames;
          rec->obs_frames = like.obs_frames;
          rec->has_seed = random;
          rec->seed = seed;
          rec->matches = random ? eval::RandomMatches(
                                      rec->ref_frames, rec->obs_frames, seed)
                                : eval::LinearTimeWarpMatches(rec->ref_frames,
                                                              rec->obs_frames);
          rec->matched_frames = rec->obs_frames;
          const std::vector<int> truth = has_alignment
                                             ? ComposeAlignment(align[i],
                                                                i == 0,
                                                                align[j],
                                                                j == 0,
                                                                rec->ref_frames,
                                                                rec->obs_frames)
                                             : std::vector<int>();
          ScoreMatches(rec->matches,
                       labels[i],
                       labels[j],
                       task.actions,
                       truth,
                       options,
                       rec.get());
          baseline_records.push_back(rec.get());
          records.push_back(std::move(rec));
        }
      }
      MethodSummary summary = Summarize(task.name, baseline, baseline_records);
      summary.baseline = true;
      curves.push_back(vis::PrCurveFromSweep(
          baseline, summary.coverage.sweep, summary.coverage.at_fixed));
      report.summaries.push_back(std::move(summary));
    }
    vis::PrPlotOptions pr;
    pr.title = task.name + ": class coverage P/R (" +
               PairModeToString(options.pairs) + " pairs)";
    vis::WritePng(
        (fs::path(options.out_dir) / task.name / "pr_curves.png").string(),
        vis::RenderPrCurves(curves, pr));
  }
  progress.Finish();

  // pairs.csv
  std::ostringstream csv;
  csv << "task,method,reference,observation,precision,recall,f1,tp,fp,fn,"
         "best_threshold,best_precision,best_recall,best_f1,frame_precision,"
         "frame_recall,frame_f1,mean_abs_frame_error,matched_frames,"
         "ref_frames,obs_frames,seconds,online_current_accuracy,"
         "online_anticipation_rate,online_mean_frames_early,seed,"
         "step_accuracy,tracked_accuracy,next_announced_rate,transitions,"
         "online_high_conf_share,online_high_conf_accuracy\n";
  for (const auto& r : records) {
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
        << OnlineField(r->online, "current_accuracy") << ","
        << OnlineField(r->online, "anticipation_rate") << ","
        << OnlineField(r->online, "mean_frames_early") << ","
        << (r->has_seed ? std::to_string(r->seed) : "") << ","
        << Fmt(r->steps.accuracy, 4) << ","
        << Fmt(r->tracked.labelled_frames > 0
                   ? double(r->tracked.correct_frames) /
                         r->tracked.labelled_frames
                   : std::numeric_limits<double>::quiet_NaN(),
               4)
        << ","
        << Fmt(r->tracked.num_transitions > 0
                   ? double(r->tracked.num_anticipated) /
                         r->tracked.num_transitions
                   : std::numeric_limits<double>::quiet_NaN(),
               4)
        << "," << r->tracked.num_transitions << ",";
    if (r->online.is_object() && r->online.contains("calibration")) {
      const eval::CalibrationResult c =
          CalibrationFromJson(r->online.at("calibration"));
      csv << Fmt(c.high_share, 4) << "," << Fmt(c.high_accuracy, 4);
    } else {
      csv << ",";
    }
    csv << "\n";
  }
  WriteStringAtomically(fs::path(options.out_dir) / "pairs.csv", csv.str());

  // summary.csv and summary.md
  std::ostringstream sum;
  sum << "task,method,precision,recall,f1,pairs,baseline,frame_precision,"
         "frame_recall,frame_f1,step_accuracy,tracked_accuracy,"
         "next_announced_rate,transitions,online_current_accuracy,"
         "online_next_announced_rate,online_high_conf_share,"
         "online_high_conf_accuracy,online_ece\n";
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
    sum << "\n";
  }
  WriteStringAtomically(fs::path(options.out_dir) / "summary.csv", sum.str());
  // classes.csv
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
  WriteStringAtomically(fs::path(options.out_dir) / "classes.csv", cls.str());
  std::vector<std::string> columns = options.methods;
  columns.push_back(eval::kLinearBaselineName);
  columns.push_back(eval::kRandomBaselineName);
  WriteStringAtomically(fs::path(options.out_dir) / "summary.md",
                        SummaryMarkdown(report.summaries, columns, options));
  return report;
}

}  // namespace artis::apps
