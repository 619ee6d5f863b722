#include "artis/deep/feature_map_pooling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/util/check.h"

namespace artis::deep {
namespace {

// A 2 x 3 x 4 map worked by hand: channel 0 is y * 4 + x (0..11), channel 1
// is 1 everywhere but -7 at (0, 0) and 5 at (2, 3).
std::vector<float> HandMap() {
  std::vector<float> m(2 * 12);
  for (int i = 0; i < 12; ++i) {
    m[i] = static_cast<float>(i);
    m[12 + i] = 1.0f;
  }
  m[12 + 0] = -7.0f;
  m[12 + 11] = 5.0f;
  return m;
}

std::vector<float> Pool(const FeatureMapPooling& p) {
  const std::vector<float> m = HandMap();
  std::vector<float> out(2 * PoolingCells(p.grids), -99.0f);
  PoolFeatureMap(m.data(), 2, 3, 4, p, out.data());
  return out;
}

TEST(FeatureMapPooling, GlobalAverageWorkedByHand) {
  const std::vector<float> out = Pool({});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0], 5.5f);          // (0 + ... + 11) / 12
  EXPECT_FLOAT_EQ(out[1], 8.0f / 12.0f);  // (-7 + 5 + 10) / 12
}

// 2 x 2 grid on 3 x 4: rows [0, 2) and [1, 3) (adaptive bounds overlap on
// row 1), columns [0, 2) and [2, 4); cells row-major, C values each.
TEST(FeatureMapPooling, GridCellsWorkedByHand) {
  FeatureMapPooling p;
  p.grids = {2};
  const std::vector<float> out = Pool(p);
  ASSERT_EQ(out.size(), 8u);
  const float expect[8] = {2.5f,
                           -1.0f,  // rows 0-1, cols 0-1: 0 1 4 5
                           4.5f,
                           1.0f,  // rows 0-1, cols 2-3: 2 3 6 7
                           6.5f,
                           1.0f,  // rows 1-2, cols 0-1: 4 5 8 9
                           8.5f,
                           2.0f};  // rows 1-2, cols 2-3: 6 7 10 11
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(out[i], expect[i]) << i;
  EXPECT_EQ(PoolingCells({1, 2, 3}), 14);
}

TEST(FeatureMapPooling, PyramidGemPowerAndCellL2WorkedByHand) {
  FeatureMapPooling p;
  p.grids = {1, 2};
  const std::vector<float> pyr = Pool(p);
  ASSERT_EQ(pyr.size(), 10u);
  EXPECT_FLOAT_EQ(pyr[0], 5.5f);  // the whole map first
  EXPECT_FLOAT_EQ(pyr[2], 2.5f);  // then the 2 x 2 cells
  EXPECT_FLOAT_EQ(pyr[9], 2.0f);

  // GeM p = 2 of max(x, 0): cell (0, 0) channel 0 sqrt((0 + 1 + 16 + 25) /
  // 4), channel 1 (-7 clamped to 0) sqrt(3 / 4).
  p.grids = {2};
  p.p = 2.0;
  const std::vector<float> gem = Pool(p);
  EXPECT_NEAR(gem[0], std::sqrt(10.5), 1e-6);
  EXPECT_NEAR(gem[1], std::sqrt(0.75), 1e-6);
  EXPECT_NEAR(gem[7], std::sqrt((1.0 + 1 + 1 + 25) / 4), 1e-6);

  // Signed square root: -1 stays -1, 8.5 -> sqrt(8.5).
  p.p = 1.0;
  p.power = 0.5;
  const std::vector<float> sq = Pool(p);
  EXPECT_FLOAT_EQ(sq[1], -1.0f);
  EXPECT_NEAR(sq[6], std::sqrt(8.5), 1e-6);

  // L2 per cell, then 1 / sqrt(4 cells): cell (0, 0) = (2.5, -1) /
  // sqrt(7.25) / 2; the whole vector has unit norm.
  p.power = 1.0;
  p.cell_l2 = true;
  const std::vector<float> l2 = Pool(p);
  EXPECT_NEAR(l2[0], 2.5 / std::sqrt(7.25) / 2, 1e-6);
  EXPECT_NEAR(l2[1], -1.0 / std::sqrt(7.25) / 2, 1e-6);
  double n2 = 0;
  for (float v : l2) n2 += double(v) * v;
  EXPECT_NEAR(n2, 1.0, 1e-6);
}

TEST(FeatureMapPooling, BadOptionsAndSizesAreRefused) {
  std::string why;
  FeatureMapPooling p;
  p.grids = {2, 0};
  EXPECT_FALSE(p.Check(&why));
  EXPECT_NE(why.find("g = 0"), std::string::npos) << why;
  p.grids = {1};
  p.p = 0.5;
  why.clear();
  EXPECT_FALSE(p.Check(&why));
  EXPECT_NE(why.find("p = 0.5"), std::string::npos) << why;
  p.p = 1.0;
  p.power = 0.0;
  EXPECT_FALSE(p.Check());
  p.power = 1.0;
  float v = 0, out[8] = {};
  EXPECT_THROW(PoolFeatureMap(&v, 1, 0, 1, p, out), std::invalid_argument);
  p.grids = {2};  // finer than a 1 x 1 map
  EXPECT_THROW(PoolFeatureMap(&v, 1, 1, 1, p, out), std::invalid_argument);

  CnnFeatureOptions o;
  o.pool_grids = {2, 65};
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("65"), std::string::npos) << why;
  o.pool_grids = {2};
  o.pool_p = 0.0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("pool_p = 0"), std::string::npos) << why;
  o.pool_p = 1.0;
  o.pool_power = -1.0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("pool_power = -1"), std::string::npos) << why;
}

