#include "artis/features/motion_histograms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "artis/features/extractor.h"
#include "artis/features/hofmbh_features.h"

namespace artis::features {
namespace {

// One frame pair, one cell, raw sums: the hand-worked setting.
MotionHistogramOptions Raw(int cols = 1, int rows = 1) {
  MotionHistogramOptions o;
  o.grid_cols = cols;
  o.grid_rows = rows;
  o.temporal_cells = 1;
  o.frames_per_cell = 1;
  o.normalization = MotionNormalization::kNone;
  return o;
}

cv::Mat Uniform(cv::Size size, float dx, float dy) {
  return cv::Mat(size, CV_32FC2, cv::Scalar(dx, dy));
}

std::vector<float> Histograms(const cv::Mat& flow,
                              const MotionHistogramOptions& o,
                              std::vector<cv::Rect> regions = {}) {
  if (regions.empty()) regions.push_back(cv::Rect(0, 0, flow.cols, flow.rows));
  std::vector<float> out(regions.size() * o.grid_cols * o.grid_rows *
                         MotionCellDimension(o));
  ComputeMotionHistograms(flow, regions, o, out.data());
  return out;
}

// Offsets inside a cell: HOF 0..8 (8 = zero bin), MBHx 9..16, MBHy 17..24.
constexpr int kHof = 0, kZero = 8, kMbhx = 9, kMbhy = 17, kCell = 25;

TEST(MotionHistograms, OptionsDefaultsAreIdtsAndCheckNamesFields) {
  const MotionHistogramOptions o;
  EXPECT_EQ(o.bins, 8);
  EXPECT_DOUBLE_EQ(o.min_flow, 0.4);
  EXPECT_EQ(o.grid_cols * o.grid_rows, 4);
  EXPECT_EQ(o.temporal_cells, 3);
  EXPECT_EQ(o.frames_per_cell, 5);
  EXPECT_EQ(o.normalization, MotionNormalization::kRootL1);
  EXPECT_EQ(MotionCellDimension(o), kCell);
  EXPECT_EQ(MotionRegionDimension(o), 2 * 2 * 3 * 25);
  EXPECT_TRUE(o.Check());
  std::string why;
  MotionHistogramOptions bad = o;
  bad.bins = 0;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("bins"), std::string::npos) << why;
  bad = o;
  bad.frames_per_cell = 0;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("frames_per_cell"), std::string::npos) << why;
  bad = o;
  bad.hof = bad.mbhx = bad.mbhy = false;
  EXPECT_FALSE(bad.Check(&why));
  bad = o;
  bad.min_flow = -1;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("min_flow"), std::string::npos) << why;
  EXPECT_THROW(MotionNormalizationFromString("l3"), std::invalid_argument);
}

// A uniform translation lands in one orientation bin with its magnitude times
// the pixel count; halfway between two bin centres it splits evenly.
TEST(MotionHistograms, UniformTranslationLandsInOneBin) {
  const cv::Size size(40, 30);
  const float n = 40 * 30;
  struct Case {
    float dx, dy;
    int bin;
  };
  // Angles from +x towards +y (image down): right 0°, down 90°, left 180°,
  // up 270°, down-right 45°.
  for (const Case& c : {Case{3, 0, 0},
                        Case{0, 2, 2},
                        Case{-1, 0, 4},
                        Case{0, -3, 6},
                        Case{2, 2, 1}}) {
    const auto h = Histograms(Uniform(size, c.dx, c.dy), Raw());
    const float mag = std::hypot(c.dx, c.dy);
    for (int b = 0; b <= 8; ++b) {
      EXPECT_NEAR(h[kHof + b], b == c.bin ? mag * n : 0.0f, 1e-2f * mag * n)
          << "flow (" << c.dx << "," << c.dy << ") bin " << b;
    }
    // A uniform flow has no motion boundary.
    for (int b = kMbhx; b < kCell; ++b) EXPECT_EQ(h[b], 0.0f) << b;
  }
  // 22.5°: half into bin 0, half into bin 1 (cartToPolar is accurate to
  // ~0.3°, i.e. ~0.7 % of a bin).
  const float a = static_cast<float>(22.5 * CV_PI / 180.0);
  const auto h =
      Histograms(Uniform(size, 2 * std::cos(a), 2 * std::sin(a)), Raw());
  EXPECT_NEAR(h[0], n, 0.01f * n);
  EXPECT_NEAR(h[1], n, 0.01f * n);
  // RootSIFT of one bin: 1 there, 0 elsewhere.
  MotionHistogramOptions root = Raw();
  root.normalization = MotionNormalization::kRootL1;
  const auto r = Histograms(Uniform(size, 3, 0), root);
  EXPECT_FLOAT_EQ(r[0], 1.0f);
  for (int b = 1; b <= 8; ++b) EXPECT_EQ(r[b], 0.0f);
}

