#pragma once

// Private: the on-line TPDF matcher (online_recognizer.h, method kTpdf,
// paper III-B): rank pooling of the last W frame features (warm-started),
// cosine similarity with the reference's pooled windows, the causal
// threshold and the causal temporal-consistency search. A pooled window
// stands for its last frame, on both sides.

#include <memory>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/matching/temporal_consistency.h"
#include "artis/online/causal_matcher.h"
#include "reference_rows.h"
#include "running_stats.h"

namespace artis::online::internal {

class TpdfMatcher : public CausalMatcher {
 public:
  /// Throws std::invalid_argument when the reference has fewer than W
  /// frames.
  TpdfMatcher(const Descriptors& reference,
              const OnlineRecognizerOptions& options);

  int dim() const override { return d_; }
  void Extract(const cv::Mat& frame, Eigen::RowVectorXf* descriptor) override;
  CausalMatch Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                   Estimate* e) override;
  void Reset() override;
  void AddBufferSizes(BufferSizes* sizes) const override;

 private:
  Match MatchWindow(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                    float* confidence);
  int m() const { return rows_.m(); }

  OnlineRecognizerOptions options_;
  int d_ = 0;  // frame descriptor length
  // L2-normalised pooled reference windows; row r stands for reference
  // frame r + row_offset_ (W - 1).
  ReferenceRows rows_;
  int row_offset_ = 0;
  Descriptors frame_ring_;  // W x d, slot t % W
  Descriptors clip_;        // W x d, ordered
  Eigen::VectorXf sim_;     // m'
  std::unique_ptr<deep::CnnFeatureExtractor> cnn_;

  int frames_ = 0;
  Eigen::VectorXd warm_fwd_, warm_rev_;
  std::unique_ptr<matching::CausalTemporalConsistency> consistency_;
  RunningStats sim_stats_;
  std::vector<RunningStats> row_stats_;
};

}  // namespace artis::online::internal
