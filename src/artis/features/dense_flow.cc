#include "artis/features/dense_flow.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "artis/util/check.h"

namespace artis::features {

bool DenseFlowOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(width, 0);
  ARTIS_CHECK_OPTION_GE(height, 0);
  ARTIS_CHECK_OPTION_GT(pyr_scale, 0.0);
  ARTIS_CHECK_OPTION_LT(pyr_scale, 1.0);
  ARTIS_CHECK_OPTION_GE(levels, 1);
  ARTIS_CHECK_OPTION_GE(winsize, 1);
  ARTIS_CHECK_OPTION_GE(iterations, 1);
  ARTIS_CHECK_OPTION(poly_n == 5 || poly_n == 7, poly_n, "must be 5 or 7");
  ARTIS_CHECK_OPTION_GT(poly_sigma, 0.0);
  return true;
}

struct DenseFlow::Dis {
  cv::Ptr<cv::DISOpticalFlow> flow;
};

DenseFlow::DenseFlow(const DenseFlowOptions& options) : options_(options) {
  ThrowIfInvalid(options_, "DenseFlowOptions");
  if (options_.algorithm == FlowAlgorithm::kDis) {
    dis_ = std::make_unique<Dis>();
    int preset = cv::DISOpticalFlow::PRESET_FAST;
    if (options_.dis_preset == DisPreset::kUltrafast)
      preset = cv::DISOpticalFlow::PRESET_ULTRAFAST;
    if (options_.dis_preset == DisPreset::kMedium)
      preset = cv::DISOpticalFlow::PRESET_MEDIUM;
    dis_->flow = cv::DISOpticalFlow::create(preset);
  }
}

DenseFlow::~DenseFlow() = default;

cv::Size DenseFlow::WorkingSize(const cv::Size& input_size) const {
  ARTIS_THROW_CHECK(input_size.width > 0 && input_size.height > 0,
                    "DenseFlow: empty input size " << input_size);
  int w = options_.width;
  int h = options_.height;
  if (w == 0 && h == 0) return input_size;
  if (w == 0)
    w = std::max(
        1,
        static_cast<int>(std::lround(static_cast<double>(h) * input_size.width /
                                     input_size.height)));
  if (h == 0)
    h = std::max(
        1,
        static_cast<int>(std::lround(static_cast<double>(w) *
                                     input_size.height / input_size.width)));
  return {w, h};
}

void DenseFlow::Prepare(const cv::Mat& frame, cv::Mat* gray) const {
  ARTIS_THROW_CHECK(!frame.empty(), "DenseFlow: empty frame");
  ARTIS_THROW_CHECK(
      frame.depth() == CV_8U,
      "DenseFlow: frame must be 8-bit, got depth " << frame.depth());
  const cv::Size size = WorkingSize(frame.size());
  const cv::Mat* src = &frame;
  cv::Mat converted;
  if (frame.channels() != 1) {
    ARTIS_THROW_CHECK(frame.channels() == 3 || frame.channels() == 4,
                      "DenseFlow: frame must have 1, 3 or 4 channels, got "
                          << frame.channels());
    if (size == frame.size()) {
      cv::cvtColor(
          frame,
          *gray,
          frame.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      return;
    }
    // Resize first (fewer pixels to convert), then convert.
    thread_local cv::Mat small;
    cv::resize(frame, small, size, 0, 0, cv::INTER_AREA);
    cv::cvtColor(
        small,
        *gray,
        frame.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    return;
  }
  if (size == src->size()) {
    src->copyTo(*gray);
  } else {
    cv::resize(*src, *gray, size, 0, 0, cv::INTER_AREA);
  }
}

void DenseFlow::ComputeFlow(const cv::Mat& gray) {
  if (options_.algorithm == FlowAlgorithm::kFarneback) {
    // OPTFLOW_USE_INITIAL_FLOW is not used: each pair is estimated afresh.
    cv::calcOpticalFlowFarneback(
        prev_,
        gray,
        flow_,
        options_.pyr_scale,
        options_.levels,
        options_.winsize,
        options_.iterations,
        options_.poly_n,
        options_.poly_sigma,
        options_.gaussian_window ? cv::OPTFLOW_FARNEBACK_GAUSSIAN : 0);
  } else {
    dis_->flow->calc(prev_, gray, flow_);
  }
}

bool DenseFlow::PushPrepared(const cv::Mat& gray,
                             int input_width,
                             const cv::Size& grid,
                             cv::Mat* out) {
  ARTIS_THROW_CHECK(out != nullptr, "DenseFlow: out is null");
  ARTIS_THROW_CHECK(gray.type() == CV_8UC1 && !gray.empty(),
                    "DenseFlow: prepared frame must be non-empty CV_8UC1");
  ARTIS_THROW_CHECK(grid.width > 0 && grid.height > 0,
                    "DenseFlow: empty grid " << grid);
  ARTIS_THROW_CHECK_GT(input_width, 0);
  out->create(grid, CV_32FC1);
  if (!has_prev_ || prev_.size() != gray.size()) {
    gray.copyTo(prev_);
    has_prev_ = true;
    out->setTo(0.0f);
    return false;
  }
  ComputeFlow(gray);
  magnitude_.create(flow_.size(), CV_32FC1);
  const float scale =
      options_.magnitude_in_source_pixels
          ? static_cast<float>(input_width) / static_cast<float>(gray.cols)
          : 1.0f;
  for (int r = 0; r < flow_.rows; ++r) {
    const float* f = flow_.ptr<float>(r);
    float* m = magnitude_.ptr<float>(r);
    for (int c = 0; c < flow_.cols; ++c) {
      m[c] =
          scale * std::sqrt(f[2 * c] * f[2 * c] + f[2 * c + 1] * f[2 * c + 1]);
    }
  }
  cv::resize(
      magnitude_,
      *out,
      grid,
      0,
      0,
      options_.resize == GridResize::kArea ? cv::INTER_AREA : cv::INTER_LINEAR);
  gray.copyTo(prev_);
  return true;
}

bool DenseFlow::PushPreparedFlow(const cv::Mat& gray) {
  ARTIS_THROW_CHECK(gray.type() == CV_8UC1 && !gray.empty(),
                    "DenseFlow: prepared frame must be non-empty CV_8UC1");
  if (!has_prev_ || prev_.size() != gray.size()) {
    gray.copyTo(prev_);
    has_prev_ = true;
    flow_.release();
    return false;
  }
  ComputeFlow(gray);
  gray.copyTo(prev_);
  return true;
}

bool DenseFlow::Push(const cv::Mat& frame, const cv::Size& grid, cv::Mat* out) {
  Prepare(frame, &push_gray_);
  return PushPrepared(push_gray_, frame.cols, grid, out);
}

void DenseFlow::Reset() { has_prev_ = false; }

}  // namespace artis::features
