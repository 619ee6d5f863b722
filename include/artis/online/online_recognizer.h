#pragma once

// On-line recognition of the current and the next action against a one-shot
// reference (the paper's purpose: "identify the current action in order to
// predict the next one", section I; the matchers of section III run causally).
//
//   auto recognizer = OnlineRecognizer(reference_descriptors, ref_labels,
//                                      actions, options);
//   for each camera frame:  Estimate e = recognizer.Push(frame);
//
// Per pushed frame (constant work and memory, whatever the observation's
// length; nothing but ring buffers of a few columns is kept):
//  * method kFhdof (paper III-A): one column of the difference matrix
//    (SSD / d, the values of similarity::ComputeDifferenceColumn, with the
//    reference's norms computed once and an AVX2 product), causal contrast
//    enhancement over the square window of rows i−h..i+h × the last 2h+1
//    columns (ContrastMode::kSquareCausal, h = window/2), then SeqSLAM's
//    trailing sequence search over the last ds+1 columns
//    (TrajectoryPlacement::kTrailing; the trajectory ends at the current
//    frame, so ref_frame is its row at the current frame).
//  * method kSeqslam (baseline): SAD / m, the 1-D reference-axis window of
//    the current column only (kReference1d), trailing search.
//  * method kTpdf (paper III-B): rank pooling of the last W frame features
//    (warm-started from the previous window's solution), cosine similarity
//    with the reference's pooled features (pooled off-line once), the
//    threshold T = mean + k std, and the causal temporal-consistency search
//    (matching::CausalTemporalConsistency). A pooled window stands for its
//    last frame (the on-line anchor), on both sides.
//
// Causal departures from the off-line matchers (each is forced, not an
// option, because the off-line form needs the future):
//  * the enhancement guard's "std of the whole matrix" is the std of every
//    difference value seen so far; OpenSeqSLAM's "subtract the global minimum"
//    subtracts the minimum enhanced value seen so far (it shifts every
//    trajectory score equally, so only the uniqueness ratio depends on it);
//  * TPDF's global threshold (ThresholdScope::kGlobal) uses the mean and std
//    of every similarity value seen so far; kPerColumn uses the current
//    column; kPerRow keeps running per-row statistics.
// Before a full window exists (the first ds frames, or W frames for TPDF) the
// estimate has ref_frame = kNoMatch.
//  * method kTrack (beyond the paper; docs/TRACKER.md): delegates to
//    tracking::StepTracker (options `tracker`); the current action is its
//    action posterior's argmax, the next action, progress and the time to
//    the next action are its own (the same first-pending rule as below, on
//    its posterior "done" set); confidence = the current action's
//    posterior; the action options below (hysteresis_frames, visit_fraction,
//    speed_window, ...) do not apply. Push(frame) uses `track_features`.
//    With tracker.fixed_lag = L > 0 every estimate also carries the step of
//    the frame L frames back, smoothed over the L frames since
//    (Estimate::lagged_*; the current action is unchanged). The paper's
//    methods have no lagged output (Estimate::fixed_lag = 0).
//
// From the matched reference frame to actions. The reference's labels are a
// list of segments (reference order). Every frame:
//  1. the raw segment is the labelled segment holding ref_frame (unlabelled
//     reference frames keep the previous raw segment);
//  2. hysteresis: the current segment changes only when a new raw segment
//     has been seen on `hysteresis_frames` consecutive frames whose confidence
//     is >= min_confidence (frames below min_confidence do not count);
//  3. the current segment is marked "visited" once it has been current on
//     visit_fraction × its reference length frames in all (visits accumulate
//     over the run: one bit per reference segment; a short spurious match
//     does not make a segment done);
//  4. next action (NextActionRule::kFirstPending, the default; "different
//     paths" of the paper): the action of the first reference segment, in
//     reference order, that is not visited and whose action differs from the
//     current one — the task needs every part, so an action the person
//     skipped is still pending and comes next; when nothing is pending, or
//     when the current segment is a revisit (it was done before this stint:
//     the person repeats a part of the task, and a repeated step tends to be
//     followed by what followed it in the reference), the action of the
//     reference successor of the current segment; none (-1) after the last.
//     Example: reference A B C D, person does A C B D: on A next = B, on C
//     next = B (skipped, pending), on B next = D. The paper's drawer (A B C
//     D done as A B A B C D): on the second A (a revisit) next = B, on the
//     second B next = C. A person following the reference gets the
//     reference successor.
//     NextActionRule::kReferenceSuccessor always gives the reference
//     successor (the plain reference order). Failure mode of kFirstPending:
//     a segment the matcher never recognises stays pending.
//  5. progress = (frames of visited reference segments other than the
//     current one + frames of the current segment up to ref_frame) / labelled
//     reference frames, in [0, 1];
//  6. expected time to the next action = reference frames left in the current
//     segment / observed speed (reference frames per observation frame: the
//     slope of the matched reference frame over the last `speed_window`
//     frames within the current segment, clamped to [min_speed, max_speed];
//     1 until known), in frames and in seconds (÷ fps).
// Time stamps: Push(frame, stamp) / Push(descriptor, stamp) take the capture
// time in seconds. The slope is then taken over time — reference frames per
// second of the observation, ÷ fps to express it per nominal observation
// frame — so a dropped frame or an irregular camera rate does not change
// speed, frames_to_next or seconds_to_next. Without a stamp (Push(frame)),
// the stamp is frames pushed / fps (the old behaviour). Note: the sequence
// search's velocities (search.vmin..vmax) are reference frames per *pushed*
// frame; a camera that delivers every other frame needs them doubled.
// Confidence in [0, 1]: FHDOF/SeqSLAM 1 − the uniqueness ratio (best /
// second-best trajectory score; 0 = ambiguous); TPDF the margin of the
// matched similarity above the threshold, (s − T) / (1 − T).
//
// Threads: Push() is meant for one producer thread (the camera loop); it is
// serialised by an internal mutex, so several producers are safe but
// pointless. Latest() may be called from any thread at any time and returns a
// copy of the last estimate under a separate mutex held only for the copy, so
// a reader never waits for a frame's computation.

