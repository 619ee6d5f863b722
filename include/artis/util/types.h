#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace artis {

/// One descriptor per row: n frames x d dimensions, row-major float32.
/// This is how every feature extractor returns features and how they are
/// stored in HDF5 feature files.
using Descriptors =
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A (difference or similarity) matrix between two sequences:
/// rows are reference frames (m), columns are observation frames (n), as in
/// the paper's S (m x n) and OpenSeqSLAM's D. Column-major, so that one
/// observation frame's column is contiguous (the on-line matcher appends
/// columns).
using MatrixXf = Eigen::MatrixXf;

/// Marks an observation frame without a match.
inline constexpr int kNoMatch = -1;

/// The result of a matcher for one observation frame.
struct Match {
  /// Observation frame index (0-based).
  int obs_frame = 0;
  /// Matched reference frame index (0-based) or kNoMatch.
  int ref_frame = kNoMatch;
  /// Matcher-specific score: for difference-based matchers (FHDOF, SeqSLAM)
  /// lower is better; for similarity-based matchers (TPDF) higher is better.
  float score = std::numeric_limits<float>::quiet_NaN();
  /// Distinctiveness of the match in [0, inf): best / second-best for
  /// SeqSLAM-style search (lower is more distinctive); NaN where undefined.
  float ratio = std::numeric_limits<float>::quiet_NaN();
};

using Matches = std::vector<Match>;

}  // namespace artis
