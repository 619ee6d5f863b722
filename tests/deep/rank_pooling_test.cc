#include "artis/deep/rank_pooling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace artis::deep {
namespace {

// Gradient of 1/2||w||^2 + C sum max(0,|t - w^T v_t| - eps)^2 (C^1 objective).
Eigen::VectorXd SvrGradient(const Eigen::MatrixXd& V,
                            const Eigen::VectorXd& w,
                            double C,
                            double eps) {
  Eigen::VectorXd g = w;
  for (Eigen::Index t = 0; t < V.rows(); ++t) {
    const double z = static_cast<double>(t + 1) - V.row(t).dot(w);
    const double h =
        std::abs(z) > eps ? std::copysign(std::abs(z) - eps, z) : 0.0;
    g -= 2.0 * C * h * V.row(t).transpose();
  }
  return g;
}

Descriptors RandomFeatures(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Descriptors X(n, d);
  // A slowly drifting, non-negative signal, like CNN pool5 features.
  for (int j = 0; j < d; ++j) {
    float level = u(rng);
    for (int i = 0; i < n; ++i) {
      level = std::max(0.0f, level + 0.2f * (u(rng) - 0.5f));
      X(i, j) = level;
    }
  }
  return X;
}

TEST(RankPooling, OptionsCheckNamesTheField) {
  RankPoolingOptions options;
  EXPECT_TRUE(options.Check());
  options.C = 0.0;
  std::string why;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("C = 0"), std::string::npos) << why;
  EXPECT_THROW(RankPool(Descriptors::Ones(3, 2), options),
               std::invalid_argument);
}

// D = 1, v = [1, 1]: for w in (1.1, 1.9) the objective is
// w^2/2 + (w - 1.1)^2 + (1.9 - w)^2, minimised at 5w = 6.
TEST(RankPooling, HandWorkedTwoFrames) {
  Eigen::MatrixXd V(2, 1);
  V << 1.0, 1.0;
  EXPECT_NEAR(SolveRankSvr(V, RankPoolingOptions())[0], 1.2, 1e-9);
}

// D = 1, v = [1, 1, 1]: for w in (1.1, 1.9) all three labels are outside the
// tube: 7w = 1.1 + 1.9 + 2.9 + ... = 11.8.
TEST(RankPooling, HandWorkedThreeFrames) {
  Eigen::MatrixXd V = Eigen::MatrixXd::Ones(3, 1);
  EXPECT_NEAR(SolveRankSvr(V, RankPoolingOptions())[0], 11.8 / 7.0, 1e-9);
}

// Orthogonal rows in D = 3 > T = 2 (the span path): the problem decouples,
// 3 w_1 = 1.8, 3 w_2 = 3.8, w_3 = 0.
TEST(RankPooling, HandWorkedOrthogonalRowsInSpanAndFull) {
  Eigen::MatrixXd V(2, 3);
  V << 1, 0, 0, 0, 1, 0;
  for (bool span : {true, false}) {
    RankPoolingOptions options;
    options.solve_in_span = span;
    const Eigen::VectorXd w = SolveRankSvr(V, options);
    EXPECT_NEAR(w[0], 0.6, 1e-9) << span;
    EXPECT_NEAR(w[1], 3.8 / 3.0, 1e-9) << span;
    EXPECT_NEAR(w[2], 0.0, 1e-9) << span;
  }
}

// X = [4, -8]: means 4, -2, SSR + normalisation give v = [1, -1]; forward
// 5w + 2 = 0. Reversed X = [-8, 4]: means -8, -2, v = [-1, -1], minimum in the
// region w < -1.1: 5w + 6 = 0.
TEST(RankPooling, HandWorkedForwardAndReverse) {
  Descriptors X(2, 1);
  X << 4.0f, -8.0f;
  const Eigen::VectorXf u = RankPool(X, RankPoolingOptions());
  ASSERT_EQ(u.size(), 2);
  EXPECT_NEAR(u[0], -0.4f, 1e-6f);
  EXPECT_NEAR(u[1], -1.2f, 1e-6f);
  RankPoolingOptions forward_only;
  forward_only.reverse = false;
  const Eigen::VectorXf f = RankPool(X, forward_only);
  ASSERT_EQ(f.size(), 1);
  EXPECT_NEAR(f[0], -0.4f, 1e-6f);
}

