#include "artis/hands/hand_crop_features.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "artis/deep/cnn_frame_features.h"
#include "artis/features/extractor.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/hands/tracked_frame_extractor.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::hands {
namespace {

class HandCropFrameExtractor : public internal::TrackedFrameExtractor {
 public:
  explicit HandCropFrameExtractor(const HandCropOptions& options)
      : TrackedFrameExtractor("cnn_hands", options.tracker),
        options_(options),
        cnn_(options.cnn),
        selector_(options) {}

  int dim() const override {
    return HandCropDimension(cnn_.dim(), options_.descriptor_flags);
  }
  std::string OptionsJson() const override {
    return HandCropOptionsToJson(options_);
  }

 protected:
  // The side image: the motion gray.
  void PrepareSide(const cv::Mat& frame, cv::Mat* side) const override {
    selector_.Prepare(frame, side);
  }
  void PushTracked(const cv::Mat& frame,
                   const std::vector<Hand>& hands,
                   const cv::Mat& side,
                   float* out) override {
    const std::array<int, 2> slot = AssignHandSlots(hands);
    HandCropSource source = HandCropSource::kFrame;
    const cv::Rect crop = selector_.Next(hands, frame.size(), side, &source);
    if (!options_.descriptor_flags) {
      cnn_.Extract(frame(crop).clone(), out);
      return;
    }
    out[0] = slot[0] >= 0 ? 1.0f : 0.0f;
    out[1] = slot[1] >= 0 ? 1.0f : 0.0f;
    out[2] = static_cast<float>(source) / 3.0f;
    cnn_.Extract(frame(crop).clone(), out + 3);
  }
  void ResetSide() override { selector_.Reset(); }

 private:
  HandCropOptions options_;
  deep::CnnFeatureExtractor cnn_;
  HandCropSelector selector_;
};

}  // namespace

bool HandCropOptions::Check(std::string* why) const {
  if (!tracker.Check(why)) return false;
  if (!cnn.Check(why)) return false;
  ARTIS_CHECK_OPTION_GT(box_scale, 0.0f);
  ARTIS_CHECK_OPTION_GE(min_side, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_side, 1.0f);
  ARTIS_CHECK_OPTION_GE(hold_frames, 0);
  ARTIS_CHECK_OPTION_GE(motion_width, 8);
  ARTIS_CHECK_OPTION_GE(motion_threshold, 0);
  ARTIS_CHECK_OPTION_LE(motion_threshold, 255);
  ARTIS_CHECK_OPTION_GE(min_motion_fraction, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_motion_fraction, 1.0f);
  ARTIS_CHECK_OPTION_GE(motion_quantile, 0.0f);
  ARTIS_CHECK_OPTION_LT(motion_quantile, 0.5f);
  return true;
}

cv::Rect SquareCrop(const cv::Rect& box, cv::Size frame, float min_side) {
  if (box.width <= 0 || box.height <= 0) return {};
  const int shorter = std::min(frame.width, frame.height);
  int side = std::max(box.width, box.height);
  side = std::max(side, static_cast<int>(std::lround(min_side * shorter)));
  side = std::min(side, shorter);
  // Centre (rounded down) of the box, then the square's corner, shifted
  // into the frame.
  const int cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  int x = cx - side / 2, y = cy - side / 2;
  x = std::clamp(x, 0, frame.width - side);
  y = std::clamp(y, 0, frame.height - side);
  return cv::Rect(x, y, side, side);
}

cv::Rect HandsUnionBox(const std::vector<Hand>& hands,
                       cv::Size frame_size,
                       float box_scale) {
  cv::Rect out;
  for (const Hand& h : hands) {
    const cv::Rect b = HandBox(h.crop, box_scale, frame_size);
    if (b.empty()) continue;
    out = out.empty() ? b : (out | b);
  }
  return out;
}

