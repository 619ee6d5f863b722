// Python bindings of the eval module: class-coverage and frame-based
// evaluation, step accuracy and per-class scores, calibration, the trivial
// baselines, and the on-line action tracker on off-line matches
// (online/action_tracker.h), on numpy arrays. Conversion only; the rules live
// in include/artis/eval/*.h.
#include <algorithm>
#include <sstream>

#include "artis/eval/baselines.h"
#include "artis/eval/calibration.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/eval/step_accuracy.h"
#include "artis/online/action_tracker.h"
#include "bindings.h"

namespace artis::python {
namespace {

using eval::AreaMode;
using eval::ClassCoverageResult;
using eval::CoverageArea;
using eval::CoverageCounts;
using eval::FrameEvaluationResult;

constexpr const char* kLabelsDoc =
    "Labels are either a 1-D integer array of per-frame action ids (-1 = "
    "unlabelled), or a sequence of (action, start, end) or (action, start, "
    "end, "
    "action_id) tuples with inclusive frame bounds (action: a name or an "
    "integer "
    "id). Give both runs in the same form.";

// Per-frame action ids -> segments (runs of equal ids >= 0).
io::RunLabels LabelsFromFrames(const py::array& array, const char* name) {
  if (array.ndim() != 1) {
    throw std::invalid_argument(std::string(name) +
                                " as per-frame action ids must be 1-D, got " +
                                std::to_string(array.ndim()) + " dimensions");
  }
  if (array.dtype().kind() != 'i' && array.dtype().kind() != 'u') {
    throw std::invalid_argument(
        std::string(name) + " as per-frame action ids must be integers, got " +
        std::string(py::str(array.dtype())));
  }
  auto ids =
      py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(
          array);
  io::RunLabels labels;
  const int64_t* d = ids.data();
  const int n = static_cast<int>(ids.size());
  for (int f = 0; f < n; ++f) {
    if (d[f] < -1) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(f) +
                                  "] = " + std::to_string(d[f]) +
                                  " must be >= -1");
    }
    if (d[f] < 0) continue;
    if (f > 0 && d[f - 1] == d[f]) {
      labels.segments.back().end = f;
      continue;
    }
    io::Segment s;
    s.action_id = static_cast<int>(d[f]);
    s.action = std::to_string(d[f]);
    s.start = f;
    s.end = f;
    labels.segments.push_back(s);
  }
  return labels;
}

io::RunLabels LabelsFromPython(const py::object& obj, const char* name) {
  if (py::detail::get_type_info(typeid(io::RunLabels)) != nullptr &&
      py::isinstance<io::RunLabels>(obj)) {
    return obj.cast<io::RunLabels>();
  }
  if (py::isinstance<py::array>(obj))
    return LabelsFromFrames(obj.cast<py::array>(), name);
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj)) {
    throw std::invalid_argument(std::string(name) + ": " + kLabelsDoc);
  }
  const auto seq = obj.cast<py::sequence>();
  // A flat sequence (of integers) is a per-frame array.
  bool flat = seq.size() > 0;
  for (const auto& item : seq)
    flat = flat && !py::isinstance<py::sequence>(item);
  if (flat) {
    return LabelsFromFrames(
        py::module_::import("numpy").attr("asarray")(seq).cast<py::array>(),
        name);
  }
  io::RunLabels labels;
  for (size_t i = 0; i < seq.size(); ++i) {
    const py::object item = seq[i];
    if (!py::isinstance<py::sequence>(item) || py::isinstance<py::str>(item) ||
        (py::len(item) != 3 && py::len(item) != 4)) {
      throw std::invalid_argument(
          std::string(name) + "[" + std::to_string(i) +
          "] must be (action, start, end[, action_id])");
    }
    const auto t = item.cast<py::sequence>();
    io::Segment s;
    const py::object action = t[0];
    const std::string at = std::string(name) + "[" + std::to_string(i) + "]";
    if (py::isinstance<py::str>(action)) {
      s.action = action.cast<std::string>();
    } else {
      s.action_id = CastArg<int>(action, at + " action");
      s.action = std::to_string(s.action_id);
    }
    s.start = CastArg<int>(t[1], at + " start");
    s.end = CastArg<int>(t[2], at + " end");
    if (py::len(t) == 4) s.action_id = CastArg<int>(t[3], at + " action_id");
    labels.segments.push_back(s);
  }
  return labels;
}

