#include "artis/eval/step_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "eval_test_labels.h"

namespace artis::eval {
namespace {

using test::AddLine;
using test::Labels;
using test::MakeMatch;

io::RunLabels Abc() { return Labels({{0, 0, 9}, {1, 10, 19}, {2, 20, 29}}); }

TEST(StepAccuracy, PerfectAlignment) {
  Matches m;
  AddLine(0, 30, 0, &m);
  const StepAccuracyResult r = EvaluateStepAccuracy(m, Abc(), Abc());
  EXPECT_EQ(r.labelled_frames, 30);
  EXPECT_EQ(r.correct_frames, 30);
  EXPECT_EQ(r.unmatched_frames, 0);
  EXPECT_DOUBLE_EQ(r.accuracy, 1.0);
  ASSERT_EQ(r.classes.size(), 3u);
  for (const auto& c : r.classes) {
    EXPECT_DOUBLE_EQ(c.accuracy, 1.0);
    EXPECT_DOUBLE_EQ(c.f1, 1.0);
  }
}

TEST(StepAccuracy, ADeliberatelyBadClassIsVisible) {
  // A -> A (right), B -> C (the "mirrored" step: every B frame matched to
  // C), C -> C for obs 20..24, obs 25..29 unmatched (wrong).
  // Overall: (10 + 0 + 5) / 30. Per class: A 10/10; B support 10,
  // predicted 0, correct 0 -> accuracy 0, F1 0; C support 10, predicted
  // 10 (B's) + 5 = 15, correct 5 -> accuracy 0.5, precision 1/3, F1 0.4.
  Matches m;
  AddLine(0, 10, 0, &m);
  AddLine(10, 20, 10, &m);
  AddLine(20, 25, 0, &m);
  for (int o = 25; o < 30; ++o) m.push_back(MakeMatch(o, kNoMatch));
  StepAccuracyResult r = EvaluateStepAccuracy(m, Abc(), Abc());
  EXPECT_EQ(r.labelled_frames, 30);
  EXPECT_EQ(r.matched_frames, 25);
  EXPECT_EQ(r.unmatched_frames, 5);
  EXPECT_EQ(r.correct_frames, 15);
  EXPECT_DOUBLE_EQ(r.accuracy, 0.5);
  const auto& a = r.classes[0];
  const auto& b = r.classes[1];
  const auto& c = r.classes[2];
  EXPECT_EQ(a.action, "A");
  EXPECT_DOUBLE_EQ(a.accuracy, 1.0);
  EXPECT_DOUBLE_EQ(a.f1, 1.0);
  EXPECT_EQ(b.support, 10);
  EXPECT_EQ(b.predicted, 0);
  EXPECT_DOUBLE_EQ(b.accuracy, 0.0);
  EXPECT_DOUBLE_EQ(b.f1, 0.0);
  EXPECT_EQ(c.support, 10);
  EXPECT_EQ(c.predicted, 15);
  EXPECT_EQ(c.correct, 5);
  EXPECT_DOUBLE_EQ(c.accuracy, 0.5);
  EXPECT_DOUBLE_EQ(c.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.f1, 0.4);

  // Class coverage of the same matches: A 10/10 hit, B 0/10 missed, C
  // 5/10 = 0.5, not above 0.5 (missed), above 0.45.
  const ClassCoverageResult cc = EvaluateClassCoverage(m, Abc(), Abc());
  AddClassCoverage(cc, 0.5, &r);
  EXPECT_TRUE(r.classes[0].has_coverage);
  EXPECT_DOUBLE_EQ(r.classes[0].coverage, 1.0);
  EXPECT_TRUE(r.classes[0].coverage_hit);
  EXPECT_DOUBLE_EQ(r.classes[1].coverage, 0.0);
  EXPECT_FALSE(r.classes[1].coverage_hit);
  EXPECT_DOUBLE_EQ(r.classes[2].coverage, 0.5);
  EXPECT_FALSE(r.classes[2].coverage_hit);
  AddClassCoverage(cc, 0.45, &r);
  EXPECT_TRUE(r.classes[2].coverage_hit);
  EXPECT_NE(r.Report().find("B: support 10"), std::string::npos) << r.Report();
}

TEST(StepAccuracy, FirstMatchPerFrameUnlabelledAndMissingClasses) {
  // Reference A [0,4], gap 5..9, B [10,14]; observation A [0,4], C [5,9]
  // (not in the reference). obs 0: first match ref 12 (B, wrong), then ref
  // 0 (ignored). obs 1: ref 7 (unlabelled: predicted none, wrong). obs 2..4
  // right. obs 5..9 (C) -> ref 10..14: wrong, C not in the reference.
  const io::RunLabels ref = Labels({{0, 0, 4}, {1, 10, 14}});
  const io::RunLabels obs = Labels({{0, 0, 4}, {2, 5, 9}});
  Matches m = {MakeMatch(0, 12), MakeMatch(0, 0), MakeMatch(1, 7)};
  AddLine(2, 5, 0, &m);
  AddLine(5, 10, 5, &m);
  const StepAccuracyResult r = EvaluateStepAccuracy(m, ref, obs);
  EXPECT_EQ(r.labelled_frames, 10);
  EXPECT_EQ(r.matched_frames, 10);
  EXPECT_EQ(r.correct_frames, 3);
  EXPECT_DOUBLE_EQ(r.accuracy, 0.3);
  ASSERT_EQ(r.classes.size(), 3u);
  EXPECT_TRUE(r.classes[0].in_reference && r.classes[0].in_observation);
  EXPECT_TRUE(r.classes[1].in_reference);
  EXPECT_FALSE(r.classes[1].in_observation);
  EXPECT_TRUE(std::isnan(r.classes[1].accuracy));  // no support
  EXPECT_EQ(r.classes[1].predicted, 6);            // obs 0 and C's frames
  EXPECT_FALSE(r.classes[2].in_reference);
  EXPECT_DOUBLE_EQ(r.classes[2].accuracy, 0.0);
}

TEST(StepAccuracy, EmptyAndInvalid) {
  const StepAccuracyResult r = EvaluateStepAccuracy({}, Abc(), Abc());
  EXPECT_EQ(r.labelled_frames, 30);
  EXPECT_EQ(r.unmatched_frames, 30);
  EXPECT_DOUBLE_EQ(r.accuracy, 0.0);
  EXPECT_THROW(EvaluateStepAccuracy({MakeMatch(-1, 0)}, Abc(), Abc()),
               std::invalid_argument);
  EXPECT_THROW(EvaluateStepAccuracy({MakeMatch(0, -2)}, Abc(), Abc()),
               std::invalid_argument);
}

TEST(StepAccuracy, PoolClassScoresSumsPairs) {
  Matches right, wrong;
  AddLine(0, 30, 0, &right);
  AddLine(0, 10, 10, &wrong);  // A -> B
  AddLine(10, 30, 0, &wrong);
  std::vector<StepAccuracyResult> rs = {
      EvaluateStepAccuracy(right, Abc(), Abc()),
      EvaluateStepAccuracy(wrong, Abc(), Abc())};
  AddClassCoverage(EvaluateClassCoverage(right, Abc(), Abc()), 0.5, &rs[0]);
  AddClassCoverage(EvaluateClassCoverage(wrong, Abc(), Abc()), 0.5, &rs[1]);
  const std::vector<PooledClassScore> p = PoolClassScores(rs);
  ASSERT_EQ(p.size(), 3u);
  // A: 20 frames, 10 right; predicted A only in the first pair (10).
  EXPECT_EQ(p[0].action, "A");
  EXPECT_EQ(p[0].pairs, 2);
  EXPECT_EQ(p[0].support, 20);
  EXPECT_EQ(p[0].correct, 10);
  EXPECT_DOUBLE_EQ(p[0].accuracy, 0.5);
  EXPECT_DOUBLE_EQ(p[0].precision, 1.0);
  EXPECT_EQ(p[0].coverage_areas, 2);
  EXPECT_EQ(p[0].coverage_hits, 1);
  EXPECT_DOUBLE_EQ(p[0].mean_coverage, 0.5);
  // B: 20 right of 20; predicted 10 + 20 = 30.
  EXPECT_DOUBLE_EQ(p[1].accuracy, 1.0);
  EXPECT_EQ(p[1].predicted, 30);
  EXPECT_EQ(p[1].coverage_hits, 2);
}

TEST(StepAccuracy, UnusedActionIdsAreNotPooled) {
  // Ids from an action list with a gap: id 1 is in neither run.
  const io::RunLabels l = Labels({{0, 0, 9}, {2, 10, 19}});
  Matches m;
  AddLine(0, 20, 0, &m);
  const StepAccuracyResult r = EvaluateStepAccuracy(m, l, l);
  ASSERT_EQ(r.classes.size(), 3u);
  EXPECT_FALSE(r.classes[1].in_reference || r.classes[1].in_observation);
  const std::vector<PooledClassScore> p = PoolClassScores({r});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].action, "A");
  EXPECT_EQ(p[1].action, "C");
  EXPECT_DOUBLE_EQ(p[1].accuracy, 1.0);
}

}  // namespace
}  // namespace artis::eval
