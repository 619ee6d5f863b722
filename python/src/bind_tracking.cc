// Bindings of the tracking module (the step tracker, off-line over a whole
// observation; OnlineRecognizer(method="track") is the on-line form).
#include "artis/matching/matcher_options_json.h"
#include "artis/tracking/step_tracker.h"
#include "bindings.h"

namespace artis::python {
namespace {

// Labels from a CSV path or (action, start, end) tuples, action ids from
// `actions` (extended by first appearance when empty).
io::RunLabels TrackLabels(const py::object& labels,
                          std::vector<std::string>* actions) {
  io::RunLabels l;
  if (labels.is_none()) return l;
  if (py::isinstance<py::str>(labels)) {
    l = io::ReadRunLabels(labels.cast<std::string>(), *actions);
  } else {
    for (const auto& item : labels) {
      const auto t = item.cast<std::tuple<std::string, int, int>>();
      l.segments.push_back(
          {std::get<0>(t), std::get<1>(t), std::get<2>(t), -1});
    }
  }
  const bool fixed = !actions->empty();
  for (auto& s : l.segments) {
    auto it = std::find(actions->begin(), actions->end(), s.action);
    if (it == actions->end()) {
      if (fixed) {
        throw std::invalid_argument("label action \"" + s.action +
                                    "\" is not in the action list");
      }
      actions->push_back(s.action);
      it = actions->end() - 1;
    }
    s.action_id = static_cast<int>(it - actions->begin());
  }
  return l;
}

}  // namespace

void BindTracking(py::module_& m) {
  m.def(
      "track_sequence",
      [](const py::array& reference,
         const py::array& observation,
         const py::object& ref_labels,
         std::vector<std::string> actions,
         const std::string& options_json) {
        matching::MatcherOptions options;
        options.method = matching::MatchMethod::kTrack;
        matching::ApplyMatcherOptionsJson(options_json, &options);
        const io::RunLabels labels = TrackLabels(ref_labels, &actions);
        const Descriptors ref = ToDescriptors(reference, "reference");
        const Descriptors obs = ToDescriptors(observation, "observation");
        tracking::TrackResult r;
        {
          py::gil_scoped_release release;
          tracking::TrackSequence(ref,
                                  obs,
                                  labels,
                                  static_cast<int>(actions.size()),
                                  options.track,
                                  &r);
        }
        const int n = static_cast<int>(r.online.size());
        const int a = static_cast<int>(actions.size());
        py::array_t<int> ref_frame(n), action(n), next(n), segment(n),
            evidence(n), lagged(n);
        py::array_t<double> margin(n), lagged_p(n), lagged_c(n);
        py::array_t<double> conf(n), none(n), tempo(n), to_next(n);
        py::array_t<double> probs({n, a});
        auto rf = ref_frame.mutable_unchecked<1>();
        auto ac = action.mutable_unchecked<1>();
        auto nx = next.mutable_unchecked<1>();
        auto sg = segment.mutable_unchecked<1>();
        auto cf = conf.mutable_unchecked<1>();
        auto no = none.mutable_unchecked<1>();
        auto tp = tempo.mutable_unchecked<1>();
        auto tn = to_next.mutable_unchecked<1>();
        auto pr = probs.mutable_unchecked<2>();
        auto ev = evidence.mutable_unchecked<1>();
        auto mg = margin.mutable_unchecked<1>();
        auto lg = lagged.mutable_unchecked<1>();
        auto lp = lagged_p.mutable_unchecked<1>();
        auto lc = lagged_c.mutable_unchecked<1>();
        for (int t = 0; t < n; ++t) {
          const auto& e = r.online[t];
          rf(t) = e.ref_frame;
          ac(t) = e.action_id;
          nx(t) = e.next_action_id;
          sg(t) = e.segment;
          cf(t) = e.confidence;
          no(t) = e.none_probability;
          tp(t) = e.tempo;
          tn(t) = e.frames_to_next;
          ev(t) = e.evidence_action_id;
          mg(t) = e.evidence_margin;
          lg(t) = e.lagged_action_id;
          lp(t) = e.lagged_probability;
          lc(t) = e.lagged_confidence;
          for (int k = 0; k < a; ++k)
            pr(t, k) = k < static_cast<int>(e.action_probabilities.size())
                           ? e.action_probabilities[k]
                           : 0.0;
        }
        py::dict online;
        online["ref_frame"] = ref_frame;
        online["action_id"] = action;
        online["next_action_id"] = next;
        online["segment"] = segment;
        online["confidence"] = conf;
        online["none_probability"] = none;
        online["tempo"] = tempo;
        online["frames_to_next"] = to_next;
        online["action_probabilities"] = probs;
        online["evidence_action_id"] = evidence;
        online["evidence_margin"] = margin;
        online["lagged_action_id"] = lagged;
        online["lagged_probability"] = lagged_p;
        online["lagged_confidence"] = lagged_c;
        py::dict out;
        out["matches"] = MatchesToNumpy(r.matches);
        out["posterior"] = ToNumpy(r.posterior);
        Descriptors none_post(1, r.none_posterior.size());
        none_post.row(0) = r.none_posterior.transpose();
        out["none_posterior"] = ToNumpy(none_post);
        out["online"] = online;
        out["actions"] = actions;
        out["options"] = matching::MatcherOptionsToJson(options);
        return out;
      },
      py::arg("reference"),
      py::arg("observation"),
      py::arg("ref_labels") = py::none(),
      py::arg("actions") = std::vector<std::string>{},
      py::arg("options_json") = "{}",
      R"doc(The step tracker (tracking/step_tracker.h) over a whole observation.
reference, observation: (frames, d) float arrays. ref_labels: a label CSV
path or (action, start, end) tuples (None: jumps land anywhere). actions:
the action list (empty: from the labels). options_json: matcher options
JSON, the tracker's under "track", e.g. '{"track": {"emission": {"beta":
3}}}'. Returns a dict: matches (n, 4) [obs_frame, ref_frame (-1 = none),
score, ratio] on the off-line path, posterior (m, n) smoothed, none_posterior
(1, n), online (the causal filter per frame: ref_frame, action_id,
next_action_id, segment, confidence, none_probability, tempo,
frames_to_next, action_probabilities (n, actions), evidence_action_id,
evidence_margin, lagged_action_id, lagged_probability and
lagged_confidence: with track.fixed_lag L > 0, entry t is frame t - L's
smoothed action, its posterior and that times frame t's confidence factor,
-1 / 0 before),
actions, options.
Releases the GIL.)doc");
}

}  // namespace artis::python
