#include "artis/deep/rank_pooling.h"

#include <ceres/ceres.h>
#include <ceres/tiny_solver.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "artis/util/check.h"

namespace artis::deep {
namespace {

using RowsRef = Eigen::Ref<const Descriptors>;

// Residuals r_t = sqrt(2C) sign(z_t) max(0, |z_t| - eps), z_t = t - f_t^T w,
// for the rows f_t of F (T x K). 1/2 sum r_t^2 = C sum max(0,|z_t|-eps)^2.
class SvrLossCost : public ceres::CostFunction {
 public:
  SvrLossCost(const Eigen::MatrixXd& F, double C, double epsilon)
      : F_(F), scale_(std::sqrt(2.0 * C)), epsilon_(epsilon) {
    set_num_residuals(static_cast<int>(F.rows()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(F.cols()));
  }

  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    const Eigen::Index T = F_.rows();
    const Eigen::Index K = F_.cols();
    const Eigen::Map<const Eigen::VectorXd> w(parameters[0], K);
    const Eigen::VectorXd pred = F_ * w;
    using RowMajorMap = Eigen::Map<
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
    for (Eigen::Index t = 0; t < T; ++t) {
      const double z = static_cast<double>(t + 1) - pred[t];
      const double excess = std::abs(z) - epsilon_;
      const bool active = excess > 0.0;
      residuals[t] = active ? scale_ * std::copysign(excess, z) : 0.0;
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        RowMajorMap J(jacobians[0], T, K);
        if (active) {
          J.row(t) = -scale_ * F_.row(t);
        } else {
          J.row(t).setZero();
        }
      }
    }
    return true;
  }

 private:
  const Eigen::MatrixXd& F_;
  double scale_;
  double epsilon_;
};

// Residuals w_i: 1/2 sum w_i^2 = 1/2 ||w||^2.
class L2RegulariserCost : public ceres::CostFunction {
 public:
  explicit L2RegulariserCost(int K) {
    set_num_residuals(K);
    mutable_parameter_block_sizes()->push_back(K);
  }
  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    const int K = num_residuals();
    std::copy(parameters[0], parameters[0] + K, residuals);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::MatrixXd>(jacobians[0], K, K).setIdentity();
    }
    return true;
  }
};

// The same residuals (SVR loss, then regulariser) for ceres::TinySolver.
struct TinySvrFunction {
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = Eigen::Dynamic };
  const Eigen::MatrixXd& F;
  double scale;
  double epsilon;
  int NumResiduals() const { return static_cast<int>(F.rows() + F.cols()); }
  int NumParameters() const { return static_cast<int>(F.cols()); }
  bool operator()(const double* parameters,
                  double* residuals,
                  double* jacobian) const {
    const Eigen::Index T = F.rows();
    const Eigen::Index K = F.cols();
    const Eigen::Map<const Eigen::VectorXd> w(parameters, K);
    const Eigen::VectorXd pred = F * w;
    // Column-major (T + K) x K Jacobian.
    Eigen::Map<Eigen::MatrixXd> J(
        jacobian, jacobian ? T + K : 0, jacobian ? K : 0);
    if (jacobian != nullptr) {
      J.setZero();
      J.bottomRows(K).setIdentity();
    }
    for (Eigen::Index t = 0; t < T; ++t) {
      const double z = static_cast<double>(t + 1) - pred[t];
      const double excess = std::abs(z) - epsilon;
      const bool active = excess > 0.0;
      residuals[t] = active ? scale * std::copysign(excess, z) : 0.0;
      if (jacobian != nullptr && active) J.row(t) = -scale * F.row(t);
    }
    std::copy(parameters, parameters + K, residuals + T);
    return true;
  }
};

int SolveTinySvr(const Eigen::MatrixXd& F,
                 const RankPoolingOptions& options,
                 Eigen::VectorXd* w) {
  const TinySvrFunction function{
      F, std::sqrt(2.0 * options.C), options.epsilon};
  ceres::TinySolver<TinySvrFunction> solver;
  solver.options.max_num_iterations = options.max_iterations;
  solver.options.gradient_tolerance = options.tolerance;
  solver.options.parameter_tolerance = 1e-14;
  solver.options.function_tolerance = 1e-15;
  solver.options.initial_trust_region_radius = 1e12;
  const auto& summary = solver.Solve(function, w);
  ARTIS_THROW_CHECK(w->allFinite(), "rank pooling: TinySolver diverged");
  return summary.iterations;
}

