#include "artis/eval/class_coverage.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "eval_test_labels.h"
#include "test_util/test_util.h"

namespace artis::eval {
namespace {

using test::AddLine;
using test::Labels;
using test::MakeMatch;

// Three classes A [0,9], B [10,19], C [20,29] in both runs.
io::RunLabels Abc() { return Labels({{0, 0, 9}, {1, 10, 19}, {2, 20, 29}}); }

const CoverageArea& FindArea(const ClassCoverageResult& r,
                             int ref_class,
                             int obs_class) {
  for (const auto& a : r.areas) {
    if (a.ref_class == ref_class && a.obs_class == obs_class) return a;
  }
  throw std::runtime_error("no such area");
}

void ExpectCounts(const CoverageCounts& c,
                  int tp,
                  int fp,
                  int fn,
                  double p,
                  double r,
                  double f1) {
  EXPECT_EQ(c.tp, tp);
  EXPECT_EQ(c.fp, fp);
  EXPECT_EQ(c.fn, fn);
  EXPECT_NEAR(c.precision, p, 1e-12);
  EXPECT_NEAR(c.recall, r, 1e-12);
  EXPECT_NEAR(c.f1, f1, 1e-12);
}

TEST(ClassCoverage, PerfectDiagonal) {
  // obs i -> ref i: every within-class area holds 10 points, min(10, 10) = 10
  // -> coverage 1; between-class areas 0. 3 classes: 3 + 3*2 = 9 areas.
  Matches m;
  AddLine(0, 30, 0, &m);
  const ClassCoverageResult r = EvaluateClassCoverage(m, Abc(), Abc());
  EXPECT_EQ(r.num_within_areas, 3);
  EXPECT_EQ(r.num_between_areas, 6);
  ASSERT_EQ(r.areas.size(), 9u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(r.areas[c].within_class);  // within-class areas first
    EXPECT_EQ(r.areas[c].ref_class, c);
    EXPECT_DOUBLE_EQ(r.areas[c].coverage, 1.0);
    EXPECT_EQ(r.areas[c].matched_points, 10);
  }
  for (size_t a = 3; a < r.areas.size(); ++a) {
    EXPECT_FALSE(r.areas[a].within_class);
    EXPECT_EQ(r.areas[a].matched_points, 0);
  }
  EXPECT_EQ(FindArea(r, 1, 1).ref_action, "B");
  EXPECT_EQ(r.num_in_within_areas, 30);
  EXPECT_EQ(r.num_in_between_areas, 0);
  // Fixed threshold 0.5: TP 3, FP 0, FN 0 -> P = R = F1 = 1.
  EXPECT_DOUBLE_EQ(r.at_fixed.threshold, 0.5);
  ExpectCounts(r.at_fixed, 3, 0, 0, 1, 1, 1);
  // Threshold 1.0: coverage 1.0 does not exceed it -> TP 0, FN 3.
  ASSERT_EQ(r.sweep.size(), 21u);
  EXPECT_DOUBLE_EQ(r.sweep.back().threshold, 1.0);
  ExpectCounts(r.sweep.back(), 0, 0, 3, 0, 0, 0);
  // Best: the smallest threshold with F1 = 1 (0.0).
  EXPECT_DOUBLE_EQ(r.best.threshold, 0.0);
  EXPECT_DOUBLE_EQ(r.best.f1, 1.0);
  EXPECT_NE(r.Report().find("within  B x B: 10 / min(10, 10) = 1.000"),
            std::string::npos)
      << r.Report();
}

TEST(ClassCoverage, EmptyMatchSet) {
  // No points: every coverage is 0, nothing exceeds any threshold >= 0.
  // TP 0, FP 0 (precision 0/0 := 0), FN 3 -> recall 0, F1 0.
  const ClassCoverageResult r = EvaluateClassCoverage({}, Abc(), Abc());
  ExpectCounts(r.at_fixed, 0, 0, 3, 0, 0, 0);
  ExpectCounts(r.best, 0, 0, 3, 0, 0, 0);
  for (const auto& c : r.sweep) ExpectCounts(c, 0, 0, 3, 0, 0, 0);
}

TEST(ClassCoverage, AllMatchesInBetweenClassArea) {
  // obs A frames 0..9 -> ref B frames 10..19: area (ref B, obs A) holds 10
  // points / min(10, 10) = 1 -> one FP; all 3 within-class areas are FN.
  // P = 0 / 1 = 0, R = 0 / 3 = 0, F1 = 0.
  Matches m;
  AddLine(0, 10, 10, &m);
  const ClassCoverageResult r = EvaluateClassCoverage(m, Abc(), Abc());
  EXPECT_DOUBLE_EQ(FindArea(r, 1, 0).coverage, 1.0);
  EXPECT_EQ(r.num_in_between_areas, 10);
  ExpectCounts(r.at_fixed, 0, 1, 3, 0, 0, 0);
}

TEST(ClassCoverage, ThresholdEdgeIsExclusive) {
  // 5 points in a 10 x 10 within-class area: coverage exactly 0.5, which
  // does not exceed 0.5 (hit means coverage > threshold) but exceeds 0.49.
  const io::RunLabels a = Labels({{0, 0, 9}});
  Matches m;
  AddLine(0, 5, 0, &m);
  ClassCoverageOptions options;
  options.sweep_thresholds = {0.49, 0.5};
  const ClassCoverageResult r = EvaluateClassCoverage(m, a, a, options);
  ASSERT_EQ(r.areas.size(), 1u);
  EXPECT_DOUBLE_EQ(r.areas[0].coverage, 0.5);
  EXPECT_FALSE(r.areas[0].IsHit(0.5));
  EXPECT_TRUE(r.areas[0].IsHit(0.49));
  ExpectCounts(r.sweep[0], 1, 0, 0, 1, 1, 1);  // 0.49
  ExpectCounts(r.sweep[1], 0, 0, 1, 0, 0, 0);  // 0.5
  ExpectCounts(r.at_fixed, 0, 0, 1, 0, 0, 0);
  EXPECT_DOUBLE_EQ(r.best.threshold, 0.49);
}

// Reference S [0,9], D [10,19]; observation (another macro order)
// S [0,4], D [5,9], S [10,14], D [15,19]: as in the paper's Fig. 4.
io::RunLabels RefSD() { return Labels({{0, 0, 9}, {1, 10, 19}}); }
io::RunLabels ObsSDSD() {
  return Labels({{0, 0, 4}, {1, 5, 9}, {0, 10, 14}, {1, 15, 19}});
}

TEST(ClassCoverage, RepeatedClassesFollowTheOtherPath) {
  // The matcher follows the observation's path: obs 0..4 -> ref 0..4 (S),
  // obs 5..9 -> ref 10..14 (D), obs 10..14 -> ref 5..9 (S), obs 15..19 ->
  // ref 15..19 (D).
  Matches m;
  AddLine(0, 5, 0, &m);
  AddLine(5, 10, 5, &m);
  AddLine(10, 15, -5, &m);
  AddLine(15, 20, 0, &m);
  // Class union: S x S holds 10 points / min(10, 5 + 5) = 1, D x D the same;
  // 2 + 2 areas; TP 2, FP 0, FN 0.
  const ClassCoverageResult r = EvaluateClassCoverage(m, RefSD(), ObsSDSD());
  EXPECT_EQ(r.num_within_areas, 2);
  EXPECT_EQ(r.num_between_areas, 2);
  const CoverageArea& ss = FindArea(r, 0, 0);
  EXPECT_EQ(ss.obs_length, 10);
  EXPECT_EQ(ss.ref_length, 10);
  EXPECT_DOUBLE_EQ(ss.coverage, 1.0);
  EXPECT_EQ(ss.rects.size(), 2u);  // S x S1 and S x S2
  EXPECT_DOUBLE_EQ(FindArea(r, 1, 1).coverage, 1.0);
  ExpectCounts(r.at_fixed, 2, 0, 0, 1, 1, 1);

  // Segment pairs: 1 x 2 ref/obs S pairs and 1 x 2 D pairs are within-class
  // (4), each with 5 points / min(10, 5) = 1; the 4 mixed pairs are empty.
  ClassCoverageOptions seg;
  seg.area_mode = AreaMode::kSegmentPairs;
  const ClassCoverageResult s =
      EvaluateClassCoverage(m, RefSD(), ObsSDSD(), seg);
  EXPECT_EQ(s.num_within_areas, 4);
  EXPECT_EQ(s.num_between_areas, 4);
  for (const auto& a : s.areas) {
    EXPECT_DOUBLE_EQ(a.coverage, a.within_class ? 1.0 : 0.0);
    EXPECT_EQ(a.rects.size(), 1u);
  }
  ExpectCounts(s.at_fixed, 4, 0, 0, 1, 1, 1);
}

TEST(ClassCoverage, RepeatedClassesHalfCovered) {
  // As above, but the first observed S (obs 0..4) goes to ref frame 15 (D).
  Matches m;
  for (int o = 0; o < 5; ++o) m.push_back(MakeMatch(o, 15));
  AddLine(5, 10, 5, &m);
  AddLine(10, 15, -5, &m);
  AddLine(15, 20, 0, &m);
  // Class union: S x S 5 / min(10, 10) = 0.5; D x D 10 / 10 = 1;
  // (ref D, obs S) 5 / min(10, 10) = 0.5; (ref S, obs D) 0.
  // At 0.5 (exclusive): TP 1 (D), FN 1 (S), FP 0 -> P 1, R 1/2, F1 2/3.
  // At 0.45: TP 2, FP 1, FN 0 -> P 2/3, R 1, F1 2*(2/3)/(5/3) = 0.8.
  ClassCoverageOptions options;
  options.sweep_thresholds = {0.45, 0.5};
  const ClassCoverageResult r =
      EvaluateClassCoverage(m, RefSD(), ObsSDSD(), options);
  EXPECT_DOUBLE_EQ(FindArea(r, 0, 0).coverage, 0.5);
  EXPECT_DOUBLE_EQ(FindArea(r, 1, 1).coverage, 1.0);
  EXPECT_DOUBLE_EQ(FindArea(r, 1, 0).coverage, 0.5);
  EXPECT_DOUBLE_EQ(FindArea(r, 0, 1).coverage, 0.0);
  ExpectCounts(r.at_fixed, 1, 0, 1, 1, 0.5, 2.0 / 3.0);
  ExpectCounts(r.sweep[0], 2, 1, 0, 2.0 / 3.0, 1, 0.8);
  EXPECT_DOUBLE_EQ(r.best.threshold, 0.45);

  // Segment pairs: within (S, S1) 0/5, (S, S2) 5/5, (D, D1) 5/5, (D, D2) 5/5;
  // between (D, S1) 5 / min(10, 5) = 1, others 0.
  // At 0.5: TP 3, FN 1, FP 1 -> P = R = F1 = 3/4.
  options.area_mode = AreaMode::kSegmentPairs;
  const ClassCoverageResult s =
      EvaluateClassCoverage(m, RefSD(), ObsSDSD(), options);
  ExpectCounts(s.at_fixed, 3, 1, 1, 0.75, 0.75, 0.75);
}

TEST(ClassCoverage, ClassMissingFromOneRun) {
  // Reference A, B, C; observation A, B, D (C never performed, D never
  // demonstrated). Within-class areas: A, B only (C and D have none: neither
  // TP nor FN). Between-class: {A,B,C} x {A,B,D} minus A x A, B x B = 7.
  // obs i -> ref i puts obs D [20,29] onto ref C [20,29]: (C, D) coverage 1
  // -> FP. At 0.5: TP 2, FP 1, FN 0 -> P 2/3, R 1, F1 0.8.
  const io::RunLabels obs = Labels({{0, 0, 9}, {1, 10, 19}, {3, 20, 29}});
  Matches m;
  AddLine(0, 30, 0, &m);
  const ClassCoverageResult r = EvaluateClassCoverage(m, Abc(), obs);
  EXPECT_EQ(r.num_within_areas, 2);
  EXPECT_EQ(r.num_between_areas, 7);
  EXPECT_EQ(r.classes_only_in_reference, std::vector<int>({2}));
  EXPECT_EQ(r.classes_only_in_observation, std::vector<int>({3}));
  EXPECT_DOUBLE_EQ(FindArea(r, 2, 3).coverage, 1.0);
  EXPECT_EQ(FindArea(r, 2, 3).obs_action, "D");
  ExpectCounts(r.at_fixed, 2, 1, 0, 2.0 / 3.0, 1, 0.8);
}

TEST(ClassCoverage, UnlabelledFramesAndNoMatchAreIgnored) {
  // Reference A [0,9], frames 10..14 unlabelled, B [15,24];
  // observation A [0,9], B [10,19], frames 20.. unlabelled.
  // obs i -> ref i (i < 25): obs 0..9 -> A x A (10 points); obs 10..14 ->
  // unlabelled ref frames (5 ignored); obs 15..19 -> ref B 15..19: B x B 5
  // points / min(10, 10) = 0.5; obs 20..24 unlabelled (5 ignored);
  // obs 30 -> ref 0: obs frame past the labels (ignored); obs 25: kNoMatch.
  const io::RunLabels ref = Labels({{0, 0, 9}, {1, 15, 24}});
  const io::RunLabels obs = Labels({{0, 0, 9}, {1, 10, 19}});
  Matches m;
  AddLine(0, 25, 0, &m);
  m.push_back(MakeMatch(30, 0));
  m.push_back(MakeMatch(25, kNoMatch));
  const ClassCoverageResult r = EvaluateClassCoverage(m, ref, obs);
  EXPECT_EQ(r.num_matches, 27);
  EXPECT_EQ(r.num_no_match, 1);
  EXPECT_EQ(r.num_unlabelled, 11);
  EXPECT_EQ(r.num_in_within_areas, 15);
  EXPECT_DOUBLE_EQ(FindArea(r, 0, 0).coverage, 1.0);
  EXPECT_DOUBLE_EQ(FindArea(r, 1, 1).coverage, 0.5);
  // At 0.5: TP 1, FN 1 -> P 1, R 0.5, F1 2/3; at 0.45 both hit -> F1 1.
  ExpectCounts(r.at_fixed, 1, 0, 1, 1, 0.5, 2.0 / 3.0);
  ExpectCounts(r.CountsAt(0.45), 2, 0, 0, 1, 1, 1);
}

TEST(ClassCoverage, SeveralMatchesPerFrameAndDuplicates) {
  // A [0,9], B [10,19] in both runs; every obs A frame i is matched to ref i
  // (A) and ref i + 10 (B); (0, 0) is given twice. A x A 10/10 = 1 (TP),
  // (ref B, obs A) 10/10 = 1 (FP), B x B 0 (FN) -> P = R = F1 = 1/2.
  const io::RunLabels ab = Labels({{0, 0, 9}, {1, 10, 19}});
  Matches m;
  AddLine(0, 10, 0, &m);
  AddLine(0, 10, 10, &m);
  m.push_back(MakeMatch(0, 0));
  const ClassCoverageResult r = EvaluateClassCoverage(m, ab, ab);
  EXPECT_EQ(r.num_duplicates, 1);
  EXPECT_EQ(FindArea(r, 0, 0).matched_points, 10);
  ExpectCounts(r.at_fixed, 1, 1, 1, 0.5, 0.5, 0.5);
}

TEST(ClassCoverage, ClassesByNameWhenIdsAreMissing) {
  // Names only (action_id -1): ref x [0,4], y [5,9]; obs y [0,4], x [5,9].
  // obs i -> ref (i + 5) % 10 is always the same action: TP 2.
  io::RunLabels ref;
  ref.segments = {{"x", 0, 4, -1}, {"y", 5, 9, -1}};
  io::RunLabels obs;
  obs.segments = {{"y", 0, 4, -1}, {"x", 5, 9, -1}};
  Matches m;
  for (int o = 0; o < 10; ++o) m.push_back(MakeMatch(o, (o + 5) % 10));
  const ClassCoverageResult r = EvaluateClassCoverage(m, ref, obs);
  EXPECT_EQ(r.class_names, std::vector<std::string>({"x", "y"}));
  ExpectCounts(r.at_fixed, 2, 0, 0, 1, 1, 1);
}

TEST(ClassCoverage, SummaryIsMicroAverage) {
  // Perfect diagonal (TP 3, FP 0, FN 0) + all-between (TP 0, FP 1, FN 3):
  // TP 3, FP 1, FN 3 -> P 3/4, R 1/2, F1 2 * 3/8 / (5/4) = 0.6.
  Matches diag;
  AddLine(0, 30, 0, &diag);
  Matches between;
  AddLine(0, 10, 10, &between);
  const CoverageSummary s =
      SummarizeClassCoverage({EvaluateClassCoverage(diag, Abc(), Abc()),
                              EvaluateClassCoverage(between, Abc(), Abc())});
  EXPECT_EQ(s.pairs, 2);
  ExpectCounts(s.at_fixed, 3, 1, 3, 0.75, 0.5, 0.6);
  EXPECT_FALSE(s.Report().empty());
}

TEST(ClassCoverage, SweepIsMonotone) {
  // Property: raising the threshold can only remove hits, so TP and FP never
  // grow, FN never shrinks, TP + FN = number of within-class areas, and
  // recall never grows. Random labels and matches.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    auto random_labels = [&]() {
      io::RunLabels l;
      int f = 0;
      const int n = 2 + rng() % 6;
      for (int s = 0; s < n; ++s) {
        f += rng() % 3;  // unlabelled gaps
        const int len = 1 + rng() % 15;
        const int id = rng() % 4;
        l.segments.push_back(
            {std::string(1, static_cast<char>('A' + id)), f, f + len - 1, id});
        f += len;
      }
      return l;
    };
    const io::RunLabels ref = random_labels();
    const io::RunLabels obs = random_labels();
    Matches m;
    const int n_obs = obs.segments.back().end + 3;
    const int n_ref = ref.segments.back().end + 3;
    for (int o = 0; o < n_obs; ++o) {
      const int k = rng() % 3;
      for (int j = 0; j < k; ++j)
        m.push_back(MakeMatch(o, static_cast<int>(rng() % n_ref)));
    }
    ClassCoverageOptions options;
    options.area_mode =
        trial % 2 ? AreaMode::kSegmentPairs : AreaMode::kClassUnion;
    const ClassCoverageResult r = EvaluateClassCoverage(m, ref, obs, options);
    for (size_t i = 0; i < r.sweep.size(); ++i) {
      EXPECT_EQ(r.sweep[i].tp + r.sweep[i].fn, r.num_within_areas);
      EXPECT_LE(r.sweep[i].fp, r.num_between_areas);
      if (i == 0) continue;
      EXPECT_LE(r.sweep[i].tp, r.sweep[i - 1].tp);
      EXPECT_LE(r.sweep[i].fp, r.sweep[i - 1].fp);
      EXPECT_GE(r.sweep[i].fn, r.sweep[i - 1].fn);
      EXPECT_LE(r.sweep[i].recall, r.sweep[i - 1].recall);
    }
    for (const auto& c : r.sweep) EXPECT_LE(c.f1, r.best.f1);
  }
}

