// Bindings of the matching module.
#include "artis/features/seqslam_descriptor.h"
#include "artis/matching/matcher.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/matching/seqslam_baseline.h"
#include "artis/matching/seqslam_search.h"
#include "artis/matching/temporal_consistency.h"
#include "bindings.h"

namespace artis::python {
namespace {

// ---- TPDF temporal-consistency search (temporal_consistency.h) -------------

matching::TemporalConsistencyOptions MakeTemporalConsistencyOptions(
    int max_obs_step,
    int min_ref_step,
    int max_ref_step,
    int min_chain_length,
    double node_reward,
    float min_similarity,
    bool fill_gaps) {
  matching::TemporalConsistencyOptions options;
  options.max_obs_step = max_obs_step;
  options.min_ref_step = min_ref_step;
  options.max_ref_step = max_ref_step;
  options.min_chain_length = min_chain_length;
  options.node_reward = node_reward;
  options.min_similarity = min_similarity;
  options.fill_gaps = fill_gaps;
  return options;
}

void BindTemporalConsistency(py::module_& m) {
  const matching::TemporalConsistencyOptions defaults;
  m.def(
      "temporal_consistency_search",
      [](const py::array& similarity,
         bool causal,
         int max_obs_step,
         int min_ref_step,
         int max_ref_step,
         int min_chain_length,
         double node_reward,
         float min_similarity,
         bool fill_gaps) {
        const auto options = MakeTemporalConsistencyOptions(max_obs_step,
                                                            min_ref_step,
                                                            max_ref_step,
                                                            min_chain_length,
                                                            node_reward,
                                                            min_similarity,
                                                            fill_gaps);
        const MatrixXf S = ToMatrix(similarity, "similarity");
        Matches matches;
        std::vector<matching::TemporalChain> chains;
        {
          py::gil_scoped_release release;
          if (causal) {
            matching::CausalTemporalConsistencySearch(S, options, &matches);
          } else {
            matching::TemporalConsistencySearch(S, options, &matches, &chains);
          }
        }
        py::list chain_list;
        for (const auto& chain : chains) {
          chain_list.append(py::make_tuple(
              chain.ref_frames, chain.obs_frames, chain.similarity));
        }
        return py::make_tuple(MatchesToNumpy(matches), chain_list);
      },
      py::arg("similarity"),
      py::arg("causal") = false,
      py::arg("max_obs_step") = defaults.max_obs_step,
      py::arg("min_ref_step") = defaults.min_ref_step,
      py::arg("max_ref_step") = defaults.max_ref_step,
      py::arg("min_chain_length") = defaults.min_chain_length,
      py::arg("node_reward") = defaults.node_reward,
      py::arg("min_similarity") = defaults.min_similarity,
      py::arg("fill_gaps") = defaults.fill_gaps,
      R"doc(TPDF temporal-consistency search on a thresholded similarity matrix
(m x n, rows = reference; non-candidates -inf). Returns (matches, chains):
matches is (n, 4) [obs_frame, ref_frame, score, ratio] with ref_frame = -1 for
no match; chains a list of (ref_frames, obs_frames, similarity) (empty when
causal=True, which decides frame j from columns <= j only).)doc");

  py::class_<matching::CausalTemporalConsistency>(
      m,
      "CausalTemporalConsistency",
      "On-line TPDF temporal-consistency search: add one observation column "
      "(m similarities, non-candidates -inf) at a time; each frame is decided "
      "from the columns seen so far.")
      .def(py::init([](int num_reference,
                       int max_obs_step,
                       int min_ref_step,
                       int max_ref_step,
                       int min_chain_length,
                       double node_reward,
                       float min_similarity) {
             return matching::CausalTemporalConsistency(
                 MakeTemporalConsistencyOptions(max_obs_step,
                                                min_ref_step,
                                                max_ref_step,
                                                min_chain_length,
                                                node_reward,
                                                min_similarity,
                                                false),
                 num_reference);
           }),
           py::arg("num_reference"),
           py::arg("max_obs_step") = defaults.max_obs_step,
           py::arg("min_ref_step") = defaults.min_ref_step,
           py::arg("max_ref_step") = defaults.max_ref_step,
           py::arg("min_chain_length") = defaults.min_chain_length,
           py::arg("node_reward") = defaults.node_reward,
           py::arg("min_similarity") = defaults.min_similarity)
      .def(
          "add_column",
          [](matching::CausalTemporalConsistency& self,
             const py::array& column) {
            // (Converted by hand: pybind11 2.10's Eigen caster cannot load
            // from numpy 2 arrays.)
            auto a =
                py::array_t<float, py::array::c_style | py::array::forcecast>::
                    ensure(column);
            if (!a || a.ndim() != 1)
              throw std::invalid_argument("column must be a 1-D array");
            const Eigen::Map<const Eigen::VectorXf> v(a.data(), a.shape(0));
            const Match match = self.AddColumn(v);
            return py::make_tuple(
                match.obs_frame, match.ref_frame, match.score);
          },
          py::arg("column"),
          "Adds the next column; returns (obs_frame, ref_frame or -1, score).")
      .def_property_readonly("num_columns",
                             &matching::CausalTemporalConsistency::num_columns);
}

// ---- SeqSLAM-style matching (seqslam_search.h, seqslam_descriptor.h,
// seqslam_baseline.h) ----
matching::SeqslamSearchOptions SearchOptions(int ds,
                                             double vmin,
                                             double vmax,
                                             double vstep,
                                             int rwindow,
                                             bool exclusion_end_inclusive,
                                             double max_ratio,
                                             const std::string& placement,
                                             bool velocity_aware_index) {
  matching::SeqslamSearchOptions o;
  o.ds = ds;
  o.vmin = vmin;
  o.vmax = vmax;
  o.vstep = vstep;
  o.rwindow = rwindow;
  o.exclusion_end_inclusive = exclusion_end_inclusive;
  o.max_ratio = max_ratio;
  o.placement = matching::TrajectoryPlacementFromString(placement);
  o.velocity_aware_index = velocity_aware_index;
  return o;
}

features::SeqslamDescriptorOptions DescriptorOptions(
    int width,
    int height,
    int patch_size,
    bool round_gray,
    bool round_output,
    const std::string& resize,
    const std::string& gray_weights) {
  features::SeqslamDescriptorOptions o;
  o.width = width;
  o.height = height;
  o.patch_size = patch_size;
  o.round_gray = round_gray;
  o.round_output = round_output;
  o.resize = util::EnumFromString<features::SeqslamResize>(resize, "resize");
  o.gray_weights = util::EnumFromString<features::SeqslamGrayWeights>(
      gray_weights, "gray_weights");
  return o;
}

constexpr const char* kSearchDoc = R"doc(

ds: trajectory length (ds + 1 observation frames; even for "centred").
vmin, vmax, vstep: velocities searched (OpenSeqSLAM: 0.8, 0.9, ..., 1.2).
rwindow: the second best lies outside +-rwindow/2 rows of the best;
exclusion_end_inclusive=False gives the Python ports' [m-5, m+5).
max_ratio: accept when best/second-best <= max_ratio (1.0 accepts every best
trajectory; OpenSeqSLAM's demo uses 0.9; inf gives raw argmins).
placement: "centred" (OpenSeqSLAM, needs ds/2 future frames) or "trailing"
(causal: the trajectory ends at the current frame).
velocity_aware_index: centred only, report the trajectory's row at the frame
instead of OpenSeqSLAM's start + ds/2.
Returns an (n, 4) float64 array [obs_frame, ref_frame (-1 = none), score,
ratio]; score/ratio are NaN where the window does not fit.)doc";

void BindSeqslam(py::module_& m) {
  m.def(
      "seqslam_search",
      [](const py::array& difference,
         int ds,
         double vmin,
         double vmax,
         double vstep,
         int rwindow,
         bool exclusion_end_inclusive,
         double max_ratio,
         const std::string& placement,
         bool velocity_aware_index,
         int num_threads) {
        matching::SeqslamSearchOptions options =
            SearchOptions(ds,
                          vmin,
                          vmax,
                          vstep,
                          rwindow,
                          exclusion_end_inclusive,
                          max_ratio,
                          placement,
                          velocity_aware_index);
        options.num_threads = num_threads;
        const MatrixXf d = ToMatrix(difference, "difference");
        Matches matches;
        {
          py::gil_scoped_release release;
          matching::SeqslamSearch(d, options, &matches);
        }
        return MatchesToNumpy(matches);
      },
      py::arg("difference"),
      py::arg("ds") = 10,
      py::arg("vmin") = 0.8,
      py::arg("vmax") = 1.2,
      py::arg("vstep") = 0.1,
      py::arg("rwindow") = 10,
      py::arg("exclusion_end_inclusive") = true,
      py::arg("max_ratio") = 1.0,
      py::arg("placement") = "centred",
      py::arg("velocity_aware_index") = false,
      py::arg("num_threads") = 0,
      (std::string("SeqSLAM trajectory search (OpenSeqSLAM doFindMatches "
                   "semantics) on an "
                   "enhanced difference matrix (m reference x n observation "
                   "frames, lower = "
                   "more similar, >= 0).") +
       kSearchDoc)
          .c_str());

  m.def(
      "seqslam_descriptor",
      [](const py::array& image,
         int width,
         int height,
         int patch_size,
         bool round_gray,
         bool round_output,
         const std::string& resize,
         const std::string& gray_weights) {
        const features::SeqslamDescriptorOptions options =
            DescriptorOptions(width,
                              height,
                              patch_size,
                              round_gray,
                              round_output,
                              resize,
                              gray_weights);
        const cv::Mat view = ImageView(image, "image");
        Descriptors d(1, features::SeqslamDescriptorDimension(options));
        features::ComputeSeqslamDescriptor(view, options, d.data());
        // Written through the float* overload: a 1-D float32 array of width *
        // height.
        py::array out = ToNumpy(d);
        return out.reshape({static_cast<py::ssize_t>(d.cols())});
      },
      py::arg("image"),
      py::arg("width") = 64,
      py::arg("height") = 32,
      py::arg("patch_size") = 8,
      py::arg("round_gray") = true,
      py::arg("round_output") = true,
      py::arg("resize") = "area",
      py::arg("gray_weights") = "matlab",
      R"doc(SeqSLAM baseline descriptor of one uint8 image (H x W gray, or
H x W x 3 BGR / x 4 BGRA): gray, resized to width x height ("area" or
"lanczos", skipped when already that size), every whole patch_size^2 patch
-> 127 + round((P - mean)/std) (N-1 std, uint8 saturation, constant patch -> 0).
gray_weights: "matlab" (rgb2gray's 0.2989/0.5870/0.1140, default) or "opencv".
round_gray=False keeps unrounded double gray (the Python port of the reference
file); round_output=False skips rounding.
Returns a float32 vector of width * height values (row-major).)doc");

  m.def(
      "seqslam_baseline",
      [](const py::array& reference,
         const py::array& observation,
         int ds,
         double vmin,
         double vmax,
         double vstep,
         int rwindow,
         bool exclusion_end_inclusive,
         double max_ratio,
         const std::string& placement,
         bool velocity_aware_index,
         int window) {
        matching::SeqslamBaselineOptions options;
        options.search = SearchOptions(ds,
                                       vmin,
                                       vmax,
                                       vstep,
                                       rwindow,
                                       exclusion_end_inclusive,
                                       max_ratio,
                                       placement,
                                       velocity_aware_index);
        options.enhancement.window = window;
        const Descriptors r = ToDescriptors(reference, "reference");
        const Descriptors o = ToDescriptors(observation, "observation");
        Matches matches;
        MatrixXf enhanced;
        {
          py::gil_scoped_release release;
          matching::MatchSeqslamBaseline(r, o, options, &matches, &enhanced);
        }
        return py::make_tuple(MatchesToNumpy(matches), ToNumpy(enhanced));
      },
      py::arg("reference"),
      py::arg("observation"),
      py::arg("ds") = 10,
      py::arg("vmin") = 0.8,
      py::arg("vmax") = 1.2,
      py::arg("vstep") = 0.1,
      py::arg("rwindow") = 10,
      py::arg("exclusion_end_inclusive") = true,
      py::arg("max_ratio") = 1.0,
      py::arg("placement") = "centred",
      py::arg("velocity_aware_index") = false,
      py::arg("window") = 10,
      (std::string("The SeqSLAM baseline on SeqSLAM descriptors (m x d "
                   "reference, n x d "
                   "observation): SAD / m, 1-D contrast enhancement along the "
                   "reference "
                   "(R = window), centred search. Returns (matches (n, 4), "
                   "enhanced matrix "
                   "(m, n)).") +
       kSearchDoc)
          .c_str());
}

}  // namespace

void BindMatcher(py::module_& m) {
  m.def(
      "match_sequences",
      [](const py::array& reference,
         const py::array& observation,
         const std::string& method,
         const std::string& options_json) {
        matching::MatcherOptions options;
        options.method = matching::MatchMethodFromString(method);
        matching::ApplyMatcherOptionsJson(options_json, &options);
        options.method = matching::MatchMethodFromString(method);
        const Descriptors ref = ToDescriptors(reference, "reference");
        const Descriptors obs = ToDescriptors(observation, "observation");
        matching::MatchResult r;
        {
          py::gil_scoped_release release;
          matching::MatchSequences(ref, obs, options, &r);
        }
        py::dict out;
        out["method"] = method;
        out["matches"] = MatchesToNumpy(r.matches);
        out["matrix"] = ToNumpy(r.matrix);
        out["higher_is_better"] = r.higher_is_better;
        out["ref_frame_offset"] = r.ref_frame_offset;
        out["obs_frame_offset"] = r.obs_frame_offset;
        out["frame_step"] = r.frame_step;
        out["threshold"] = r.threshold;
        out["options"] = matching::MatcherOptionsToJson(options);
        out["report"] = r.Report();
        return out;
      },
      py::arg("reference"),
      py::arg("observation"),
      py::arg("method") = "fhdof",
      py::arg("options_json") = "{}",
      R"doc(Aligns two descriptor sequences (frames x dims float arrays) with
the fhdof, seqslam or tpdf matcher (matching/matcher.h). options_json: a
(partial) nested JSON object of matcher options, e.g.
'{"fhdof": {"search": {"ds": 20}}}' (see matcher_options()). Returns a dict:
matches (N, 4) [obs_frame, ref_frame (-1 = none), score, ratio], matrix (the
enhanced difference or thresholded similarity, reference x observation),
higher_is_better, frame offsets/step of the matrix, threshold, options, report.)doc");
  m.def(
      "matcher_options",
      [](const std::string& options_json) {
        matching::MatcherOptions options;
        matching::ApplyMatcherOptionsJson(options_json, &options);
        return matching::MatcherOptionsToJson(options);
      },
      py::arg("options_json") = "{}",
      "All matcher options (defaults overlaid with options_json) as nested "
      "JSON.");
  m.def(
      "feature_method_for",
      [](const std::string& method) {
        return matching::FeatureMethodFor(
            matching::MatchMethodFromString(method));
      },
      py::arg("method"),
      "The per-frame feature method a matcher consumes (tpdf -> 'cnn').");
}

void BindMatching(py::module_& m) {
  BindTemporalConsistency(m);
  BindSeqslam(m);
  BindMatcher(m);
}

}  // namespace artis::python
