#pragma once

// Frame-based evaluation (the paper's "modified version of the frame-based
// evaluation" of visual place recognition; see docs/EVALUATION.md).
//
// A match (obs_frame, ref_frame) is *correct* when both frames carry the same
// action.
//  * precision = correct matches / matches whose observation and reference
//    frames are both labelled (kNoMatch and matches touching an unlabelled
//    frame are left out);
//  * recall = labelled observation frames with at least one correct match /
//    labelled observation frames whose action also occurs in the reference
//    (frames of an action the reference never shows cannot be matched
//    correctly and are left out, as in the class-coverage evaluation; set
//    `count_unmatchable_frames` to count them too);
//  * F1 = 2PR / (P + R). Ratios with a zero denominator are 0.
// Several matches per observation frame are allowed; each distinct
// (obs_frame, ref_frame) point counts once.
//
// Where the true alignment is known (synthetic runs: per observation frame
// the reference frame showing the same moment, or -1 where undefined), the
// absolute frame error |ref_frame - true_ref_frame| of every distinct match
// with a defined truth gives the mean, median and maximum frame error and
// the share within `frame_tolerance` frames.

#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::eval {

struct FrameEvaluationOptions {
  /// Count observation frames whose action does not occur in the reference
  /// in the recall denominator (false: leave them out, like the
  /// class-coverage evaluation). The paper does not say.
  bool count_unmatchable_frames = false;
  /// Tolerance (frames) for `within_tolerance` of the alignment error.
  int frame_tolerance = 5;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("count_unmatchable_frames",
            &FrameEvaluationOptions::count_unmatchable_frames,
            "frame recall also counts frames of actions the reference lacks");
    v.Field("frame_tolerance",
            &FrameEvaluationOptions::frame_tolerance,
            "frames within which an aligned match counts as close");
  }
};

struct FrameEvaluationResult {
  int num_matches = 0;     ///< Matches given.
  int num_no_match = 0;    ///< ref_frame == kNoMatch.
  int num_duplicates = 0;  ///< Repeated (obs, ref) points (ignored).
  int num_unlabelled = 0;  ///< Distinct points with an unlabelled frame.
  int num_evaluated = 0;   ///< Distinct points with both frames labelled.
  int num_correct = 0;     ///< ... of which both frames share the action.
  int num_labelled_obs_frames = 0;  ///< Labelled observation frames.
  int num_recall_frames = 0;        ///< The recall denominator.
  int num_recalled_frames = 0;      ///< Of those, frames with a correct match.
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;

  /// Alignment error (only when a true alignment was given).
  bool has_alignment = false;
  int num_aligned = 0;  ///< Distinct points with a defined truth.
  double mean_abs_frame_error = 0.0;
  double median_abs_frame_error = 0.0;
  int max_abs_frame_error = 0;
  int frame_tolerance = 0;
  double within_tolerance =
      0.0;  ///< Share of num_aligned with error <= tolerance.

  std::string Report() const;
};

/// Evaluates `matches` frame by frame. `true_alignment` (may be empty: no
/// alignment error) holds per observation frame the true reference frame or
/// -1; a match whose obs_frame is past its end has no defined truth. Throws
/// std::invalid_argument on invalid options, obs_frame < 0, ref_frame <
/// kNoMatch, true_alignment entries < -1 or invalid labels.
FrameEvaluationResult EvaluateFrames(
    const Matches& matches,
    const io::RunLabels& ref_labels,
    const io::RunLabels& obs_labels,
    const std::vector<int>& true_alignment = {},
    const FrameEvaluationOptions& options = {});

}  // namespace artis::eval
