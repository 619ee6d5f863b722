// Bindings of the similarity module.
#include <pybind11/eigen.h>

#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/cosine_similarity.h"
#include "artis/similarity/difference_matrix.h"
#include "artis/similarity/gemm.h"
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
        // The one name table (cosine_similarity.h); "row" / "column" are
        // this keyword's spellings of per_row / per_column.
        options.scope = util::EnumFromString<similarity::ThresholdScope>(
            scope == "row"      ? "per_row"
            : scope == "column" ? "per_column"
                                : scope,
            "scope");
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

// ---- SeqSLAM-style matching (difference_matrix.h, contrast_enhancement.h)
// ---- (m, n) float array -> column-major MatrixXf (copy).
void BindDifferenceAndContrast(py::module_& m) {
  m.def("blas_info",
        &BlasInfo,
        "The optimised CBLAS this build uses for its GEMMs (e.g. \"OpenBLAS "
        "0.3.21 ... SkylakeX\"), or \"none\" (Eigen's GEMM only).");
  m.def(
      "difference_matrix",
      [](const py::array& reference,
         const py::array& observation,
         const std::string& metric,
         const std::string& normalisation,
         int num_threads,
         const std::string& gemm) {
        similarity::DifferenceMatrixOptions options;
        options.metric = similarity::DifferenceMetricFromString(metric);
        options.normalisation =
            similarity::DifferenceNormalisationFromString(normalisation);
        options.num_threads = num_threads;
        options.gemm = similarity::GemmBackendFromString(gemm);
        const Descriptors r = ToDescriptors(reference, "reference");
        const Descriptors o = ToDescriptors(observation, "observation");
        MatrixXf d;
        {
          py::gil_scoped_release release;
          similarity::ComputeDifferenceMatrix(r, o, options, &d);
        }
        return ToNumpy(d);
      },
      py::arg("reference"),
      py::arg("observation"),
      py::arg("metric") = "ssd",
      py::arg("normalisation") = "dimension",
      py::arg("num_threads") = 0,
      py::arg("gemm") = "auto",
      R"doc(Difference matrix D (m x n float32) between reference (m x d) and
observation (n x d) descriptors; rows = reference frames, lower = more similar.

metric: "ssd" (the paper's sum of squared differences, via a GEMM) or
"sad" (SeqSLAM). gemm: the SSD product's implementation, "auto" (OpenBLAS
where the build has it, see artis.blas_info()), "eigen" or "blas". normalisation: D is divided by "dimension" (d, default),
"reference_count" (m, OpenSeqSLAM) or "none". Raises ValueError on mismatched
descriptor sizes, empty input or NaN/inf. Releases the GIL.)doc");

  m.def(
      "enhance_contrast",
      [](const py::array& difference,
         const std::string& mode,
         int window,
         double min_relative_std,
         bool subtract_min,
         int num_threads) {
        similarity::ContrastEnhancementOptions options;
        options.mode = similarity::ContrastModeFromString(mode);
        options.window = window;
        options.min_relative_std = min_relative_std;
        options.subtract_min = subtract_min;
        options.num_threads = num_threads;
        const MatrixXf d = ToMatrix(difference, "difference");
        MatrixXf out;
        {
          py::gil_scoped_release release;
          similarity::EnhanceContrast(d, options, &out);
        }
        return ToNumpy(out);
      },
      py::arg("difference"),
      py::arg("mode") = "square",
      py::arg("window") = 10,
      py::arg("min_relative_std") = 1e-6,
      py::arg("subtract_min") = true,
      py::arg("num_threads") = 0,
      R"doc(Local contrast enhancement (S - mean_W) / std_W (N-1 std) of a
difference matrix (m x n).

mode: "square" (the paper: (2h+1)^2 window, h = window // 2), "square_causal"
(past observation columns only, for on-line use) or "reference_1d"
(OpenSeqSLAM: rows i-h..i+h of column j). Windows are clipped at the edges;
windows with std <= min_relative_std * std(S) give 0. subtract_min shifts the
result so that its minimum is 0 (OpenSeqSLAM). Releases the GIL.)doc");
}

}  // namespace

void BindSimilarity(py::module_& m) {
  BindCosineSimilarity(m);
  BindDifferenceAndContrast(m);
}

}  // namespace artis::python