AreaMode AreaModeFromString(const std::string& mode) {
  return util::EnumFromString<AreaMode>(mode, "area_mode");
}

py::dict CountsDict(const CoverageCounts& c) {
  py::dict d;
  d["threshold"] = c.threshold;
  d["tp"] = c.tp;
  d["fp"] = c.fp;
  d["fn"] = c.fn;
  d["precision"] = c.precision;
  d["recall"] = c.recall;
  d["f1"] = c.f1;
  return d;
}

py::list RectsList(const CoverageArea& a) {
  py::list rects;
  for (const auto& r : a.rects) {
    rects.append(
        py::make_tuple(r.ref_start, r.ref_end, r.obs_start, r.obs_end));
  }
  return rects;
}

py::dict AreaDict(const CoverageArea& a) {
  py::dict d;
  d["ref_class"] = a.ref_class;
  d["obs_class"] = a.obs_class;
  d["ref_action"] = a.ref_action;
  d["obs_action"] = a.obs_action;
  d["within_class"] = a.within_class;
  d["ref_length"] = a.ref_length;
  d["obs_length"] = a.obs_length;
  d["matched_points"] = a.matched_points;
  d["coverage"] = a.coverage;
  d["rects"] = RectsList(a);
  return d;
}

template <typename F>
py::array_t<double> SweepColumn(const std::vector<CoverageCounts>& sweep, F f) {
  py::array_t<double> out(
      std::vector<py::ssize_t>{static_cast<py::ssize_t>(sweep.size())});
  double* data = out.mutable_data();
  for (size_t i = 0; i < sweep.size(); ++i) data[i] = f(sweep[i]);
  return out;
}

template <typename Class>
void DefSweepArrays(Class& cls) {
  cls.def_property_readonly(
         "thresholds",
         [](const typename Class::type& r) {
           return SweepColumn(
               r.sweep, [](const CoverageCounts& c) { return c.threshold; });
         },
         "Sweep thresholds (numpy array).")
      .def_property_readonly(
          "precision",
          [](const typename Class::type& r) {
            return SweepColumn(
                r.sweep, [](const CoverageCounts& c) { return c.precision; });
          },
          "Precision at each sweep threshold (numpy array).")
      .def_property_readonly(
          "recall",
          [](const typename Class::type& r) {
            return SweepColumn(
                r.sweep, [](const CoverageCounts& c) { return c.recall; });
          },
          "Recall at each sweep threshold (numpy array).")
      .def_property_readonly(
          "f1",
          [](const typename Class::type& r) {
            return SweepColumn(r.sweep,
                               [](const CoverageCounts& c) { return c.f1; });
          },
          "F1 at each sweep threshold (numpy array).");
}

}  // namespace

