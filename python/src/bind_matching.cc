// Bindings of the matching module.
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

MatrixXf ToMatrixXf(const py::array& array, const char* name) {
  auto a =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!a || a.ndim() != 2)
    throw std::invalid_argument(std::string(name) + " must be a 2-D array");
  MatrixXf out(a.shape(0), a.shape(1));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) out(i, j) = r(i, j);
  return out;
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
        const MatrixXf S = ToMatrixXf(similarity, "similarity");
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

}  // namespace

void BindMatching(py::module_& m) { BindTemporalConsistency(m); }

}  // namespace artis::python
