#include "artis/similarity/difference_matrix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace artis::similarity {
namespace {

Descriptors Random(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.5f, 2.0f);
  Descriptors x(n, d);
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < d; ++p) x(i, p) = g(rng);
  return x;
}

MatrixXf Naive(const Descriptors& r,
               const Descriptors& o,
               DifferenceMetric metric,
               double z) {
  MatrixXf out(r.rows(), o.rows());
  for (int i = 0; i < r.rows(); ++i) {
    for (int j = 0; j < o.rows(); ++j) {
      double s = 0;
      for (int p = 0; p < r.cols(); ++p) {
        const double d = static_cast<double>(r(i, p)) - o(j, p);
        s += metric == DifferenceMetric::kSsd ? d * d : std::abs(d);
      }
      out(i, j) = static_cast<float>(s / z);
    }
  }
  return out;
}

struct Case {
  DifferenceMetric metric;
  DifferenceNormalisation normalisation;
  int block_columns;
  GemmBackend gemm = GemmBackend::kAuto;
};

class DifferenceMatrixVsNaive : public ::testing::TestWithParam<Case> {};

TEST_P(DifferenceMatrixVsNaive, Agrees) {
  const Case c = GetParam();
  const Descriptors r = Random(37, 129, 1);
  const Descriptors o = Random(53, 129, 2);
  DifferenceMatrixOptions options;
  options.metric = c.metric;
  options.normalisation = c.normalisation;
  options.block_columns = c.block_columns;
  options.gemm = c.gemm;
  MatrixXf d;
  if (c.gemm == GemmBackend::kBlas && !HasBlas() &&
      c.metric == DifferenceMetric::kSsd) {
    EXPECT_THROW(ComputeDifferenceMatrix(r, o, options, &d),
                 std::invalid_argument);
    GTEST_SKIP() << "this build has no BLAS; checked that asking for it fails";
  }
  ComputeDifferenceMatrix(r, o, options, &d);
  const double z =
      c.normalisation == DifferenceNormalisation::kDimension        ? 129.0
      : c.normalisation == DifferenceNormalisation::kReferenceCount ? 37.0
                                                                    : 1.0;
  const MatrixXf expected = Naive(r, o, c.metric, z);
  ASSERT_EQ(d.rows(), 37);
  ASSERT_EQ(d.cols(), 53);
  EXPECT_LE((d - expected).cwiseAbs().maxCoeff(),
            1e-4f * expected.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(
    Metrics,
    DifferenceMatrixVsNaive,
    ::testing::Values(
        Case{DifferenceMetric::kSsd, DifferenceNormalisation::kDimension, 512},
        Case{DifferenceMetric::kSsd, DifferenceNormalisation::kNone, 7},
        Case{DifferenceMetric::kSsd,
             DifferenceNormalisation::kDimension,
             512,
             GemmBackend::kEigen},
        Case{DifferenceMetric::kSsd,
             DifferenceNormalisation::kDimension,
             512,
             GemmBackend::kBlas},
        Case{DifferenceMetric::kSsd,
             DifferenceNormalisation::kNone,
             7,
             GemmBackend::kBlas},
        Case{DifferenceMetric::kSsd,
             DifferenceNormalisation::kReferenceCount,
             1},
        Case{DifferenceMetric::kSad, DifferenceNormalisation::kDimension, 512},
        Case{DifferenceMetric::kSad,
             DifferenceNormalisation::kReferenceCount,
             5},
        Case{DifferenceMetric::kSad, DifferenceNormalisation::kNone, 64}));

TEST(DifferenceMatrix, SelfDifferenceHasZeroDiagonalAndNoNegatives) {
  const Descriptors x = Random(40, 2304, 3) * 100.0f;
  for (auto metric : {DifferenceMetric::kSsd, DifferenceMetric::kSad}) {
    DifferenceMatrixOptions options;
    options.metric = metric;
    MatrixXf d;
    ComputeDifferenceMatrix(x, x, options, &d);
    EXPECT_GE(d.minCoeff(), 0.0f);
    // SSD by the norm identity leaves a little float noise on the diagonal:
    // far below the off-diagonal values.
    const float off = (d + MatrixXf::Identity(40, 40) * 1e30f).minCoeff();
    EXPECT_LT(d.diagonal().maxCoeff(), 1e-4f * off);
    for (int i = 0; i < 40; ++i) {
      Eigen::Index argmin;
      d.col(i).minCoeff(&argmin);
      EXPECT_EQ(argmin, i);
    }
  }
}

TEST(DifferenceMatrix, HandWorkedValues) {
  Descriptors r(2, 2), o(1, 2);
  r << 0, 0, 1, 2;
  o << 3, 4;
  DifferenceMatrixOptions options;
  options.normalisation = DifferenceNormalisation::kNone;
  MatrixXf d;
  ComputeDifferenceMatrix(r, o, options, &d);
  EXPECT_FLOAT_EQ(d(0, 0), 25.0f);
  EXPECT_FLOAT_EQ(d(1, 0), 8.0f);
  options.metric = DifferenceMetric::kSad;
  options.normalisation =
      DifferenceNormalisation::kReferenceCount;  // OpenSeqSLAM: / m = 2
  ComputeDifferenceMatrix(r, o, options, &d);
  EXPECT_FLOAT_EQ(d(0, 0), 3.5f);
  EXPECT_FLOAT_EQ(d(1, 0), 2.0f);
}

TEST(DifferenceMatrix, AppendColumnEqualsFullMatrix) {
  const Descriptors r = Random(30, 64, 4);
  const Descriptors o = Random(9, 64, 5);
  for (auto metric : {DifferenceMetric::kSsd, DifferenceMetric::kSad}) {
    DifferenceMatrixOptions options;
    options.metric = metric;
    options.normalisation = DifferenceNormalisation::kReferenceCount;
    MatrixXf full, online;
    ComputeDifferenceMatrix(r, o, options, &full);
    for (int j = 0; j < o.rows(); ++j)
      AppendDifferenceColumn(r, o.row(j), options, &online);
    ASSERT_EQ(online.rows(), 30);
    ASSERT_EQ(online.cols(), 9);
    EXPECT_LE((online - full).cwiseAbs().maxCoeff(), 1e-4f * full.maxCoeff());
  }
}

TEST(DifferenceMatrix, MismatchedSizesGiveAClearError) {
  MatrixXf d;
  try {
    ComputeDifferenceMatrix(
        Random(3, 10, 1), Random(4, 12, 2), DifferenceMatrixOptions{}, &d);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("descriptor sizes differ"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("12"), std::string::npos) << e.what();
  }
  MatrixXf wrong(5, 2);
  EXPECT_THROW(AppendDifferenceColumn(
                   Random(3, 4, 1), Random(1, 4, 2).row(0), {}, &wrong),
               std::invalid_argument);
  EXPECT_THROW(
      ComputeDifferenceMatrix(Descriptors(0, 4), Random(2, 4, 1), {}, &d),
      std::invalid_argument);
}

TEST(DifferenceMatrix, NanOrInfInputIsAnError) {
  Descriptors r = Random(3, 4, 1);
  Descriptors o = Random(3, 4, 2);
  MatrixXf d;
  o(1, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(ComputeDifferenceMatrix(r, o, {}, &d), std::invalid_argument);
  o(1, 2) = 0;
  r(0, 0) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(ComputeDifferenceMatrix(r, o, {}, &d), std::invalid_argument);
}

TEST(DifferenceMatrix, OptionsAndNames) {
  DifferenceMatrixOptions options;
  EXPECT_TRUE(options.Check());
  options.block_columns = 0;
  std::string why;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("block_columns"), std::string::npos);
  EXPECT_EQ(DifferenceMetricFromString("sad"), DifferenceMetric::kSad);
  EXPECT_EQ(DifferenceMetricToString(DifferenceMetric::kSsd), "ssd");
  EXPECT_EQ(DifferenceNormalisationFromString("reference_count"),
            DifferenceNormalisation::kReferenceCount);
  EXPECT_THROW(DifferenceMetricFromString("l3"), std::invalid_argument);
}

}  // namespace
}  // namespace artis::similarity