#include <limits>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/deep/rank_pooling.h"
#include "artis/features/extractor.h"
#include "artis/io/labels.h"
#include "artis/matching/matcher.h"
#include "artis/matching/seqslam_baseline.h"
#include "artis/matching/seqslam_search.h"
#include "artis/matching/temporal_consistency.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/cosine_similarity.h"
#include "artis/similarity/difference_matrix.h"
#include "artis/tracking/step_tracker.h"
#include "artis/util/enum_names.h"
#include "artis/util/reference_precision.h"
#include "artis/util/types.h"

namespace artis::online {

enum class OnlineMethod {
  kFhdof,    ///< Paper III-A (FHDOF features, SSD, square window).
  kSeqslam,  ///< SeqSLAM baseline (SAD, 1-D window).
  kTpdf,     ///< Paper III-B (rank pooling, cosine, temporal consistency).
  kTrack,    ///< The step tracker (tracking::StepTracker; recommended).
};
/// The one name table of OnlineMethod (util/enum_names.h).
inline constexpr util::EnumName<OnlineMethod> kOnlineMethodNames[] = {
    {OnlineMethod::kFhdof, "fhdof"},
    {OnlineMethod::kSeqslam, "seqslam"},
    {OnlineMethod::kTpdf, "tpdf"},
    {OnlineMethod::kTrack, "track"}};
constexpr util::EnumNameTable<OnlineMethod> EnumNames(OnlineMethod) {
  return kOnlineMethodNames;
}

/// "fhdof", "seqslam", "tpdf", "track"; throws std::invalid_argument
/// otherwise.
inline OnlineMethod OnlineMethodFromString(const std::string& name) {
  return util::EnumFromString<OnlineMethod>(name, "on-line method");
}
inline std::string OnlineMethodToString(OnlineMethod method) {
  return util::EnumToString(method);
}

/// How the next action is predicted (see the header comment, step 4).
enum class NextActionRule {
  kFirstPending,        ///< First unvisited reference segment (default).
  kReferenceSuccessor,  ///< The segment after the current one.
};
/// The one name table of NextActionRule (util/enum_names.h).
inline constexpr util::EnumName<NextActionRule> kNextActionRuleNames[] = {
    {NextActionRule::kFirstPending, "first_pending"},
    {NextActionRule::kReferenceSuccessor, "reference_successor"}};
constexpr util::EnumNameTable<NextActionRule> EnumNames(NextActionRule) {
  return kNextActionRuleNames;
}
inline NextActionRule NextActionRuleFromString(const std::string& name) {
  return util::EnumFromString<NextActionRule>(name, "next-action rule");
}
inline std::string NextActionRuleToString(NextActionRule rule) {
  return util::EnumToString(rule);
}

/// Storage of the reference rows for the per-frame products (fhdof,
/// seqslam). The per-frame step reads the whole reference (4000 x 2304
/// floats = 37 MB), so it is bound by memory bandwidth
/// (util/reference_precision.h).
using artis::ReferencePrecision;
using artis::ReferencePrecisionFromString;
using artis::ReferencePrecisionToString;

struct OnlineRecognizerOptions {
  /// Matcher.
  OnlineMethod method = OnlineMethod::kFhdof;

