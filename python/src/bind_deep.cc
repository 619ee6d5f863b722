// Bindings of the deep module: frame features and temporal rank pooling.
#include <pybind11/eigen.h>

#include "artis/deep/rank_pooling.h"
#include "bindings.h"

namespace artis::python {
namespace {

// ---- Temporal rank pooling (artis/deep/rank_pooling.h) ----------------------

deep::RankPoolingNonlinearity ParseNonlinearity(const std::string& name) {
  if (name == "ssr") return deep::RankPoolingNonlinearity::kSsr;
  if (name == "none") return deep::RankPoolingNonlinearity::kNone;
  if (name == "tanh") return deep::RankPoolingNonlinearity::kTanh;
  if (name == "root_expand") return deep::RankPoolingNonlinearity::kRootExpand;
  throw std::invalid_argument(
      "nonlinearity must be \"ssr\", \"none\", \"tanh\" or "
      "\"root_expand\", got \"" +
      name + "\"");
}

deep::RankPoolingSolver ParseSolver(const std::string& name) {
  if (name == "ceres") return deep::RankPoolingSolver::kCeres;
  if (name == "approximate") return deep::RankPoolingSolver::kApproximate;
  throw std::invalid_argument(
      "solver must be \"ceres\" or \"approximate\", got \"" + name + "\"");
}

deep::ApproximateRankPoolingInput ParseApproximateInput(
    const std::string& name) {
  if (name == "raw") return deep::ApproximateRankPoolingInput::kRawFrames;
  if (name == "preprocessed")
    return deep::ApproximateRankPoolingInput::kPreprocessed;
  throw std::invalid_argument(
      "approximate_input must be \"raw\" or \"preprocessed\", got \"" + name +
      "\"");
}

deep::RankPoolingOptions MakeRankPoolingOptions(
    double C,
    double epsilon,
    const std::string& nonlinearity,
    bool reverse,
    const std::string& solver,
    const std::string& approximate_input,
    bool solve_in_span,
    double tolerance,
    int max_iterations) {
  deep::RankPoolingOptions options;
  options.C = C;
  options.epsilon = epsilon;
  options.nonlinearity = ParseNonlinearity(nonlinearity);
  options.reverse = reverse;
  options.solver = ParseSolver(solver);
  options.approximate_input = ParseApproximateInput(approximate_input);
  options.solve_in_span = solve_in_span;
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  return options;
}

Eigen::MatrixXd ToMatrixXd(const py::array& array, const char* name) {
  auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!a || a.ndim() != 2)
    throw std::invalid_argument(std::string(name) + " must be a 2-D array");
  Eigen::MatrixXd out(a.shape(0), a.shape(1));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) out(i, j) = r(i, j);
  return out;
}