void BindEval(py::module_& m) {
  py::class_<CoverageCounts>(
      m, "CoverageCounts", "TP/FP/FN and ratios at one threshold.")
      .def_readonly(
          "threshold", &CoverageCounts::threshold, "Hit: coverage > threshold.")
      .def_readonly("tp", &CoverageCounts::tp, "Within-class areas hit.")
      .def_readonly("fp", &CoverageCounts::fp, "Between-class areas hit.")
      .def_readonly("fn", &CoverageCounts::fn, "Within-class areas not hit.")
      .def_readonly("precision",
                    &CoverageCounts::precision,
                    "TP / (TP + FP), 0 if undefined.")
      .def_readonly(
          "recall", &CoverageCounts::recall, "TP / (TP + FN), 0 if undefined.")
      .def_readonly("f1", &CoverageCounts::f1, "2PR / (P + R), 0 if undefined.")
      .def("as_dict", &CountsDict)
      .def("__repr__", [](const CoverageCounts& c) {
        std::ostringstream out;
        out << "CoverageCounts(threshold=" << c.threshold << ", tp=" << c.tp
            << ", fp=" << c.fp << ", fn=" << c.fn
            << ", precision=" << c.precision << ", recall=" << c.recall
            << ", f1=" << c.f1 << ")";
        return out.str();
      });

  py::class_<CoverageArea>(
      m, "CoverageArea", "One ground-truth area and its coverage.")
      .def_readonly(
          "ref_class", &CoverageArea::ref_class, "Reference class id.")
      .def_readonly(
          "obs_class", &CoverageArea::obs_class, "Observation class id.")
      .def_readonly(
          "ref_action", &CoverageArea::ref_action, "Reference action name.")
      .def_readonly(
          "obs_action", &CoverageArea::obs_action, "Observation action name.")
      .def_readonly("within_class",
                    &CoverageArea::within_class,
                    "TP candidate (else FP).")
      .def_readonly("ref_length",
                    &CoverageArea::ref_length,
                    "Reference frames of the area.")
      .def_readonly("obs_length",
                    &CoverageArea::obs_length,
                    "Observation frames of the area.")
      .def_readonly("matched_points",
                    &CoverageArea::matched_points,
                    "Distinct points inside.")
      .def_readonly("coverage",
                    &CoverageArea::coverage,
                    "matched_points / min(ref_length, obs_length).")
      .def_property_readonly(
          "rects",
          &RectsList,
          "Rectangles (ref_start, ref_end, obs_start, obs_end), inclusive.")
      .def("as_dict", &AreaDict)
      .def("__repr__", [](const CoverageArea& a) {
        std::ostringstream out;
        out << "CoverageArea(" << (a.within_class ? "within " : "between ")
            << a.ref_action << " x " << a.obs_action
            << ", coverage=" << a.coverage << ")";
        return out.str();
      });

  py::class_<ClassCoverageResult> result(
      m, "ClassCoverageResult", "Result of evaluate_class_coverage.");
  result
      .def_readonly("areas",
                    &ClassCoverageResult::areas,
                    "All areas, within-class first.")
      .def_readonly("num_within_areas", &ClassCoverageResult::num_within_areas)
      .def_readonly("num_between_areas",
                    &ClassCoverageResult::num_between_areas)
      .def_readonly("class_names", &ClassCoverageResult::class_names)
      .def_readonly("classes_only_in_reference",
                    &ClassCoverageResult::classes_only_in_reference)
      .def_readonly("classes_only_in_observation",
                    &ClassCoverageResult::classes_only_in_observation)
      .def_readonly("num_matches", &ClassCoverageResult::num_matches)
      .def_readonly("num_no_match", &ClassCoverageResult::num_no_match)
      .def_readonly("num_duplicates", &ClassCoverageResult::num_duplicates)
      .def_readonly("num_unlabelled", &ClassCoverageResult::num_unlabelled)
      .def_readonly("num_in_within_areas",
                    &ClassCoverageResult::num_in_within_areas)
      .def_readonly("num_in_between_areas",
                    &ClassCoverageResult::num_in_between_areas)
      .def_readonly("sweep",
                    &ClassCoverageResult::sweep,
                    "CoverageCounts per sweep threshold.")
      .def_readonly(
          "at_fixed", &ClassCoverageResult::at_fixed, "At the fixed threshold.")
      .def_readonly("best",
                    &ClassCoverageResult::best,
                    "Sweep entry with the highest F1.")
      .def("counts_at",
           &ClassCoverageResult::CountsAt,
           py::arg("threshold"),
           "CoverageCounts at any threshold.")
      .def("report", &ClassCoverageResult::Report, "Human-readable report.")
      .def("as_dict",
           [](const ClassCoverageResult& r) {
             py::dict d;
             py::list areas, sweep;
             for (const auto& a : r.areas) areas.append(AreaDict(a));
             for (const auto& c : r.sweep) sweep.append(CountsDict(c));
             d["area_mode"] = eval::AreaModeName(r.area_mode);
             d["areas"] = areas;
             d["num_within_areas"] = r.num_within_areas;
             d["num_between_areas"] = r.num_between_areas;
             d["class_names"] = r.class_names;
             d["classes_only_in_reference"] = r.classes_only_in_reference;
             d["classes_only_in_observation"] = r.classes_only_in_observation;
             d["num_matches"] = r.num_matches;
             d["num_no_match"] = r.num_no_match;
             d["num_duplicates"] = r.num_duplicates;
             d["num_unlabelled"] = r.num_unlabelled;
             d["num_in_within_areas"] = r.num_in_within_areas;
             d["num_in_between_areas"] = r.num_in_between_areas;
             d["sweep"] = sweep;
             d["at_fixed"] = CountsDict(r.at_fixed);
             d["best"] = CountsDict(r.best);
             return d;
           })
      .def("__repr__", [](const ClassCoverageResult& r) {
        std::ostringstream out;
        out << "ClassCoverageResult(areas=" << r.num_within_areas << "+"
            << r.num_between_areas << ", at_fixed: P=" << r.at_fixed.precision
            << " R=" << r.at_fixed.recall << " F1=" << r.at_fixed.f1
            << ", best F1=" << r.best.f1 << " at " << r.best.threshold << ")";
        return out.str();
      });
  DefSweepArrays(result);

  py::class_<eval::CoverageSummary> summary(
      m, "CoverageSummary", "Micro-average of several class-coverage results.");
  summary.def_readonly("pairs", &eval::CoverageSummary::pairs)
      .def_readonly("sweep", &eval::CoverageSummary::sweep)
      .def_readonly("at_fixed", &eval::CoverageSummary::at_fixed)
      .def_readonly("best", &eval::CoverageSummary::best)
      .def("report", &eval::CoverageSummary::Report)
      .def("__repr__", [](const eval::CoverageSummary& s) {
        std::ostringstream out;
        out << "CoverageSummary(pairs=" << s.pairs
            << ", at_fixed F1=" << s.at_fixed.f1 << ", best F1=" << s.best.f1
            << ")";
        return out.str();
      });
  DefSweepArrays(summary);

  m.def(
      "evaluate_class_coverage",
      [](const py::array& matches,
         const py::object& ref_labels,
         const py::object& obs_labels,
         const py::object& thresholds,
         double fixed_threshold,
         const std::string& area_mode) {
        eval::ClassCoverageOptions options;
        options.fixed_threshold = fixed_threshold;
        options.area_mode = AreaModeFromString(area_mode);
        if (!thresholds.is_none()) {
          auto t =
              py::array_t<double, py::array::c_style | py::array::forcecast>::
                  ensure(thresholds);
          if (!t || t.ndim() != 1)
            throw std::invalid_argument("thresholds must be a 1-D array");
          options.sweep_thresholds.assign(t.data(), t.data() + t.size());
        }
        const Matches m = MatchesFromNumpy(matches, "matches");
        const io::RunLabels ref = LabelsFromPython(ref_labels, "ref_labels");
        const io::RunLabels obs = LabelsFromPython(obs_labels, "obs_labels");
        py::gil_scoped_release release;
        return eval::EvaluateClassCoverage(m, ref, obs, options);
      },
      py::arg("matches"),
      py::arg("ref_labels"),
      py::arg("obs_labels"),
      py::arg("thresholds") = py::none(),
      py::arg("fixed_threshold") = 0.5,
      py::arg("area_mode") = "class-union",
      (std::string("Class-coverage evaluation (the paper's): every class pair "
                   "defines an area "
                   "of frame pairs; coverage = matched points / min(segment "
                   "lengths); hit = "
                   "coverage > threshold; TP = within-class hits, FP = "
                   "between-class hits, FN "
                   "= within-class areas not hit.\n\nmatches: (N, 2..4) array "
                   "[obs_frame, "
                   "ref_frame, score, ratio] (ref_frame -1 = no match).\n") +
       kLabelsDoc +
       "\nthresholds: sweep thresholds (increasing; default 0, 0.05, ..., 1).\n"
       "area_mode: 'class-union' (default) or 'segment-pairs' for repeated "
       "classes.\n"
       "Returns a ClassCoverageResult.")
          .c_str());

  m.def(
      "coverage_areas",
      [](const py::object& ref_labels,
         const py::object& obs_labels,
         const std::string& mode) {
        return eval::CoverageAreas(LabelsFromPython(ref_labels, "ref_labels"),
                                   LabelsFromPython(obs_labels, "obs_labels"),
                                   AreaModeFromString(mode));
      },
      py::arg("ref_labels"),
      py::arg("obs_labels"),
      py::arg("area_mode") = "class-union",
      "The ground-truth areas of two runs (coverage 0), e.g. for plotting.");

  m.def("summarize_class_coverage",
        &eval::SummarizeClassCoverage,
        py::arg("results"),
        "Micro-average (summed TP/FP/FN) over several ClassCoverageResults.");

  py::class_<FrameEvaluationResult>(
      m, "FrameEvaluationResult", "Result of evaluate_frames.")
      .def_readonly("num_matches", &FrameEvaluationResult::num_matches)
      .def_readonly("num_no_match", &FrameEvaluationResult::num_no_match)
      .def_readonly("num_duplicates", &FrameEvaluationResult::num_duplicates)
      .def_readonly("num_unlabelled", &FrameEvaluationResult::num_unlabelled)
      .def_readonly("num_evaluated", &FrameEvaluationResult::num_evaluated)
      .def_readonly("num_correct", &FrameEvaluationResult::num_correct)
      .def_readonly("num_labelled_obs_frames",
                    &FrameEvaluationResult::num_labelled_obs_frames)
      .def_readonly("num_recall_frames",
                    &FrameEvaluationResult::num_recall_frames)
      .def_readonly("num_recalled_frames",
                    &FrameEvaluationResult::num_recalled_frames)
      .def_readonly("precision", &FrameEvaluationResult::precision)
      .def_readonly("recall", &FrameEvaluationResult::recall)
      .def_readonly("f1", &FrameEvaluationResult::f1)
      .def_readonly("has_alignment", &FrameEvaluationResult::has_alignment)
      .def_readonly("num_aligned", &FrameEvaluationResult::num_aligned)
      .def_readonly("mean_abs_frame_error",
                    &FrameEvaluationResult::mean_abs_frame_error)
      .def_readonly("median_abs_frame_error",
                    &FrameEvaluationResult::median_abs_frame_error)
      .def_readonly("max_abs_frame_error",
                    &FrameEvaluationResult::max_abs_frame_error)
      .def_readonly("frame_tolerance", &FrameEvaluationResult::frame_tolerance)
      .def_readonly("within_tolerance",
                    &FrameEvaluationResult::within_tolerance)
      .def("report", &FrameEvaluationResult::Report)
      .def("as_dict",
           [](const FrameEvaluationResult& r) {
             py::dict d;
             d["num_matches"] = r.num_matches;
             d["num_no_match"] = r.num_no_match;
             d["num_duplicates"] = r.num_duplicates;
             d["num_unlabelled"] = r.num_unlabelled;
             d["num_evaluated"] = r.num_evaluated;
             d["num_correct"] = r.num_correct;
             d["num_labelled_obs_frames"] = r.num_labelled_obs_frames;
             d["num_recall_frames"] = r.num_recall_frames;
             d["num_recalled_frames"] = r.num_recalled_frames;
             d["precision"] = r.precision;
             d["recall"] = r.recall;
             d["f1"] = r.f1;
             if (r.has_alignment) {
               d["num_aligned"] = r.num_aligned;
               d["mean_abs_frame_error"] = r.mean_abs_frame_error;
               d["median_abs_frame_error"] = r.median_abs_frame_error;
               d["max_abs_frame_error"] = r.max_abs_frame_error;
               d["frame_tolerance"] = r.frame_tolerance;
               d["within_tolerance"] = r.within_tolerance;
             }
             return d;
           })
      .def("__repr__", [](const FrameEvaluationResult& r) {
        std::ostringstream out;
        out << "FrameEvaluationResult(precision=" << r.precision
            << ", recall=" << r.recall << ", f1=" << r.f1;
        if (r.has_alignment)
          out << ", mean_abs_frame_error=" << r.mean_abs_frame_error;
        out << ")";
        return out.str();
      });

  m.def(
      "evaluate_frames",
      [](const py::array& matches,
         const py::object& ref_labels,
         const py::object& obs_labels,
         const py::object& true_alignment,
         bool count_unmatchable_frames,
         int frame_tolerance) {
        eval::FrameEvaluationOptions options;
        options.count_unmatchable_frames = count_unmatchable_frames;
        options.frame_tolerance = frame_tolerance;
        std::vector<int> truth;
        if (!true_alignment.is_none()) {
          auto t =
              py::array_t<int64_t, py::array::c_style | py::array::forcecast>::
                  ensure(true_alignment);
          if (!t || t.ndim() != 1) {
            throw std::invalid_argument(
                "true_alignment must be a 1-D integer array (per observation "
                "frame the true "
                "reference frame, -1 = undefined)");
          }
          truth.assign(t.data(), t.data() + t.size());
        }
        const Matches m = MatchesFromNumpy(matches, "matches");
        const io::RunLabels ref = LabelsFromPython(ref_labels, "ref_labels");
        const io::RunLabels obs = LabelsFromPython(obs_labels, "obs_labels");
        py::gil_scoped_release release;
        return eval::EvaluateFrames(m, ref, obs, truth, options);
      },
      py::arg("matches"),
      py::arg("ref_labels"),
      py::arg("obs_labels"),
      py::arg("true_alignment") = py::none(),
      py::arg("count_unmatchable_frames") = false,
      py::arg("frame_tolerance") = 5,
      (std::string("Frame-based evaluation: a match is correct when both "
                   "frames carry the same "
                   "action; precision over matches with both frames labelled, "
                   "recall over "
                   "labelled observation frames (whose action the reference "
                   "shows, unless "
                   "count_unmatchable_frames); with true_alignment (per "
                   "observation frame the "
                   "true reference frame, -1 = undefined) the absolute frame "
                   "error.\n") +
       kLabelsDoc + "\nReturns a FrameEvaluationResult.")
          .c_str());

  // ---- baselines ----
  m.def(
      "linear_time_warp_matches",
      [](int ref_frames, int obs_frames) {
        return MatchesToNumpy(
            eval::LinearTimeWarpMatches(ref_frames, obs_frames));
      },
      py::arg("ref_frames"),
      py::arg("obs_frames"),
      "The linear-time-warp baseline (the diagonal): observation frame j -> "
      "reference frame round(j (m - 1) / (n - 1)). Returns an (n, 4) match "
      "array [obs_frame, ref_frame, score, ratio] (score, ratio NaN).");
  m.def(
      "random_matches",
      [](int ref_frames, int obs_frames, uint64_t seed) {
        return MatchesToNumpy(
            eval::RandomMatches(ref_frames, obs_frames, seed));
      },
      py::arg("ref_frames"),
      py::arg("obs_frames"),
      py::arg("seed") = 1,
      "The random-alignment baseline: every observation frame -> a uniform "
      "random reference frame (std::mt19937_64(seed), x mod m). Report it "
      "as the mean over a few seeds (artis_eval: seeds 1..5). Returns an "
      "(n, 4) match array.");
  m.attr("LINEAR_BASELINE") = eval::kLinearBaselineName;
  m.attr("RANDOM_BASELINE") = eval::kRandomBaselineName;

  // ---- step accuracy and per-class scores ----
  py::class_<eval::ClassStepScore>(
      m, "ClassStepScore", "Per-class frame scores of one pair.")
      .def_readonly("cls", &eval::ClassStepScore::cls)
      .def_readonly("action", &eval::ClassStepScore::action)
      .def_readonly("in_reference", &eval::ClassStepScore::in_reference)
      .def_readonly("in_observation", &eval::ClassStepScore::in_observation)
      .def_readonly("support",
                    &eval::ClassStepScore::support,
                    "Labelled observation frames of the class.")
      .def_readonly("predicted",
                    &eval::ClassStepScore::predicted,
                    "Labelled observation frames predicted the class.")
      .def_readonly("correct", &eval::ClassStepScore::correct)
      .def_readonly("accuracy",
                    &eval::ClassStepScore::accuracy,
                    "correct / support (NaN without support).")
      .def_readonly("precision", &eval::ClassStepScore::precision)
      .def_readonly("recall", &eval::ClassStepScore::recall)
      .def_readonly("f1", &eval::ClassStepScore::f1)
      .def_readonly("has_coverage", &eval::ClassStepScore::has_coverage)
      .def_readonly("coverage",
                    &eval::ClassStepScore::coverage,
                    "Class coverage of the within-class area (NaN if none).")
      .def_readonly("coverage_hit",
                    &eval::ClassStepScore::coverage_hit,
                    "coverage > the fixed threshold.")
      .def("__repr__", [](const eval::ClassStepScore& c) {
        std::ostringstream out;
        out << "ClassStepScore(" << c.action << ", support=" << c.support
            << ", accuracy=" << c.accuracy << ", f1=" << c.f1 << ")";
        return out.str();
      });
  py::class_<eval::StepAccuracyResult>(
      m, "StepAccuracyResult", "Result of evaluate_step_accuracy.")
      .def_readonly("labelled_frames",
                    &eval::StepAccuracyResult::labelled_frames)
      .def_readonly("matched_frames", &eval::StepAccuracyResult::matched_frames)
      .def_readonly("unmatched_frames",
                    &eval::StepAccuracyResult::unmatched_frames)
      .def_readonly("correct_frames", &eval::StepAccuracyResult::correct_frames)
      .def_readonly("accuracy", &eval::StepAccuracyResult::accuracy)
      .def_readonly("classes",
                    &eval::StepAccuracyResult::classes,
                    "ClassStepScore per class id.")
      .def("report", &eval::StepAccuracyResult::Report)
      .def("__repr__", [](const eval::StepAccuracyResult& r) {
        std::ostringstream out;
        out << "StepAccuracyResult(accuracy=" << r.accuracy << ", "
            << r.correct_frames << " of " << r.labelled_frames << ")";
        return out.str();
      });
  m.def(
      "evaluate_step_accuracy",
      [](const py::array& matches,
         const py::object& ref_labels,
         const py::object& obs_labels,
         double fixed_threshold,
         const std::string& area_mode) {
        eval::ClassCoverageOptions options;
        options.fixed_threshold = fixed_threshold;
        options.area_mode = AreaModeFromString(area_mode);
        const Matches mt = MatchesFromNumpy(matches, "matches");
        const io::RunLabels ref = LabelsFromPython(ref_labels, "ref_labels");
        const io::RunLabels obs = LabelsFromPython(obs_labels, "obs_labels");
        py::gil_scoped_release release;
        eval::StepAccuracyResult r = eval::EvaluateStepAccuracy(mt, ref, obs);
        eval::AddClassCoverage(
            eval::EvaluateClassCoverage(mt, ref, obs, options),
            fixed_threshold,
            &r);
        return r;
      },
      py::arg("matches"),
      py::arg("ref_labels"),
      py::arg("obs_labels"),
      py::arg("fixed_threshold") = 0.5,
      py::arg("area_mode") = "class-union",
      (std::string(
           "Per-frame step accuracy (labelled observation frames whose "
           "first matched reference frame carries their action; unmatched = "
           "wrong) and per-class scores (frame accuracy, precision, F1, and "
           "the class coverage of the within-class area with its hit at "
           "fixed_threshold).\n") +
       kLabelsDoc + "\nReturns a StepAccuracyResult.")
          .c_str());

  // ---- calibration ----
  py::class_<eval::CalibrationResult>(
      m, "CalibrationResult", "Result of evaluate_calibration.")
      .def_readonly("high_confidence",
                    &eval::CalibrationResult::high_confidence)
      .def_readonly("frames", &eval::CalibrationResult::frames)
      .def_readonly("right", &eval::CalibrationResult::right)
      .def_readonly("high_frames", &eval::CalibrationResult::high_frames)
      .def_readonly("high_right", &eval::CalibrationResult::high_right)
      .def_readonly("high_share", &eval::CalibrationResult::high_share)
      .def_readonly("high_accuracy",
                    &eval::CalibrationResult::high_accuracy,
                    "Fraction right among frames with confidence >= "
                    "high_confidence (NaN if none).")
      .def_readonly("expected_calibration_error",
                    &eval::CalibrationResult::expected_calibration_error)
      .def_property_readonly(
          "bins",
          [](const eval::CalibrationResult& r) {
            py::list out;
            for (const auto& b : r.bins) {
              py::dict d;
              d["lower"] = b.lower;
              d["upper"] = b.upper;
              d["frames"] = b.frames;
              d["right"] = b.right;
              d["mean_confidence"] = b.mean_confidence;
              d["accuracy"] = b.accuracy;
              out.append(d);
            }
            return out;
          },
          "The reliability table: one dict per bin.")
      .def("report", &eval::CalibrationResult::Report)
      .def("__repr__", [](const eval::CalibrationResult& r) {
        std::ostringstream out;
        out << "CalibrationResult(high_share=" << r.high_share
            << ", high_accuracy=" << r.high_accuracy
            << ", ece=" << r.expected_calibration_error << ")";
        return out.str();
      });
  m.def(
      "evaluate_calibration",
      [](const std::vector<double>& confidence,
         const std::vector<int>& right,
         double high_confidence,
         int bins) {
        eval::CalibrationOptions o;
        o.high_confidence = high_confidence;
        o.bins = bins;
        return eval::EvaluateCalibration(confidence, right, o);
      },
      py::arg("confidence"),
      py::arg("right"),
      py::arg("high_confidence") = 0.9,
      py::arg("bins") = 10,
      "Calibration of a per-frame confidence: right per frame is 1, 0 or -1 "
      "(not counted). Returns a CalibrationResult (high_accuracy: fraction "
      "right among frames with confidence >= high_confidence; bins: the "
      "reliability table; expected_calibration_error).");
  m.def(
      "action_correctness",
      [](const std::vector<std::string>& predicted, const py::object& labels) {
        return eval::ActionCorrectness(predicted,
                                       LabelsFromPython(labels, "labels"));
      },
      py::arg("predicted"),
      py::arg("labels"),
      "Per frame of predicted (action names, '' = none): 1 right, 0 wrong, "
      "-1 unlabelled.");

  // ---- the on-line action tracker on off-line matches ----
  m.def(
      "track_matches",
      [](const py::array& matches,
         int obs_frames,
         const py::object& ref_labels,
         const std::vector<std::string>& actions,
         int ref_frames) {
        const Matches mt = MatchesFromNumpy(matches, "matches");
        const io::RunLabels ref = LabelsFromPython(ref_labels, "ref_labels");
        if (ref_frames < 0) {
          ref_frames = 1;
          for (const auto& s : ref.segments)
            ref_frames = std::max(ref_frames, s.end + 1);
          for (const auto& x : mt)
            ref_frames = std::max(ref_frames, x.ref_frame + 1);
        }
        std::vector<online::Estimate> e;
        {
          py::gil_scoped_release release;
          e = online::TrackMatches(mt, obs_frames, ref, actions, ref_frames);
        }
        py::list current, next;
        for (const auto& x : e) {
          current.append(x.action);
          next.append(x.next_action);
        }
        return py::make_tuple(current, next);
      },
      py::arg("matches"),
      py::arg("obs_frames"),
      py::arg("ref_labels"),
      py::arg("actions") = std::vector<std::string>{},
      py::arg("ref_frames") = -1,
      "Turns off-line matches into per-frame current and next actions with "
      "the on-line recognizer's action tracker (hysteresis, visited "
      "segments, next-action rule; default options). ref_frames: reference "
      "length (default: past the last label and match). Returns "
      "(current_actions, next_actions), lists of names ('' = none), for "
      "evaluate_anticipation.");
}

}  // namespace artis::python