  // ---- kFhdof stages (the off-line matcher's options; causal forms) ----
  /// SSD / d (the paper).
  similarity::DifferenceMatrixOptions difference = DefaultDifference();
  /// The paper's square window w = 10, past-only along the observation
  /// (mode must be kSquareCausal or kReference1d).
  similarity::ContrastEnhancementOptions enhancement = DefaultEnhancement();
  /// OpenSeqSLAM's search (ds = 10, v = 0.8..1.2, Rwindow 10), trailing
  /// (placement must be kTrailing).
  matching::SeqslamSearchOptions search = DefaultSearch();

  // ---- kSeqslam stages ----
  /// The baseline's options (descriptor for Push(frame), SAD / m, 1-D
  /// window); its search placement must be kTrailing.
  matching::SeqslamBaselineOptions seqslam = DefaultSeqslam();

  // ---- kTpdf stages ----
  /// Rank pooling over the last `pooling.window` frames (W = 30); stride must
  /// be 1. warm_start starts each solve from the previous window's solution.
  deep::RankPoolingOptions pooling;
  /// Cosine similarity and threshold T = mean + k std (k = 0.5); see the
  /// header comment for the causal scopes.
  similarity::CosineSimilarityOptions similarity;
  /// Causal temporal-consistency search.
  matching::TemporalConsistencyOptions consistency;

  // ---- frame features for Push(const cv::Mat&) ----
  /// kFhdof: the frame-feature extractor (method "fhdof" by default).
  features::ExtractorOptions extractor;
  /// kTpdf: the CNN frame features.
  deep::CnnFeatureOptions cnn;

  // ---- kTrack ----
  /// The step tracker (matcher options "track.*").
  tracking::StepTrackerOptions tracker;
  /// kTrack: the frame features (method matching::kTrackFeatureMethod).
  features::ExtractorOptions track_features = DefaultTrackFeatures();

  // ---- actions ----
  /// Consecutive frames a new segment must be seen before it becomes current.
  int hysteresis_frames = 5;
  /// Frames below this confidence neither change the current action nor
  /// count for hysteresis; Estimate::announced is false for them.
  double min_confidence = 0.0;
  /// A segment counts as visited (done) once it has been current on this
  /// fraction of its reference length (observation frames, in all).
  double visit_fraction = 0.25;
  /// Next-action rule.
  NextActionRule next_action_rule = NextActionRule::kFirstPending;
  /// Frames over which the observed speed is estimated.
  int speed_window = 30;
  /// Clamp of the observed speed (reference frames per observation frame).
  double min_speed = 0.25;
  double max_speed = 4.0;
  /// Frame rate of the observation, for seconds (0: seconds are NaN).
  double fps = 30.0;