// Zero flow (and flow of at most min_flow) votes 1 per pixel into the zero bin.
TEST(MotionHistograms, ZeroFlowLandsInTheZeroBin) {
  const cv::Size size(20, 10);
  for (float f : {0.0f, 0.4f}) {
    const auto h = Histograms(Uniform(size, f, 0), Raw());
    EXPECT_FLOAT_EQ(h[kZero], 200.0f) << f;
    for (int b = 0; b < 8; ++b) EXPECT_EQ(h[b], 0.0f) << f;
  }
  // Just above min_flow: an orientation vote with the magnitude.
  const auto above = Histograms(Uniform(size, 0.41f, 0), Raw());
  EXPECT_EQ(above[kZero], 0.0f);
  EXPECT_NEAR(above[0], 0.41f * 200, 1e-3);
  // Normalised: the zero bin is 1.
  MotionHistogramOptions root = Raw();
  root.normalization = MotionNormalization::kRootL1;
  EXPECT_FLOAT_EQ(Histograms(Uniform(size, 0, 0), root)[kZero], 1.0f);
}

// A rotation at constant speed inside a disc spreads evenly over the 8
// orientation bins (a square would favour the diagonals).
TEST(MotionHistograms, RotationSpreadsEvenly) {
  const int side = 201;
  const float c = 100.0f;
  cv::Mat flow(side, side, CV_32FC2);
  int inside = 0;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float rx = x - c, ry = y - c;
      const float r = std::hypot(rx, ry);
      // Counter-clockwise in image coordinates: v = (-ry, rx) / r * 2.
      const bool moving = r > 0 && r <= c;
      flow.at<cv::Vec2f>(y, x) =
          moving ? cv::Vec2f(-ry / r * 2, rx / r * 2) : cv::Vec2f(0, 0);
      inside += moving ? 1 : 0;
    }
  }
  const auto h = Histograms(flow, Raw());
  const double total = 2.0 * inside;
  double sum = 0;
  for (int b = 0; b < 8; ++b) {
    sum += h[b];
    EXPECT_NEAR(h[b], total / 8, 0.01 * total / 8) << "bin " << b;
  }
  EXPECT_NEAR(sum, total, 1e-4 * total);
  EXPECT_FLOAT_EQ(h[kZero], side * side - inside);  // centre and outside
}

