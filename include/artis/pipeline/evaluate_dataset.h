#pragma once

// The dataset evaluation behind artis_eval and artis.evaluate_dataset: for
// every task folder of a dataset and every method, extract the runs'
// features once (cached HDF5, features/feature_cache.h), match pairs of runs
// (matching/matcher.h), evaluate each pair by class coverage and frame by
// frame (eval/), beside the trivial baselines, and write the files of
// evaluation_report.h plus per pair
//
//   OUT/<task>/<method>/<ref>__<obs>.json  per-pair result (idempotence)
//   OUT/<task>/<method>/<ref>__<obs>.png   Fig. 3 / Fig. 4 style match plot
//
// Idempotent: a pair whose input key (feature cache files of both runs, label
// and alignment files, matcher and evaluation options) equals the one stored
// in its JSON is not recomputed; features are loaded (or extracted) only for
// pairs that need computing. Off-line matches (methods and baselines) also
// go through the on-line recognizer's action tracker (online::TrackMatches)
// for the current action after hysteresis and the next-step announcements.
// True alignments: alignment.h.

#include "artis/pipeline/evaluate_options.h"
#include "artis/pipeline/evaluation_report.h"

namespace artis::pipeline {

/// Runs the plan of evaluation_plan.h in this process: the extractions,
/// the pairs, then the reduce step. Throws std::invalid_argument on bad
/// options or unknown methods, IoError on missing datasets and unwritable
/// files.
EvaluationReport EvaluateDataset(const EvaluateOptions& options);

}  // namespace artis::pipeline
