#pragma once

// Private: the on-line step tracker (online_recognizer.h, method kTrack;
// docs/TRACKER.md): tracking::StepTracker gives the match and the actions
// itself, so Push() fills the estimate (CausalMatch::actions_estimated).

#include <memory>
#include <string>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/online/causal_matcher.h"
#include "artis/tracking/step_tracker.h"

namespace artis::online::internal {

class TrackMatcher : public CausalMatcher {
 public:
  TrackMatcher(const Descriptors& reference,
               const io::RunLabels& labels,
               const std::vector<std::string>& actions,
               const OnlineRecognizerOptions& options);

  int dim() const override { return d_; }
  void Extract(const cv::Mat& frame, Eigen::RowVectorXf* descriptor) override;
  CausalMatch Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                   Estimate* e) override;
  void Reset() override;
  void AddBufferSizes(BufferSizes* /*sizes*/) const override {}

 private:
  // options.tracker with the track features' missing blocks
  // (matching::ImputeBlocksFromFeatures).
  static tracking::StepTrackerOptions TrackerOptions(
      const OnlineRecognizerOptions& options);

  int d_ = 0;
  std::vector<std::string> actions_;
  double min_confidence_ = 0.0;
  int fixed_lag_ = 0;  // tracker.fixed_lag, reported in Estimate::fixed_lag
  features::ExtractorOptions extractor_options_;
  std::unique_ptr<features::FrameFeatureExtractor> extractor_;
  std::unique_ptr<tracking::StepTracker> tracker_;
};

}  // namespace artis::online::internal
