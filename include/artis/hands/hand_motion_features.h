#pragma once

// HOF/MBH in the hand regions (frame-feature method "hofmbh_hands"; issue 15
// item 3): per frame, HandTracker (hand_tracker.h; palm detection only when a
// track is lost) gives each hand's rotated crop; its axis-aligned bounding
// box (optionally scaled about its centre, clipped to the frame) is mapped to
// the flow's pixels (features::ScaleRectToFlow: the flow runs at a reduced
// width, 320 px by default) and HOF + MBHx + MBHy
// (features/motion_histograms.h, IDT's defaults: 2 x 2 cells x 3 trailing
// temporal cells of 5 frame pairs, RootSIFT per region) are computed inside it.
// One flow per frame serves all regions.
//
// Layout (R = features::MotionRegionDimension(motion.histograms), 300 by
// default):
//   [0, R)           the whole-frame grid descriptor (the "hofmbh" method's),
//                    only when whole_frame is true
//   then two slots, left and right (hands::AssignHandSlots), 1 + R each:
//   [0]              present (1) or no hand in this frame (0)
//   [1, 1 + R)       HOF/MBH of the hand box (the temporal cells sum the
//                    slot's boxes of the earlier frames); all 0 when absent
// dim() = 2 * (1 + R) (+ R with whole_frame) = 602 by default.

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/features/motion_histograms.h"
#include "artis/hands/hand_tracker.h"

namespace artis::hands {

struct HandMotionOptions {
  HandTrackerOptions tracker;
  /// Flow and histograms: the "hofmbh" method's defaults (num_regions is set
  /// internally and must stay 1 here).
  features::HofMbhOptions motion;
  /// Prepend the whole-frame grid descriptor (shares the flow; cheaper than
  /// stacking "hofmbh" beside this method, which computes the flow twice).
  /// Default false: the method describes the hands only.
  bool whole_frame = false;
  /// Scale of the hand crop about its centre before its axis-aligned box is
  /// taken. 1 = MediaPipe's crop itself (the landmarks' rotated box x 2.0,
  /// i.e. the hand with a margin of about its own size).
  float box_scale = 1.0f;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h), flat: the
  /// tracker's keys (as in the "hands" method), the "hofmbh" method's keys
  /// (num_regions must stay 1), whole_frame and box_scale.
  template <class V>
  static void Visit(V& v) {
    v.Nested("", &HandMotionOptions::tracker);
    v.Nested("", &HandMotionOptions::motion);
    v.Field("whole_frame",
            &HandMotionOptions::whole_frame,
            "prepend the whole-frame grid descriptor (shares the flow)");
    v.Field("box_scale",
            &HandMotionOptions::box_scale,
            "scale of the hand crop about its centre before its box is taken "
            "(1 = MediaPipe's crop)");
  }
};

/// Floats of the descriptor.
int HandMotionDimension(const HandMotionOptions& options);

/// The axis-aligned box (pixels of a frame of `frame_size`) of a rotated crop
/// scaled by `scale` about its centre: [floor(min), ceil(max)) of its corners
/// in x and y, clipped to the frame (possibly empty).
cv::Rect HandBox(const cv::RotatedRect& crop, float scale, cv::Size frame_size);

/// Streaming descriptor from the flow and each frame's hands (no tracker):
/// the testable core of the "hofmbh_hands" method. Not thread-safe; Prepare()
/// is.
class HandMotionDescriptor {
 public:
  explicit HandMotionDescriptor(const HandMotionOptions& options = {});

  int dim() const;
  /// Gray at the flow's working size.
  void Prepare(const cv::Mat& frame, cv::Mat* gray) const;
  /// The next prepared gray frame with the hands of that frame (crops in
  /// pixels of the decoded frame, of `frame_size`). Writes dim() floats.
  void PushPrepared(const cv::Mat& gray,
                    cv::Size frame_size,
                    const std::vector<Hand>& hands,
                    float* out);
  /// The same on a given flow (CV_32FC2 at its own size; empty = no flow
  /// yet, as on a video's first frame).
  void PushFlow(const cv::Mat& flow,
                cv::Size frame_size,
                const std::vector<Hand>& hands,
                float* out);
  void Reset();

 private:
  void Assemble(const std::array<bool, 2>& present, float* out) const;
  std::array<cv::Rect, 2> SlotBoxes(const std::vector<Hand>& hands,
                                    cv::Size frame_size,
                                    std::array<bool, 2>* present) const;

  HandMotionOptions options_;
  features::HofMbhExtractor motion_;
  std::vector<float> scratch_;
};

/// Reads the "hofmbh_hands" options (HandMotionOptions::Visit): a flat JSON
/// object with the tracker's keys of the "hands" method, the "hofmbh"
/// method's keys (num_regions must be 1) and whole_frame, box_scale. Throws
/// std::invalid_argument on unknown keys (naming the nearest) and bad values.
HandMotionOptions HandMotionOptionsFromJson(const std::string& json);
std::string HandMotionOptionsToJson(const HandMotionOptions& options);

/// Registers the frame-feature method "hofmbh_hands" with
/// features::RegisterExtractor (RegisterHandFrameFeatures() calls it).
/// Idempotent.
void RegisterHandMotionFeatures();

}  // namespace artis::hands