// Ceres solve of the SVR on rows F (T x K) from w (K), in place.
int SolveDenseSvr(const Eigen::MatrixXd& F,
                  const RankPoolingOptions& options,
                  Eigen::VectorXd* w) {
  if (options.ceres_interface == CeresInterface::kTinySolver &&
      F.cols() <= 512) {
    return SolveTinySvr(F, options, w);
  }
  const int K = static_cast<int>(F.cols());
  SvrLossCost loss(F, options.C, options.epsilon);
  L2RegulariserCost reg(K);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(&loss, nullptr, w->data());
  problem.AddResidualBlock(&reg, nullptr, w->data());

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // The loss is convex piecewise quadratic: start as (almost) Gauss-Newton.
  solver_options.initial_trust_region_radius = 1e12;
  solver_options.max_trust_region_radius = 1e16;
  solver_options.linear_solver_type =
      K <= 256 ? ceres::DENSE_QR : ceres::DENSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.gradient_tolerance = options.tolerance;
  solver_options.function_tolerance = 1e-15;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  ARTIS_THROW_CHECK(summary.IsSolutionUsable(),
                    "rank pooling: Ceres failed: " << summary.message);
  return static_cast<int>(summary.iterations.size());
}

// The exact solve on Vt (K x T, column t = v_t), optionally in span(V).
Eigen::VectorXd SolveOnColumns(const Eigen::MatrixXd& Vt,
                               const RankPoolingOptions& options,
                               const Eigen::VectorXd& init,
                               int* iterations) {
  const Eigen::Index K = Vt.rows();
  const Eigen::Index T = Vt.cols();
  int its = 0;
  Eigen::VectorXd w;
  if (options.solve_in_span && K > T) {
    // V V^T = U diag(lambda) U^T (a T x T GEMM and eigen-decomposition): the
    // orthonormal basis q_k = V^T u_k / sqrt(lambda_k) of span(V) gives
    // beta_k = q_k^T w, ||w|| = ||beta|| and V w = F beta with F = U
    // sqrt(lambda). Directions with lambda_k below 1e-14 lambda_max
    // (numerically outside the span) are dropped. (SYRK: unlike the GEMM it
    // does not start Eigen's OpenMP threads.)
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(T, T);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(Vt.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
    const Eigen::VectorXd& lambda = eig.eigenvalues();  // increasing
    const double floor = 1e-14 * std::max(lambda[T - 1], 1e-300);
    Eigen::Index first = 0;
    while (first < T && lambda[first] <= floor) ++first;
    const Eigen::Index r = T - first;
    if (r == 0) {  // V = 0: w = 0 is optimal
      w = Eigen::VectorXd::Zero(K);
    } else {
      const Eigen::MatrixXd U = eig.eigenvectors().rightCols(r);
      const Eigen::ArrayXd root = lambda.tail(r).array().sqrt();
      const Eigen::MatrixXd F = U * root.matrix().asDiagonal();
      // Basis coefficients: w = Vt * (U diag(1/sqrt(lambda)) beta).
      const Eigen::MatrixXd to_w = U * root.inverse().matrix().asDiagonal();
      Eigen::VectorXd beta = Eigen::VectorXd::Zero(r);
      if (init.size() == K) beta = to_w.transpose() * (Vt.transpose() * init);
      its = SolveDenseSvr(F, options, &beta);
      w.noalias() = Vt * (to_w * beta);
    }
  } else {
    const Eigen::MatrixXd F = Vt.transpose();
    w = init.size() == K ? init : Eigen::VectorXd::Zero(K);
    its = SolveDenseSvr(F, options, &w);
  }
  if (iterations != nullptr) *iterations = its;
  return w;
}

int PreprocessedDim(Eigen::Index D, const RankPoolingOptions& options) {
  return static_cast<int>(
      options.nonlinearity == RankPoolingNonlinearity::kRootExpand ? 2 * D : D);
}

// Steps 1-3 on the rows of X (reversed order if `reversed`); returns K x T.
Eigen::MatrixXd PreprocessColumns(const RowsRef& X,
                                  bool reversed,
                                  const RankPoolingOptions& options) {
  const Eigen::Index T = X.rows();
  const Eigen::Index D = X.cols();
  const int K = PreprocessedDim(D, options);
  Eigen::MatrixXd Vt(K, T);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(D);
  for (Eigen::Index t = 0; t < T; ++t) {
    const Eigen::Index row = reversed ? T - 1 - t : t;
    sum += X.row(row).transpose().cast<double>();
    const double inv_t = 1.0 / static_cast<double>(t + 1);
    auto v = Vt.col(t);
    switch (options.nonlinearity) {
      case RankPoolingNonlinearity::kSsr:
        v = (sum.array() * inv_t).abs().sqrt() * sum.array().sign();
        break;
      case RankPoolingNonlinearity::kNone:
        v = sum * inv_t;
        break;
      case RankPoolingNonlinearity::kTanh:
        v = (sum.array() * inv_t).tanh().matrix();
        break;
      case RankPoolingNonlinearity::kRootExpand:
        v.head(D) = (sum.array() * inv_t).max(0.0).sqrt().matrix();
        v.tail(D) = (-sum.array() * inv_t).max(0.0).sqrt().matrix();
        break;
    }
    const double norm = v.norm();
    if (norm > 0.0) v /= norm;
  }
  return Vt;
}

// Approximate rank pooling of one direction.
Eigen::VectorXd ApproximateOneDirection(const RowsRef& X,
                                        bool reversed,
                                        const RankPoolingOptions& options) {
  const Eigen::Index T = X.rows();
  if (options.approximate_input == ApproximateRankPoolingInput::kRawFrames) {
    const Eigen::VectorXd alpha =
        ApproximateRankPoolingWeights(static_cast<int>(T));
    Eigen::VectorXd d = Eigen::VectorXd::Zero(X.cols());
    for (Eigen::Index t = 0; t < T; ++t) {
      const Eigen::Index row = reversed ? T - 1 - t : t;
      d += alpha[t] * X.row(row).transpose().cast<double>();
    }
    return d;
  }
  const Eigen::MatrixXd Vt = PreprocessColumns(X, reversed, options);
  Eigen::VectorXd beta(T);
  for (Eigen::Index t = 0; t < T; ++t)
    beta[t] = static_cast<double>(2 * (t + 1) - T - 1);
  return Vt * beta;
}

void CheckInput(const RowsRef& X, const char* what) {
  ARTIS_THROW_CHECK(
      X.rows() >= 1 && X.cols() >= 1,
      what << ": X must be non-empty, got " << X.rows() << " x " << X.cols());
  ARTIS_THROW_CHECK(X.allFinite(), what << ": X contains NaN or Inf");
}

// Pools one clip; *init_fwd / *init_rev are warm starts (updated) or null.
Eigen::VectorXf PoolClip(const RowsRef& X,
                         const RankPoolingOptions& options,
                         Eigen::VectorXd* init_fwd,
                         Eigen::VectorXd* init_rev) {
  const int directions = options.reverse ? 2 : 1;
  std::vector<Eigen::VectorXd> parts(directions);
  for (int dir = 0; dir < directions; ++dir) {
    const bool reversed = dir == 1;
    if (options.solver == RankPoolingSolver::kApproximate) {
      parts[dir] = ApproximateOneDirection(X, reversed, options);
    } else {
      Eigen::VectorXd* init = reversed ? init_rev : init_fwd;
      const Eigen::VectorXd none;
      parts[dir] = SolveOnColumns(PreprocessColumns(X, reversed, options),
                                  options,
                                  init ? *init : none,
                                  nullptr);
      if (init != nullptr) *init = parts[dir];
    }
  }
  const Eigen::Index K = parts[0].size();
  Eigen::VectorXf out(K * directions);
  for (int dir = 0; dir < directions; ++dir)
    out.segment(dir * K, K) = parts[dir].cast<float>();
  return out;
}

}  // namespace

