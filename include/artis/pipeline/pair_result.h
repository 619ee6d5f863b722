#pragma once

// The result of one pair of runs (one method or baseline, one reference, one
// observation): every metric the summary and pairs.csv need, as computed by
// ScorePair, and its JSON form (the per-pair file
// OUT/<task>/<method>/<ref>__<obs>.json, and what a pair task sends back when
// it runs in another process).

#include <cstdint>
#include <string>
#include <vector>

#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/eval/step_accuracy.h"
#include "artis/io/labels.h"
#include "artis/online/anticipation.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/util/types.h"

namespace artis::pipeline {

/// Version of the per-pair JSON and of the way results are computed; part of
/// every pair's input key.
constexpr int kPairFormat = 2;

struct PairResult {
  std::string task, method, reference, observation;
  eval::ClassCoverageResult coverage;  // sweep, at_fixed, best only
  eval::FrameEvaluationResult frames;
  int matched_frames = 0;
  int ref_frames = 0;
  int obs_frames = 0;
  /// Matcher time (seconds).
  double seconds = 0.0;
  Matches matches;
  /// On-line anticipation metrics (EvaluateOptions::online) as a JSON object
  /// (online::AnticipationReport::ToJson plus "calibration", and with a
  /// fixed-lag output "fixed_lag" and the "lagged_*" counts, accuracies and
  /// calibration: docs/EVALUATION.md, "Fixed lag"); empty when not run.
  std::string online_json;
  /// The random baseline's seed (baselines are not stored).
  bool has_seed = false;
  uint64_t seed = 0;
  /// Step accuracy and per-class scores of the matches.
  eval::StepAccuracyResult steps;
  /// The matches through the action tracker (counts only).
  online::AnticipationReport tracked;
  /// Read back from its stored file rather than computed (not stored).
  bool reused = false;
};

/// Scores a pair's matches by every metric: the one code path of methods and
/// baselines alike. result->ref_frames and result->obs_frames must be set.
void ScorePair(const Matches& matches,
               const io::RunLabels& ref_labels,
               const io::RunLabels& obs_labels,
               const std::vector<std::string>& actions,
               const std::vector<int>& truth,
               const EvaluateOptions& options,
               PairResult* result);

/// The stored JSON of a pair, with its input key.
std::string PairResultToJson(const PairResult& result,
                             const std::string& key,
                             int indent = 1);

/// Reads a pair's JSON; false when it is not valid, of another format or of
/// another key (empty `key`: any key).
bool PairResultFromJson(const std::string& text,
                        const std::string& key,
                        PairResult* result);

}  // namespace artis::pipeline
