#include "artis/similarity/cosine_similarity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace artis::similarity {
namespace {

TEST(CosineSimilarity, HandWorkedMatrix) {
  Descriptors R(2, 2);
  R << 3, 4, 1, 0;
  Descriptors O(3, 2);
  O << 1, 0, 0, 2, -1, -1;
  const MatrixXf A = CosineSimilarityMatrix(R, O);
  ASSERT_EQ(A.rows(), 2);
  ASSERT_EQ(A.cols(), 3);
  EXPECT_NEAR(A(0, 0), 0.6f, 1e-6f);
  EXPECT_NEAR(A(0, 1), 0.8f, 1e-6f);
  EXPECT_NEAR(A(0, 2), -0.7f * std::sqrt(2.0f), 1e-6f);
  EXPECT_NEAR(A(1, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(A(1, 1), 0.0f, 1e-6f);
  EXPECT_NEAR(A(1, 2), -1.0f / std::sqrt(2.0f), 1e-6f);
  // Without normalisation it is the plain product.
  EXPECT_NEAR(CosineSimilarityMatrix(R, O, false)(0, 1), 8.0f, 1e-6f);
}

TEST(CosineSimilarity, SelfSimilarityIsSymmetricWithUnitDiagonal) {
  std::mt19937 rng(0);
  std::normal_distribution<float> g;
  Descriptors X(50, 64);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = g(rng);
  const MatrixXf A = CosineSimilarityMatrix(X, X);
  EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_LT((A.diagonal().array() - 1.0f).abs().maxCoeff(), 1e-5f);
  EXPECT_LE(A.maxCoeff(), 1.0f + 1e-5f);
  EXPECT_GE(A.minCoeff(), -1.0f - 1e-5f);
}

// A = [1 2; 3 4]: mean 2.5, sample std sqrt(5/3); T = 2.5 + 0.5 * 1.29099
// = 3.1455.
TEST(CosineSimilarity, GlobalThresholdOnHandMatrix) {
  MatrixXf A(2, 2);
  A << 1, 2, 3, 4;
  CosineSimilarityResult result;
  CosineSimilarityOptions options;
  ThresholdSimilarity(options, &A, &result);
  EXPECT_NEAR(result.mean, 2.5, 1e-12);
  EXPECT_NEAR(result.stddev, std::sqrt(5.0 / 3.0), 1e-12);
  ASSERT_EQ(result.thresholds.size(), 1);
  EXPECT_NEAR(result.thresholds[0], 2.5 + 0.5 * std::sqrt(5.0 / 3.0), 1e-6);
  EXPECT_TRUE(std::isinf(A(0, 0)) && A(0, 0) < 0);
  EXPECT_TRUE(std::isinf(A(0, 1)));
  EXPECT_TRUE(std::isinf(A(1, 0)));
  EXPECT_EQ(A(1, 1), 4.0f);
  // Population std and a zero fill value.
  MatrixXf B(2, 2);
  B << 1, 2, 3, 4;
  options.population_std = true;
  options.below_threshold_value = 0.0f;
  ThresholdSimilarity(options, &B, &result);
  EXPECT_NEAR(result.stddev, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(B(1, 0), 0.0f);  // 3 < 2.5 + 0.5 * 1.118 = 3.059
  EXPECT_EQ(B(1, 1), 4.0f);
}

TEST(CosineSimilarity, PerRowAndPerColumnThresholds) {
  // Rows [0 10], [1 2]: per-row means 5 and 1.5, so each row keeps its max.
  MatrixXf A(2, 2);
  A << 0, 10, 1, 2;
  CosineSimilarityOptions options;
  options.scope = ThresholdScope::kPerRow;
  options.below_threshold_value = -1.0f;
  CosineSimilarityResult result;
  MatrixXf rows = A;
  ThresholdSimilarity(options, &rows, &result);
  ASSERT_EQ(result.thresholds.size(), 2);
  EXPECT_NEAR(result.ThresholdAt(1, 0), 1.5 + 0.5 * std::sqrt(0.5), 1e-6);
  MatrixXf expected_rows(2, 2);
  expected_rows << -1, 10, -1, 2;
  EXPECT_EQ(rows, expected_rows);
  // Columns [0 1], [10 2]: means 0.5 and 6; each column keeps its max.
  options.scope = ThresholdScope::kPerColumn;
  MatrixXf cols = A;
  ThresholdSimilarity(options, &cols, &result);
  MatrixXf expected_cols(2, 2);
  expected_cols << -1, 10, 1, -1;
  EXPECT_EQ(cols, expected_cols);
  // The global threshold 3.25 + 0.5 * 4.27 keeps only the 10.
  options.scope = ThresholdScope::kGlobal;
  MatrixXf all = A;
  ThresholdSimilarity(options, &all, &result);
  EXPECT_EQ((all.array() > -1.0f).count(), 1);
}

TEST(CosineSimilarity, FullPipelineKeepsRawMatrixOnRequest) {
  Descriptors R(3, 2);
  R << 1, 0, 0, 1, 1, 1;
  CosineSimilarityOptions options;
  options.keep_similarity = true;
  CosineSimilarityResult result;
  CosineSimilarity(R, R, options, &result);
  ASSERT_EQ(result.similarity.rows(), 3);
  for (Eigen::Index j = 0; j < 3; ++j) {
    for (Eigen::Index i = 0; i < 3; ++i) {
      const float a = result.similarity(i, j);
      const float t = result.ThresholdAt(i, j);
      EXPECT_EQ(result.thresholded(i, j),
                a >= t ? a : options.below_threshold_value);
    }
  }
}

TEST(CosineSimilarity, RejectsBadShapes) {
  EXPECT_THROW(
      CosineSimilarityMatrix(Descriptors::Ones(2, 3), Descriptors::Ones(2, 4)),
      std::invalid_argument);
  EXPECT_THROW(
      CosineSimilarityMatrix(Descriptors(0, 3), Descriptors::Ones(2, 3)),
      std::invalid_argument);
  Descriptors bad = Descriptors::Ones(2, 3);
  bad(0, 0) = std::nanf("");
  EXPECT_THROW(CosineSimilarityMatrix(bad, bad), std::invalid_argument);
}

}  // namespace
}  // namespace artis::similarity
