#include "artis/pipeline/pair_result.h"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artis/online/action_tracker.h"
#include "internal.h"

namespace artis::pipeline {
namespace {

using nlohmann::json;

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

}  // namespace

namespace internal {

std::string Fmt(double v, int digits) {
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

json OnlineJson(const std::string& text) {
  return text.empty() ? json() : json::parse(text);
}

}  // namespace internal

void ScorePair(const Matches& matches,
               const io::RunLabels& ref_labels,
               const io::RunLabels& obs_labels,
               const std::vector<std::string>& actions,
               const std::vector<int>& truth,
               const EvaluateOptions& options,
               PairResult* rec) {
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

std::string PairResultToJson(const PairResult& r,
                             const std::string& key,
                             int indent) {
  json sweep = json::array();
  for (const auto& c : r.coverage.sweep) sweep.push_back(CountsToJson(c));
  json matches = json::array();
  for (const Match& m : r.matches) {
    if (m.ref_frame != kNoMatch) matches.push_back({m.obs_frame, m.ref_frame});
  }
  const json j = {{"format", kPairFormat},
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
                  {"online", internal::OnlineJson(r.online_json)},
                  {"steps", StepsToJson(r.steps)},
                  {"tracked", TrackedToJson(r.tracked)},
                  {"matches", matches}};
  return j.dump(indent);
}

bool PairResultFromJson(const std::string& text,
                        const std::string& key,
                        PairResult* r) {
  try {
    const json j = json::parse(text);
    if (j.at("format").get<int>() != kPairFormat ||
        (!key.empty() && j.at("key").get<std::string>() != key)) {
      return false;
    }
    r->task = j.value("task", r->task);
    r->method = j.value("method", r->method);
    r->reference = j.value("reference", r->reference);
    r->observation = j.value("observation", r->observation);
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
    const json online = j.value("online", json());
    r->online_json = online.is_null() ? std::string() : online.dump();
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
    return false;  // Damaged or foreign text.
  }
}

}  // namespace artis::pipeline