// A single vertical motion boundary: MBHx votes only at the two columns next
// to it, in the direction the x-flow increases; MBHy stays empty.
TEST(MotionHistograms, SingleMotionBoundary) {
  const cv::Size size(40, 20);
  cv::Mat flow = Uniform(size, 0, 0);
  flow(cv::Rect(10, 0, 30, 20)).setTo(cv::Scalar(2, 0));  // x >= 10 moves right
  const auto h = Histograms(flow, Raw(2, 1));             // cells x<20, x>=20
  const float* left = h.data();
  const float* right = h.data() + kCell;
  // [-1 0 1] derivative: d fx/dx = 2 at x = 9 and x = 10 (20 rows each).
  EXPECT_FLOAT_EQ(left[kMbhx + 0], 2.0f * 2 * 20);
  for (int b = 1; b < 8; ++b) EXPECT_EQ(left[kMbhx + b], 0.0f) << b;
  for (int b = 0; b < 8; ++b) {
    EXPECT_EQ(left[kMbhy + b], 0.0f) << b;
    EXPECT_EQ(right[kMbhx + b], 0.0f) << b;
    EXPECT_EQ(right[kMbhy + b], 0.0f) << b;
  }
  // HOF of the same field: 10 x 20 still pixels, 10 x 20 moving in the left
  // cell; 20 x 20 moving in the right.
  EXPECT_FLOAT_EQ(left[kZero], 200.0f);
  EXPECT_FLOAT_EQ(left[kHof + 0], 2.0f * 200);
  EXPECT_FLOAT_EQ(right[kHof + 0], 2.0f * 400);
  EXPECT_EQ(right[kZero], 0.0f);

  // Reversed (moving part on the left): the gradient points to -x, bin 4.
  cv::Mat rev = Uniform(size, 2, 0);
  rev(cv::Rect(10, 0, 30, 20)).setTo(cv::Scalar(0, 0));
  EXPECT_FLOAT_EQ(Histograms(rev, Raw(2, 1))[kMbhx + 4], 80.0f);

  // A horizontal boundary of the y-flow (lower half moves down): MBHy votes
  // at +y (90°, bin 2); MBHx is empty.
  cv::Mat down = Uniform(size, 0, 0);
  down(cv::Rect(0, 10, 40, 10)).setTo(cv::Scalar(0, 3));
  const auto hd = Histograms(down, Raw());
  EXPECT_FLOAT_EQ(hd[kMbhy + 2], 3.0f * 2 * 40);
  for (int b = 0; b < 8; ++b) {
    if (b != 2) {
      EXPECT_EQ(hd[kMbhy + b], 0.0f) << b;
    }
    EXPECT_EQ(hd[kMbhx + b], 0.0f) << b;
  }
}

// RootSIFT per descriptor kind: sqrt(v / |v|_1) over all cells of the region.
TEST(MotionHistograms, RootL1PerKindOverTheRegion) {
  const cv::Size size(40, 20);
  cv::Mat flow = Uniform(size, 0, 0);
  flow(cv::Rect(10, 0, 30, 20)).setTo(cv::Scalar(2, 0));
  MotionHistogramOptions o = Raw(2, 1);
  o.normalization = MotionNormalization::kRootL1;
  const auto h = Histograms(flow, o);
  // HOF over both cells: 200 (zero) + 400 (bin 0, left) + 800 (bin 0, right).
  EXPECT_NEAR(h[kZero], std::sqrt(200.0 / 1400), 1e-6);
  EXPECT_NEAR(h[kHof], std::sqrt(400.0 / 1400), 1e-6);
  EXPECT_NEAR(h[kCell + kHof], std::sqrt(800.0 / 1400), 1e-6);
  EXPECT_FLOAT_EQ(h[kMbhx], 1.0f);  // all MBHx mass in one bin
  for (int b = 0; b < 8; ++b) EXPECT_EQ(h[kMbhy + b], 0.0f);  // stays zero
  o.normalization = MotionNormalization::kL2;
  const auto l2 = Histograms(flow, o);
  const double n2 = std::sqrt(200.0 * 200 + 400.0 * 400 + 800.0 * 800);
  EXPECT_NEAR(l2[kCell + kHof], 800.0 / n2, 1e-6);
}

// Regions: each box gets its own grid of cells; boxes are clipped.
TEST(MotionHistograms, RegionsHook) {
  const cv::Size size(60, 40);
  cv::Mat flow = Uniform(size, 0, 0);
  flow(cv::Rect(30, 0, 30, 40)).setTo(cv::Scalar(0, -1));  // right half up
  const auto h = Histograms(flow,
                            Raw(),
                            {cv::Rect(0, 0, 30, 40),
                             cv::Rect(30, 0, 30, 40),
                             cv::Rect(50, 30, 100, 100),  // clipped to 10x10
                             cv::Rect(100, 100, 5, 5)});  // outside: zeros
  EXPECT_FLOAT_EQ(h[kZero], 1200.0f);
  EXPECT_FLOAT_EQ(h[kCell + kHof + 6], 1200.0f);
  EXPECT_FLOAT_EQ(h[2 * kCell + kHof + 6], 100.0f);
  for (int i = 3 * kCell; i < 4 * kCell; ++i) EXPECT_EQ(h[i], 0.0f);
  EXPECT_EQ(ScaleRectToFlow(cv::Rect(10, 10, 21, 20), {640, 480}, {320, 240}),
            cv::Rect(5, 5, 11, 10));
}

