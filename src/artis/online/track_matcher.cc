#include "track_matcher.h"

#include <limits>

#include "artis/deep/cnn_frame_features.h"
#include "artis/matching/matcher.h"
#include "artis/util/check.h"

namespace artis::online::internal {

TrackMatcher::TrackMatcher(const Descriptors& reference,
                           const io::RunLabels& labels,
                           const std::vector<std::string>& actions,
                           const OnlineRecognizerOptions& options)
    : d_(static_cast<int>(reference.cols())),
      actions_(actions),
      min_confidence_(options.min_confidence),
      fixed_lag_(options.tracker.fixed_lag),
      extractor_options_(options.track_features),
      tracker_(std::make_unique<tracking::StepTracker>(
          reference,
          labels,
          static_cast<int>(actions.size()),
          TrackerOptions(options))) {
  TrackMatcher::Reset();
}

tracking::StepTrackerOptions TrackMatcher::TrackerOptions(
    const OnlineRecognizerOptions& options) {
  // The hand methods' slots, where the track features have them.
  tracking::StepTrackerOptions o = options.tracker;
  deep::RegisterCnnFrameFeatures();
  matching::ImputeBlocksFromFeatures(options.track_features, &o);
  return o;
}

void TrackMatcher::Reset() {
  if (extractor_) extractor_->Reset();
  tracker_->Reset();
}

void TrackMatcher::Extract(const cv::Mat& frame,
                           Eigen::RowVectorXf* descriptor) {
  if (!extractor_) {
    deep::RegisterCnnFrameFeatures();
    extractor_ = features::FrameFeatureExtractor::Create(extractor_options_);
  }
  ARTIS_THROW_CHECK(extractor_->dim() == d_,
                    "OnlineRecognizer: the extractor gives "
                        << extractor_->dim()
                        << " values per frame, the reference has " << d_);
  descriptor->resize(d_);
  extractor_->Push(frame, descriptor->data());
}

CausalMatch TrackMatcher::Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                               Estimate* e) {
  const tracking::StepEstimate s = tracker_->Step(x);
  CausalMatch r;
  r.match.obs_frame = s.frame;
  r.match.ref_frame = s.ref_frame;
  r.match.score = s.score;
  r.confidence = static_cast<float>(s.confidence);
  r.actions_estimated = true;
  e->frame = s.frame;
  e->ref_frame = s.ref_frame;
  e->score = s.ref_frame == kNoMatch ? std::numeric_limits<float>::quiet_NaN()
                                     : s.score;
  e->confidence = static_cast<float>(s.confidence);
  e->announced = s.ref_frame != kNoMatch && s.confidence >= min_confidence_;
  e->action_id = s.action_id;
  e->action = s.action_id >= 0 ? actions_[s.action_id] : std::string();
  e->segment = s.segment;
  e->next_action_id = s.next_action_id;
  e->next_action =
      s.next_action_id >= 0 ? actions_[s.next_action_id] : std::string();
  e->progress = s.progress;
  e->speed = s.tempo;
  e->frames_to_next = s.frames_to_next;
  e->seconds_to_next = s.seconds_to_next;
  e->action_probabilities = s.action_probabilities;
  e->fixed_lag = fixed_lag_;
  e->lagged_frame = s.lagged_frame;
  e->lagged_action_id = s.lagged_action_id;
  e->lagged_action =
      s.lagged_action_id >= 0 ? actions_[s.lagged_action_id] : std::string();
  e->lagged_probability = s.lagged_probability;
  e->lagged_confidence = s.lagged_confidence;
  return r;
}

}  // namespace artis::online::internal
