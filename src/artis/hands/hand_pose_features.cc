#include "artis/hands/hand_pose_features.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "artis/features/extractor.h"
#include "artis/hands/hand_crop_features.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::hands {
namespace {

constexpr float kPi = 3.14159265358979323846f;

float WrapAngle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

float HandAngle(const std::array<cv::Point3f, 21>& l) {
  return std::atan2(l[9].y - l[0].y, l[9].x - l[0].x);
}

float HandSize(const std::array<cv::Point3f, 21>& l) {
  return std::hypot(l[9].x - l[0].x, l[9].y - l[0].y);
}

class HandFrameFeatureExtractor : public features::FrameFeatureExtractor {
 public:
  explicit HandFrameFeatureExtractor(const HandFeatureOptions& options)
      : options_(options),
        tracker_(options.tracker),
        pose_(options.pose, options.frame_stride) {}

  int dim() const override { return kHandPoseDim; }
  std::string method() const override { return "hands"; }
  // Left slot, right slot, the pair block: each all zero without its hands.
  std::vector<int> MissingBlocks() const override {
    return {kSlotDim, kSlotDim, kPairDim};
  }
  std::string OptionsJson() const override {
    return HandOptionsToJson(options_);
  }
  void PushPrepared(const features::PreparedFrame& prepared,
                    float* out) override {
    ARTIS_THROW_CHECK(prepared.images.size() == 1,
                      "hands: PushPrepared needs a frame from Prepare()");
    const cv::Mat& frame = prepared.images[0];
    // frame_stride: the tracker on frames 0, k, 2k, ...; the last descriptor
    // held in between.
    const int stride = options_.frame_stride;
    if (stride > 1 && frame_ % stride != 0) {
      std::copy(held_.begin(), held_.end(), out);
    } else {
      pose_.Push(tracker_.Track(frame), frame.size(), out);
      if (stride > 1) held_.assign(out, out + kHandPoseDim);
    }
    ++frame_;
  }
  void Reset() override {
    tracker_.Reset();
    pose_.Reset();
    frame_ = 0;
  }

 private:
  HandFeatureOptions options_;
  HandTracker tracker_;
  HandPoseDescriptor pose_;
  int64_t frame_ = 0;        // frames pushed since Reset()
  std::vector<float> held_;  // the last computed descriptor (frame_stride)
};

}  // namespace

bool HandPoseOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(velocity_window, 1);
  return true;
}

bool HandFeatureOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(frame_stride, 1);
  return tracker.Check(why) && pose.Check(why);
}

void NormalisedHandPose(const std::array<cv::Point3f, 21>& l, float* out) {
  const float size = HandSize(l);
  const float angle = HandAngle(l);
  // Rotate the wrist -> landmark 9 direction onto -y.
  const float rot = -kPi / 2 - angle;
  const float c = std::cos(rot), s = std::sin(rot);
  const float inv = size > 0 ? 1.0f / size : 0.0f;
  for (int i = 1; i < 21; ++i) {
    const float dx = l[i].x - l[0].x, dy = l[i].y - l[0].y;
    out[2 * (i - 1)] = (c * dx - s * dy) * inv;
    out[2 * (i - 1) + 1] = (s * dx + c * dy) * inv;
  }
  float* angles = out + 40;
  for (int f = 0; f < 5; ++f) {
    const int chain[5] = {0, 4 * f + 1, 4 * f + 2, 4 * f + 3, 4 * f + 4};
    for (int j = 0; j < 3; ++j) {
      const cv::Point3f u = l[chain[j + 1]] - l[chain[j]];
      const cv::Point3f v = l[chain[j + 2]] - l[chain[j + 1]];
      const double nu = cv::norm(u), nv = cv::norm(v);
      float a = 0.0f;
      if (nu > 0 && nv > 0) {
        const double cosine = std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0);
        a = static_cast<float>(std::acos(cosine));
      }
      angles[3 * f + j] = a;
    }
  }
}

std::array<int, 2> AssignHandSlots(const std::vector<Hand>& hands) {
  std::array<int, 2> slot{-1, -1};
  // Most confident first: |handedness - 0.5| large.
  std::vector<int> order(hands.size());
  for (size_t i = 0; i < hands.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(hands[a].handedness - 0.5f) >
           std::abs(hands[b].handedness - 0.5f);
  });
  for (int i : order) {
    const int want = hands[i].right ? 1 : 0;
    if (slot[want] < 0) {
      slot[want] = i;
    } else if (slot[1 - want] < 0) {
      slot[1 - want] = i;
    }
  }
  return slot;
}

