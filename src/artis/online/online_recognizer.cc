#include "artis/online/online_recognizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "artis/deep/cnn_frame_features.h"
#include "artis/features/feature_cache.h"
#include "artis/online/action_tracker.h"
#include "artis/online/causal_matcher.h"
#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::online {

similarity::DifferenceMatrixOptions
OnlineRecognizerOptions::DefaultDifference() {
  similarity::DifferenceMatrixOptions o;
  o.num_threads = 1;
  return o;
}

similarity::ContrastEnhancementOptions
OnlineRecognizerOptions::DefaultEnhancement() {
  similarity::ContrastEnhancementOptions o;
  o.mode = similarity::ContrastMode::kSquareCausal;
  o.num_threads = 1;
  return o;
}

matching::SeqslamSearchOptions OnlineRecognizerOptions::DefaultSearch() {
  matching::SeqslamSearchOptions o;
  o.placement = matching::TrajectoryPlacement::kTrailing;
  o.num_threads = 1;
  return o;
}

matching::SeqslamBaselineOptions OnlineRecognizerOptions::DefaultSeqslam() {
  matching::SeqslamBaselineOptions o;
  o.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.search.num_threads = 1;
  o.difference.num_threads = 1;
  o.enhancement.num_threads = 1;
  return o;
}

features::ExtractorOptions OnlineRecognizerOptions::DefaultTrackFeatures() {
  features::ExtractorOptions o;
  o.method = matching::kTrackFeatureMethod;
  return o;
}

