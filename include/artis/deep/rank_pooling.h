#pragma once

// Temporal rank pooling: the sequence-level representation of the paper's
// "Temporally Pooled Deep Features" (TPDF), after Fernando et al.'s
// VideoDarwin and Bilen et al.'s approximate rank pooling
// (../shared/reference/rankpool/ALGORITHM.md).
//
// VideoDarwin (solver = kCeres), for X (T x D, one row per frame):
//   1. time-varying mean  m_t = (1/t) sum_{tau<=t} x_tau;
//   2. non-linearity      psi(m_t) (default SSR: sign(m) sqrt|m|);
//   3. row L2 norm        v_t = psi(m_t) / ||psi(m_t)||  (a zero row stays 0);
//   4. L2-regularised L2-loss epsilon-SVR without bias (liblinear -s 11 -B -1):
//        u = argmin_w 1/2 ||w||^2 + C sum_t max(0, |t - w^T v_t| - epsilon)^2,
//      with t = 1..T;
//   5. reverse = true: repeat on the reversed frame order, output [u_fwd;
//   u_rev].
//
// Solver. The problem is handed to Ceres as a least-squares problem with the
// residuals r_t = sqrt(2C) sign(z_t) max(0, |z_t| - epsilon), z_t = t - w^T v_t
// (an analytic CostFunction; the loss is piecewise quadratic and C^1, so the
// Gauss-Newton step is the generalised Newton step of liblinear's primal
// solver), and the residuals w_i for the regulariser. By the representer
// theorem the minimiser lies in the span of the T rows v_t, so with
// solve_in_span = true (default) we decompose V V^T = U diag(lambda) U^T
// (T x T SYRK + eigen-decomposition, O(D T^2)) and solve the *identical*
// problem in the coordinates beta of w in the orthonormal basis
// q_k = V^T u_k / sqrt(lambda_k) of span(V): the features are the rows of
// F = U diag(sqrt(lambda)) (||w|| = ||beta||, V w = F beta); then
// u = V^T U diag(1/sqrt(lambda)) beta. Directions with lambda_k below
// 1e-14 lambda_max are dropped. This is exact, not an approximation, and
// makes a D = 2048, T = 30 solve a 30-unknown Ceres problem (about 1000x
// faster). solve_in_span = false gives Ceres the D-dimensional problem
// (ceres::Solve with DENSE_NORMAL_CHOLESKY; for checks and small D).
//
// Approximate rank pooling (solver = kApproximate, Bilen et al.'s
// vl_nnarpooltemporal): d = sum_t alpha_t x_t over the raw frames with
// alpha_t = 2(T-t+1) - (T+1)(H_T - H_{t-1}); no non-linearity, no
// normalisation (approximate_input = kRawFrames). approximate_input =
// kPreprocessed instead applies beta_t = 2t - T - 1 to the preprocessed rows
// v_t (steps 1-3), which is the same closed form on Fernando's features.
//
// Sliding windows (the paper's P = <p_1 ... p_{n-W}>): pooled feature i
// (0-based) pools the W frames [i, i + W); the paper gives n - W of them, so
// the last possible window [n - W, n) is dropped unless
// include_last_window = true (n - W + 1 windows). The paper gives no value
// of W; we choose W = 30 frames (1 s at 30 fps, the gesture clips' rate; the
// paper does not state its videos' rate). On the gesture tasks W = 30 beat
// 10 and 15 (docs/TPDF.md).

#include <string>

#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::deep {

/// The non-linearity psi applied to the time-varying means.
enum class RankPoolingNonlinearity {
  kSsr,         ///< signed square root sign(m) sqrt|m| (VideoDarwin default)
  kNone,        ///< identity
  kTanh,        ///< tanh(m)
  kRootExpand,  ///< [sqrt(m) 1(m>0), sqrt(-m) 1(m<0)]: doubles the dimension
};
/// The one name table of RankPoolingNonlinearity (util/enum_names.h).
inline constexpr util::EnumName<RankPoolingNonlinearity>
    kRankPoolingNonlinearityNames[] = {
        {RankPoolingNonlinearity::kSsr, "ssr"},
        {RankPoolingNonlinearity::kNone, "none"},
        {RankPoolingNonlinearity::kTanh, "tanh"},
        {RankPoolingNonlinearity::kRootExpand, "root_expand"}};
