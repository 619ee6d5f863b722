#pragma once

// Private: the difference-matrix matchers of the on-line recognizer
// (online_recognizer.h, methods kFhdof and kSeqslam). Both run the same
// causal stages on different options: one column of the difference matrix
// per frame, causal contrast enhancement, trailing sequence search. They
// differ in their frame features only.

#include <limits>
#include <memory>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/matching/seqslam_search.h"
#include "artis/online/causal_matcher.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/difference_matrix.h"
#include "reference_rows.h"
#include "running_stats.h"

namespace artis::online::internal {

class DifferenceMatcher : public CausalMatcher {
 public:
  DifferenceMatcher(const Descriptors& reference,
                    const similarity::DifferenceMatrixOptions& difference,
                    const similarity::ContrastEnhancementOptions& enhancement,
                    const matching::SeqslamSearchOptions& search,
                    const OnlineRecognizerOptions& options);

  int dim() const override { return rows_.d(); }
  CausalMatch Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                   Estimate* e) override;
  void Reset() override;
  void AddBufferSizes(BufferSizes* sizes) const override;

 private:
  Match MatchColumn(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                    float* confidence);

  similarity::DifferenceMatrixOptions diff_options_;
  similarity::ContrastEnhancementOptions enh_options_;
  matching::SeqslamSearchOptions search_options_;
  ReferenceRows rows_;
  Eigen::VectorXf row_norms_;  // ||R_i||^2 / z (SSD)
  int h_ = 0;                  // contrast half width
  int diff_cols_ = 1;          // raw columns kept (2h + 1 or 1)
  MatrixXf diff_ring_;         // m x diff_cols
  MatrixXf enh_ring_;          // m x (ds + 1)
  MatrixXf window_;            // m x (ds + 1), ordered, minus the minimum
  Eigen::VectorXf column_;     // m
  std::vector<double> col_sum_, col_sq_, pre1_, pre2_;  // m, m, m+1, m+1

  int frames_ = 0;
  double centre_ = 0.0;
  RunningStats diff_stats_;
  float enh_min_ = std::numeric_limits<float>::infinity();
};

/// kFhdof (paper III-A): SSD / d, square causal window; frames through
/// options.extractor.
class FhdofMatcher : public DifferenceMatcher {
 public:
  FhdofMatcher(const Descriptors& reference,
               const OnlineRecognizerOptions& options);
  void Extract(const cv::Mat& frame, Eigen::RowVectorXf* descriptor) override;
  void Reset() override;

 private:
  features::ExtractorOptions extractor_options_;
  std::unique_ptr<features::FrameFeatureExtractor> extractor_;
};

/// kSeqslam (baseline): options.seqslam's stages and descriptor.
class SeqslamMatcher : public DifferenceMatcher {
 public:
  SeqslamMatcher(const Descriptors& reference,
                 const OnlineRecognizerOptions& options);
  void Extract(const cv::Mat& frame, Eigen::RowVectorXf* descriptor) override;

 private:
  features::SeqslamDescriptorOptions descriptor_options_;
};

}  // namespace artis::online::internal
