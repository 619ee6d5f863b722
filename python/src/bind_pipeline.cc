// Python bindings of the pipeline module: the dataset evaluation of
// artis_eval as a plan of tasks (extractions, pairs) and a reduce step, each
// a call into the library with the GIL released. Tasks and pair results
// cross as JSON text, so that python/artis/pipeline.py can run them in this
// process or on Dask workers. Conversion only; the rules live in
// include/artis/pipeline/*.h.
#include <utility>
#include <vector>

#include "artis/deep/cnn_frame_features.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/pipeline/evaluate_dataset.h"
#include "artis/pipeline/evaluation_plan.h"
#include "artis/pipeline/evaluation_report.h"
#include "bindings.h"
#include "options_class.h"

namespace artis::python {
namespace {

using pipeline::EvaluateOptions;
using pipeline::EvaluationPlan;
using pipeline::EvaluationReport;

}  // namespace

void BindPipeline(py::module_& m) {
  // From the options' descriptions (options_class.h): the --eval.* flags
  // of artis_eval and their nested groups.
  BindOptionsClass<eval::ClassCoverageOptions>(
      m,
      "ClassCoverageOptions",
      "Class-coverage evaluation (--eval.coverage.*).");
  BindOptionsClass<eval::FrameEvaluationOptions>(
      m, "FrameEvaluationOptions", "Frame-based evaluation (--eval.frames.*).");
  BindOptionsClass<eval::RandomBaselineOptions>(
      m,
      "RandomBaselineOptions",
      "The random-alignment baseline (--eval.random_baseline.*).");
  BindOptionsClass<eval::CalibrationOptions>(
      m,
      "CalibrationOptions",
      "Calibration of the on-line confidence (--eval.calibration.*).");
  BindOptionsClass<features::PipelineOptions>(
      m, "PipelineOptions", "The decode pipeline (--pipeline.*).");
  BindOptionsClass<pipeline::EvaluationFeatureOptions>(
      m,
      "EvaluationFeatureOptions",
      "Frame features of every method (--features.fhdof.*, "
      "--features.hofmbh.*, --features.seqslam.*, --features.cnn.*, "
      "--features.hands.*, --features.stack.*).");
  BindOptionsClass<EvaluateOptions>(
      m,
      "EvaluateOptions",
      "Options of the dataset evaluation (pipeline/evaluate_options.h; the "
      "--eval.* flags of artis_eval, matcher = its matcher flags); defaults "
      "are artis_eval's.");

  py::class_<EvaluationPlan>(
      m,
      "EvaluationPlan",
      "The evaluation as independent tasks (pipeline/evaluation_plan.h)")
      .def_property_readonly(
          "extraction_tasks",
          [](const EvaluationPlan& p) {
            std::vector<std::string> out;
            for (const auto& t : p.extractions)
              out.push_back(pipeline::ExtractionTaskToJson(t));
            return out;
          })
      .def_property_readonly("pair_tasks",
                             [](const EvaluationPlan& p) {
                               std::vector<std::string> out;
                               for (const auto& t : p.pairs)
                                 out.push_back(pipeline::PairTaskToJson(t));
                               return out;
                             })
      .def_readonly("pairs_stored", &EvaluationPlan::pairs_stored);

  py::class_<EvaluationReport>(m, "EvaluationReport")
      .def_readonly("tasks", &EvaluationReport::tasks)
      .def_readonly("pairs_total", &EvaluationReport::pairs_total)
      .def_readonly("pairs_reused", &EvaluationReport::pairs_reused)
      .def_readonly("pairs_computed", &EvaluationReport::pairs_computed)
      .def("summary_csv", &pipeline::SummaryCsv, "The text of summary.csv")
      .def("pairs_csv", &pipeline::PairsCsv, "The text of pairs.csv")
      .def("classes_csv", &pipeline::ClassesCsv, "The text of classes.csv");

  m.def("plan_evaluation",
        &pipeline::MakeEvaluationPlan,
        py::arg("options"),
        py::call_guard<py::gil_scoped_release>(),
        "Checks the options, loads the dataset and plans the extraction and "
        "pair tasks");
  m.def(
      "run_extraction_task",
      [](const std::string& task, const EvaluateOptions& options) {
        pipeline::RunExtractionTask(pipeline::ExtractionTaskFromJson(task),
                                    options);
      },
      py::arg("task"),
      py::arg("options"),
      py::call_guard<py::gil_scoped_release>(),
      "Runs one extraction task (JSON from EvaluationPlan.extraction_tasks)");
  m.def(
      "run_pair_task",
      [](const std::string& task, const EvaluateOptions& options) {
        const pipeline::PairTask t = pipeline::PairTaskFromJson(task);
        const pipeline::PairResult r = pipeline::RunPairTask(t, options);
        return std::make_pair(pipeline::PairResultToJson(r, t.key, -1),
                              r.reused);
      },
      py::arg("task"),
      py::arg("options"),
      py::call_guard<py::gil_scoped_release>(),
      "Runs one pair task (JSON from EvaluationPlan.pair_tasks); returns "
      "(result JSON, reused)");
  m.def(
      "reduce_evaluation",
      [](const EvaluationPlan& plan,
         const std::vector<std::pair<std::string, bool>>& results,
         const EvaluateOptions& options) {
        std::vector<pipeline::PairResult> pairs(results.size());
        for (size_t k = 0; k < results.size(); ++k) {
          ARTIS_THROW_CHECK(
              pipeline::PairResultFromJson(results[k].first, "", &pairs[k]),
              "reduce_evaluation: result " << k << " is not a pair result");
          pairs[k].reused = results[k].second;
        }
        return pipeline::ReduceEvaluation(plan, pairs, options);
      },
      py::arg("plan"),
      py::arg("results"),
      py::arg("options"),
      py::call_guard<py::gil_scoped_release>(),
      "The reduce step: baselines, summaries and output files from the pair "
      "results (in plan order)");
  m.def("run_evaluation",
        &pipeline::EvaluateDataset,
        py::arg("options"),
        py::call_guard<py::gil_scoped_release>(),
        "The whole evaluation in this process (as artis_eval)");
}

}  // namespace artis::python