HandPoseDescriptor::HandPoseDescriptor(const HandPoseOptions& options,
                                       int frames_per_push)
    : options_(options), frames_per_push_(frames_per_push) {
  ThrowIfInvalid(options_, "HandPoseOptions");
  ARTIS_THROW_CHECK(frames_per_push_ >= 1,
                    "HandPoseDescriptor: frames_per_push must be >= 1, is "
                        << frames_per_push_);
  window_pushes_ =
      (options_.velocity_window + frames_per_push_ - 1) / frames_per_push_;
}

void HandPoseDescriptor::Reset() { history_.clear(); }

void HandPoseDescriptor::Push(const std::vector<Hand>& hands,
                              cv::Size image,
                              float* out) {
  std::fill(out, out + kHandPoseDim, 0.0f);
  const std::array<int, 2> slot = AssignHandSlots(hands);
  const float iw = static_cast<float>(std::max(image.width, 1));
  std::array<SlotState, 2> state{};
  const std::array<SlotState, 2>* past =
      static_cast<int>(history_.size()) >= window_pushes_
          ? &history_[history_.size() - window_pushes_]
          : nullptr;
  for (int s = 0; s < 2; ++s) {
    if (slot[s] < 0) continue;
    const auto& l = hands[slot[s]].landmarks;
    float* o = out + s * kSlotDim;
    o[0] = 1.0f;
    NormalisedHandPose(l, o + 1);
    const float angle = HandAngle(l);
    o[56] = std::cos(angle);
    o[57] = std::sin(angle);
    o[58] = l[0].x / iw;
    o[59] = l[0].y / iw;
    o[60] = std::log(std::max(HandSize(l), 1e-3f) / iw);
    state[s] = {true, o[58], o[59], angle};
    if (past != nullptr && (*past)[s].present) {
      // Video frames the window spans (velocity_window with stride 1).
      const float w = static_cast<float>(window_pushes_ * frames_per_push_);
      o[61] = (state[s].x - (*past)[s].x) / w;
      o[62] = (state[s].y - (*past)[s].y) / w;
      o[63] = WrapAngle(state[s].angle - (*past)[s].angle) / w;
    }
  }
  if (slot[0] >= 0 && slot[1] >= 0) {
    const auto& a = hands[slot[0]].landmarks;
    const auto& b = hands[slot[1]].landmarks;
    const float unit = std::max(0.5f * (HandSize(a) + HandSize(b)), 1e-3f);
    float* p = out + 2 * kSlotDim;
    p[0] = 1.0f;
    p[1] = (b[0].x - a[0].x) / unit;
    p[2] = (b[0].y - a[0].y) / unit;
    p[3] = std::hypot(p[1], p[2]);
    const float d = WrapAngle(HandAngle(b) - HandAngle(a));
    p[4] = std::cos(d);
    p[5] = std::sin(d);
  }
  history_.push_back(state);
  while (static_cast<int>(history_.size()) > window_pushes_) {
    history_.pop_front();
  }
}

void ApplyHandOptionsJson(const std::string& json,
                          HandFeatureOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr,
                    "ApplyHandOptionsJson: options is null");
  // By the description (HandFeatureOptions::Visit): an unknown key names
  // the nearest one.
  util::ApplyOptionsJsonText(json, options, "hands options");
}

std::string HandOptionsToJson(const HandFeatureOptions& o) {
  return util::OptionsToJson(o).dump();
}

void RegisterHandFrameFeatures() {
  static std::once_flag once;
  std::call_once(once, [] {
    features::RegisterExtractor(
        "hands", [](const features::ExtractorOptions& options) {
          HandFeatureOptions o;
          ApplyHandOptionsJson(options.method_options_json, &o);
          ThrowIfInvalid(o, "hands options");
          return std::make_unique<HandFrameFeatureExtractor>(o);
        });
    features::RegisterMissingBlocks("hands");
    // HOF/MBH in the hand regions (hand_motion_features.h).
    RegisterHandMotionFeatures();
    // CNN features of the hand region (hand_crop_features.h).
    RegisterHandCropFeatures();
  });
}

}  // namespace artis::hands
