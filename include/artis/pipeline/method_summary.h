#pragma once

// Pooled result of one task and method (or baseline) over its pairs: a row
// of summary.csv.

#include <string>
#include <vector>

#include "artis/eval/calibration.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/step_accuracy.h"
#include "artis/pipeline/pair_result.h"

namespace artis::pipeline {

struct MethodSummary {
  std::string task;
  std::string method;
  eval::CoverageSummary coverage;
  /// Frame-based metrics pooled over pairs (sums of the counts).
  double frame_precision = 0.0;
  double frame_recall = 0.0;
  double frame_f1 = 0.0;
  /// Mean absolute frame error over all aligned matches; NaN when unknown.
  double mean_abs_frame_error = 0.0;
  bool has_alignment = false;
  /// Mean matcher time per pair (seconds).
  double mean_seconds = 0.0;
  /// A trivial baseline (eval/baselines.h), not a matcher.
  bool baseline = false;
  /// Per-frame step accuracy of the matches (pooled counts; step_accuracy.h).
  eval::StepAccuracyResult steps;
  /// The matches through the action tracker (online::TrackMatches): current
  /// action accuracy after hysteresis, and next step announced on the frame
  /// before each observation transition (pooled counts; NaN without any).
  double tracked_accuracy = 0.0;
  int transitions = 0;
  int anticipated = 0;
  double next_announced_rate = 0.0;
  /// EvaluateOptions::online: the on-line recognizer's current-step
  /// accuracy, next-step rate and confidence calibration (pooled);
  /// has_online false otherwise.
  bool has_online = false;
  double online_current_accuracy = 0.0;
  double online_next_announced_rate = 0.0;
  eval::CalibrationResult online_calibration;
  /// The on-line recognizer's fixed-lag output (method track with
  /// matcher.track.fixed_lag L > 0 and EvaluateOptions::online;
  /// docs/ONLINE.md, "Fixed lag"): fixed_lag = L of its pairs (0: no lagged
  /// output -- L = 0, a paper method, a baseline or no on-line run; the
  /// fields below are then unset). Scored, like the causal step, against the
  /// observation's labels, on the labelled frames that get a lagged step (all
  /// but the last L of each run): the lagged step's accuracy, the causal
  /// current step's accuracy on the same frames, and the calibration of
  /// lagged_confidence (pooled counts; NaN without frames).
  int fixed_lag = 0;
  double online_lagged_accuracy = 0.0;
  double online_lagged_causal_accuracy = 0.0;
  eval::CalibrationResult online_lagged_calibration;
  /// Per-class scores pooled over the pairs.
  std::vector<eval::PooledClassScore> classes;
};

/// Pools the pairs of one task and method (the random baseline: one result
/// per seed and pair; pairs are counted once).
MethodSummary SummarizePairs(const std::string& task,
                             const std::string& method,
                             const std::vector<const PairResult*>& results);

}  // namespace artis::pipeline