TEST(ClassCoverage, AreasWithoutMatches) {
  const std::vector<CoverageArea> areas = CoverageAreas(RefSD(), ObsSDSD());
  ASSERT_EQ(areas.size(), 4u);
  EXPECT_EQ(areas[0].rects.size(), 2u);
  EXPECT_EQ(areas[0].rects[1].obs_start, 10);
  EXPECT_EQ(areas[0].rects[1].ref_end, 9);
}

TEST(ClassCoverage, LabelFilesFromIo) {
  // Labels written and read back through io (action ids from the action
  // list) evaluate like the hand-written ones: a diagonal over the reference
  // order S D and the observation order S D S D gives TP 2 of 2.
  const std::string dir = artis::test::TempDir();
  const std::vector<std::string> actions = {"S", "D"};
  io::RunLabels ref;
  ref.segments = {{"S", 0, 9, -1}, {"D", 10, 19, -1}};
  io::RunLabels obs;
  obs.segments = {
      {"S", 0, 4, -1}, {"D", 5, 9, -1}, {"S", 10, 14, -1}, {"D", 15, 19, -1}};
  io::WriteRunLabels(dir + "/ref.csv", ref);
  io::WriteRunLabels(dir + "/obs.csv", obs);
  const io::RunLabels ref_read = io::ReadRunLabels(dir + "/ref.csv", actions);
  const io::RunLabels obs_read = io::ReadRunLabels(dir + "/obs.csv", actions);
  ASSERT_EQ(obs_read.segments.size(), 4u);
  EXPECT_EQ(obs_read.segments[3].action_id, 1);
  Matches m;
  AddLine(0, 5, 0, &m);
  AddLine(5, 10, 5, &m);
  AddLine(10, 15, -5, &m);
  AddLine(15, 20, 0, &m);
  const ClassCoverageResult r = EvaluateClassCoverage(m, ref_read, obs_read);
  EXPECT_EQ(r.class_names, actions);
  ExpectCounts(r.at_fixed, 2, 0, 0, 1, 1, 1);
}