// The temporal stack: temporal_cells cells of frames_per_cell pairs each,
// oldest first, trailing.
TEST(MotionHistograms, TemporalStackIsTrailingOldestFirst) {
  HofMbhOptions o;
  o.histograms = Raw();
  o.histograms.temporal_cells = 2;
  o.histograms.frames_per_cell = 2;
  o.histograms.mbhx = o.histograms.mbhy = false;  // HOF only: 9 per cell
  HofMbhExtractor e(o);
  ASSERT_EQ(e.dim(), 18);
  const cv::Size size(10, 10);
  std::vector<float> out(18);
  auto push = [&](float dx, float dy) {
    e.PushFlow(Uniform(size, dx, dy), nullptr, out.data());
  };
  push(1, 0);  // right: bin 0, 100 per pair
  EXPECT_FLOAT_EQ(out[9 + 0], 100.0f);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  push(0, 1);  // down: bin 2
  EXPECT_FLOAT_EQ(out[9 + 0], 100.0f);
  EXPECT_FLOAT_EQ(out[9 + 2], 100.0f);
  push(-1, 0);  // left: bin 4 -> newest cell; the first two move back
  EXPECT_FLOAT_EQ(out[0], 100.0f);
  EXPECT_FLOAT_EQ(out[2], 0.0f);
  EXPECT_FLOAT_EQ(out[9 + 2], 100.0f);
  EXPECT_FLOAT_EQ(out[9 + 4], 100.0f);
  push(0, -1);  // up: bin 6
  push(0, -1);  // the window now holds down, left, up, up
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[2], 100.0f);
  EXPECT_FLOAT_EQ(out[4], 100.0f);
  EXPECT_FLOAT_EQ(out[9 + 6], 200.0f);
  EXPECT_FLOAT_EQ(out[9 + 4], 0.0f);
  e.Reset();
  e.PushFlow(cv::Mat(), nullptr, out.data());  // no flow: all zero
  for (float v : out) EXPECT_EQ(v, 0.0f);
}

// A textured image moving right 2 px a frame: the "hofmbh" method's HOF puts
// its mass into bin 0 (through the registry and Farnebäck).
TEST(MotionHistograms, HofMbhMethodSeesTheMotion) {
  cv::Mat noise(300, 400, CV_8UC1);
  cv::RNG(5).fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  ExtractorOptions eo;
  eo.method = "hofmbh";
  ApplyOptionsJson(R"({"grid_cols": 1, "grid_rows": 1, "temporal_cells": 1,
                       "frames_per_cell": 1, "flow_width": 0})",
                   &eo);
  auto e = FrameFeatureExtractor::Create(eo);
  ASSERT_EQ(e->dim(), kCell);
  EXPECT_EQ(e->method(), "hofmbh");
  const Eigen::RowVectorXf first = e->Push(noise(cv::Rect(40, 20, 320, 240)));
  EXPECT_EQ(first.cwiseAbs().maxCoeff(), 0.0f);  // no predecessor
  const Eigen::RowVectorXf second = e->Push(noise(cv::Rect(38, 20, 320, 240)));
  Eigen::Index best = -1;
  second.head(9).maxCoeff(&best);
  EXPECT_EQ(best, 0);
  EXPECT_GT(second[0], 0.9f);  // sqrt of > 81 % of the HOF mass
  // Options round trip through the feature file's JSON; unknown keys fail.
  const auto j = nlohmann::json::parse(e->OptionsJson());
  EXPECT_EQ(j["grid_cols"], 1);
  EXPECT_EQ(j["normalization"], "root_l1");
  EXPECT_EQ(HofMbhOptionsToJson(HofMbhOptionsFromJson(e->OptionsJson())),
            e->OptionsJson());
  try {
    HofMbhOptionsFromJson(R"({"bin": 4})");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("did you mean 'bins'"),
              std::string::npos)
        << ex.what();
  }
  EXPECT_THROW(HofMbhOptionsFromJson(R"({"bins": 0})"), std::invalid_argument);
  // Regions: at most num_regions.
  auto* hm = dynamic_cast<HofMbhFrameExtractor*>(e.get());
  ASSERT_NE(hm, nullptr);
  EXPECT_THROW(hm->SetRegions({cv::Rect(0, 0, 1, 1), cv::Rect(0, 0, 1, 1)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::features
