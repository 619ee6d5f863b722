#include "artis/pipeline/evaluate_dataset.h"

#include "artis/pipeline/evaluation_plan.h"
#include "artis/util/progress.h"

namespace artis::pipeline {

EvaluationReport EvaluateDataset(const EvaluateOptions& options) {
  const EvaluationPlan plan = MakeEvaluationPlan(options);
  for (const ExtractionTask& task : plan.extractions)
    RunExtractionTask(task, options);
  Progress progress("artis_eval pairs",
                    static_cast<int64_t>(plan.pairs.size()),
                    options.progress);
  std::vector<PairResult> results;
  results.reserve(plan.pairs.size());
  for (const PairTask& task : plan.pairs) {
    results.push_back(RunPairTask(task, options));
    progress.Update(static_cast<int64_t>(results.size()));
  }
  progress.Finish();
  return ReduceEvaluation(plan, results, options);
}

}  // namespace artis::pipeline
