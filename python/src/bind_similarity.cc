// Bindings of the similarity module.
#include <pybind11/eigen.h>

#include "artis/similarity/cosine_similarity.h"
#include "bindings.h"

namespace artis::python {
namespace {

// ---- Cosine similarity and the TPDF threshold (cosine_similarity.h) --------

void BindCosineSimilarity(py::module_& m) {
  m.def(
      "cosine_similarity",
      [](const py::array& reference,
         const py::array& observation,
         bool normalize,
         double k,
         const std::string& scope,
         bool population_std,
         float below_threshold_value) {
        similarity::CosineSimilarityOptions options;
        options.normalize = normalize;
        options.k = k;
        if (scope == "global") {
          options.scope = similarity::ThresholdScope::kGlobal;
        } else if (scope == "row") {
          options.scope = similarity::ThresholdScope::kPerRow;
        } else if (scope == "column") {
          options.scope = similarity::ThresholdScope::kPerColumn;
        } else {
          throw std::invalid_argument(
              "scope must be \"global\", \"row\" or \"column\", got \"" +
              scope + "\"");
        }
        options.population_std = population_std;
        options.below_threshold_value = below_threshold_value;
        options.keep_similarity = true;
        const Descriptors r = ToDescriptors(reference, "reference");
        const Descriptors o = ToDescriptors(observation, "observation");
        similarity::CosineSimilarityResult result;
        {
          py::gil_scoped_release release;
          similarity::CosineSimilarity(r, o, options, &result);
        }
        return py::make_tuple(ToNumpy(result.similarity),
                              ToNumpy(result.thresholded),
                              Eigen::VectorXf(result.thresholds));
      },
      py::arg("reference"),
      py::arg("observation"),
      py::arg("normalize") = true,
      py::arg("k") = 0.5,
      py::arg("scope") = "global",
      py::arg("population_std") = false,
      py::arg("below_threshold_value") =
          -std::numeric_limits<float>::infinity(),
      R"doc(TPDF similarity: A = normalise(R) normalise(O)^T (m x n, rows =
reference), threshold T = mean(A) + k std(A) over the whole matrix ("global",
the paper), per reference row ("row") or per observation column ("column"),
sample std unless population_std. Returns (A, thresholded A, thresholds)
where entries below T are below_threshold_value.)doc");
}

}  // namespace

void BindSimilarity(py::module_& m) { BindCosineSimilarity(m); }

}  // namespace artis::python
