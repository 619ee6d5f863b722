#pragma once

// The live overlay of an on-line run: one picture per processed frame with
//  * the camera frame (left) beside the matched reference frame (right; a
//    grey panel before the first match or without a reference video),
//  * the current and the next action, progress (a bar) and time to next,
//    confidence and the frame's stamp; with a fixed lag (Estimate::fixed_lag
//    L > 0, method track) a line "step at t-L: <action>   p <probability>"
//    below the current action: the step of the frame L frames back, smoothed
//    ("-" for the first L frames),
//  * a strip of the recent matches: matched reference frame (y) over the last
//    `history` frames (x), each dot in its reference segment's action colour,
//    above a band of the current action per frame (the one-hot posterior of
//    the paper's methods; a per-action probability band once a method gives
//    one), with the reference's segments drawn along the y axis.
// Used by `artis_online --overlay/--show`, the ROS node's ~overlay topic and
// Python's artis.render_overlay, so all three draw the same picture.
//
// ReferenceFrames reads the reference video by frame index without holding
// it in memory: a forward reader (reopened at the wanted index when the
// match jumps back) and a small cache of the last frames.

#include <deque>
#include <list>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "artis/io/labels.h"
#include "artis/io/video_source.h"
#include "artis/online/online_recognizer.h"

namespace artis::online {

struct OverlayOptions {
  /// Height of the camera and reference panels in pixels (frames are scaled
  /// to it keeping their aspect ratio).
  int panel_height = 240;
  /// Frames shown in the strip of recent matches.
  int history = 150;
  /// Height of the strip of recent matches in pixels.
  int strip_height = 90;
  /// Font scale of the text lines.
  double font_scale = 0.5;

  bool Check(std::string* why = nullptr) const;
};

/// Draws overlay pictures; keeps the last `history` estimates for the strip
/// (O(history) memory).
class OverlayRenderer {
 public:
  /// `actions`: the task's action list; `ref_labels`: the reference's
  /// segments; `reference_frames`: the reference's length (the strip's y
  /// range). Throws std::invalid_argument on bad options.
  OverlayRenderer(std::vector<std::string> actions,
                  io::RunLabels ref_labels,
                  int reference_frames,
                  const OverlayOptions& options = {});

  /// Adds `estimate` to the history and draws the picture (8-bit BGR; its
  /// size depends only on the frame's aspect ratio, the options and whether
  /// estimate.fixed_lag > 0, which adds one text line: constant over a run).
  /// `frame`: the camera frame (BGR or gray); `reference_frame`: the matched
  /// reference frame (may be empty).
  cv::Mat Render(const cv::Mat& frame,
                 const cv::Mat& reference_frame,
                 const Estimate& estimate);

  /// Forgets the history.
  void Reset();

  const OverlayOptions& options() const { return options_; }

 private:
  struct Sample {
    int frame;
    int ref_frame;
    int action_id;
    int ref_action_id;
  };
  void DrawStrip(cv::Mat* canvas, const cv::Rect& area) const;

  std::vector<std::string> actions_;
  io::RunLabels ref_labels_;
  std::vector<int> action_of_ref_frame_;
  int reference_frames_;
  OverlayOptions options_;
  std::deque<Sample> history_;
};

/// Frames of a reference video by index, streamed (see the header comment).
class ReferenceFrames {
 public:
  /// `spec`: anything io::VideoSource opens (not a camera). `cache`: frames
  /// kept. Throws IoError naming the source.
  explicit ReferenceFrames(std::string spec, int cache = 16);
  /// Frame `index` (BGR), or an empty Mat when index is out of range.
  cv::Mat Get(int index);

 private:
  std::string spec_;
  int cache_size_;
  std::unique_ptr<io::VideoSource> source_;
  int next_ = 0;  // index of the frame source_->Read() gives next
  std::list<std::pair<int, cv::Mat>> cache_;  // most recent first
  bool at_end_ = false;
};

}  // namespace artis::online
