// The evaluation plan on the demo dataset (data/demo: one task of 2 runs):
// its tasks, their JSON round trip, and the plan run task by task through
// JSON (as on Dask workers) reducing to the same summary as
// EvaluateDataset; a rerun plans no extraction and reuses every pair.
#include "artis/pipeline/evaluation_plan.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "artis/pipeline/evaluate_dataset.h"
#include "artis/pipeline/evaluation_report.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::pipeline {
namespace {

namespace fs = std::filesystem;

EvaluateOptions DemoOptions(const std::string& out) {
  EvaluateOptions o;
  o.dataset = test::SourcePath("data/demo");
  o.out_dir = out;
  o.methods = {"seqslam"};
  o.figures = 0;
  o.progress = false;
  return o;
}

TEST(PairsOf, Modes) {
  EXPECT_EQ(PairsOf(3, PairMode::kAll),
            (std::vector<std::pair<int, int>>{
                {0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}}));
  EXPECT_EQ(PairsOf(3, PairMode::kFirstAsReference),
            (std::vector<std::pair<int, int>>{{0, 1}, {0, 2}}));
}

TEST(EvaluationPlan, DemoTasksRoundTripAndReduceLikeTheSerialRun) {
  const std::string root = test::TempDir() + "/pipeline_plan";
  fs::remove_all(root);
  const EvaluateOptions serial_options = DemoOptions(root + "/serial");
  const EvaluationReport serial = EvaluateDataset(serial_options);
  EXPECT_EQ(serial.pairs_computed, 2);

  const EvaluateOptions options = DemoOptions(root + "/tasks");
  const EvaluationPlan plan = MakeEvaluationPlan(options);
  ASSERT_EQ(plan.tasks.size(), 1u);
  EXPECT_EQ(plan.tasks[0].name, "kallax");
  // One extraction per run, two ordered pairs.
  ASSERT_EQ(plan.extractions.size(), 2u);
  ASSERT_EQ(plan.pairs.size(), 2u);
  EXPECT_EQ(plan.pairs_stored, 0);
  EXPECT_EQ(plan.pairs[0].reference, 0);
  EXPECT_EQ(plan.pairs[0].observation, 1);
  EXPECT_EQ(plan.pairs[1].reference, 1);
  EXPECT_TRUE(plan.pairs[0].task_has_alignment);
  for (const ExtractionTask& e : plan.extractions) {
    const ExtractionTask back = ExtractionTaskFromJson(ExtractionTaskToJson(e));
    EXPECT_EQ(back.video, e.video);
    EXPECT_EQ(back.cache_path, e.cache_path);
    RunExtractionTask(back, options);
    EXPECT_TRUE(fs::exists(e.cache_path)) << e.cache_path;
  }
  std::vector<PairResult> results;
  for (const PairTask& t : plan.pairs) {
    const std::string text = PairTaskToJson(t);
    const PairTask back = PairTaskFromJson(text);
    EXPECT_EQ(PairTaskToJson(back), text);
    const PairResult r = RunPairTask(back, options);
    EXPECT_FALSE(r.reused);
    // The result crosses processes as JSON.
    PairResult received;
    ASSERT_TRUE(
        PairResultFromJson(PairResultToJson(r, t.key), t.key, &received));
    EXPECT_FALSE(
        PairResultFromJson(PairResultToJson(r, t.key), "other", &received));
    results.push_back(received);
  }
  const EvaluationReport report = ReduceEvaluation(plan, results, options);
  EXPECT_EQ(SummaryCsv(report), SummaryCsv(serial));
  EXPECT_EQ(ClassesCsv(report), ClassesCsv(serial));
  // seqslam, linear, random; seqslam F1 0.4545 on the demo (as artis_eval).
  ASSERT_EQ(report.summaries.size(), 3u);
  EXPECT_NEAR(report.summaries[0].coverage.at_fixed.f1, 0.4545, 1e-4);
  EXPECT_TRUE(report.summaries[2].baseline);
  // pairs.csv: seqslam 2, linear 2, random 2 x 5 seeds.
  EXPECT_EQ(report.pairs.size(), 14u);

  // A rerun: every pair stored, nothing to extract.
  const EvaluationPlan again = MakeEvaluationPlan(options);
  EXPECT_EQ(again.pairs_stored, 2);
  EXPECT_TRUE(again.extractions.empty());
  EXPECT_TRUE(RunPairTask(again.pairs[0], options).reused);
  // Results out of plan order are refused.
  std::vector<PairResult> short_results = {results[0]};
  EXPECT_THROW(ReduceEvaluation(plan, short_results, options),
               std::invalid_argument);
}

TEST(EvaluationPlan, BadOptionsAndDatasets) {
  EvaluateOptions o = DemoOptions(test::TempDir() + "/pipeline_bad");
  o.methods = {"sift"};
  EXPECT_THROW(MakeEvaluationPlan(o), std::invalid_argument);
  o = DemoOptions(test::TempDir() + "/pipeline_bad");
  o.dataset = test::TempDir() + "/no_such_dataset";
  EXPECT_THROW(MakeEvaluationPlan(o), IoError);
  EXPECT_THROW(PairTaskFromJson("{}"), std::invalid_argument);
  EXPECT_THROW(ExtractionTaskFromJson("not json"), std::invalid_argument);
}

}  // namespace
}  // namespace artis::pipeline