  /// Threads of the per-frame reference products (OpenMP; 0 = OpenMP's
  /// default). 1 by default: the product is bound by memory bandwidth, and a
  /// robot's other processes need the cores.
  int num_threads = 1;
  /// Storage of the reference for the per-frame products (fhdof, seqslam;
  /// the tracker's is tracker.emission.reference_precision, float16 by
  /// default).
  ReferencePrecision reference_precision = ReferencePrecision::kFloat32;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("method", &OnlineRecognizerOptions::method, "matcher");
    v.Nested("difference", &OnlineRecognizerOptions::difference);
    v.Nested("enhancement", &OnlineRecognizerOptions::enhancement);
    v.Nested("search", &OnlineRecognizerOptions::search);
    v.Nested("seqslam", &OnlineRecognizerOptions::seqslam);
    v.Nested("pooling", &OnlineRecognizerOptions::pooling);
    v.Nested("similarity", &OnlineRecognizerOptions::similarity);
    v.Nested("consistency", &OnlineRecognizerOptions::consistency);
    v.Nested("extractor", &OnlineRecognizerOptions::extractor);
    v.Nested("cnn", &OnlineRecognizerOptions::cnn);
    v.Nested("tracker", &OnlineRecognizerOptions::tracker);
    v.Nested("track_features", &OnlineRecognizerOptions::track_features);
    v.Field("hysteresis_frames",
            &OnlineRecognizerOptions::hysteresis_frames,
            "consecutive frames a new segment must be seen to become current");
    v.Field("min_confidence",
            &OnlineRecognizerOptions::min_confidence,
            "frames below this confidence neither change nor announce");
    v.Field("visit_fraction",
            &OnlineRecognizerOptions::visit_fraction,
            "a segment is visited once current on this fraction of its "
            "reference length");
    v.Field("next_action_rule",
            &OnlineRecognizerOptions::next_action_rule,
            "next-action rule");
    v.Field("speed_window",
            &OnlineRecognizerOptions::speed_window,
            "frames over which the observed speed is estimated");
    v.Field("min_speed",
            &OnlineRecognizerOptions::min_speed,
            "speed clamp (reference frames per observation frame)");
    v.Field("max_speed",
            &OnlineRecognizerOptions::max_speed,
            "speed clamp (reference frames per observation frame)");
    v.Field("fps",
            &OnlineRecognizerOptions::fps,
            "observation frame rate (0: seconds are NaN)");
    v.Field("num_threads",
            &OnlineRecognizerOptions::num_threads,
            "threads of the per-frame reference products (0 = OpenMP's)");
    v.Field("reference_precision",
            &OnlineRecognizerOptions::reference_precision,
            "storage of the reference for the per-frame products");
  }

  bool Check(std::string* why = nullptr) const;

  static similarity::DifferenceMatrixOptions DefaultDifference();
  static similarity::ContrastEnhancementOptions DefaultEnhancement();
  static matching::SeqslamSearchOptions DefaultSearch();
  static matching::SeqslamBaselineOptions DefaultSeqslam();
  static features::ExtractorOptions DefaultTrackFeatures();
};

/// On-line options that share the off-line matcher's settings
/// (matching::MatcherOptions: method and every stage), with the causal forms
/// forced: a kSquare enhancement becomes kSquareCausal, the search placement
/// kTrailing, and pooled windows stand for their last frame. The action
/// options keep their defaults.
OnlineRecognizerOptions OnlineOptionsFromMatcher(
    const matching::MatcherOptions& matcher);

