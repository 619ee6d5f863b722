#pragma once

// The dataset evaluation as a plan of independent tasks:
//
//   extractions   one ExtractionTask per (run, method) whose features a pair
//                 to compute needs (deduplicated by cache file; none for a
//                 pair whose stored result is current);
//   pairs         one PairTask per (task, method, reference, observation),
//                 in output order;
//   reduce        ReduceEvaluation (evaluation_report.h): the baselines,
//                 summaries, tables and figures from the pair results.
//
// Every extraction may run in parallel; every pair after the extractions it
// needs (or on its own: it extracts what is missing); the reduce step after
// all pairs. EvaluateDataset (evaluate_dataset.h) runs them in turn;
// Python's evaluate_dataset(client=...) maps them onto a Dask cluster.

#include <string>
#include <vector>

#include "artis/io/task_dataset.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/pipeline/extraction_task.h"
#include "artis/pipeline/pair_task.h"

namespace artis::pipeline {

struct EvaluationPlan {
  /// The task folders of the dataset, in order.
  std::vector<io::TaskDataset> tasks;
  std::vector<ExtractionTask> extractions;
  /// Per task, per method (options.methods order), per pair.
  std::vector<PairTask> pairs;
  /// How many pairs have a current stored result.
  int pairs_stored = 0;
};

/// The pairs of a task of `runs` runs in `mode`, in order.
std::vector<std::pair<int, int>> PairsOf(int runs, PairMode mode);

/// Plans the evaluation: checks the options (std::invalid_argument), loads
/// the dataset (IoError), creates the output folders and decides which
/// pairs are stored and which features must be extracted.
EvaluationPlan MakeEvaluationPlan(const EvaluateOptions& options);

}  // namespace artis::pipeline
