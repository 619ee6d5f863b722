#pragma once

// Anticipation metrics of an on-line run against the observation's labels.
//
// For every action transition of the observation — consecutive labelled
// segments s_k (action a) and s_{k+1} (action b != a; unlabelled gaps between
// them are allowed) with s_{k+1} starting at frame t — the transition is
// anticipated when the next action announced at frame t − 1 (the last frame
// before b began) is b. frames_early is the length of the run of frames
// t − L … t − 1 on which the announced next action was b without a break
// (0 when not anticipated; the run may reach back before s_k's start). With
// `require_announced`, only frames whose estimate was announced (confidence
// >= the recognizer's min_confidence) count as announcing b.
//
// Current-action accuracy: over the observation's labelled frames, the
// fraction whose current action (by name) equals the label. Frames after the
// last estimate count as wrong; frames of the first `warmup_frames` are left
// out of both counts.
//
// Memory: O(number of segments); frames are streamed through Add().

#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/online/online_recognizer.h"

namespace artis::online {

struct AnticipationOptions {
  /// Only announced estimates count as announcing the next action.
  bool require_announced = false;
  /// Frames at the start left out of the current-action accuracy.
  int warmup_frames = 0;

  bool Check(std::string* why = nullptr) const;
};

/// One action transition of the observation.
struct TransitionResult {
  /// First frame of the new action.
  int frame = 0;
  std::string from_action;
  std::string to_action;
  /// The next action announced at frame − 1 ("" if none / no estimate).
  std::string announced_next;
  bool anticipated = false;
  /// Frames before `frame` on which to_action was announced without a break.
  int frames_early = 0;
};

struct AnticipationReport {
  std::vector<TransitionResult> transitions;
  int num_transitions = 0;
  int num_anticipated = 0;
  /// num_anticipated / num_transitions (NaN without transitions).
  double anticipation_rate = 0.0;
  /// Mean frames_early over anticipated transitions (NaN if none).
  double mean_frames_early = 0.0;
  /// Labelled frames counted and those whose current action was right.
  int labelled_frames = 0;
  int correct_frames = 0;
  /// correct_frames / labelled_frames (NaN if none).
  double current_accuracy = 0.0;

  /// A few lines: accuracy, anticipation rate, per-transition results.
  std::string Report() const;
  /// The same as a JSON object (transitions as an array).
  std::string ToJson() const;
};

/// Streams estimates of one run and scores them against `labels`.
class AnticipationEvaluator {
 public:
  explicit AnticipationEvaluator(const io::RunLabels& labels,
                                 const AnticipationOptions& options = {});
  /// Adds the estimate of frame `frame` (in increasing order; a skipped
  /// frame — e.g. dropped in real time — counts as no estimate).
  void Add(int frame,
           const std::string& action,
           const std::string& next_action,
           bool announced = true);
  void Add(const Estimate& estimate);
  /// The metrics of everything added so far.
  AnticipationReport Finish() const;

 private:
  /// Labelled frames in [begin, end) (after the warm-up).
  int LabelledIn(int begin, int end) const;

  io::RunLabels labels_;
  AnticipationOptions options_;
  /// The transitions, in frame order, filled as their frame is reached.
  std::vector<TransitionResult> transitions_;
  size_t next_transition_ = 0;
  /// The next action announced on the last frames without a break.
  std::string streak_action_;
  int streak_ = 0;
  size_t segment_ = 0;  // first segment not ending before the last frame
  int labelled_ = 0;
  int correct_ = 0;
  int last_frame_ = -1;
};

/// Batch form for artis_eval: per observation frame, the current and next
/// action names ("" = none) and whether the estimate was announced (empty:
/// all announced).
AnticipationReport EvaluateAnticipation(
    const io::RunLabels& labels,
    const std::vector<std::string>& current_actions,
    const std::vector<std::string>& next_actions,
    const std::vector<bool>& announced = {},
    const AnticipationOptions& options = {});

}  // namespace artis::online
