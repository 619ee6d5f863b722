#include "artis/features/dense_flow.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace artis::features {
namespace {

// A smooth random texture (blurred noise), good for dense flow.
cv::Mat Texture(cv::Size size, uint32_t seed) {
  cv::Mat noise(size, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

// The texture shifted right by `dx` pixels (integer, so exact).
cv::Mat Shifted(const cv::Mat& big, int dx, cv::Size size) {
  return big(cv::Rect(20 - dx, 20, size.width, size.height)).clone();
}

// Mean of the interior cells (away from borders, where flow is unreliable).
double InteriorMean(const cv::Mat& grid) {
  const cv::Rect inner(2, 2, grid.cols - 4, grid.rows - 4);
  return cv::mean(grid(inner))[0];
}

TEST(DenseFlow, OptionsCheck) {
  DenseFlowOptions o;
  EXPECT_TRUE(o.Check());
  o.poly_n = 6;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("poly_n"), std::string::npos) << why;
  o = DenseFlowOptions();
  o.pyr_scale = 1.0;
  EXPECT_FALSE(o.Check());
  o = DenseFlowOptions();
  o.width = -1;
  EXPECT_THROW(DenseFlow{o}, std::invalid_argument);
  EXPECT_EQ(FlowAlgorithmFromString("dis"), FlowAlgorithm::kDis);
  EXPECT_THROW(FlowAlgorithmFromString("lk"), std::invalid_argument);
  EXPECT_EQ(GridResizeFromString("bilinear"), GridResize::kBilinear);
  EXPECT_EQ(GridResizeToString(GridResize::kArea), "area");
}

TEST(DenseFlow, WorkingSizeFollowsAspectRatio) {
  DenseFlowOptions o;
  o.width = 320;
  EXPECT_EQ(DenseFlow(o).WorkingSize({1920, 1080}), cv::Size(320, 180));
  o.width = 0;
  EXPECT_EQ(DenseFlow(o).WorkingSize({1920, 1080}), cv::Size(1920, 1080));
  o.height = 90;
  EXPECT_EQ(DenseFlow(o).WorkingSize({1920, 1080}), cv::Size(160, 90));
  o.width = 100;
  EXPECT_EQ(DenseFlow(o).WorkingSize({1920, 1080}), cv::Size(100, 90));
}

TEST(DenseFlow, FirstFrameGivesZeros) {
  DenseFlow flow(DenseFlowOptions{});
  cv::Mat out;
  const cv::Mat frame = Texture({320, 180}, 1);
  EXPECT_FALSE(flow.Push(frame, {16, 9}, &out));
  ASSERT_EQ(out.size(), cv::Size(16, 9));
  ASSERT_EQ(out.type(), CV_32FC1);
  EXPECT_EQ(cv::countNonZero(out), 0);
  EXPECT_TRUE(flow.Push(frame, {16, 9}, &out));
  flow.Reset();
  EXPECT_FALSE(flow.Push(frame, {16, 9}, &out));
}

TEST(DenseFlow, StillFramesGiveZeroMagnitude) {
  for (FlowAlgorithm algorithm :
       {FlowAlgorithm::kFarneback, FlowAlgorithm::kDis}) {
    DenseFlowOptions o;
    o.algorithm = algorithm;
    DenseFlow flow(o);
    const cv::Mat frame = Texture({320, 180}, 2);
    cv::Mat out;
    flow.Push(frame, {32, 18}, &out);
    flow.Push(frame, {32, 18}, &out);
    // Farnebäck's border handling leaves tiny non-zero flow in the outermost
    // pixels even for identical frames; the interior is zero.
    double max_value = 0.0;
    cv::minMaxLoc(out(cv::Rect(1, 1, 30, 16)), nullptr, &max_value);
    EXPECT_LT(max_value, 1e-3) << FlowAlgorithmToString(algorithm);
    cv::minMaxLoc(out, nullptr, &max_value);
    EXPECT_LT(max_value, 0.05) << FlowAlgorithmToString(algorithm);
  }
}

// A global translation by 2 px: magnitude 2 in every interior cell, in pixels
// of the input frame whatever the working size.
class TranslationTest : public testing::TestWithParam<
                            std::tuple<FlowAlgorithm, int, GridResize>> {};

TEST_P(TranslationTest, MagnitudeIsTheShift) {
  const auto [algorithm, width, resize] = GetParam();
  DenseFlowOptions o;
  o.algorithm = algorithm;
  o.width = width;
  o.resize = resize;
  DenseFlow flow(o);
  const cv::Size size(320, 192);
  const cv::Mat big = Texture({size.width + 40, size.height + 40}, 3);
  cv::Mat bgr;
  cv::cvtColor(
      Shifted(big, 0, size), bgr, cv::COLOR_GRAY2BGR);  // colour input too
  cv::Mat out;
  flow.Push(bgr, {32, 16}, &out);
  ASSERT_TRUE(flow.Push(Shifted(big, 4, size), {32, 16}, &out));
  EXPECT_NEAR(InteriorMean(out), 4.0, 0.4);
}

INSTANTIATE_TEST_SUITE_P(
    Settings,
    TranslationTest,
    testing::Values(
        std::make_tuple(FlowAlgorithm::kFarneback, 0, GridResize::kBilinear),
        std::make_tuple(FlowAlgorithm::kFarneback, 160, GridResize::kBilinear),
        std::make_tuple(FlowAlgorithm::kFarneback, 0, GridResize::kArea),
        std::make_tuple(FlowAlgorithm::kDis, 0, GridResize::kBilinear)));

TEST(DenseFlow, MagnitudeInWorkingPixelsWhenAsked) {
  DenseFlowOptions o;
  o.width = 160;  // half of the input
  o.magnitude_in_source_pixels = false;
  DenseFlow flow(o);
  const cv::Size size(320, 192);
  const cv::Mat big = Texture({size.width + 40, size.height + 40}, 4);
  cv::Mat out;
  flow.Push(Shifted(big, 0, size), {32, 16}, &out);
  flow.Push(Shifted(big, 4, size), {32, 16}, &out);
  EXPECT_NEAR(InteriorMean(out), 2.0, 0.2);
}

TEST(DenseFlow, AreaAndBilinearDifferOnLocalMotion) {
  // Motion in one 40x40 block: area averaging spreads it over whole cells,
  // bilinear at reduction 10 samples single pixels, so the two grids differ
  // while both are zero far from the block.
  const cv::Size size(320, 160);
  const cv::Mat bg = Texture(size, 5);
  const cv::Mat patch = Texture({60, 60}, 6);
  auto frame = [&](int dx) {
    cv::Mat f = bg.clone();
    patch(cv::Rect(10 - dx, 10, 40, 40)).copyTo(f(cv::Rect(140, 60, 40, 40)));
    return f;
  };
  cv::Mat linear, area;
  for (GridResize r : {GridResize::kBilinear, GridResize::kArea}) {
    DenseFlowOptions o;
    o.width = 0;
    o.resize = r;
    DenseFlow flow(o);
    cv::Mat out;
    flow.Push(frame(0), {32, 16}, &out);
    flow.Push(frame(3), {32, 16}, &out);
    (r == GridResize::kArea ? area : linear) = out.clone();
  }
  EXPECT_GT(cv::norm(linear, area, cv::NORM_INF), 1e-3);
  EXPECT_LT(cv::norm(area(cv::Rect(1, 1, 4, 4)), cv::NORM_INF), 1e-3);
  EXPECT_GT(area.at<float>(8, 16), 0.5f);
}

}  // namespace
}  // namespace artis::features
