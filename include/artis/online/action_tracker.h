#pragma once

// From the matched reference frame to actions: the action-tracking rule of
// the on-line recognizer (online_recognizer.h, header comment "From the
// matched reference frame to actions": raw segment, hysteresis, visited
// segments, next-action rule, progress, speed and time to the next action),
// as a class of its own so that the same code turns any matcher's matches
// into current and next actions:
//  * OnlineRecognizer feeds it the match of every pushed frame;
//  * TrackMatches() feeds it the matches of an off-line matcher (or of a
//    baseline alignment), frame by frame in observation order, so that
//    artis_eval scores the next-step announcements of off-line methods with
//    exactly the rule a robot would run.
// Only the action fields of OnlineRecognizerOptions are read
// (hysteresis_frames, min_confidence, visit_fraction, next_action_rule,
// speed_window, min_speed, max_speed, fps).

#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/online/online_recognizer.h"
#include "artis/util/types.h"

namespace artis::online {

/// The reference labels with Segment::action_id set to the index of the
/// segment's action in `*actions`, which starts as `action_list` (empty: the
/// actions are taken from the labels in order of first appearance). Throws
/// std::invalid_argument on no segments, an action not in a non-empty list,
/// start < 0, end < start, end >= ref_frames or overlapping segments.
io::RunLabels ResolveReferenceActions(
    const io::RunLabels& labels,
    const std::vector<std::string>& action_list,
    int ref_frames,
    std::vector<std::string>* actions);

class ActionTracker {
 public:
  /// `labels`: the reference segments with action_id indexing `actions`
  /// (ResolveReferenceActions); `ref_frames`: reference length. Throws
  /// std::invalid_argument on invalid options or labels.
  ActionTracker(const io::RunLabels& labels,
                const std::vector<std::string>& actions,
                int ref_frames,
                const OnlineRecognizerOptions& options);

  /// Starts a new observation run.
  void Reset();
  /// One observation frame: its match (ref_frame may be kNoMatch), the
  /// matcher's confidence and the frame's time (seconds, or frames when fps =
  /// 0; the speed is taken over time, see online_recognizer.h "Time
  /// stamps"). Fills every field of `*e` but latency_ms and stamp.
  void Update(const Match& match, float confidence, double time, Estimate* e);
  /// The same at the nominal time of the frame: obs_frame / fps (obs_frame
  /// when fps = 0).
  void Update(const Match& match, float confidence, Estimate* e);

  const io::RunLabels& labels() const { return labels_; }
  const std::vector<std::string>& actions() const { return actions_; }
  /// Values of the per-frame state (constant), and of the speed history.
  size_t state_size() const;
  size_t speed_history_size() const { return speed_obs_.size(); }

 private:
  int NextSegmentAction() const;

  OnlineRecognizerOptions options_;
  io::RunLabels labels_;
  std::vector<std::string> actions_;
  std::vector<int> segment_of_frame_;  // per reference frame, -1 unlabelled
  int labelled_total_ = 0;

  int raw_segment_ = -1;
  int candidate_ = -1;
  int candidate_count_ = 0;
  int current_ = -1;
  std::vector<char> visited_;
  std::vector<int> dwell_;  // frames each segment has been current
  bool revisit_ = false;    // the current segment was done before this stint
  int visited_frames_ = 0;  // frames of visited segments (current included)
  std::vector<int> speed_obs_, speed_ref_;  // ring of speed_window matches
  std::vector<double> speed_time_;          // their time (s, or frames)
  int speed_count_ = 0;
  double speed_ = 1.0;
};

/// The estimates an off-line alignment gives, frame by frame: per
/// observation frame 0..obs_frames-1 the first match of `matches` with that
/// obs_frame and a reference frame (none: kNoMatch) goes through an
/// ActionTracker with confidence `confidence` (default 1: every match
/// announced). Matches whose obs_frame is outside [0, obs_frames) are
/// ignored. Throws as ResolveReferenceActions and on ref_frame >= ref_frames.
std::vector<Estimate> TrackMatches(const Matches& matches,
                                   int obs_frames,
                                   const io::RunLabels& ref_labels,
                                   const std::vector<std::string>& actions,
                                   int ref_frames,
                                   const OnlineRecognizerOptions& options = {},
                                   float confidence = 1.0f);

}  // namespace artis::online