bool RankPoolingOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GT(C, 0.0);
  ARTIS_CHECK_OPTION_GE(epsilon, 0.0);
  ARTIS_CHECK_OPTION_GE(window, 1);
  ARTIS_CHECK_OPTION_GE(stride, 1);
  ARTIS_CHECK_OPTION_GT(tolerance, 0.0);
  ARTIS_CHECK_OPTION_GE(max_iterations, 1);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

Eigen::MatrixXd RankPoolingPreprocess(const Descriptors& X,
                                      const RankPoolingOptions& options) {
  ThrowIfInvalid(options, "RankPoolingOptions");
  CheckInput(X, "RankPoolingPreprocess");
  return PreprocessColumns(X, false, options).transpose();
}

Eigen::VectorXd SolveRankSvr(const Eigen::MatrixXd& V,
                             const RankPoolingOptions& options,
                             const Eigen::VectorXd& init,
                             int* iterations) {
  ThrowIfInvalid(options, "RankPoolingOptions");
  ARTIS_THROW_CHECK(V.rows() >= 1 && V.cols() >= 1,
                    "SolveRankSvr: V must be non-empty");
  ARTIS_THROW_CHECK(V.allFinite(), "SolveRankSvr: V contains NaN or Inf");
  ARTIS_THROW_CHECK(init.size() == 0 || init.size() == V.cols(),
                    "SolveRankSvr: init has " << init.size()
                                              << " entries, V has " << V.cols()
                                              << " columns");
  return SolveOnColumns(V.transpose(), options, init, iterations);
}