constexpr util::EnumNameTable<RankPoolingNonlinearity> EnumNames(
    RankPoolingNonlinearity) {
  return kRankPoolingNonlinearityNames;
}

/// How the pooled vector is computed.
enum class RankPoolingSolver {
  kCeres,        ///< exact SVR solve with Ceres (VideoDarwin)
  kApproximate,  ///< Bilen et al.'s closed-form approximate rank pooling
};
/// The one name table of RankPoolingSolver (util/enum_names.h).
inline constexpr util::EnumName<RankPoolingSolver> kRankPoolingSolverNames[] = {
    {RankPoolingSolver::kCeres, "ceres"},
    {RankPoolingSolver::kApproximate, "approximate"}};
constexpr util::EnumNameTable<RankPoolingSolver> EnumNames(RankPoolingSolver) {
  return kRankPoolingSolverNames;
}

/// The input of the approximate (closed-form) rank pooling.
enum class ApproximateRankPoolingInput {
  kRawFrames,     ///< alpha_t weights on the raw frames (Bilen et al.)
  kPreprocessed,  ///< beta_t = 2t-T-1 weights on the rows v_t (steps 1-3)
};
/// The one name table of ApproximateRankPoolingInput (util/enum_names.h).
inline constexpr util::EnumName<ApproximateRankPoolingInput>
    kApproximateRankPoolingInputNames[] = {
        {ApproximateRankPoolingInput::kRawFrames, "raw_frames"},
        {ApproximateRankPoolingInput::kPreprocessed, "preprocessed"}};
constexpr util::EnumNameTable<ApproximateRankPoolingInput> EnumNames(
    ApproximateRankPoolingInput) {
  return kApproximateRankPoolingInputNames;
}

/// Which Ceres entry point solves the (small, dense) SVR.
enum class CeresInterface {
  kTinySolver,  ///< ceres::TinySolver: dense LM without the Problem machinery
  kSolve,       ///< ceres::Problem + ceres::Solve (LM, DENSE_QR)
};
/// The one name table of CeresInterface (util/enum_names.h).
inline constexpr util::EnumName<CeresInterface> kCeresInterfaceNames[] = {
    {CeresInterface::kTinySolver, "tiny_solver"},
    {CeresInterface::kSolve, "solve"}};
constexpr util::EnumNameTable<CeresInterface> EnumNames(CeresInterface) {
  return kCeresInterfaceNames;
}

struct RankPoolingOptions {
  /// SVR cost C (VideoDarwin's CVAL = 1; Fernando's dynamic-image code uses
  /// 10).
  double C = 1.0;
  /// Width of the epsilon-insensitive tube (liblinear -p 0.1).
  double epsilon = 0.1;
  /// Non-linearity on the time-varying means (VideoDarwin: SSR).
  RankPoolingNonlinearity nonlinearity = RankPoolingNonlinearity::kSsr;
  /// Pool the reversed sequence too and concatenate [u_fwd; u_rev]
  /// (VideoDarwin).
  bool reverse = true;
  /// Exact (Ceres) or approximate (closed-form) pooling.
  RankPoolingSolver solver = RankPoolingSolver::kCeres;
  /// Input of the approximate pooling (used only with solver = kApproximate).
  ApproximateRankPoolingInput approximate_input =
      ApproximateRankPoolingInput::kRawFrames;
  /// Solve in the span of the preprocessed rows (exact; see the header
  /// comment).
  bool solve_in_span = true;
  /// Ceres entry point (both Levenberg-Marquardt on the same residuals;
  /// kTinySolver is used for problems of at most 512 unknowns, i.e. always
  /// with solve_in_span and W <= 512; larger ones use ceres::Solve).
  CeresInterface ceres_interface = CeresInterface::kTinySolver;