void BindRankPooling(py::module_& m) {
  m.def(
      "rank_pool",
      [](const py::array& X,
         double C,
         double epsilon,
         const std::string& nonlinearity,
         bool reverse,
         const std::string& solver,
         const std::string& approximate_input,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        const deep::RankPoolingOptions options =
            MakeRankPoolingOptions(C,
                                   epsilon,
                                   nonlinearity,
                                   reverse,
                                   solver,
                                   approximate_input,
                                   solve_in_span,
                                   tolerance,
                                   max_iterations);
        const Descriptors d = ToDescriptors(X, "X");
        Eigen::VectorXf u;
        {
          py::gil_scoped_release release;
          u = deep::RankPool(d, options);
        }
        return u;
      },
      py::arg("X"),
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("nonlinearity") = "ssr",
      py::arg("reverse") = true,
      py::arg("solver") = "ceres",
      py::arg("approximate_input") = "raw",
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      R"doc(Temporal rank pooling of one clip X (T x D) into a vector.

VideoDarwin (solver="ceres"): time-varying mean, non-linearity ("ssr" signed
square root, "none", "tanh", "root_expand"), row L2 normalisation, then the
L2-regularised L2-loss epsilon-SVR without bias
min_w 1/2 ||w||^2 + C sum_t max(0, |t - w.v_t| - epsilon)^2, solved with Ceres.
reverse=True appends the solution on the reversed clip (2D entries).
solver="approximate": Bilen's closed form sum_t alpha_t x_t on the raw frames
(approximate_input="raw") or beta_t = 2t-T-1 on the preprocessed rows
("preprocessed"). Returns float32 (D or 2D; doubled dims for root_expand).)doc");

  m.def(
      "rank_pool_sequence",
      [](const py::array& X,
         int window,
         int stride,
         bool include_last_window,
         bool warm_start,
         double C,
         double epsilon,
         const std::string& nonlinearity,
         bool reverse,
         const std::string& solver,
         const std::string& approximate_input,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        deep::RankPoolingOptions options =
            MakeRankPoolingOptions(C,
                                   epsilon,
                                   nonlinearity,
                                   reverse,
                                   solver,
                                   approximate_input,
                                   solve_in_span,
                                   tolerance,
                                   max_iterations);
        options.window = window;
        options.stride = stride;
        options.include_last_window = include_last_window;
        options.warm_start = warm_start;
        const Descriptors d = ToDescriptors(X, "X");
        Descriptors pooled;
        {
          py::gil_scoped_release release;
          pooled = deep::RankPoolSequence(d, options);
        }
        return ToNumpy(pooled);
      },
      py::arg("X"),
      py::arg("window") = deep::RankPoolingOptions().window,
      py::arg("stride") = 1,
      py::arg("include_last_window") = false,
      py::arg("warm_start") = true,
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("nonlinearity") = "ssr",
      py::arg("reverse") = true,
      py::arg("solver") = "ceres",
      py::arg("approximate_input") = "raw",
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      R"doc(Sliding-window rank pooling of X (n x D): row i pools frames
[i*stride, i*stride + window). With stride 1 this is the paper's
p_1 ... p_{n-W} (n - W rows; n - W + 1 with include_last_window). warm_start
starts each window from the previous solution (sequential); without it the
windows run in parallel. Other arguments as in rank_pool.)doc");

  m.def(
      "rank_pool_preprocess",
      [](const py::array& X, const std::string& nonlinearity) {
        deep::RankPoolingOptions options;
        options.nonlinearity = ParseNonlinearity(nonlinearity);
        return deep::RankPoolingPreprocess(ToDescriptors(X, "X"), options);
      },
      py::arg("X"),
      py::arg("nonlinearity") = "ssr",
      "VideoDarwin steps 1-3 on X (T x D): time-varying mean, non-linearity, "
      "row "
      "L2 normalisation. Returns float64 T x D (T x 2D for root_expand).");

  m.def(
      "rank_svr",
      [](const py::array& V,
         double C,
         double epsilon,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        deep::RankPoolingOptions options;
        options.C = C;
        options.epsilon = epsilon;
        options.solve_in_span = solve_in_span;
        options.tolerance = tolerance;
        options.max_iterations = max_iterations;
        const Eigen::MatrixXd v = ToMatrixXd(V, "V");
        py::gil_scoped_release release;
        return deep::SolveRankSvr(v, options);
      },
      py::arg("V"),
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      "Ceres solve of min_w 1/2||w||^2 + C sum_t max(0, |t - w.v_t| - "
      "epsilon)^2 "
      "(t = 1..T) on given rows V (T x K). Returns float64 w (K).");

  m.def("approximate_rank_pooling_weights",
        &deep::ApproximateRankPoolingWeights,
        py::arg("T"),
        "Bilen's alpha_t = 2(T-t+1) - (T+1)(H_T - H_{t-1}), t = 1..T (1 when T "
        "= 1).");
}

}  // namespace

void BindDeep(py::module_& m) { BindRankPooling(m); }

}  // namespace artis::python
