#include "artis/hands/hand_motion_features.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "artis/features/extractor.h"
#include "artis/features/hofmbh_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/hands/tracked_frame_extractor.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::hands {
namespace {

features::HofMbhOptions InnerMotionOptions(const HandMotionOptions& o) {
  features::HofMbhOptions m = o.motion;
  m.num_regions = (o.whole_frame ? 1 : 0) + 2;
  return m;
}

class HandMotionFrameExtractor : public internal::TrackedFrameExtractor {
 public:
  explicit HandMotionFrameExtractor(const HandMotionOptions& options)
      : TrackedFrameExtractor("hofmbh_hands", options.tracker),
        options_(options),
        descriptor_(options) {}

  int dim() const override { return descriptor_.dim(); }
  std::string OptionsJson() const override {
    return HandMotionOptionsToJson(options_);
  }
  // [whole frame,] left slot, right slot (presence + histograms, all zero
  // without the hand).
  std::vector<int> MissingBlocks() const override {
    const int r = features::MotionRegionDimension(options_.motion.histograms);
    std::vector<int> out;
    if (options_.whole_frame) out.push_back(r);
    out.push_back(1 + r);
    out.push_back(1 + r);
    return out;
  }

 protected:
  // The side image: the flow's gray.
  void PrepareSide(const cv::Mat& frame, cv::Mat* side) const override {
    descriptor_.Prepare(frame, side);
  }
  void PushTracked(const cv::Mat& frame,
                   const std::vector<Hand>& hands,
                   const cv::Mat& side,
                   float* out) override {
    descriptor_.PushPrepared(side, frame.size(), hands, out);
  }
  void ResetSide() override { descriptor_.Reset(); }

 private:
  HandMotionOptions options_;
  HandMotionDescriptor descriptor_;
};

}  // namespace

bool HandMotionOptions::Check(std::string* why) const {
  if (!tracker.Check(why)) return false;
  if (!motion.Check(why)) return false;
  ARTIS_CHECK_OPTION_EQ(motion.num_regions, 1);
  ARTIS_CHECK_OPTION_GT(box_scale, 0.0f);
  return true;
}

int HandMotionDimension(const HandMotionOptions& o) {
  const int r = features::MotionRegionDimension(o.motion.histograms);
  return (o.whole_frame ? r : 0) + 2 * (1 + r);
}

cv::Rect HandBox(const cv::RotatedRect& crop, float scale, cv::Size frame) {
  const cv::RotatedRect scaled(
      crop.center,
      cv::Size2f(crop.size.width * scale, crop.size.height * scale),
      crop.angle);
  cv::Point2f p[4];
  scaled.points(p);
  float x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
  for (int i = 1; i < 4; ++i) {
    x0 = std::min(x0, p[i].x);
    x1 = std::max(x1, p[i].x);
    y0 = std::min(y0, p[i].y);
    y1 = std::max(y1, p[i].y);
  }
  const int ix0 = static_cast<int>(std::floor(x0));
  const int iy0 = static_cast<int>(std::floor(y0));
  const int ix1 = static_cast<int>(std::ceil(x1));
  const int iy1 = static_cast<int>(std::ceil(y1));
  return cv::Rect(ix0, iy0, ix1 - ix0, iy1 - iy0) &
         cv::Rect(0, 0, frame.width, frame.height);
}

HandMotionDescriptor::HandMotionDescriptor(const HandMotionOptions& options)
    : options_((ThrowIfInvalid(options, "HandMotionOptions"), options)),
      motion_(InnerMotionOptions(options)) {}

int HandMotionDescriptor::dim() const { return HandMotionDimension(options_); }

void HandMotionDescriptor::Prepare(const cv::Mat& frame, cv::Mat* gray) const {
  motion_.Prepare(frame, gray);
}

std::array<cv::Rect, 2> HandMotionDescriptor::SlotBoxes(
    const std::vector<Hand>& hands,
    cv::Size frame_size,
    std::array<bool, 2>* present) const {
  const std::array<int, 2> slot = AssignHandSlots(hands);
  std::array<cv::Rect, 2> boxes;
  for (int s = 0; s < 2; ++s) {
    (*present)[s] = slot[s] >= 0;
    if ((*present)[s])
      boxes[s] = HandBox(hands[slot[s]].crop, options_.box_scale, frame_size);
  }
  return boxes;
}

void HandMotionDescriptor::PushPrepared(const cv::Mat& gray,
                                        cv::Size frame_size,
                                        const std::vector<Hand>& hands,
                                        float* out) {
  std::array<bool, 2> present;
  const std::array<cv::Rect, 2> boxes = SlotBoxes(hands, frame_size, &present);
  std::vector<cv::Rect> regions;
  if (options_.whole_frame)
    regions.emplace_back(0, 0, frame_size.width, frame_size.height);
  regions.push_back(boxes[0]);
  regions.push_back(boxes[1]);
  scratch_.resize(motion_.dim());
  motion_.PushPrepared(gray, frame_size, &regions, scratch_.data());
  Assemble(present, out);
}

void HandMotionDescriptor::PushFlow(const cv::Mat& flow,
                                    cv::Size frame_size,
                                    const std::vector<Hand>& hands,
                                    float* out) {
  std::array<bool, 2> present;
  const std::array<cv::Rect, 2> boxes = SlotBoxes(hands, frame_size, &present);
  std::vector<cv::Rect> regions;
  if (!flow.empty()) {
    if (options_.whole_frame) regions.emplace_back(0, 0, flow.cols, flow.rows);
    for (const cv::Rect& b : boxes)
      regions.push_back(features::ScaleRectToFlow(b, frame_size, flow.size()) &
                        cv::Rect(0, 0, flow.cols, flow.rows));
  }
  scratch_.resize(motion_.dim());
  motion_.PushFlow(flow, &regions, scratch_.data());
  Assemble(present, out);
}

void HandMotionDescriptor::Assemble(const std::array<bool, 2>& present,
                                    float* out) const {
  const int r = features::MotionRegionDimension(options_.motion.histograms);
  const float* in = scratch_.data();
  if (options_.whole_frame) {
    std::copy(in, in + r, out);
    in += r;
    out += r;
  }
  for (int s = 0; s < 2; ++s) {
    float* o = out + s * (1 + r);
    o[0] = present[s] ? 1.0f : 0.0f;
    if (present[s]) {
      std::copy(in + s * r, in + (s + 1) * r, o + 1);
    } else {
      std::fill(o + 1, o + 1 + r, 0.0f);
    }
  }
}

void HandMotionDescriptor::Reset() { motion_.Reset(); }

HandMotionOptions HandMotionOptionsFromJson(const std::string& json) {
  HandMotionOptions o;
  util::ApplyOptionsJsonText(json, &o, "hofmbh_hands options");
  ThrowIfInvalid(o, "hofmbh_hands options");
  return o;
}

std::string HandMotionOptionsToJson(const HandMotionOptions& o) {
  return util::OptionsToJson(o).dump();
}

void RegisterHandMotionFeatures() {
  static std::once_flag once;
  std::call_once(once, [] {
    features::RegisterExtractor(
        "hofmbh_hands", [](const features::ExtractorOptions& options) {
          return std::make_unique<HandMotionFrameExtractor>(
              HandMotionOptionsFromJson(options.method_options_json));
        });
    features::RegisterMissingBlocks("hofmbh_hands");
  });
}

}  // namespace artis::hands