  /// Sliding-window length W in frames (the paper gives no number; 1 s at 30
  /// fps).
  int window = 30;
  /// Step between window starts (1: every frame, as in the paper).
  int stride = 1;
  /// Also pool the last window [n-W, n), giving n-W+1 windows instead of the
  /// paper's n-W.
  bool include_last_window = false;
  /// Start each window's solve from the previous window's solution. Windows
  /// are split into one contiguous block per thread, warm-started within it
  /// (results agree with cold solves to the solver tolerance).
  bool warm_start = true;
  /// OpenMP threads over windows (0: as many as OpenMP offers).
  int num_threads = 0;

  /// Ceres convergence: gradient_tolerance (liblinear uses -e 1e-4 relative;
  /// we solve tighter).
  double tolerance = 1e-10;
  /// Ceres max_num_iterations.
  int max_iterations = 100;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("C", &RankPoolingOptions::C, "SVR cost C (VideoDarwin: 1)");
    v.Field("epsilon",
            &RankPoolingOptions::epsilon,
            "epsilon-insensitive tube (0.1)");
    v.Field("nonlinearity",
            &RankPoolingOptions::nonlinearity,
            "on the time-varying means");
    v.Field("reverse",
            &RankPoolingOptions::reverse,
            "also pool the reversed window and concatenate");
    v.Field("solver",
            &RankPoolingOptions::solver,
            "exact SVR with Ceres or Bilen's approximation");
    v.Field("approximate_input",
            &RankPoolingOptions::approximate_input,
            "input of the approximate pooling");
    v.Field("solve_in_span",
            &RankPoolingOptions::solve_in_span,
            "solve in the span of the window (exact, fast)");
    v.Field("ceres_interface",
            &RankPoolingOptions::ceres_interface,
            "Ceres entry point");
    v.Field(
        "window", &RankPoolingOptions::window, "pooling window W in frames");
    v.Field(
        "stride", &RankPoolingOptions::stride, "step between window starts");
    v.Field("include_last_window",
            &RankPoolingOptions::include_last_window,
            "n-W+1 windows instead of n-W");
    v.Field("warm_start",
            &RankPoolingOptions::warm_start,
            "start each solve from the previous window's");
    v.Field(
        "num_threads", &RankPoolingOptions::num_threads, "threads (0 = all)");
    v.Field("tolerance",
            &RankPoolingOptions::tolerance,
            "solver gradient tolerance");
    v.Field("max_iterations",
            &RankPoolingOptions::max_iterations,
            "solver iteration limit");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Steps 1-3 of VideoDarwin: time-varying mean, non-linearity, row L2
/// normalisation. X is T x D; returns T x D (2D for kRootExpand), double.
Eigen::MatrixXd RankPoolingPreprocess(const Descriptors& X,
                                      const RankPoolingOptions& options);

/// Solves the SVR of step 4 with Ceres on preprocessed rows V (T x K), labels
/// t = 1..T. `init` (K, or empty) is the starting point. Returns w (K).
/// `iterations` (optional) receives the number of Ceres iterations.
Eigen::VectorXd SolveRankSvr(const Eigen::MatrixXd& V,
                             const RankPoolingOptions& options,
                             const Eigen::VectorXd& init = Eigen::VectorXd(),
                             int* iterations = nullptr);

/// Bilen's alpha_t (t = 1..T) for approximate rank pooling on raw frames.
Eigen::VectorXd ApproximateRankPoolingWeights(int T);

/// Pools one clip X (T x D, T >= 1) into one vector of K (or 2K with
/// reverse) entries; K = D, or 2D for kRootExpand with the exact solver.
/// Throws std::invalid_argument on bad options, empty or non-finite input.
Eigen::VectorXf RankPool(const Descriptors& X,
                         const RankPoolingOptions& options);

/// Sliding-window rank pooling of a sequence X (n x D): row i of the result
/// pools frames [i*stride, i*stride + W). With stride 1 that is the paper's
/// p_1 ... p_{n-W} (n - W rows; n - W + 1 with include_last_window).
/// Throws when n < W + 1 (n < W with include_last_window).
Descriptors RankPoolSequence(const Descriptors& X,
                             const RankPoolingOptions& options);

/// Number of sliding windows RankPoolSequence gives for n frames (0 if none).
int NumRankPoolingWindows(int n, const RankPoolingOptions& options);

}  // namespace artis::deep
