// An FHDOF descriptor worked by hand on a tiny image.
//
// The scene: a 192 x 96 window onto a smooth sinusoidal canvas (values
// 100 +- 20, at most ~5 grey levels a pixel: no FAST corner at threshold 40)
// carrying four bright single-pixel dots (255: FAST corners), three in the
// left half and one in the right half. Between the two frames the window
// moves 2 px left, i.e. the whole scene moves 2 px right: the true flow is
// (2, 0) everywhere.
//
// With a 2 x 1 grid (cells of 96 x 96 px), FH(1) = (3, 1) keypoints and
// DOF(1) = (2, 2) px, so FHDOF(1) = FH o DOF = (6, 2): the flow part within
// the estimator's error (Farneback, area mean over the cell, borders
// included: 10 %; today (5.77, 1.92)), the keypoint part exactly (the ratio
// of the cells is 3: today 3.01). Frame 0 is zero (no predecessor).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "artis/features/fhdof.h"

namespace artis::features {
namespace {

constexpr int kW = 192, kH = 96, kMargin = 16;

// The canvas, with dots at canvas coordinates chosen so that they stay in
// their cell (and 8 px from any border) in both windows.
cv::Mat Canvas() {
  cv::Mat c(kH + 2 * kMargin, kW + 2 * kMargin, CV_8UC1);
  for (int y = 0; y < c.rows; ++y)
    for (int x = 0; x < c.cols; ++x)
      c.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(
          100.0 + 20.0 * std::sin(2 * CV_PI * x / 24.0) *
                      std::cos(2 * CV_PI * y / 20.0));
  // Left cell (window x < 96 in both frames): three dots; right cell: one.
  for (const cv::Point p : {cv::Point(46, 56),
                            cv::Point(76, 86),
                            cv::Point(96, 46),
                            cv::Point(166, 66)})
    c.at<uint8_t>(p) = 255;
  return c;
}

FhdofOptions HandOptions() {
  FhdofOptions o;
  o.detector.type = DetectorType::kFast;
  o.detector.fast_threshold = 40;
  o.histogram.grid_cols = 2;
  o.histogram.grid_rows = 1;
  o.histogram.working_width = kW;  // native: no resize
  o.histogram.working_height = kH;
  o.histogram.patch_size = 0;
  o.flow.width = 0;  // native
  o.flow.resize = GridResize::kArea;
  return o;
}

TEST(FhdofByHand, TwoCellsThreeAndOneDotMovingTwoPixels) {
  const cv::Mat canvas = Canvas();
  const cv::Mat frame0 = canvas(cv::Rect(kMargin, kMargin, kW, kH)).clone();
  // Window 2 px further left: content moves 2 px right.
  const cv::Mat frame1 = canvas(cv::Rect(kMargin - 2, kMargin, kW, kH)).clone();
  FhdofExtractor fhdof(HandOptions());
  ASSERT_EQ(fhdof.dim(), 2);
  std::vector<float> d(2, -1.0f);
  EXPECT_FALSE(fhdof.Push(frame0, d.data()));
  EXPECT_EQ(d[0], 0.0f);
  EXPECT_EQ(d[1], 0.0f);
  ASSERT_TRUE(fhdof.Push(frame1, d.data()));
  std::printf("FHDOF(1) = (%.3f, %.3f)\n", d[0], d[1]);
  EXPECT_NEAR(d[0], 6.0f, 0.6f);  // 3 keypoints x 2 px
  EXPECT_NEAR(d[1], 2.0f, 0.2f);  // 1 keypoint x 2 px
  // Equal flow in both cells: the ratio is the keypoint count ratio.
  EXPECT_NEAR(d[0] / d[1], 3.0f, 0.15f);
}

}  // namespace
}  // namespace artis::features