bool OnlineRecognizerOptions::Check(std::string* why) const {
  if (method == OnlineMethod::kTrack) {
    if (!tracker.Check(why)) return false;
  } else if (method == OnlineMethod::kFhdof) {
    if (!difference.Check(why) || !enhancement.Check(why) ||
        !search.Check(why) || !extractor.Check(why)) {
      return false;
    }
    ARTIS_CHECK_OPTION(
        enhancement.mode != similarity::ContrastMode::kSquare,
        similarity::ContrastModeToString(enhancement.mode),
        "(enhancement.mode) is not causal: use square_causal or reference_1d");
    ARTIS_CHECK_OPTION(
        search.placement == matching::TrajectoryPlacement::kTrailing,
        matching::TrajectoryPlacementToString(search.placement),
        "(search.placement) is not causal: use trailing");
  } else if (method == OnlineMethod::kSeqslam) {
    if (!seqslam.Check(why)) return false;
    ARTIS_CHECK_OPTION(
        seqslam.enhancement.mode != similarity::ContrastMode::kSquare,
        similarity::ContrastModeToString(seqslam.enhancement.mode),
        "(seqslam.enhancement.mode) is not causal");
    ARTIS_CHECK_OPTION(
        seqslam.search.placement == matching::TrajectoryPlacement::kTrailing,
        matching::TrajectoryPlacementToString(seqslam.search.placement),
        "(seqslam.search.placement) is not causal: use trailing");
  } else {
    if (!pooling.Check(why) || !similarity.Check(why) ||
        !consistency.Check(why)) {
      return false;
    }
    ARTIS_CHECK_OPTION_EQ(pooling.stride, 1);
  }
  ARTIS_CHECK_OPTION(
      reference_precision == ReferencePrecision::kFloat32 ||
          method != OnlineMethod::kTpdf,
      ReferencePrecisionToString(reference_precision),
      "(reference_precision) is for the difference matchers only");
  ARTIS_CHECK_OPTION_GE(hysteresis_frames, 1);
  ARTIS_CHECK_OPTION_GE(min_confidence, 0.0);
  ARTIS_CHECK_OPTION_LE(min_confidence, 1.0);
  ARTIS_CHECK_OPTION_GE(visit_fraction, 0.0);
  ARTIS_CHECK_OPTION_LE(visit_fraction, 1.0);
  ARTIS_CHECK_OPTION_GE(speed_window, 2);
  ARTIS_CHECK_OPTION_GT(min_speed, 0.0);
  ARTIS_CHECK_OPTION_GE(max_speed, min_speed);
  ARTIS_CHECK_OPTION_GE(fps, 0.0);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

OnlineRecognizerOptions OnlineOptionsFromMatcher(
    const matching::MatcherOptions& matcher) {
  auto causal = [](similarity::ContrastEnhancementOptions e) {
    if (e.mode == similarity::ContrastMode::kSquare) {
      e.mode = similarity::ContrastMode::kSquareCausal;
    }
    return e;
  };
  OnlineRecognizerOptions o;
  switch (matcher.method) {
    case matching::MatchMethod::kFhdof:
      o.method = OnlineMethod::kFhdof;
      break;
    case matching::MatchMethod::kSeqslam:
      o.method = OnlineMethod::kSeqslam;
      break;
    case matching::MatchMethod::kTpdf:
      o.method = OnlineMethod::kTpdf;
      break;
    case matching::MatchMethod::kTrack:
      o.method = OnlineMethod::kTrack;
      break;
  }
  o.tracker = matcher.track;
  o.difference = matcher.fhdof.difference;
  o.enhancement = causal(matcher.fhdof.enhancement);
  o.search = matcher.fhdof.search;
  o.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.seqslam = matcher.seqslam;
  o.seqslam.enhancement = causal(matcher.seqslam.enhancement);
  o.seqslam.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.pooling = matcher.tpdf.pooling;
  o.pooling.stride = 1;
  o.similarity = matcher.tpdf.similarity;
  o.consistency = matcher.tpdf.consistency;
  return o;
}

// ---------------------------------------------------------------------------

// The method's matcher (causal_matcher.h) and the action tracker
// (action_tracker.h) that turns its matches into actions.
struct OnlineRecognizer::Impl {
  OnlineRecognizerOptions options;
  int ref_frames = 0;
  int d = 0;  // frame descriptor length
  std::vector<std::string> actions;
  io::RunLabels labels;

  std::unique_ptr<CausalMatcher> matcher;
  std::unique_ptr<ActionTracker> tracker;
  Eigen::RowVectorXf frame_descriptor;  // Push(frame)'s features

  int frames = 0;
  // Time of the frame being pushed (seconds; frames / fps without a stamp,
  // the frame index when fps = 0) and the last given stamp.
  double time = 0.0;
  double last_stamp = -std::numeric_limits<double>::infinity();
  // Sets `time` for the next frame from `stamp` (NaN: none); returns the
  // stamp to report.
  double BeginFrame(double stamp);

  void Init(const Descriptors& reference,
            const io::RunLabels& ref_labels,
            const std::vector<std::string>& action_list);
  void ResetState();
  void ExtractFrame(const cv::Mat& frame) {
    ARTIS_THROW_CHECK(!frame.empty(), "OnlineRecognizer::Push: empty frame");
    matcher->Extract(frame, &frame_descriptor);
  }
  /// One frame's matching and action tracking (both Push() overloads).
  void Step(const Eigen::Ref<const Eigen::RowVectorXf>& x, Estimate* e) {
    const CausalMatch r = matcher->Push(x, e);
    if (!r.actions_estimated) tracker->Update(r.match, r.confidence, time, e);
    ++frames;
  }
};

void OnlineRecognizer::Impl::Init(const Descriptors& reference,
                                  const io::RunLabels& ref_labels,
                                  const std::vector<std::string>& action_list) {
  ThrowIfInvalid(options, "OnlineRecognizerOptions");
  ARTIS_THROW_CHECK(reference.rows() > 0 && reference.cols() > 0,
                    "OnlineRecognizer: the reference is empty ("
                        << reference.rows() << " x " << reference.cols()
                        << ")");
  ARTIS_THROW_CHECK(AllFinite(reference),
                    "OnlineRecognizer: the reference holds NaN or infinity");
  ref_frames = static_cast<int>(reference.rows());
  d = static_cast<int>(reference.cols());
  labels =
      ResolveReferenceActions(ref_labels, action_list, ref_frames, &actions);
  matcher = CreateCausalMatcher(reference, labels, actions, options);
  tracker =
      std::make_unique<ActionTracker>(labels, actions, ref_frames, options);
  ResetState();
}

void OnlineRecognizer::Impl::ResetState() {
  frames = 0;
  tracker->Reset();
  last_stamp = -std::numeric_limits<double>::infinity();
  matcher->Reset();
}

// ---------------------------------------------------------------------------

OnlineRecognizer::OnlineRecognizer(const Descriptors& reference,
                                   const io::RunLabels& labels,
                                   const std::vector<std::string>& actions,
                                   const OnlineRecognizerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->Init(reference, labels, actions);
}

OnlineRecognizer::~OnlineRecognizer() = default;

std::unique_ptr<OnlineRecognizer> OnlineRecognizer::FromReference(
    const std::string& reference,
    const io::RunLabels& labels,
    const std::vector<std::string>& actions,
    const OnlineRecognizerOptions& options) {
  ThrowIfInvalid(options, "OnlineRecognizerOptions");
  // The reference's features as the batch tools compute them (feature files
  // are read as they are, after checking their method).
  features::ExtractorOptions extractor;
  switch (options.method) {
    case OnlineMethod::kFhdof:
      extractor = options.extractor;
      break;
    case OnlineMethod::kSeqslam:
      extractor.method = "seqslam";
      extractor.method_options_json =
          features::SeqslamOptionsToJson(options.seqslam.descriptor);
      break;
    case OnlineMethod::kTpdf:
      deep::RegisterCnnFrameFeatures();
      extractor.method = "cnn";
      extractor.method_options_json = deep::CnnOptionsToJson(options.cnn);
      break;
    case OnlineMethod::kTrack:
      deep::RegisterCnnFrameFeatures();
      extractor = options.track_features;
      break;
  }
  features::FeatureCacheOptions cache;
  cache.progress = false;
  const Descriptors features =
      features::LoadOrExtractFeatures(reference, extractor, cache);
  return std::make_unique<OnlineRecognizer>(features, labels, actions, options);
}

double OnlineRecognizer::Impl::BeginFrame(double stamp) {
  if (std::isfinite(stamp)) {
    ARTIS_THROW_CHECK(stamp >= last_stamp,
                      "OnlineRecognizer::Push: stamp "
                          << stamp << " s is before the previous stamp "
                          << last_stamp << " s");
    last_stamp = stamp;
    time = stamp;
    return stamp;
  }
  if (options.fps > 0.0) {
    time = frames / options.fps;
    return time;
  }
  time = frames;
  return std::numeric_limits<double>::quiet_NaN();
}

Estimate OnlineRecognizer::Push(const cv::Mat& frame) {
  return Push(frame, std::numeric_limits<double>::quiet_NaN());
}

Estimate OnlineRecognizer::Push(
    const Eigen::Ref<const Eigen::RowVectorXf>& descriptor) {
  return Push(descriptor, std::numeric_limits<double>::quiet_NaN());
}

namespace {

// The frame's timing and publication, shared by both Push() overloads:
// `step` runs under `push_mutex` and fills the estimate.
template <typename StepFn>
Estimate TimedPush(std::mutex& push_mutex,
                   std::mutex& latest_mutex,
                   Estimate* latest,
                   StepFn&& step) {
  const auto start = std::chrono::steady_clock::now();
  Estimate e;
  {
    std::lock_guard<std::mutex> lock(push_mutex);
    step(&e);
  }
  e.latency_ms = std::chrono::duration<double, std::milli>(
                     std::chrono::steady_clock::now() - start)
                     .count();
  {
    std::lock_guard<std::mutex> lock(latest_mutex);
    *latest = e;
  }
  return e;
}

}  // namespace

Estimate OnlineRecognizer::Push(const cv::Mat& frame, double stamp) {
  return TimedPush(push_mutex_, latest_mutex_, &latest_, [&](Estimate* e) {
    e->stamp = impl_->BeginFrame(stamp);
    impl_->ExtractFrame(frame);
    const Eigen::RowVectorXf descriptor = impl_->frame_descriptor;
    impl_->Step(descriptor, e);
  });
}

Estimate OnlineRecognizer::Push(
    const Eigen::Ref<const Eigen::RowVectorXf>& descriptor, double stamp) {
  return TimedPush(push_mutex_, latest_mutex_, &latest_, [&](Estimate* e) {
    e->stamp = impl_->BeginFrame(stamp);
    ARTIS_THROW_CHECK(descriptor.size() == impl_->d,
                      "OnlineRecognizer::Push: descriptor has "
                          << descriptor.size() << " values, the reference has "
                          << impl_->d);
    ARTIS_THROW_CHECK(AllFinite(descriptor),
                      "OnlineRecognizer::Push: descriptor holds NaN or "
                      "infinity");
    impl_->Step(descriptor, e);
  });
}

Estimate OnlineRecognizer::Latest() const {
  std::lock_guard<std::mutex> lock(latest_mutex_);
  return latest_;
}

void OnlineRecognizer::Reset() {
  std::lock_guard<std::mutex> lock(push_mutex_);
  impl_->ResetState();
  std::lock_guard<std::mutex> lock2(latest_mutex_);
  latest_ = Estimate();
}

int OnlineRecognizer::frames() const {
  std::lock_guard<std::mutex> lock(push_mutex_);
  return impl_->frames;
}
int OnlineRecognizer::reference_frames() const { return impl_->ref_frames; }
int OnlineRecognizer::dim() const { return impl_->d; }
const std::vector<std::string>& OnlineRecognizer::actions() const {
  return impl_->actions;
}
const io::RunLabels& OnlineRecognizer::reference_labels() const {
  return impl_->labels;
}
const OnlineRecognizerOptions& OnlineRecognizer::options() const {
  return impl_->options;
}

BufferSizes OnlineRecognizer::buffer_sizes() const {
  std::lock_guard<std::mutex> lock(push_mutex_);
  const Impl& p = *impl_;
  BufferSizes b;
  p.matcher->AddBufferSizes(&b);
  b.speed_history = p.tracker->speed_history_size();
  b.total_floats +=
      static_cast<size_t>(p.frame_descriptor.size()) + p.tracker->state_size();
  return b;
}

}  // namespace artis::online
