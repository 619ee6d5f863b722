#include "artis/features/feature_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace artis::features {
namespace {

cv::KeyPoint At(float x, float y) { return cv::KeyPoint(x, y, 10.0f); }

TEST(FeatureHistogram, DefaultsAreThePaperReading) {
  const FeatureHistogramOptions o;
  EXPECT_EQ(o.grid_cols, 64);
  EXPECT_EQ(o.grid_rows, 36);
  EXPECT_EQ(o.working_width, 64 * o.patch_size);
  EXPECT_EQ(o.working_height, 36 * o.patch_size);
  EXPECT_TRUE(o.Check());
}

// 4 x 2 grid over 40 x 20 px: cells are 10 x 10.
TEST(FeatureHistogram, HandWorkedCounts) {
  FeatureHistogramOptions o;
  o.grid_cols = 4;
  o.grid_rows = 2;
  o.patch_size = 0;
  const std::vector<cv::KeyPoint> kps = {At(0, 0),
                                         At(9.9f, 9.9f),
                                         At(15, 5),
                                         At(39.5f, 19.5f),
                                         At(25, 12),
                                         At(26, 13),
                                         At(27, 14)};
  FeatureHistogram h;
  FeatureHistogramStats stats;
  ComputeFeatureHistogram(kps, cv::Size(40, 20), o, &h, &stats);
  ASSERT_EQ(h.rows(), 2);
  ASSERT_EQ(h.cols(), 4);
  FeatureHistogram expected(2, 4);
  expected << 2, 1, 0, 0,  //
      0, 0, 3, 1;
  EXPECT_EQ(h, expected);
  EXPECT_EQ(stats.inside, 7);
  EXPECT_EQ(stats.outside, 0);
  EXPECT_FLOAT_EQ(h.sum(), 7.0f);
}

// Points exactly on a border go to the cell right / below; the last border
// (x = W, y = H) is outside the frame.
TEST(FeatureHistogram, CellBorders) {
  FeatureHistogramOptions o;  // 64 x 36 over 960 x 540: 15 px cells
  const std::vector<cv::KeyPoint> kps = {At(15, 0),
                                         At(14.999f, 0),
                                         At(0, 15),
                                         At(945, 525),
                                         At(959.99f, 539.99f),
                                         At(960, 10),
                                         At(10, 540)};
  FeatureHistogram h;
  FeatureHistogramStats stats;
  ComputeFeatureHistogram(kps, cv::Size(960, 540), o, &h, &stats);
  EXPECT_EQ(h(0, 1), 1.0f);
  EXPECT_EQ(h(0, 0), 1.0f);
  EXPECT_EQ(h(1, 0), 1.0f);
  EXPECT_EQ(h(35, 63), 2.0f);
  EXPECT_EQ(stats.inside, 5);
  EXPECT_EQ(stats.outside, 2);
  EXPECT_EQ(h.sum(), 5.0f);
}

// The cells scale with the frame: keypoints of a 1920 x 1080 frame bin like
// the same points halved on the 960 x 540 working frame.
TEST(FeatureHistogram, IndependentOfFrameScale) {
  const FeatureHistogramOptions o;
  std::vector<cv::KeyPoint> full, half;
  for (int k = 0; k < 500; ++k) {
    const float x = static_cast<float>((k * 37) % 1920);
    const float y = static_cast<float>((k * 53) % 1080);
    full.push_back(At(x, y));
    half.push_back(At(x / 2, y / 2));
  }
  FeatureHistogram a, b;
  ComputeFeatureHistogram(full, cv::Size(1920, 1080), o, &a);
  ComputeFeatureHistogram(half, cv::Size(960, 540), o, &b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.sum(), 500.0f);
}

TEST(FeatureHistogram, OutOfFrameAndNonFiniteIgnored) {
  FeatureHistogramOptions o;
  o.grid_cols = 2;
  o.grid_rows = 2;
  o.patch_size = 0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<cv::KeyPoint> kps = {At(-0.01f, 5),
                                         At(5, -3),
                                         At(100, 5),
                                         At(5, 100),
                                         At(nan, 5),
                                         At(5, nan),
                                         At(5, 5)};
  FeatureHistogram h;
  FeatureHistogramStats stats;
  ComputeFeatureHistogram(kps, cv::Size(20, 20), o, &h, &stats);
  EXPECT_EQ(stats.inside, 1);
  EXPECT_EQ(stats.outside, 6);
  EXPECT_EQ(h(0, 0), 1.0f);
  EXPECT_EQ(h.sum(), 1.0f);
}

TEST(FeatureHistogram, NormalizeAndMatOutput) {
  FeatureHistogramOptions o;
  o.grid_cols = 2;
  o.grid_rows = 1;
  o.patch_size = 0;
  o.normalize = true;
  const std::vector<cv::KeyPoint> kps = {
      At(1, 1), At(2, 1), At(3, 1), At(15, 1)};
  cv::Mat m;
  ComputeFeatureHistogram(kps, cv::Size(20, 10), o, &m);
  ASSERT_EQ(m.type(), CV_32F);
  ASSERT_EQ(m.rows, 1);
  ASSERT_EQ(m.cols, 2);
  EXPECT_FLOAT_EQ(m.at<float>(0, 0), 0.75f);
  EXPECT_FLOAT_EQ(m.at<float>(0, 1), 0.25f);
  FeatureHistogram empty;
  ComputeFeatureHistogram(
      std::vector<cv::KeyPoint>(), cv::Size(20, 10), o, &empty);
  EXPECT_EQ(empty.sum(), 0.0f);
  // Points overload.
  FeatureHistogram h;
  o.normalize = false;
  ComputeFeatureHistogram(
      std::vector<cv::Point2f>{{1, 1}, {19, 9}}, cv::Size(20, 10), o, &h);
  EXPECT_EQ(h(0, 0), 1.0f);
  EXPECT_EQ(h(0, 1), 1.0f);
}

TEST(FeatureHistogram, RejectsBadOptionsAndSizes) {
  FeatureHistogramOptions o;
  std::string why;
  o.grid_cols = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("grid_cols"), std::string::npos) << why;
  o = FeatureHistogramOptions();
  o.working_width = 1000;  // != 64 * 15
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("working_width"), std::string::npos) << why;
  o.patch_size = 0;
  EXPECT_TRUE(o.Check());
  FeatureHistogram h;
  EXPECT_THROW(ComputeFeatureHistogram(
                   std::vector<cv::KeyPoint>(), cv::Size(0, 10), o, &h),
               std::invalid_argument);
  o.grid_rows = -1;
  EXPECT_THROW(ComputeFeatureHistogram(
                   std::vector<cv::KeyPoint>(), cv::Size(10, 10), o, &h),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::features