TEST(ClassCoverage, RejectsBadInput) {
  const io::RunLabels good = Abc();
  EXPECT_THROW(EvaluateClassCoverage({MakeMatch(-1, 0)}, good, good),
               std::invalid_argument);
  EXPECT_THROW(EvaluateClassCoverage({MakeMatch(0, -2)}, good, good),
               std::invalid_argument);
  EXPECT_THROW(EvaluateClassCoverage({}, Labels({{0, 0, 9}, {1, 9, 12}}), good),
               std::invalid_argument);  // overlap
  EXPECT_THROW(EvaluateClassCoverage({}, good, Labels({{0, 5, 4}})),
               std::invalid_argument);
  EXPECT_THROW(EvaluateClassCoverage({}, good, Labels({{0, -1, 4}})),
               std::invalid_argument);
  ClassCoverageOptions options;
  options.sweep_thresholds = {0.5, 0.2};
  std::string why;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("greater than the previous"), std::string::npos) << why;
  EXPECT_THROW(EvaluateClassCoverage({}, good, good, options),
               std::invalid_argument);
  options = {};
  options.fixed_threshold = -0.1;
  why.clear();
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("fixed_threshold = -0.1"), std::string::npos) << why;
  EXPECT_TRUE(ClassCoverageOptions().Check());
}

}  // namespace
}  // namespace artis::eval
