#include "artis/pipeline/method_summary.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "internal.h"

namespace artis::pipeline {

MethodSummary SummarizePairs(const std::string& task,
                             const std::string& method,
                             const std::vector<const PairResult*>& records) {
  MethodSummary s;
  s.task = task;
  s.method = method;
  std::vector<eval::ClassCoverageResult> results;
  int64_t evaluated = 0, correct = 0, recall_frames = 0, recalled = 0;
  int64_t aligned = 0;
  double error_sum = 0.0, seconds = 0.0;
  for (const PairResult* r : records) {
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
    for (const PairResult* r : records)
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
  int64_t lagged_labelled = 0, lagged_correct = 0, lagged_causal = 0;
  for (const PairResult* r : records) {
    steps.push_back(r->steps);
    s.steps.labelled_frames += r->steps.labelled_frames;
    s.steps.matched_frames += r->steps.matched_frames;
    s.steps.unmatched_frames += r->steps.unmatched_frames;
    s.steps.correct_frames += r->steps.correct_frames;
    tracked_labelled += r->tracked.labelled_frames;
    tracked_correct += r->tracked.correct_frames;
    s.transitions += r->tracked.num_transitions;
    s.anticipated += r->tracked.num_anticipated;
    const nlohmann::json online = internal::OnlineJson(r->online_json);
    if (online.is_object()) {
      s.has_online = true;
      online_labelled += online.value("labelled_frames", 0);
      online_correct += online.value("correct_frames", 0);
      online_transitions += online.value("num_transitions", 0);
      online_anticipated += online.value("num_anticipated", 0);
      if (online.contains("calibration"))
        s.online_calibration.Add(
            internal::CalibrationFromJson(online.at("calibration")));
      // The fixed-lag output, where the run had one (pair_task.cc).
      if (online.value("fixed_lag", 0) > 0) {
        s.fixed_lag = std::max(s.fixed_lag, online.value("fixed_lag", 0));
        lagged_labelled += online.value("lagged_labelled_frames", 0);
        lagged_correct += online.value("lagged_correct_frames", 0);
        lagged_causal += online.value("lagged_causal_correct_frames", 0);
        if (online.contains("lagged_calibration"))
          s.online_lagged_calibration.Add(
              internal::CalibrationFromJson(online.at("lagged_calibration")));
      }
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
  s.online_lagged_accuracy =
      lagged_labelled > 0 ? double(lagged_correct) / lagged_labelled : nan;
  s.online_lagged_causal_accuracy =
      lagged_labelled > 0 ? double(lagged_causal) / lagged_labelled : nan;
  s.classes = eval::PoolClassScores(steps);
  s.frame_precision = evaluated > 0 ? double(correct) / evaluated : 0.0;
  s.frame_recall = recall_frames > 0 ? double(recalled) / recall_frames : 0.0;
  const double pr = s.frame_precision + s.frame_recall;
  s.frame_f1 = pr > 0 ? 2 * s.frame_precision * s.frame_recall / pr : 0.0;
  s.mean_abs_frame_error = aligned > 0 ? error_sum / aligned : nan;
  s.mean_seconds = records.empty() ? 0.0 : seconds / records.size();
  return s;
}

}  // namespace artis::pipeline