bool HaveLite0() {
  try {
    ResolveModelPath("");
    return true;
  } catch (const IoError&) {
    return false;
  }
}

#define REQUIRE_LITE0() \
  if (!HaveLite0())     \
  GTEST_SKIP()          \
      << "efficientnet_lite0.onnx absent (run scripts/export_models.py)"

// A mid-grey 224 x 224 frame (no crop, no resize) with a textured 80 x 80
// block whose top-left corner is at `at`.
cv::Mat BlockFrame(cv::Point at) {
  cv::Mat frame(224, 224, CV_8UC3, cv::Scalar::all(128));
  cv::Mat block(80, 80, CV_8UC3);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      block.at<cv::Vec3b>(y, x) = ((x / 10 + y / 10) % 2 == 0)
                                      ? cv::Vec3b(20, 60, 230)
                                      : cv::Vec3b(240, 220, 30);
  block.copyTo(frame(cv::Rect(at, block.size())));
  return frame;
}

// The network's global average pool equals pool_grids {1} (no cell L2) of
// the map that feeds it, and the grid options give C * cells floats.
TEST(FeatureMapPooling, OneCellOfTheHeadMapIsTheGlobalPool) {
  REQUIRE_LITE0();
  const cv::Mat frame = BlockFrame({30, 50});
  CnnFeatureExtractor plain;
  CnnFeatureOptions o;
  o.pool_grids = {1};
  o.pool_cell_l2 = false;
  CnnFeatureExtractor one(o);
  EXPECT_NE(one.output_layer(), plain.output_layer());  // the pool's input
  ASSERT_EQ(one.dim(), plain.dim());
  std::vector<float> a(plain.dim()), b(one.dim());
  plain.Extract(frame, a.data());
  one.Extract(frame, b.data());
  for (int k = 0; k < plain.dim(); ++k) ASSERT_NEAR(a[k], b[k], 1e-4f) << k;

  o.pool_grids = {1, 2};
  EXPECT_EQ(CnnFeatureExtractor(o).dim(), 5 * 1280);
  o.output_layer = "/_blocks.10/Add";  // a mid-level 112 x 14 x 14 map
  o.pool_grids = {2};
  EXPECT_EQ(CnnFeatureExtractor(o).dim(), 4 * 112);
  o.output_layer.clear();
  o.pool_grids = {8};  // finer than the 7 x 7 head map
  EXPECT_THROW(CnnFeatureExtractor{o}, std::invalid_argument);
}

// A block moved from the top-left to the bottom-right quadrant changes the
// top-left and bottom-right cells of the 2 x 2 grid most; the global average
// (translation-invariant by construction) changes less, relatively, than the
// grid.
TEST(FeatureMapPooling, AMovedBlockChangesItsCells) {
  REQUIRE_LITE0();
  CnnFeatureOptions o;
  o.center_crop = false;
  o.pool_grids = {2};
  o.pool_cell_l2 = false;
  CnnFeatureExtractor grid(o);
  const int c = 1280;
  std::vector<float> a(grid.dim()), b(grid.dim());
  grid.Extract(BlockFrame({16, 16}), a.data());
  grid.Extract(BlockFrame({128, 128}), b.data());
  double d[4] = {0, 0, 0, 0}, na = 0, nd = 0;
  for (int cell = 0; cell < 4; ++cell) {
    for (int k = 0; k < c; ++k) {
      const double e = a[cell * c + k] - b[cell * c + k];
      d[cell] += e * e;
      na += double(a[cell * c + k]) * a[cell * c + k];
    }
    nd += d[cell];
    d[cell] = std::sqrt(d[cell]);
  }
  EXPECT_GT(std::min(d[0], d[3]), 1.5 * std::max(d[1], d[2]))
      << d[0] << " " << d[1] << " " << d[2] << " " << d[3];
  CnnFeatureExtractor global;  // default: the network's global pool
  std::vector<float> ga(global.dim()), gb(global.dim());
  global.Extract(BlockFrame({16, 16}), ga.data());
  global.Extract(BlockFrame({128, 128}), gb.data());
  double gd = 0, gn = 0;
  for (int k = 0; k < c; ++k) {
    gd += double(ga[k] - gb[k]) * (ga[k] - gb[k]);
    gn += double(ga[k]) * ga[k];
  }
  EXPECT_LT(std::sqrt(gd / gn), 0.5 * std::sqrt(nd / na))
      << std::sqrt(gd / gn) << " vs " << std::sqrt(nd / na);
}

}  // namespace
}  // namespace artis::deep