/// What the recognizer believes after one frame.
struct Estimate {
  /// Observation frame index (0-based; frames pushed so far − 1).
  int frame = -1;
  /// Matched reference frame or kNoMatch (warm-up, no candidate).
  int ref_frame = kNoMatch;
  /// Matcher score (FHDOF/SeqSLAM: trajectory score, lower is better; TPDF:
  /// similarity, higher is better); NaN without a match.
  float score = std::numeric_limits<float>::quiet_NaN();
  /// Confidence in [0, 1] (see the header comment).
  float confidence = 0.0f;
  /// confidence >= min_confidence and a match exists.
  bool announced = false;
  /// Current action (after hysteresis): index in the action list and name;
  /// -1 / "" before the first.
  int action_id = -1;
  std::string action;
  /// Index of the current reference segment (-1 before the first).
  int segment = -1;
  /// Predicted next action; -1 / "" when none (after the last segment).
  int next_action_id = -1;
  std::string next_action;
  /// Progress through the task in [0, 1].
  double progress = 0.0;
  /// Observed speed (reference frames per observation frame).
  double speed = 1.0;
  /// Expected time until the next action starts (NaN before the first
  /// action).
  double frames_to_next = std::numeric_limits<double>::quiet_NaN();
  double seconds_to_next = std::numeric_limits<double>::quiet_NaN();
  /// Wall-clock time of Push() (feature extraction included for frames).
  double latency_ms = 0.0;
  /// Capture time of the frame (seconds; the stamp given to Push, else
  /// frames pushed / fps, NaN when fps = 0).
  double stamp = std::numeric_limits<double>::quiet_NaN();
  /// Per action (index as in actions()): the probability of being the
  /// current action. kTrack: the tracker's action posterior; the paper's
  /// matchers give one-hot vectors at action_id (all zeros before the first
  /// action).
  std::vector<double> action_probabilities;
  /// Fixed-lag output (kTrack with tracker.fixed_lag = L > 0; docs/ONLINE.md,
  /// "Fixed lag"): the step of the frame L frames back, from the tracker's
  /// posterior smoothed over the L frames since (tracking::StepEstimate's
  /// lagged_*). fixed_lag = L (0: no lagged output — the option is 0, or
  /// a paper method, which has no lag); lagged_frame = frame − L (-1 for the
  /// first L frames and without a lag); the lagged action's index and name
  /// (-1 / "" before the first) and its smoothed posterior (0 without);
  /// lagged_confidence: what a robot should act on, the smoothed posterior
  /// times the factor of this frame's confidence (StepEstimate's).
  int fixed_lag = 0;
  int lagged_frame = -1;
  int lagged_action_id = -1;
  std::string lagged_action;
  double lagged_probability = 0.0;
  double lagged_confidence = 0.0;
};

/// Sizes of the internal buffers (for tests: they stay constant).
struct BufferSizes {
  size_t difference_columns = 0;
  size_t enhanced_columns = 0;
  size_t frame_features = 0;
  size_t speed_history = 0;
  size_t total_floats = 0;
};

class OnlineRecognizer {
 public:
  /// `reference` (m x d): the reference run's frame descriptors (kFhdof:
  /// FHDOF, kSeqslam: SeqSLAM descriptors, kTpdf: CNN frame features; TPDF
  /// pools them here). `labels`: the reference run's segments; `actions`:
  /// the task's action list (segments' action_id index it; empty: the
  /// actions are taken from the labels in order of first appearance).
  /// Throws std::invalid_argument on bad options, empty/non-finite reference,
  /// labels outside the reference or naming unknown actions.
  OnlineRecognizer(const Descriptors& reference,
                   const io::RunLabels& labels,
                   const std::vector<std::string>& actions,
                   const OnlineRecognizerOptions& options = {});
  ~OnlineRecognizer();
  OnlineRecognizer(const OnlineRecognizer&) = delete;
  OnlineRecognizer& operator=(const OnlineRecognizer&) = delete;

  /// Builds the reference from a video / image folder / clip list (features
  /// extracted here with the method's extractor) or an HDF5 feature file
  /// (".h5"/".hdf5": read as is). Throws IoError naming the file.
  static std::unique_ptr<OnlineRecognizer> FromReference(
      const std::string& reference,
      const io::RunLabels& labels,
      const std::vector<std::string>& actions,
      const OnlineRecognizerOptions& options = {});

  /// Feeds the next frame (8-bit BGR or gray): extracts its features with
  /// the method's extractor, then Push(descriptor).
  Estimate Push(const cv::Mat& frame);
  /// Feeds the next frame's descriptor (d values).
  Estimate Push(const Eigen::Ref<const Eigen::RowVectorXf>& descriptor);
  /// The same with the frame's capture time in seconds (monotone; NaN: as
  /// without a stamp). Speed and time to next come from the stamps.
  Estimate Push(const cv::Mat& frame, double stamp);
  Estimate Push(const Eigen::Ref<const Eigen::RowVectorXf>& descriptor,
                double stamp);
  /// The last estimate (frame = -1 before the first push). Thread-safe.
  Estimate Latest() const;
  /// Starts a new observation run (keeps the reference).
  void Reset();

  /// Frames pushed since construction / Reset().
  int frames() const;
  int reference_frames() const;
  int dim() const;
  const std::vector<std::string>& actions() const;
  const io::RunLabels& reference_labels() const;
  const OnlineRecognizerOptions& options() const;
  BufferSizes buffer_sizes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex push_mutex_;
  mutable std::mutex latest_mutex_;
  Estimate latest_;
};

}  // namespace artis::online
