// artis.OnlineRecognizer, artis.evaluate_anticipation: thin wrappers of
// online/online_recognizer.h and online/anticipation.h.
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "artis/io/labels.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "artis/online/overlay.h"
#include "bindings.h"

namespace artis::python {
namespace {

using online::Estimate;
using online::OnlineRecognizer;
using online::OnlineRecognizerOptions;

py::dict EstimateToDict(const Estimate& e) {
  py::dict d;
  d["frame"] = e.frame;
  d["ref_frame"] = e.ref_frame;
  d["score"] = e.score;
  d["confidence"] = e.confidence;
  d["announced"] = e.announced;
  d["action"] = e.action;
  d["action_id"] = e.action_id;
  d["segment"] = e.segment;
  d["next_action"] = e.next_action;
  d["next_action_id"] = e.next_action_id;
  d["progress"] = e.progress;
  d["speed"] = e.speed;
  d["frames_to_next"] = e.frames_to_next;
  d["seconds_to_next"] = e.seconds_to_next;
  d["latency_ms"] = e.latency_ms;
  d["stamp"] = e.stamp;
  d["action_probabilities"] = e.action_probabilities;
  d["fixed_lag"] = e.fixed_lag;
  d["lagged_frame"] = e.lagged_frame;
  d["lagged_action"] = e.lagged_action;
  d["lagged_action_id"] = e.lagged_action_id;
  d["lagged_probability"] = e.lagged_probability;
  d["lagged_confidence"] = e.lagged_confidence;
  return d;
}

// The fields the overlay draws, from an estimate dict (missing keys keep
// their defaults).
Estimate EstimateFromDict(const py::dict& d) {
  Estimate e;
  auto get = [&](const char* key, auto* value) {
    if (d.contains(key) && !d[key].is_none()) {
      *value = d[key].cast<std::remove_pointer_t<decltype(value)>>();
    }
  };
  get("frame", &e.frame);
  get("ref_frame", &e.ref_frame);
  get("score", &e.score);
  get("confidence", &e.confidence);
  get("announced", &e.announced);
  get("action", &e.action);
  get("action_id", &e.action_id);
  get("segment", &e.segment);
  get("next_action", &e.next_action);
  get("next_action_id", &e.next_action_id);
  get("progress", &e.progress);
  get("speed", &e.speed);
  get("frames_to_next", &e.frames_to_next);
  get("seconds_to_next", &e.seconds_to_next);
  get("latency_ms", &e.latency_ms);
  get("stamp", &e.stamp);
  get("action_probabilities", &e.action_probabilities);
  get("fixed_lag", &e.fixed_lag);
  get("lagged_frame", &e.lagged_frame);
  get("lagged_action", &e.lagged_action);
  get("lagged_action_id", &e.lagged_action_id);
  get("lagged_probability", &e.lagged_probability);
  get("lagged_confidence", &e.lagged_confidence);
  return e;
}

io::RunLabels LabelsFromObject(const py::object& labels,
                               const std::vector<std::string>& actions) {
  if (py::isinstance<py::str>(labels)) {
    return io::ReadRunLabels(labels.cast<std::string>(), actions);
  }
  io::RunLabels l;
  for (const auto& item : labels) {
    const auto t = item.cast<std::tuple<std::string, int, int>>();
    l.segments.push_back({std::get<0>(t), std::get<1>(t), std::get<2>(t), -1});
  }
  return l;
}

// Applies keyword options; unknown keys raise ValueError listing the valid
// ones.
void ApplyOptions(const py::kwargs& kwargs, OnlineRecognizerOptions* o) {
  static const char* kKeys =
      "hysteresis_frames, min_confidence, next_action_rule, visit_fraction, "
      "speed_window, "
      "fps, num_threads, reference_precision, ds, vmin, vmax, vstep, "
      "rwindow, max_ratio, enhancement_window, window (rank pooling W), "
      "k, min_chain_length, max_obs_step, max_ref_step, solver, "
      "options_json (the tracker's: {\"track\": {...}}), options (an "
      "OnlineRecognizerOptions)";
  for (const auto& [key_handle, value] : kwargs) {
    const std::string key = key_handle.cast<std::string>();
    if (key == "options_json") {
      // Matcher options JSON; the tracker's (method "track") under "track".
      matching::MatcherOptions m;
      matching::ApplyMatcherOptionsJson(value.cast<std::string>(), &m);
      o->tracker = m.track;
    } else if (key == "hysteresis_frames") {
      o->hysteresis_frames = value.cast<int>();
    } else if (key == "min_confidence") {
      o->min_confidence = value.cast<double>();
    } else if (key == "next_action_rule") {
      o->next_action_rule =
          online::NextActionRuleFromString(value.cast<std::string>());
    } else if (key == "visit_fraction") {
      o->visit_fraction = value.cast<double>();
    } else if (key == "speed_window") {
      o->speed_window = value.cast<int>();
    } else if (key == "fps") {
      o->fps = value.cast<double>();
    } else if (key == "num_threads") {
      o->num_threads = value.cast<int>();
    } else if (key == "reference_precision") {
      o->reference_precision =
          online::ReferencePrecisionFromString(value.cast<std::string>());
    } else if (key == "ds") {
      o->search.ds = o->seqslam.search.ds = value.cast<int>();
    } else if (key == "vmin") {
      o->search.vmin = o->seqslam.search.vmin = value.cast<double>();
    } else if (key == "vmax") {
      o->search.vmax = o->seqslam.search.vmax = value.cast<double>();
    } else if (key == "vstep") {
      o->search.vstep = o->seqslam.search.vstep = value.cast<double>();
    } else if (key == "rwindow") {
      o->search.rwindow = o->seqslam.search.rwindow = value.cast<int>();
    } else if (key == "max_ratio") {
      o->search.max_ratio = o->seqslam.search.max_ratio = value.cast<double>();
    } else if (key == "enhancement_window") {
      o->enhancement.window = o->seqslam.enhancement.window = value.cast<int>();
    } else if (key == "window") {
      o->pooling.window = value.cast<int>();
    } else if (key == "k") {
      o->similarity.k = value.cast<double>();
    } else if (key == "min_chain_length") {
      o->consistency.min_chain_length = value.cast<int>();
    } else if (key == "max_obs_step") {
      o->consistency.max_obs_step = value.cast<int>();
    } else if (key == "max_ref_step") {
      o->consistency.max_ref_step = value.cast<int>();
    } else if (key == "solver") {
      o->pooling.solver = util::EnumFromString<deep::RankPoolingSolver>(
          value.cast<std::string>(), "solver");
    } else if (key == "options") {
      // A whole artis.OnlineRecognizerOptions (keywords after it on top).
      *o = CastArg<OnlineRecognizerOptions>(
          value, "options (an OnlineRecognizerOptions)");
    } else {
      throw std::invalid_argument("unknown OnlineRecognizer option \"" + key +
                                  "\" (valid: " + kKeys + ")");
    }
  }
}

py::dict ReportToDict(const online::AnticipationReport& r) {
  py::dict d;
  d["current_accuracy"] = r.current_accuracy;
  d["labelled_frames"] = r.labelled_frames;
  d["correct_frames"] = r.correct_frames;
  d["num_transitions"] = r.num_transitions;
  d["num_anticipated"] = r.num_anticipated;
  d["anticipation_rate"] = r.anticipation_rate;
  d["mean_frames_early"] = r.mean_frames_early;
  py::list ts;
  for (const auto& t : r.transitions) {
    py::dict td;
    td["frame"] = t.frame;
    td["from"] = t.from_action;
    td["to"] = t.to_action;
    td["announced_next"] = t.announced_next;
    td["anticipated"] = t.anticipated;
    td["frames_early"] = t.frames_early;
    ts.append(td);
  }
  d["transitions"] = ts;
  d["report"] = r.Report();
  return d;
}

}  // namespace

void BindOnline(py::module_& m) {
  py::class_<OnlineRecognizer>(m, "OnlineRecognizer", R"doc(
On-line recognition of the current and next action against a one-shot
reference (causal; constant work and memory per frame).

OnlineRecognizer(reference_features, ref_labels, actions=[], method="fhdof",
                 **options)

reference_features: (n, d) array of the reference run's frame descriptors,
  or a path (video, image folder, clip list, or .h5 feature file).
ref_labels: a label CSV path or a list of (action, start, end).
actions: the task's action list (empty: from the labels).
method: "fhdof", "seqslam", "tpdf" or "track" (the step tracker, recommended;
  its options as options_json='{"track": {"emission": {"beta": 0.5}}}';
  '{"track": {"fixed_lag": 10}}' adds the step of the frame 10 frames back,
  smoothed over the frames since, to every estimate: lagged_frame,
  lagged_action, lagged_action_id, lagged_probability, lagged_confidence).
options: hysteresis_frames, min_confidence, next_action_rule
  ("first_pending" | "reference_successor"), speed_window, fps, num_threads,
  reference_precision ("float32" | "float16"), ds, vmin, vmax, vstep, rwindow,
  max_ratio, enhancement_window, window (TPDF W), k, min_chain_length,
  max_obs_step, max_ref_step, solver ("ceres" | "approximate").)doc")
      .def(py::init([](const py::object& reference,
                       const py::object& ref_labels,
                       const std::vector<std::string>& actions,
                       const std::string& method,
                       const py::kwargs& kwargs) {
             OnlineRecognizerOptions o;
             o.method = online::OnlineMethodFromString(method);
             ApplyOptions(kwargs, &o);
             const io::RunLabels labels = LabelsFromObject(ref_labels, actions);
             if (py::isinstance<py::str>(reference)) {
               const std::string path = reference.cast<std::string>();
               py::gil_scoped_release release;
               return OnlineRecognizer::FromReference(path, labels, actions, o);
             }
             auto f =
                 py::array_t<float, py::array::c_style | py::array::forcecast>::
                     ensure(reference);
             if (!f || f.ndim() != 2) {
               throw std::invalid_argument(
                   "reference_features must be a 2-D numeric array or a path");
             }
             const Descriptors r = Eigen::Map<const Descriptors>(
                 f.data(), f.shape(0), f.shape(1));
             py::gil_scoped_release release;
             return std::make_unique<OnlineRecognizer>(r, labels, actions, o);
           }),
           py::arg("reference_features"),
           py::arg("ref_labels"),
           py::arg("actions") = std::vector<std::string>{},
           py::arg("method") = "fhdof")
      .def(
          "push",
          [](OnlineRecognizer& r,
             const py::array& x,
             const std::optional<double>& stamp) {
            Estimate e;
            const double t =
                stamp ? *stamp : std::numeric_limits<double>::quiet_NaN();
            if (x.dtype().is(py::dtype::of<uint8_t>()) && x.ndim() >= 2) {
              const cv::Mat frame = ImageView(x, "frame");
              py::gil_scoped_release release;
              e = r.Push(frame, t);
            } else {
              auto f = py::array_t<float,
                                   py::array::c_style |
                                       py::array::forcecast>::ensure(x);
              if (!f || f.ndim() != 1) {
                throw std::invalid_argument(
                    "push takes a uint8 image (H x W [x C]) or a 1-D "
                    "descriptor");
              }
              const Eigen::Map<const Eigen::RowVectorXf> d(f.data(),
                                                           f.shape(0));
              py::gil_scoped_release release;
              e = r.Push(d, t);
            }
            return EstimateToDict(e);
          },
          py::arg("frame_or_descriptor"),
          py::arg("stamp") = py::none(),
          "Feed the next frame (uint8 image) or descriptor (1-D), with its "
          "capture time in seconds (stamp; None: frames / fps); returns the "
          "estimate as a dict (frame, stamp, ref_frame, score, confidence, "
          "announced, action, next_action, progress, speed, frames_to_next, "
          "seconds_to_next, action_probabilities, latency_ms, fixed_lag, "
          "lagged_frame, lagged_action, lagged_action_id, lagged_probability, "
          "lagged_confidence (track.fixed_lag L > 0: the step of frame - L, "
          "smoothed; -1 / '' "
          "before L frames and for the paper's methods), ...). Releases the "
          "GIL.")
      .def(
          "latest",
          [](const OnlineRecognizer& r) { return EstimateToDict(r.Latest()); },
          "The last estimate (thread-safe; frame = -1 before the first).")
      .def("reset",
           &OnlineRecognizer::Reset,
           "Start a new observation run (keeps the reference).")
      .def_property_readonly("frames", &OnlineRecognizer::frames)
      .def_property_readonly("reference_frames",
                             &OnlineRecognizer::reference_frames)
      .def_property_readonly("dim", &OnlineRecognizer::dim)
      .def_property_readonly("actions", &OnlineRecognizer::actions)
      .def_property_readonly("buffer_floats",
                             [](const OnlineRecognizer& r) {
                               return r.buffer_sizes().total_floats;
                             })
      .def("__repr__", [](const OnlineRecognizer& r) {
        return "OnlineRecognizer(method=" +
               online::OnlineMethodToString(r.options().method) +
               ", reference_frames=" + std::to_string(r.reference_frames()) +
               ", dim=" + std::to_string(r.dim()) +
               ", frames=" + std::to_string(r.frames()) + ")";
      });

  py::class_<online::OverlayRenderer>(m, "OverlayRenderer", R"doc(
The live overlay (include/artis/online/overlay.h), the same picture as
artis_online --overlay and the ROS node's ~overlay: the camera frame beside the
matched reference frame, current / next action, progress, time to next and a
strip of the recent matches. Built from an OnlineRecognizer (its actions,
reference labels and length); keeps the last `history` estimates.)doc")
      .def(py::init([](const OnlineRecognizer& r,
                       int panel_height,
                       int history,
                       int strip_height) {
             online::OverlayOptions o;
             o.panel_height = panel_height;
             o.history = history;
             o.strip_height = strip_height;
             return std::make_unique<online::OverlayRenderer>(
                 r.actions(), r.reference_labels(), r.reference_frames(), o);
           }),
           py::arg("recognizer"),
           py::arg("panel_height") = 240,
           py::arg("history") = 150,
           py::arg("strip_height") = 90)
      .def(
          "render",
          [](online::OverlayRenderer& o,
             const py::array& frame,
             const std::optional<py::array>& reference_frame,
             const py::dict& estimate) {
            const cv::Mat f = ImageView(frame, "frame");
            const cv::Mat r =
                reference_frame ? ImageView(*reference_frame, "reference_frame")
                                : cv::Mat();
            const Estimate e = EstimateFromDict(estimate);
            cv::Mat picture;
            {
              py::gil_scoped_release release;
              picture = o.Render(f, r, e);
            }
            return MatToNumpy(picture);
          },
          py::arg("frame"),
          py::arg("reference_frame"),
          py::arg("estimate"),
          "Add `estimate` (a push() dict) to the history and draw the "
          "overlay (uint8 BGR, H x W x 3). reference_frame may be None.")
      .def("reset", &online::OverlayRenderer::Reset);

  m.def(
      "evaluate_anticipation",
      [](const py::object& labels,
         const std::vector<std::string>& current,
         const std::vector<std::string>& next,
         const std::vector<bool>& announced,
         bool require_announced,
         int warmup_frames) {
        online::AnticipationOptions o;
        o.require_announced = require_announced;
        o.warmup_frames = warmup_frames;
        const io::RunLabels l = LabelsFromObject(labels, {});
        return ReportToDict(
            online::EvaluateAnticipation(l, current, next, announced, o));
      },
      py::arg("labels"),
      py::arg("current_actions"),
      py::arg("next_actions"),
      py::arg("announced") = std::vector<bool>{},
      py::arg("require_announced") = false,
      py::arg("warmup_frames") = 0,
      R"doc(Anticipation metrics of an on-line run: labels (CSV path or list of
(action, start, end)) of the observation; per frame the current and next action
names ("" = none). Returns a dict: current_accuracy, num_transitions,
num_anticipated, anticipation_rate, mean_frames_early, transitions (frame, from,
to, announced_next, anticipated, frames_early), report.)doc");
}

}  // namespace artis::python
