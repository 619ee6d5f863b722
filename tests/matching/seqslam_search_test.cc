#include "artis/matching/seqslam_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/difference_matrix.h"

namespace artis::matching {
namespace {

MatrixXf Noise(int m, int n, unsigned seed, float lo = 0.5f, float hi = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  MatrixXf x(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) x(i, j) = u(rng);
  return x;
}

TEST(SeqslamSearch, DefaultsAreOpenSeqSlams) {
  SeqslamSearchOptions options;
  EXPECT_TRUE(options.Check());
  const std::vector<double> v = options.Velocities();
  ASSERT_EQ(v.size(), 5u);
  EXPECT_NEAR(v.front(), 0.8, 1e-12);
  EXPECT_NEAR(v.back(), 1.2, 1e-12);
}

TEST(SeqslamSearch, DiagonalIsFoundAndEdgesHaveNoMatch) {
  MatrixXf d = Noise(60, 60, 1);
  for (int i = 0; i < 60; ++i) d(i, i) = 0.0f;
  Matches matches;
  SeqslamSearch(d, SeqslamSearchOptions{}, &matches);
  ASSERT_EQ(matches.size(), 60u);
  for (int n = 0; n < 60; ++n) {
    EXPECT_EQ(matches[n].obs_frame, n);
    if (n < 5 || n >= 55) {
      EXPECT_EQ(matches[n].ref_frame, kNoMatch) << n;
      EXPECT_TRUE(std::isnan(matches[n].score));
    } else {
      EXPECT_EQ(matches[n].ref_frame, n) << n;
      EXPECT_FLOAT_EQ(matches[n].score, 0.0f);
      EXPECT_FLOAT_EQ(matches[n].ratio, 0.0f);
    }
  }
  // Trailing: the trajectory ends at N, so frames 0..9 have no match.
  SeqslamSearchOptions trailing;
  trailing.placement = TrajectoryPlacement::kTrailing;
  SeqslamSearch(d, trailing, &matches);
  for (int n = 0; n < 60; ++n)
    EXPECT_EQ(matches[n].ref_frame, n < 10 ? kNoMatch : n) << n;
}

// One exact trajectory s0 + floor(k v) through columns c0..c0+ds, zero cost.
MatrixXf OneTrajectory(int m, int n, int s0, int c0, double v, int ds) {
  MatrixXf d = Noise(m, n, 7);
  for (int k = 0; k <= ds; ++k)
    d(s0 + static_cast<int>(std::floor(k * v + 1e-9)), c0 + k) = 0;
  return d;
}

TEST(SeqslamSearch, SlowAndFastTrajectories) {
  for (double v : {0.8, 1.2}) {
    const MatrixXf d = OneTrajectory(80, 40, 30, 10, v, 10);
    SeqslamSearchOptions options;
    Match match = SeqslamSearchFrame(d, options, 15);  // centred: c0 = 15 - 5
    EXPECT_EQ(match.ref_frame, 35) << v;  // OpenSeqSLAM reports s* + ds/2
    EXPECT_FLOAT_EQ(match.score, 0.0f);
    options.velocity_aware_index = true;
    match = SeqslamSearchFrame(d, options, 15);
    EXPECT_EQ(match.ref_frame, 30 + static_cast<int>(std::floor(5 * v + 1e-9)))
        << v;
    SeqslamSearchOptions trailing;
    trailing.placement = TrajectoryPlacement::kTrailing;
    match = SeqslamSearchFrame(d, trailing, 20);  // trailing: c0 = 20 - 10
    EXPECT_EQ(match.ref_frame, 30 + static_cast<int>(std::floor(10 * v + 1e-9)))
        << v;
    EXPECT_FLOAT_EQ(match.score, 0.0f);
    // Velocity 1 only misses the path: a worse score.
    SeqslamSearchOptions unit;
    unit.vmin = unit.vmax = 1.0;
    EXPECT_GT(SeqslamSearchFrame(d, unit, 15).score, 1.0f);
  }
}

TEST(SeqslamSearch, TwoSwappedSegmentsGiveTwoOffDiagonalLines) {
  // Observation = reference frames 50..99 then 0..49 (two actions swapped).
  MatrixXf d = Noise(100, 100, 3);
  auto truth = [](int j) { return j < 50 ? j + 50 : j - 50; };
  for (int j = 0; j < 100; ++j) d(truth(j), j) = 0.0f;
  Matches matches;
  SeqslamSearch(d, SeqslamSearchOptions{}, &matches);
  for (int n = 5; n < 95; ++n) {
    if (n >= 45 && n < 55) continue;  // windows straddle the swap
    EXPECT_EQ(matches[n].ref_frame, truth(n)) << n;
  }
}

TEST(SeqslamSearch, UniquenessWindowEnds) {
  // v = 0 and ds = 2: S(s) = 3 f(s). f(10) = 0.1 (best), f(15) = 0.2 right at
  // best + Rwindow/2: excluded by Matlab's [s-5, s+5], counted by the ports'
  // [s-5, s+5).
  MatrixXf d = MatrixXf::Ones(30, 3);
  d.row(10).setConstant(0.1f);
  d.row(15).setConstant(0.2f);
  SeqslamSearchOptions options;
  options.ds = 2;
  options.vmin = options.vmax = 0.0;
  Match match = SeqslamSearchFrame(d, options, 1);
  EXPECT_EQ(match.ref_frame, 11);  // s* + ds/2
  EXPECT_NEAR(match.ratio, 0.1f, 1e-6);
  options.exclusion_end_inclusive = false;
  match = SeqslamSearchFrame(d, options, 1);
  EXPECT_NEAR(match.ratio, 0.5f, 1e-6);
  // Acceptance threshold: rejected, but score and ratio are still reported.
  options.max_ratio = 0.4;
  match = SeqslamSearchFrame(d, options, 1);
  EXPECT_EQ(match.ref_frame, kNoMatch);
  EXPECT_NEAR(match.score, 0.3f, 1e-6);
  EXPECT_NEAR(match.ratio, 0.5f, 1e-6);
}

TEST(SeqslamSearch, TooShortReferenceAndNanCells) {
  Matches matches;
  SeqslamSearch(Noise(8, 30, 2),
                SeqslamSearchOptions{},
                &matches);  // 8 <= floor(10 * 0.8)
  for (const Match& m : matches) EXPECT_EQ(m.ref_frame, kNoMatch);
  MatrixXf d = Noise(60, 30, 4);
  for (int j = 0; j < 30; ++j) d(j + 20, j) = 0.0f;
  d(3, 12) = std::numeric_limits<float>::quiet_NaN();
  d(40, 12) = std::numeric_limits<float>::quiet_NaN();
  SeqslamSearch(d, SeqslamSearchOptions{}, &matches);
  for (int n = 5; n < 25; ++n) EXPECT_EQ(matches[n].ref_frame, n + 20) << n;
}

// Regression (issue 14): an all-NaN matrix returned "matches".
TEST(SeqslamSearch, AllNanMatrixThrows) {
  const MatrixXf nan =
      MatrixXf::Constant(30, 30, std::numeric_limits<float>::quiet_NaN());
  Matches m;
  try {
    SeqslamSearch(nan, SeqslamSearchOptions{}, &m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("only NaN"), std::string::npos)
        << e.what();
  }
  MatrixXf some = MatrixXf::Constant(30, 30, 1.0f);
  some(3, 4) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NO_THROW(SeqslamSearch(some, SeqslamSearchOptions{}, &m));
}

TEST(SeqslamSearch, OptionsAreValidated) {
  auto fails = [](SeqslamSearchOptions o, const char* field) {
    std::string why;
    EXPECT_FALSE(o.Check(&why)) << field;
    EXPECT_NE(why.find(field), std::string::npos) << why;
    Matches matches;
    EXPECT_THROW(SeqslamSearch(MatrixXf::Ones(20, 20), o, &matches),
                 std::invalid_argument);
  };
  SeqslamSearchOptions o;
  o.ds = 0;
  fails(o, "ds");
  o = {};
  o.ds = 9;  // odd: fine for trailing only
  fails(o, "ds");
  o.placement = TrajectoryPlacement::kTrailing;
  EXPECT_TRUE(o.Check());
  o = {};
  o.vmax = 0.5;
  fails(o, "vmax");
  o = {};
  o.vstep = 0.0;
  fails(o, "vstep");
  o = {};
  o.vmin = -1.0;
  fails(o, "vmin");
  o = {};
  o.max_ratio = std::numeric_limits<double>::quiet_NaN();
  fails(o, "max_ratio");
  Matches matches;
  EXPECT_THROW(SeqslamSearch(MatrixXf(), SeqslamSearchOptions{}, &matches),
               std::invalid_argument);
  EXPECT_THROW(
      SeqslamSearchFrame(MatrixXf::Ones(20, 20), SeqslamSearchOptions{}, 20),
      std::invalid_argument);
  EXPECT_EQ(TrajectoryPlacementFromString("trailing"),
            TrajectoryPlacement::kTrailing);
  EXPECT_THROW(TrajectoryPlacementFromString("ahead"), std::invalid_argument);
}

// FHDOF-style pipeline on synthetic descriptors: SSD -> square enhancement ->
// search. A smooth random walk against itself gives the diagonal; against a
// copy with two halves swapped, two segments off the diagonal (paper Fig. 4).
TEST(SeqslamSearch, SyntheticRunAgainstItselfAndSwapped) {
  std::mt19937 rng(17);
  std::normal_distribution<float> g(0.0f, 1.0f);
  const int n = 120, d = 64;
  Descriptors run(n, d);
  Eigen::RowVectorXf x = Eigen::RowVectorXf::Zero(d);
  for (int i = 0; i < n; ++i) {
    for (int p = 0; p < d; ++p) x[p] += g(rng);
    run.row(i) = x;
  }
  Descriptors swapped(n, d);
  swapped.topRows(60) = run.bottomRows(60);
  swapped.bottomRows(60) = run.topRows(60);
  for (int pass = 0; pass < 2; ++pass) {
    const Descriptors& obs = pass == 0 ? run : swapped;
    MatrixXf diff, enhanced;
    similarity::ComputeDifferenceMatrix(run, obs, {}, &diff);
    similarity::EnhanceContrast(diff, {}, &enhanced);
    Matches matches;
    SeqslamSearch(enhanced, SeqslamSearchOptions{}, &matches);
    int correct = 0, total = 0;
    for (int j = 5; j < n - 5; ++j) {
      if (pass == 1 && j >= 55 && j < 65) continue;
      const int truth = pass == 0 ? j : (j < 60 ? j + 60 : j - 60);
      ++total;
      correct += matches[j].ref_frame == truth;
    }
    EXPECT_EQ(correct, total) << (pass == 0 ? "self" : "swapped");
  }
}

}  // namespace
}  // namespace artis::matching