cv::Rect MotionBox(const cv::Mat& previous,
                   const cv::Mat& current,
                   int threshold,
                   float min_fraction,
                   float q) {
  if (previous.empty() || current.empty() ||
      previous.size() != current.size() || previous.type() != CV_8UC1 ||
      current.type() != CV_8UC1) {
    return {};
  }
  cv::Mat diff;
  cv::absdiff(previous, current, diff);
  std::vector<int> xs, ys;
  for (int y = 0; y < diff.rows; ++y) {
    const uchar* d = diff.ptr<uchar>(y);
    for (int x = 0; x < diff.cols; ++x) {
      if (d[x] > threshold) {
        xs.push_back(x);
        ys.push_back(y);
      }
    }
  }
  const double moving = static_cast<double>(xs.size());
  if (xs.empty() || moving < min_fraction * diff.total()) return {};
  auto quantile = [](std::vector<int>* v, double p) {
    const size_t k = std::min(
        v->size() - 1, static_cast<size_t>(std::floor(p * (v->size() - 1))));
    std::nth_element(v->begin(), v->begin() + k, v->end());
    return (*v)[k];
  };
  const int x0 = quantile(&xs, q), x1 = quantile(&xs, 1.0 - q);
  const int y0 = quantile(&ys, q), y1 = quantile(&ys, 1.0 - q);
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

HandCropSelector::HandCropSelector(const HandCropOptions& options)
    : options_((ThrowIfInvalid(options, "HandCropOptions"), options)) {}

void HandCropSelector::Prepare(const cv::Mat& frame, cv::Mat* gray) const {
  ARTIS_THROW_CHECK(gray != nullptr, "HandCropSelector::Prepare: gray is null");
  if (!options_.motion_fallback || frame.empty()) {
    gray->release();
    return;
  }
  cv::Mat g;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, g, cv::COLOR_BGR2GRAY);
  } else if (frame.channels() == 4) {
    cv::cvtColor(frame, g, cv::COLOR_BGRA2GRAY);
  } else {
    g = frame;
  }
  const int w = options_.motion_width;
  const int h =
      std::max(1,
               static_cast<int>(std::lround(static_cast<double>(w) *
                                            frame.rows / frame.cols)));
  cv::resize(g, *gray, cv::Size(w, h), 0, 0, cv::INTER_AREA);
}

cv::Rect HandCropSelector::Next(const std::vector<Hand>& hands,
                                cv::Size frame_size,
                                const cv::Mat& gray,
                                HandCropSource* source) {
  HandCropSource from = HandCropSource::kFrame;
  cv::Rect box = HandsUnionBox(hands, frame_size, options_.box_scale);
  if (!box.empty()) {
    from = HandCropSource::kHands;
    held_ = box;
    held_for_ = 0;
  } else if (!held_.empty() && held_for_ < options_.hold_frames) {
    from = HandCropSource::kHeld;
    box = held_;
    ++held_for_;
  } else if (options_.motion_fallback) {
    const cv::Rect m = MotionBox(previous_,
                                 gray,
                                 options_.motion_threshold,
                                 options_.min_motion_fraction,
                                 options_.motion_quantile);
    if (!m.empty()) {
      from = HandCropSource::kMotion;
      const double s = static_cast<double>(frame_size.width) / gray.cols;
      const double t = static_cast<double>(frame_size.height) / gray.rows;
      const int x0 = static_cast<int>(std::floor(m.x * s));
      const int y0 = static_cast<int>(std::floor(m.y * t));
      const int x1 = static_cast<int>(std::ceil((m.x + m.width) * s));
      const int y1 = static_cast<int>(std::ceil((m.y + m.height) * t));
      box = cv::Rect(x0, y0, x1 - x0, y1 - y0) &
            cv::Rect(0, 0, frame_size.width, frame_size.height);
    }
  }
  if (options_.motion_fallback && !gray.empty()) previous_ = gray.clone();
  cv::Rect crop = SquareCrop(box, frame_size, options_.min_side);
  if (crop.empty()) {
    from = HandCropSource::kFrame;
    crop = cv::Rect(0, 0, frame_size.width, frame_size.height);
  }
  if (source != nullptr) *source = from;
  return crop;
}

void HandCropSelector::Reset() {
  previous_.release();
  held_ = cv::Rect();
  held_for_ = 0;
}

HandCropOptions HandCropOptionsFromJson(const std::string& json) {
  HandCropOptions o;
  util::ApplyOptionsJsonText(json, &o, "cnn_hands options");
  ThrowIfInvalid(o, "cnn_hands options");
  return o;
}

std::string HandCropOptionsToJson(const HandCropOptions& o) {
  return util::OptionsToJson(o).dump();
}

void RegisterHandCropFeatures() {
  static std::once_flag once;
  std::call_once(once, [] {
    features::RegisterExtractor(
        "cnn_hands", [](const features::ExtractorOptions& options) {
          return std::make_unique<HandCropFrameExtractor>(
              HandCropOptionsFromJson(options.method_options_json));
        });
  });
}

}  // namespace artis::hands