TEST(RankPooling, PreprocessIsMeanSsrNormalised) {
  Descriptors X(2, 2);
  X << 4, 0, 0, 18;  // means [4,0], [2,9]; SSR [2,0], [sqrt2,3]
  const Eigen::MatrixXd V = RankPoolingPreprocess(X, RankPoolingOptions());
  EXPECT_NEAR(V(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(V(0, 1), 0.0, 1e-12);
  const double n = std::sqrt(2.0 + 9.0);
  EXPECT_NEAR(V(1, 0), std::sqrt(2.0) / n, 1e-12);
  EXPECT_NEAR(V(1, 1), 3.0 / n, 1e-12);
  RankPoolingOptions expand;
  expand.nonlinearity = RankPoolingNonlinearity::kRootExpand;
  Descriptors Y(1, 2);
  Y << 4, -9;  // [2, 0, 0, 3] / sqrt(13)
  const Eigen::MatrixXd E = RankPoolingPreprocess(Y, expand);
  ASSERT_EQ(E.cols(), 4);
  EXPECT_NEAR(E(0, 0), 2.0 / std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(E(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(E(0, 3), 3.0 / std::sqrt(13.0), 1e-12);
}

// KKT: the objective is C^1 and convex, so the solution has zero gradient.
TEST(RankPooling, CeresSolutionIsStationary) {
  const Descriptors X = RandomFeatures(30, 200, 1);
  const Eigen::MatrixXd V = RankPoolingPreprocess(X, RankPoolingOptions());
  for (double C : {1.0, 10.0}) {
    for (int variant = 0; variant < 3; ++variant) {
      const bool span = variant != 1;
      RankPoolingOptions options;
      options.C = C;
      options.solve_in_span = span;
      if (variant == 2) options.ceres_interface = CeresInterface::kSolve;
      const Eigen::VectorXd w = SolveRankSvr(V, options);
      const Eigen::VectorXd g = SvrGradient(V, w, C, options.epsilon);
      EXPECT_LT(g.norm(), 1e-6 * (1.0 + w.norm()))
          << "C " << C << " span " << span;
      // Not the trivial solution: the ranks are reproduced to within a few
      // frames.
      EXPECT_GT(w.norm(), 1.0);
    }
  }
  // Span and full-space solves agree.
  RankPoolingOptions full;
  full.solve_in_span = false;
  EXPECT_LT(
      (SolveRankSvr(V, RankPoolingOptions()) - SolveRankSvr(V, full)).norm(),
      1e-6);
}

TEST(RankPooling, WarmStartGivesTheSameSolution) {
  const Descriptors X = RandomFeatures(30, 100, 2);
  const Eigen::MatrixXd V = RankPoolingPreprocess(X, RankPoolingOptions());
  const Eigen::VectorXd cold = SolveRankSvr(V, RankPoolingOptions());
  const Eigen::VectorXd init = cold + 0.01 * Eigen::VectorXd::Ones(cold.size());
  const Eigen::VectorXd warm = SolveRankSvr(V, RankPoolingOptions(), init);
  EXPECT_LT((cold - warm).norm(), 1e-7 * cold.norm());
}

TEST(RankPooling, ReverseIsForwardOfReversedClip) {
  const Descriptors X = RandomFeatures(20, 50, 3);
  const Descriptors Xr = X.colwise().reverse();
  RankPoolingOptions fwd;
  fwd.reverse = false;
  const Eigen::VectorXf both = RankPool(X, RankPoolingOptions());
  ASSERT_EQ(both.size(), 100);
  EXPECT_LT((both.head(50) - RankPool(X, fwd)).norm(), 1e-5f);
  EXPECT_LT((both.tail(50) - RankPool(Xr, fwd)).norm(), 1e-5f);
  // Forward and reverse are different functions of the clip.
  EXPECT_GT((both.head(50) - both.tail(50)).norm(), 0.1f);
}

TEST(RankPooling, ApproximateWeightsMatchTheirDefinition) {
  for (int T : {1, 2, 3, 10, 30}) {
    const Eigen::VectorXd alpha = ApproximateRankPoolingWeights(T);
    for (int t = 1; t <= T; ++t) {
      double direct = 0.0;
      for (int i = t; i <= T; ++i) direct += (2.0 * i - T - 1.0) / i;
      if (T == 1) direct = 1.0;
      EXPECT_NEAR(alpha[t - 1], direct, 1e-12) << "T " << T << " t " << t;
    }
  }
  // T = 2: alpha = [2 - 3 (1 + 1/2) + ..., ] by hand: alpha_1 = -1 + 1/2,
  // alpha_2 = 1/2.
  const Eigen::VectorXd a2 = ApproximateRankPoolingWeights(2);
  EXPECT_NEAR(a2[0], -0.5, 1e-12);
  EXPECT_NEAR(a2[1], 0.5, 1e-12);
}

// sum alpha_t x_t equals sum (2t - T - 1) m_t over the time-varying means.
TEST(RankPooling, ApproximateEqualsBetaOnMeans) {
  const Descriptors X = RandomFeatures(15, 8, 4);
  RankPoolingOptions options;
  options.solver = RankPoolingSolver::kApproximate;
  options.reverse = false;
  const Eigen::VectorXf d = RankPool(X, options);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(8);
  const int T = 15;
  for (int t = 1; t <= T; ++t) {
    sum += X.row(t - 1).transpose().cast<double>();
    expected += (2.0 * t - T - 1.0) * sum / t;
  }
  EXPECT_LT((d.cast<double>() - expected).norm(), 1e-4 * expected.norm());
}

TEST(RankPooling, SequenceCountsAndRows) {
  const Descriptors X = RandomFeatures(40, 16, 5);
  RankPoolingOptions options;
  options.window = 10;
  EXPECT_EQ(NumRankPoolingWindows(40, options), 30);  // the paper's n - W
  for (bool warm : {true, false}) {
    options.warm_start = warm;
    const Descriptors P = RankPoolSequence(X, options);
    ASSERT_EQ(P.rows(), 30);
    ASSERT_EQ(P.cols(), 32);
    for (int i : {0, 7, 29}) {
      const Eigen::VectorXf expected = RankPool(X.middleRows(i, 10), options);
      EXPECT_LT((P.row(i).transpose() - expected).norm(),
                1e-4f * expected.norm())
          << "window " << i << " warm " << warm;
    }
  }
  options.include_last_window = true;
  EXPECT_EQ(NumRankPoolingWindows(40, options), 31);
  options.include_last_window = false;
  options.stride = 4;
  EXPECT_EQ(NumRankPoolingWindows(40, options), 8);  // starts 0, 4, ..., 28
  EXPECT_EQ(RankPoolSequence(X, options).rows(), 8);
  options.stride = 1;
  EXPECT_THROW(RankPoolSequence(X.topRows(10), options), std::invalid_argument);
}

TEST(RankPooling, RejectsBadInput) {
  Descriptors X = Descriptors::Ones(3, 2);
  X(1, 1) = std::nanf("");
  EXPECT_THROW(RankPool(X, RankPoolingOptions()), std::invalid_argument);
  EXPECT_THROW(RankPool(Descriptors(0, 3), RankPoolingOptions()),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::deep
