#include "artis/eval/baselines.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/eval/step_accuracy.h"
#include "eval_test_labels.h"

namespace artis::eval {
namespace {

using test::Labels;

std::vector<int> RefFrames(const Matches& m) {
  std::vector<int> r;
  for (size_t j = 0; j < m.size(); ++j) {
    EXPECT_EQ(m[j].obs_frame, static_cast<int>(j));
    r.push_back(m[j].ref_frame);
  }
  return r;
}

TEST(LinearTimeWarp, HandWorkedDiagonals) {
  // round(j (m-1)/(n-1)): m 5, n 3 -> 0, 2, 4; m 10, n 4 -> 0, 3, 6, 9;
  // m 4, n 3 -> 0, 1.5 -> 2 (halves up), 3; m 3, n 5 -> 0, .5 -> 1, 1, 1.5
  // -> 2, 2.
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(5, 3)),
            (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(10, 4)),
            (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(4, 3)),
            (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(3, 5)),
            (std::vector<int>{0, 1, 1, 2, 2}));
  // Same length: the identity; one observation frame: frame 0; one
  // reference frame: everything on it; no observation: no matches.
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(4, 4)),
            (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(7, 1)), (std::vector<int>{0}));
  EXPECT_EQ(RefFrames(LinearTimeWarpMatches(1, 3)),
            (std::vector<int>{0, 0, 0}));
  EXPECT_TRUE(LinearTimeWarpMatches(5, 0).empty());
  EXPECT_THROW(LinearTimeWarpMatches(0, 5), std::invalid_argument);
  EXPECT_THROW(LinearTimeWarpMatches(5, -1), std::invalid_argument);
}

TEST(LinearTimeWarp, ExactlyRightWhenTheOrderAndTempoAgree) {
  // Reference A [0,9] B [10,19]; observation at half speed A [0,19]
  // B [20,39]: frame 19 -> round(19 * 19 / 39) = 9 (A), 20 -> 10 (B), so
  // every frame is right.
  const io::RunLabels ref = Labels({{0, 0, 9}, {1, 10, 19}});
  const io::RunLabels obs = Labels({{0, 0, 19}, {1, 20, 39}});
  const Matches m = LinearTimeWarpMatches(20, 40);
  const ClassCoverageResult cc = EvaluateClassCoverage(m, ref, obs);
  EXPECT_EQ(cc.at_fixed.tp, 2);
  EXPECT_EQ(cc.at_fixed.fp, 0);
  EXPECT_DOUBLE_EQ(cc.at_fixed.f1, 1.0);
  EXPECT_DOUBLE_EQ(EvaluateFrames(m, ref, obs).f1, 1.0);
  const StepAccuracyResult steps = EvaluateStepAccuracy(m, ref, obs);
  EXPECT_EQ(steps.correct_frames, 40);
  EXPECT_DOUBLE_EQ(steps.accuracy, 1.0);
}

TEST(LinearTimeWarp, ExactlyWrongWhenTheOrderIsSwapped) {
  // Reference A B, observation B A (10 frames each): the diagonal maps every
  // observation B frame onto reference A and vice versa.
  const io::RunLabels ref = Labels({{0, 0, 9}, {1, 10, 19}});
  const io::RunLabels obs = Labels({{1, 0, 9}, {0, 10, 19}});
  const Matches m = LinearTimeWarpMatches(20, 20);
  const ClassCoverageResult cc = EvaluateClassCoverage(m, ref, obs);
  EXPECT_EQ(cc.at_fixed.tp, 0);
  EXPECT_EQ(cc.at_fixed.fp, 2);
  EXPECT_EQ(cc.at_fixed.fn, 2);
  EXPECT_DOUBLE_EQ(cc.at_fixed.f1, 0.0);
  EXPECT_DOUBLE_EQ(EvaluateFrames(m, ref, obs).f1, 0.0);
  const StepAccuracyResult steps = EvaluateStepAccuracy(m, ref, obs);
  EXPECT_EQ(steps.correct_frames, 0);
  EXPECT_DOUBLE_EQ(steps.accuracy, 0.0);
}

TEST(RandomMatches, SeededUniformAndInRange) {
  const Matches a = RandomMatches(4, 40000, 1);
  EXPECT_EQ(RefFrames(a), RefFrames(RandomMatches(4, 40000, 1)));
  EXPECT_NE(RefFrames(a), RefFrames(RandomMatches(4, 40000, 2)));
  // The documented draw: mt19937_64(seed)() mod m.
  std::mt19937_64 rng(1);
  EXPECT_EQ(a[0].ref_frame, static_cast<int>(rng() % 4));
  std::vector<int> counts(4, 0);
  for (const Match& m : a) {
    ASSERT_GE(m.ref_frame, 0);
    ASSERT_LT(m.ref_frame, 4);
    ++counts[m.ref_frame];
  }
  // Uniform: 10000 each, within 3 % (a fixed seed: deterministic).
  for (int c : counts) EXPECT_NEAR(c, 10000, 300);
  EXPECT_TRUE(RandomMatches(3, 0, 1).empty());
  EXPECT_THROW(RandomMatches(0, 3, 1), std::invalid_argument);
}

TEST(RandomMatches, StepAccuracyNearOneOverTheClasses) {
  // Two equal halves: a random frame is in the right half half of the time.
  const io::RunLabels labels = Labels({{0, 0, 499}, {1, 500, 999}});
  double sum = 0.0;
  RandomBaselineOptions o;
  for (uint64_t seed : o.Seeds())
    sum += EvaluateStepAccuracy(RandomMatches(1000, 1000, seed), labels, labels)
               .accuracy;
  EXPECT_NEAR(sum / o.seeds, 0.5, 0.03);
}

TEST(RandomBaselineOptions, SeedsAndCheck) {
  RandomBaselineOptions o;
  EXPECT_EQ(o.Seeds(), (std::vector<uint64_t>{1, 2, 3, 4, 5}));
  o.first_seed = 10;
  o.seeds = 2;
  EXPECT_EQ(o.Seeds(), (std::vector<uint64_t>{10, 11}));
  o.seeds = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("seeds"), std::string::npos) << why;
}

}  // namespace
}  // namespace artis::eval
