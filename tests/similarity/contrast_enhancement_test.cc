#include "artis/similarity/contrast_enhancement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

namespace artis::similarity {
namespace {

MatrixXf Random(int m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(100.0f, 200.0f);
  MatrixXf x(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) x(i, j) = u(rng);
  return x;
}

// Direct window loops (no running sums), N - 1 std, no min shift.
MatrixXf Naive(const MatrixXf& s, ContrastMode mode, int window) {
  const int m = static_cast<int>(s.rows()), n = static_cast<int>(s.cols()),
            h = window / 2;
  MatrixXf out(m, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      int c_lo = j - h, c_hi = j + h;
      if (mode == ContrastMode::kReference1d) c_lo = c_hi = j;
      if (mode == ContrastMode::kSquareCausal) c_lo = j - 2 * h, c_hi = j;
      c_lo = std::max(0, c_lo);
      c_hi = std::min(n - 1, c_hi);
      const int r_lo = std::max(0, i - h), r_hi = std::min(m - 1, i + h);
      double sum = 0;
      int cnt = 0;
      for (int c = c_lo; c <= c_hi; ++c)
        for (int r = r_lo; r <= r_hi; ++r) sum += s(r, c), ++cnt;
      const double mean = sum / cnt;
      double ss = 0;
      for (int c = c_lo; c <= c_hi; ++c)
        for (int r = r_lo; r <= r_hi; ++r)
          ss += (s(r, c) - mean) * (s(r, c) - mean);
      out(i, j) = cnt < 2 ? 0.0f
                          : static_cast<float>((s(i, j) - mean) /
                                               std::sqrt(ss / (cnt - 1)));
    }
  }
  return out;
}

class EnhancementVsNaive
    : public ::testing::TestWithParam<std::tuple<ContrastMode, int, int, int>> {
};

TEST_P(EnhancementVsNaive, Agrees) {
  const auto [mode, window, m, n] = GetParam();
  const MatrixXf s = Random(m, n, static_cast<unsigned>(window * 1000 + m + n));
  ContrastEnhancementOptions options;
  options.mode = mode;
  options.window = window;
  options.subtract_min = false;
  MatrixXf out;
  EnhanceContrast(s, options, &out);
  const MatrixXf expected = Naive(s, mode, window);
  ASSERT_EQ(out.rows(), m);
  ASSERT_EQ(out.cols(), n);
  EXPECT_LE((out - expected).cwiseAbs().maxCoeff(), 1e-4f)
      << ContrastModeToString(mode) << " window " << window;
  // With the min shift: the same up to a constant, minimum 0.
  options.subtract_min = true;
  MatrixXf shifted;
  EnhanceContrast(s, options, &shifted);
  EXPECT_FLOAT_EQ(shifted.minCoeff(), 0.0f);
  EXPECT_LE((shifted.array() - (out.array() - out.minCoeff())).abs().maxCoeff(),
            1e-5f * (1.0f + out.cwiseAbs().maxCoeff()));
}

INSTANTIATE_TEST_SUITE_P(
    Windows,
    EnhancementVsNaive,
    ::testing::Combine(::testing::Values(ContrastMode::kSquare,
                                         ContrastMode::kSquareCausal,
                                         ContrastMode::kReference1d),
                       ::testing::Values(2, 3, 4, 10, 25),
                       ::testing::Values(1, 17, 300),
                       ::testing::Values(1, 23, 130)));

TEST(ContrastEnhancement, OpenSeqSlamColumnWorkedByHand) {
  // Column [1 2 3 4], R = 2 (rows i-1..i+1): i=0: rows 0..1, mean 1.5,
  // std 0.7071 -> -0.7071; i=1,2: 0; i=3: +0.7071. Then DD - min(DD).
  MatrixXf s(4, 1);
  s << 1, 2, 3, 4;
  ContrastEnhancementOptions options;
  options.mode = ContrastMode::kReference1d;
  options.window = 2;
  MatrixXf out;
  EnhanceContrast(s, options, &out);
  const float r = static_cast<float>(std::sqrt(0.5));
  EXPECT_NEAR(out(0, 0), 0.0f, 1e-6);
  EXPECT_NEAR(out(1, 0), r, 1e-6);
  EXPECT_NEAR(out(2, 0), r, 1e-6);
  EXPECT_NEAR(out(3, 0), 2 * r, 1e-6);
}

TEST(ContrastEnhancement, ConstantWindowsAreGuarded) {
  MatrixXf s = MatrixXf::Constant(30, 20, 5.0f);
  for (auto mode : {ContrastMode::kSquare,
                    ContrastMode::kSquareCausal,
                    ContrastMode::kReference1d}) {
    ContrastEnhancementOptions options;
    options.mode = mode;
    MatrixXf out;
    EnhanceContrast(s, options, &out);
    EXPECT_TRUE(out.allFinite());
    EXPECT_EQ(out.cwiseAbs().maxCoeff(), 0.0f);
  }
  // One constant column among varying ones: 1-D gives 0 there, not NaN.
  MatrixXf t = Random(30, 5, 9);
  t.col(2).setConstant(150.0f);
  ContrastEnhancementOptions options;
  options.mode = ContrastMode::kReference1d;
  options.subtract_min = false;
  MatrixXf out;
  EnhanceContrast(t, options, &out);
  EXPECT_TRUE(out.allFinite());
  EXPECT_EQ(out.col(2).cwiseAbs().maxCoeff(), 0.0f);
}

TEST(ContrastEnhancement, CausalIgnoresTheFuture) {
  const MatrixXf s = Random(50, 40, 11);
  MatrixXf t = s;
  t.rightCols(10) = Random(50, 10, 12);
  ContrastEnhancementOptions options;
  options.mode = ContrastMode::kSquareCausal;
  options.subtract_min = false;
  MatrixXf a, b;
  EnhanceContrast(s, options, &a);
  EnhanceContrast(t, options, &b);
  EXPECT_LE((a.leftCols(30) - b.leftCols(30)).cwiseAbs().maxCoeff(), 1e-4f);
  options.mode = ContrastMode::kSquare;  // the centred window does look ahead
  EnhanceContrast(s, options, &a);
  EnhanceContrast(t, options, &b);
  EXPECT_GT((a.col(29) - b.col(29)).cwiseAbs().maxCoeff(), 1e-3f);
}

TEST(ContrastEnhancement, RejectsBadInput) {
  MatrixXf out;
  EXPECT_THROW(EnhanceContrast(MatrixXf(), {}, &out), std::invalid_argument);
  MatrixXf s = Random(5, 5, 1);
  s(2, 3) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(EnhanceContrast(s, {}, &out), std::invalid_argument);
  ContrastEnhancementOptions bad;
  bad.window = 1;
  std::string why;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("window"), std::string::npos);
  EXPECT_THROW(EnhanceContrast(Random(5, 5, 1), bad, &out),
               std::invalid_argument);
  EXPECT_EQ(ContrastModeFromString("square_causal"),
            ContrastMode::kSquareCausal);
  EXPECT_THROW(ContrastModeFromString("round"), std::invalid_argument);
}

}  // namespace
}  // namespace artis::similarity
