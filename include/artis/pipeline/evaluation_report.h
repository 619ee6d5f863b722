#pragma once

// The reduce step of the evaluation plan: from the pair results (in plan
// order) the trivial baselines on the same pairs, the summaries per task and
// method, and the output files
//
//   OUT/pairs.csv        one row per (task, method, ref, obs) (the random
//                        baseline: one per seed)
//   OUT/summary.csv      task,method,precision,recall,f1,pairs (pooled
//                        TP/FP/FN at the fixed threshold), then the frame,
//                        step, next-step and on-line columns, and only
//                        when a method has a fixed-lag output its
//                        fixed_lag, online_lagged_* columns (see
//                        docs/EVALUATION.md)
//   OUT/classes.csv      per task, method and action: the per-class scores
//   OUT/summary.md       the same as Markdown tables
//   OUT/summary.json     {"artis_version", "config": the EvaluateOptions
//                        of the run (its Visit JSON; EvaluateOptions.
//                        from_dict reads it back), "tasks", "pairs_total",
//                        "summary": summary.csv's rows as objects}
//   OUT/<task>/pr_curves.png  P/R curves of the methods and baselines
//
// Every task's tables hold the two trivial baselines of eval/baselines.h
// beside the methods, as methods "linear" (the diagonal) and "random" (counts
// summed over RandomBaselineOptions::seeds seeds), scored by the same code
// as the methods' matches (ScorePair). All files are written atomically.

#include <memory>
#include <string>
#include <vector>

#include "artis/pipeline/evaluate_options.h"
#include "artis/pipeline/evaluation_plan.h"
#include "artis/pipeline/method_summary.h"
#include "artis/pipeline/pair_result.h"

namespace artis::pipeline {

struct EvaluationReport {
  int tasks = 0;
  int pairs_total = 0;
  int pairs_reused = 0;
  int pairs_computed = 0;
  /// Per task: the methods, then the baselines linear and random.
  std::vector<MethodSummary> summaries;
  /// Every pair result, in pairs.csv order (methods, then baselines).
  std::vector<PairResult> pairs;
};

/// The reduce step: `results[k]` is the result of `plan.pairs[k]`. Writes
/// the files above; throws IoError when they cannot be written.
EvaluationReport ReduceEvaluation(const EvaluationPlan& plan,
                                  const std::vector<PairResult>& results,
                                  const EvaluateOptions& options);

/// The text of the output files of a report.
std::string PairsCsv(const EvaluationReport& report);
std::string SummaryCsv(const EvaluationReport& report);
std::string ClassesCsv(const EvaluationReport& report);
std::string SummaryMarkdown(const EvaluationReport& report,
                            const EvaluateOptions& options);
std::string SummaryJson(const EvaluationReport& report,
                        const EvaluateOptions& options);

}  // namespace artis::pipeline