Eigen::VectorXd ApproximateRankPoolingWeights(int T) {
  ARTIS_THROW_CHECK_GE(T, 1);
  Eigen::VectorXd alpha(T);
  if (T == 1) {
    alpha[0] = 1.0;
    return alpha;
  }
  // H[k] = sum_{i<=k} 1/i.
  std::vector<double> H(T + 1, 0.0);
  for (int i = 1; i <= T; ++i) H[i] = H[i - 1] + 1.0 / i;
  for (int t = 1; t <= T; ++t) {
    alpha[t - 1] = 2.0 * (T - t + 1) - (T + 1) * (H[T] - H[t - 1]);
  }
  return alpha;
}

Eigen::VectorXf RankPool(const Descriptors& X,
                         const RankPoolingOptions& options) {
  ThrowIfInvalid(options, "RankPoolingOptions");
  CheckInput(X, "RankPool");
  return PoolClip(X, options, nullptr, nullptr);
}

int NumRankPoolingWindows(int n, const RankPoolingOptions& options) {
  const int last_start =
      options.include_last_window ? n - options.window : n - options.window - 1;
  if (last_start < 0) return 0;
  return last_start / options.stride + 1;
}

Descriptors RankPoolSequence(const Descriptors& X,
                             const RankPoolingOptions& options) {
  ThrowIfInvalid(options, "RankPoolingOptions");
  CheckInput(X, "RankPoolSequence");
  const int n = static_cast<int>(X.rows());
  const int windows = NumRankPoolingWindows(n, options);
  ARTIS_THROW_CHECK(windows >= 1,
                    "RankPoolSequence: "
                        << n
                        << " frames give no window of W = " << options.window
                        << (options.include_last_window
                                ? ""
                                : " (the paper's n - W windows need n > W)"));
  const int W = options.window;
  Eigen::Index dim =
      (options.solver == RankPoolingSolver::kApproximate &&
       options.approximate_input == ApproximateRankPoolingInput::kRawFrames)
          ? X.cols()
          : PreprocessedDim(X.cols(), options);
  if (options.reverse) dim *= 2;
  Descriptors out(windows, dim);
  // Each thread pools one contiguous block of windows (schedule(static)),
  // warm-starting every solve from its previous window when warm_start.
  const bool warm = options.warm_start;
  bool failed = false;
  std::string error;
  const int threads =
      options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
  {
    Eigen::VectorXd fwd;
    Eigen::VectorXd rev;
#pragma omp for schedule(static)
    for (int i = 0; i < windows; ++i) {
      try {
        out.row(i) = PoolClip(X.middleRows(i * options.stride, W),
                              options,
                              warm ? &fwd : nullptr,
                              warm ? &rev : nullptr)
                         .transpose();
      } catch (const std::exception& e) {
#pragma omp critical
        {
          failed = true;
          error = e.what();
        }
      }
    }
  }
  ARTIS_THROW_CHECK(!failed, error);
  return out;
}

}  // namespace artis::deep
