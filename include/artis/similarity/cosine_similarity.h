#pragma once

// Cosine similarity matrix and the paper's threshold, for TPDF
// ("Calculating the similarity matrix"):
//   1. L2-normalise every feature row (reference R: m x d, observation O: n x
//   d);
//   2. A = R O^T by one (Eigen, float) GEMM: m x n, rows = reference,
//      columns = observation (as every matrix in artis, see util/types.h);
//   3. T = mean(A) + k std(A) over the whole matrix, k = 0.5 (the paper);
//   4. the thresholded matrix: entries A_ij >= T are kept, the others are set
//      to below_threshold_value (default -inf, so that "no candidate" can
//      never be confused with a kept similarity of 0; the paper does not say
//      which value the "new similarity matrix" holds; 0 is an option).
//
// Options beyond the paper: scope = kPerRow / kPerColumn computes one
// threshold per reference row / observation column (note that MATLAB's
// mean(A) of a matrix is per column; the paper's text says the whole
// matrix). std is the sample standard deviation (N - 1, MATLAB's std) unless
// population_std = true. A zero feature row has similarity 0 to everything.

#include <string>

#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::similarity {

/// Over which entries mean and std are taken.
enum class ThresholdScope {
  kGlobal,     ///< one T for the whole matrix (the paper)
  kPerRow,     ///< one T per reference frame (row)
  kPerColumn,  ///< one T per observation frame (column)
};
/// The one name table of ThresholdScope (util/enum_names.h).
inline constexpr util::EnumName<ThresholdScope> kThresholdScopeNames[] = {
    {ThresholdScope::kGlobal, "global"},
    {ThresholdScope::kPerRow, "per_row"},
    {ThresholdScope::kPerColumn, "per_column"}};
constexpr util::EnumNameTable<ThresholdScope> EnumNames(ThresholdScope) {
  return kThresholdScopeNames;
}

struct CosineSimilarityOptions {
  /// L2-normalise the feature rows before the product (the paper).
  bool normalize = true;
  /// T = mean + k std (the paper: k = 0.5).
  double k = 0.5;
  /// Scope of mean and std.
  ThresholdScope scope = ThresholdScope::kGlobal;
  /// Sample (N - 1, MATLAB) or population (N) standard deviation.
  bool population_std = false;
  /// Value written to entries below their threshold.
  float below_threshold_value = -std::numeric_limits<float>::infinity();
  /// Keep the unthresholded matrix in CosineSimilarityResult::similarity.
  bool keep_similarity = false;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("normalize",
            &CosineSimilarityOptions::normalize,
            "L2-normalise features first (paper)");
    v.Field("k",
            &CosineSimilarityOptions::k,
            "threshold T = mean + k std (paper: 0.5)");
    v.Field("scope",
            &CosineSimilarityOptions::scope,
            "one threshold for the matrix (paper), per row or column");
    v.Field("population_std",
            &CosineSimilarityOptions::population_std,
            "std with N instead of N-1");
    v.Field("below_threshold_value",
            &CosineSimilarityOptions::below_threshold_value,
            "value of cells below T");
    v.Field("keep_similarity",
            &CosineSimilarityOptions::keep_similarity,
            "also keep the unthresholded matrix");
  }

  bool Check(std::string* why = nullptr) const;
};

struct CosineSimilarityResult {
  /// A with entries below their threshold replaced (m x n).
  MatrixXf thresholded;
  /// The raw A (m x n), only with keep_similarity; else empty.
  MatrixXf similarity;
  /// The scope the thresholds were computed over.
  ThresholdScope scope = ThresholdScope::kGlobal;
  /// The thresholds: 1 entry (kGlobal), m (kPerRow) or n (kPerColumn).
  Eigen::VectorXf thresholds;
  /// Mean and std of A over the whole matrix.
  double mean = 0.0;
  double stddev = 0.0;
  /// The threshold of entry (i, j).
  float ThresholdAt(Eigen::Index i, Eigen::Index j) const;
};

/// A = normalise(R) normalise(O)^T (m x n). Both must have the same number of
/// columns, at least one row, finite values; else std::invalid_argument.
MatrixXf CosineSimilarityMatrix(const Descriptors& reference,
                                const Descriptors& observation,
                                bool normalize = true);

/// Thresholds A in place (entries below their threshold get
/// below_threshold_value) and fills result->thresholds/mean/stddev.
/// `result->thresholded` is not touched; A becomes the thresholded matrix.
void ThresholdSimilarity(const CosineSimilarityOptions& options,
                         MatrixXf* A,
                         CosineSimilarityResult* result);

/// Steps 1-4.
void CosineSimilarity(const Descriptors& reference,
                      const Descriptors& observation,
                      const CosineSimilarityOptions& options,
                      CosineSimilarityResult* result);

}  // namespace artis::similarity
