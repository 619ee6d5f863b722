#pragma once

// Hand-pose frame features (frame-feature method "hands"): a fixed-size
// descriptor per frame from the hands of HandTracker (hand_tracker.h).
//
// Two slots, left and right (from handedness; when both hands claim the same
// side, the less sure one takes the other slot). Per slot (kSlotDim = 64):
//   [0]      present (1) or no hand (0); every other value of an empty slot is
//   0 [1, 41)  landmarks 1..20, x and y, normalised: wrist at the origin, the
//            wrist -> middle-finger MCP (landmark 9) vector rotated onto -y
//            (up) and scaled to length 1
//   [41, 56) 15 joint angles in radians (0 = straight): per finger (thumb,
//            index, middle, ring, pinky) the angles between consecutive
//            bones at its three joints (thumb: 1, 2, 3; others: MCP, PIP, DIP),
//            in 3-D with the model's z
//   [56, 58) hand orientation in the image: cos and sin of the angle of the
//            wrist -> landmark 9 vector
//   [58, 60) wrist position / image width (x and y)
//   [60]     log(hand size / image width), hand size = |wrist -> landmark 9|
//   [61, 64) velocity over velocity_window frames (backward difference per
//            frame): wrist x and y in image widths, orientation in radians;
//            0 when the hand was absent velocity_window frames ago
// then the two hands' relative pose (kPairDim = 6): both present (0/1), the
// right wrist minus the left wrist in units of the mean hand size (x, y),
// their distance in the same unit, cos and sin of the orientation difference
// (right minus left). 0 unless both are present. dim() = 2 * 64 + 6 = 134.

#include <array>
#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/hands/hand_tracker.h"
#include "artis/util/options_access.h"

namespace artis::hands {

inline constexpr int kSlotDim = 64;
inline constexpr int kPairDim = 6;
inline constexpr int kHandPoseDim = 2 * kSlotDim + kPairDim;

struct HandPoseOptions {
  /// Frames between the two samples of a velocity (backward difference).
  int velocity_window = 2;

  bool Check(std::string* why = nullptr) const;
};

/// The per-slot pose values of one hand that do not depend on other frames:
/// normalised landmarks (40), joint angles (15). Writes 55 floats.
void NormalisedHandPose(const std::array<cv::Point3f, 21>& landmarks,
                        float* out);

/// Assigns hands to the slots {left, right}: index into `hands` or -1.
std::array<int, 2> AssignHandSlots(const std::vector<Hand>& hands);

/// Streaming descriptor: call Push() once per frame with that frame's hands.
class HandPoseDescriptor {
 public:
  /// frames_per_push: video frames between two Push() calls (the hands
  /// method's frame_stride); the velocity window then spans
  /// ceil(velocity_window / frames_per_push) pushes and velocities stay per
  /// video frame.
  explicit HandPoseDescriptor(const HandPoseOptions& options = {},
                              int frames_per_push = 1);
  /// Writes kHandPoseDim floats.
  void Push(const std::vector<Hand>& hands, cv::Size image, float* out);
  void Reset();

 private:
  struct SlotState {
    bool present = false;
    float x = 0, y = 0, angle = 0;
  };
  HandPoseOptions options_;
  int frames_per_push_ = 1;
  int window_pushes_ = 1;  // pushes the velocity window spans
  std::deque<std::array<SlotState, 2>> history_;
};

struct HandFeatureOptions {
  HandTrackerOptions tracker;
  HandPoseOptions pose;
  /// Runs the hand tracker on frames 0, k, 2k, ... of a sequence (k =
  /// frame_stride) and repeats the last descriptor on the frames in between:
  /// causal, k times less hand work; tracking then bridges k frames. 1 =
  /// every frame (the default). A departure for speed, like the cnn method's
  /// frame_stride (docs/HANDS.md, "Speed").
  int frame_stride = 1;

  bool Check(std::string* why = nullptr) const;

  /// The one description of the "hands" method's options, flat names as in
  /// a feature file's `options` (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Nested("", &HandFeatureOptions::tracker);
    v.Field("velocity_window",
            util::Member(&HandFeatureOptions::pose,
                         &HandPoseOptions::velocity_window),
            "frames between the two samples of a velocity");
    v.Field("frame_stride",
            &HandFeatureOptions::frame_stride,
            "hand tracker on every k-th frame, the last descriptor held in "
            "between (1 = every frame)");
  }
};

/// Reads the "hands" method options (flat JSON: the tracker's keys,
/// HandTrackerOptions::Visit, and velocity_window); throws on unknown keys.
void ApplyHandOptionsJson(const std::string& json, HandFeatureOptions* options);
std::string HandOptionsToJson(const HandFeatureOptions& options);

/// Registers the frame-feature methods "hands", "hofmbh_hands"
/// (hand_motion_features.h) and "cnn_hands" (hand_crop_features.h) with
/// features::RegisterExtractor. Idempotent.
void RegisterHandFrameFeatures();

}  // namespace artis::hands
