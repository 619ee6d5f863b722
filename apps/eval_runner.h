#pragma once

// The dataset evaluation loop behind artis_eval: for every task folder of a
// dataset and every method, extract the runs' features once (cached HDF5,
// features/feature_cache.h), match pairs of runs (matching/matcher.h),
// evaluate each pair by class coverage and frame by frame (eval/), and write
//
//   OUT/pairs.csv                      one row per (task, method, ref, obs)
//                                      (the random baseline: one per seed)
//   OUT/summary.csv                    task,method,precision,recall,f1,pairs
//                                      (pooled TP/FP/FN at the fixed
//                                      threshold, SummarizeClassCoverage),
//                                      then the frame, step, next-step and
//                                      on-line columns (see docs/EVALUATION.md)
//   OUT/classes.csv                    per task, method and action: the
//                                      per-class scores (step_accuracy.h)
//   OUT/summary.md                     the same as Markdown tables (fixed and
//                                      best threshold, frame-based metrics,
//                                      steps, per class, calibration)
//
// Every task's tables hold the two trivial baselines of eval/baselines.h
// beside the methods, as methods "linear" (the diagonal) and "random" (counts
// summed over RandomBaselineOptions::seeds seeds), scored by the same code
// as the methods' matches (ScoreMatches in eval_runner.cc). Off-line matches
// (methods and baselines) also go through the on-line recognizer's action
// tracker (online::TrackMatches) for the current action after hysteresis and
// the next-step announcements.
//   OUT/<task>/pr_curves.png           P/R curves of all methods
//   OUT/<task>/<method>/<ref>__<obs>.json  per-pair result (idempotence)
//   OUT/<task>/<method>/<ref>__<obs>.png   Fig. 3 / Fig. 4 style match plot
//
// Idempotent: a pair whose input key (feature cache files of both runs, label
// and alignment files, matcher and evaluation options) equals the one stored
// in its JSON is not recomputed; features are loaded (or extracted) only for
// pairs that need computing. All files are written atomically.
//
// True alignment: a synthetic run <run>.align.csv ("frame,ref_frame") maps
// its frames onto run 0 (-1 = undefined). For a pair (ref i, obs j) the truth
// of obs frame f is the first frame of run i that its alignment maps to the
// same run-0 frame as f (run 0 maps onto itself); -1 where there is none.

#include <map>
#include <string>
#include <vector>

#include "artis/eval/baselines.h"
#include "artis/eval/calibration.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/eval/step_accuracy.h"
#include "artis/features/extractor.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"

namespace artis::apps {

enum class PairMode {
  kAll,               ///< Every ordered pair (i, j), i != j.
  kFirstAsReference,  ///< Run 0 as reference, every other run observed.
};

/// "all", "first-as-reference"; throws std::invalid_argument otherwise.
PairMode PairModeFromString(const std::string& name);
std::string PairModeToString(PairMode mode);

struct DatasetEvaluationOptions {
  /// Dataset root (folder of task folders) or one task folder.
  std::string dataset;
  /// Matchers: "fhdof", "seqslam", "tpdf" (tpdf needs the "cnn" features).
  std::vector<std::string> methods = {"fhdof", "tpdf", "seqslam"};
  /// Which pairs of runs of a task are matched.
  PairMode pairs = PairMode::kAll;
  /// Output folder (created).
  std::string out_dir;
  /// Feature cache folder; empty = <out_dir>/cache.
  std::string cache_dir;
  /// Per-pair match plots per task and method: the first N pairs in pair
  /// order; -1 = all pairs, 0 = none.
  int figures = 3;
  /// Options of the "fhdof" frame features (defaults: fhdof.h).
  features::FhdofOptions fhdof;
  /// Options of the other frame-feature methods ("seqslam", "cnn"), each a
  /// flat JSON object as features::ApplyOptionsJson reads (absent or "{}" =
  /// the method's defaults).
  std::map<std::string, std::string> feature_options_json;
  /// How the videos are read (range, stride) and decoded.
  io::VideoSourceOptions video;
  features::PipelineOptions pipeline;
  /// Matcher options (method is set per method).
  matching::MatcherOptions matcher;
  /// Class-coverage evaluation (fixed threshold 0.5, sweep 0..1 step 0.05).
  eval::ClassCoverageOptions coverage;
  /// Frame-based evaluation.
  eval::FrameEvaluationOptions frames;
  /// The random baseline's seeds (5 seeds from 1).
  eval::RandomBaselineOptions random_baseline;
  /// Calibration of the on-line confidence (>= 0.9, 10 bins).
  eval::CalibrationOptions calibration;
  /// Progress (pairs done, time left) and extraction progress on stderr.
  bool progress = true;
  /// Also run every pair through the on-line recognizer (causal, frame by
  /// frame; online/online_recognizer.h with the matcher's options) and record
  /// its anticipation metrics (online/anticipation.h) in pairs.csv.
  bool online = false;

  bool Check(std::string* why = nullptr) const;
};

/// Pooled result of one task and method.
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
  /// --online: the on-line recognizer's current-step accuracy, next-step
  /// rate and confidence calibration (pooled); has_online false otherwise.
  bool has_online = false;
  double online_current_accuracy = 0.0;
  double online_next_announced_rate = 0.0;
  eval::CalibrationResult online_calibration;
  /// Per-class scores pooled over the pairs.
  std::vector<eval::PooledClassScore> classes;
};

struct DatasetEvaluationReport {
  int tasks = 0;
  int pairs_total = 0;
  int pairs_reused = 0;
  int pairs_computed = 0;
  std::vector<MethodSummary> summaries;
};

/// Runs the evaluation and writes the files listed above. Throws
/// std::invalid_argument on bad options or unknown methods, IoError on
/// missing datasets and unwritable files.
DatasetEvaluationReport EvaluateDataset(
    const DatasetEvaluationOptions& options);

/// Reads a true-alignment file ("frame,ref_frame" rows); throws IoError.
std::vector<int> ReadAlignmentFile(const std::string& path);

/// The truth of a pair from per-run alignments onto run 0 (see the header
/// comment); an empty alignment stands for run 0 itself only when
/// `*_is_run0`; otherwise the result is empty (unknown).
std::vector<int> ComposeAlignment(const std::vector<int>& ref_to_run0,
                                  bool ref_is_run0,
                                  const std::vector<int>& obs_to_run0,
                                  bool obs_is_run0,
                                  int ref_frames,
                                  int obs_frames);

}  // namespace artis::apps
