#pragma once

// CNN features of the region around the hands (frame-feature method
// "cnn_hands", docs/HANDS.md "Hand-region CNN features"): per frame, the
// hand tracker (hand_tracker.h) gives the hands; the crop is the union of
// their boxes (HandBox of each hand's crop), squared on its long side; where
// no hand is found the last hands' crop is held for hold_frames frames, then
// the region that moved (frame difference) is taken, then the whole frame.
// The crop goes through the embedded CNN (deep/cnn_features.h,
// EfficientNet-Lite0's 1280-d pool by default).
//
// Layout: [0] a left hand, [1] a right hand found in this frame (1 / 0;
// AssignHandSlots), [2] where the crop came from (HandCropSource / 3), then
// the CNN feature of the crop (1280 floats by default): dim() = 3 + CNN dim.
// With descriptor_flags false the three flag values are left out: the CNN
// feature of the crop alone, dim() = CNN dim.
//
// Streams: holds the previous frame's small gray image (for the motion
// region) and the last hands' crop box, never a video's frames.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/hands/hand_tracker.h"

namespace artis::hands {

/// Where a frame's crop came from.
enum class HandCropSource { kHands = 0, kHeld = 1, kMotion = 2, kFrame = 3 };

struct HandCropOptions {
  /// The tracker (MediaPipe's defaults; palm_tiles 1).
  HandTrackerOptions tracker;
  /// The CNN (the "cnn" method's defaults: EfficientNet-Lite0, pool).
  deep::CnnFeatureOptions cnn;
  /// Scale of each hand's crop about its centre before its box joins the
  /// union (HandBox). 1 = MediaPipe's crop (the hand with a margin of about
  /// its own size).
  float box_scale = 1.0f;
  /// The square crop's side is at least this fraction of the frame's
  /// shorter side (a far hand is not blown up from a few pixels).
  float min_side = 0.25f;
  /// Frames a lost hands' crop is held before the motion region is used (0 =
  /// never held).
  int hold_frames = 15;
  /// Use the region that moved where no hand is found (and none is held);
  /// false: the whole frame.
  bool motion_fallback = true;
  /// Width of the gray image the motion is measured on (height by the
  /// frame's aspect).
  int motion_width = 160;
  /// Absolute gray difference (0-255) of a moving pixel between two frames.
  int motion_threshold = 15;
  /// The motion region needs at least this fraction of moving pixels, else
  /// the whole frame is the crop.
  float min_motion_fraction = 0.002f;
  /// The motion region: the quantiles (motion_quantile, 1 - motion_quantile)
  /// of the moving pixels' x and y.
  float motion_quantile = 0.05f;
  /// The descriptor starts with the three flag values (left, right, crop
  /// source / 3; the default layout); false: the crop's CNN feature alone
  /// (as a `stack` block beside cnn + hofmbh, the flags' 0 / 1 steps weigh
  /// like a second descriptor, docs/HANDS.md).
  bool descriptor_flags = true;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h): the
  /// tracker's keys flat (as in the "hands" method), the CNN's under "cnn"
  /// (both have a "threads").
  template <class V>
  static void Visit(V& v) {
    using T = HandCropOptions;
    v.Nested("", &T::tracker);
    v.Nested("cnn", &T::cnn);
    v.Field("box_scale",
            &T::box_scale,
            "scale of each hand's crop about its centre before the union (1 "
            "= MediaPipe's crop)");
    v.Field("min_side",
            &T::min_side,
            "the square crop's side: at least this fraction of the frame's "
            "shorter side");
    v.Field("hold_frames",
            &T::hold_frames,
            "frames a lost hands' crop is held before the motion region (0 = "
            "never)");
    v.Field("motion_fallback",
            &T::motion_fallback,
            "the region that moved where no hand is found (false: the whole "
            "frame)");
    v.Field("motion_width",
            &T::motion_width,
            "width of the gray image the motion is measured on");
    v.Field("motion_threshold",
            &T::motion_threshold,
            "gray difference (0-255) of a moving pixel");
    v.Field("min_motion_fraction",
            &T::min_motion_fraction,
            "fraction of moving pixels the motion region needs (else the "
            "whole frame)");
    v.Field("motion_quantile",
            &T::motion_quantile,
            "the motion region: quantiles (q, 1 - q) of the moving pixels' x "
            "and y");
    v.Field("descriptor_flags",
            &T::descriptor_flags,
            "the descriptor starts with the 3 flags (left, right, crop "
            "source / 3); false: the crop's CNN feature alone");
  }
};

/// Floats of the descriptor for a CNN of `cnn_dim` floats (with the three
/// flag values or without, HandCropOptions::descriptor_flags).
inline int HandCropDimension(int cnn_dim, bool flags = true) {
  return (flags ? 3 : 0) + cnn_dim;
}

/// The square crop (pixels, inside the frame) around `box`: centred on it,
/// side = max(box's long side, min_side * shorter frame side), at most the
/// shorter frame side, shifted to lie inside the frame. Empty box -> empty.
cv::Rect SquareCrop(const cv::Rect& box, cv::Size frame_size, float min_side);

/// The union of the hands' boxes (HandBox(crop, box_scale, frame_size));
/// empty when there is no hand.
cv::Rect HandsUnionBox(const std::vector<Hand>& hands,
                       cv::Size frame_size,
                       float box_scale);

/// The region that moved between two gray images of the same size (pixels
/// of those images): the quantiles (q, 1 - q) of the x and y of the pixels
/// whose absolute difference exceeds `threshold`; empty when fewer than
/// min_fraction of the pixels moved.
cv::Rect MotionBox(const cv::Mat& previous,
                   const cv::Mat& current,
                   int threshold,
                   float min_fraction,
                   float q);

/// Chooses each frame's crop from its hands (the streaming core of
/// "cnn_hands", without tracker and CNN).
class HandCropSelector {
 public:
  explicit HandCropSelector(const HandCropOptions& options = {});
  /// The small gray image of a frame the motion is measured on.
  void Prepare(const cv::Mat& frame, cv::Mat* gray) const;
  /// The next frame's crop (pixels of a frame of `frame_size`) from its
  /// hands and its Prepare()d gray image (may be empty without
  /// motion_fallback).
  cv::Rect Next(const std::vector<Hand>& hands,
                cv::Size frame_size,
                const cv::Mat& gray,
                HandCropSource* source);
  void Reset();

 private:
  HandCropOptions options_;
  cv::Mat previous_;
  cv::Rect held_;
  int held_for_ = 0;
};

/// Reads the "cnn_hands" options (HandCropOptions::Visit): a JSON object
/// with the tracker's keys of the "hands" method (palm_model,
/// landmark_model, max_num_hands, ...), the "cnn" method's keys under "cnn"
/// ({"cnn": {"output_layer": ...}} or "cnn.output_layer") and box_scale,
/// min_side, hold_frames, motion_fallback, motion_width, motion_threshold,
/// min_motion_fraction, motion_quantile, descriptor_flags. Throws
/// std::invalid_argument on unknown keys (naming the nearest) and bad values.
HandCropOptions HandCropOptionsFromJson(const std::string& json);
std::string HandCropOptionsToJson(const HandCropOptions& options);

/// Registers the frame-feature method "cnn_hands" with
/// features::RegisterExtractor (RegisterHandFrameFeatures() calls it).
/// Idempotent.
void RegisterHandCropFeatures();

}  // namespace artis::hands
