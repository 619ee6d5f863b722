#include "artis/eval/frame_evaluation.h"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

#include "eval_test_labels.h"

namespace artis::eval {
namespace {

using test::AddLine;
using test::Labels;
using test::MakeMatch;

io::RunLabels Ab() { return Labels({{0, 0, 9}, {1, 10, 19}}); }

std::vector<int> Identity(int n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

TEST(FrameEvaluation, PerfectDiagonal) {
  // obs i -> ref i: 20 evaluated, 20 correct; 20 of 20 frames recalled;
  // against the identity alignment every error is 0.
  Matches m;
  AddLine(0, 20, 0, &m);
  const FrameEvaluationResult r = EvaluateFrames(m, Ab(), Ab(), Identity(20));
  EXPECT_EQ(r.num_evaluated, 20);
  EXPECT_EQ(r.num_correct, 20);
  EXPECT_EQ(r.num_recall_frames, 20);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.f1, 1.0);
  EXPECT_TRUE(r.has_alignment);
  EXPECT_EQ(r.num_aligned, 20);
  EXPECT_DOUBLE_EQ(r.mean_abs_frame_error, 0.0);
  EXPECT_DOUBLE_EQ(r.within_tolerance, 1.0);
}

TEST(FrameEvaluation, ShiftedLine) {
  // obs i -> ref i + 2 for i < 18; obs 18, 19 -> kNoMatch.
  // obs 0..7 -> ref 2..9 (A, A) correct; obs 8, 9 -> ref 10, 11 (A vs B)
  // wrong; obs 10..17 -> ref 12..19 (B, B) correct.
  // P = 16/18 = 8/9; R = 16/20 = 4/5; F1 = 2 (32/45) / (76/45) = 16/19.
  // Every error is 2: mean = median = max = 2; within 5 frames: all; within
  // 1 frame: none.
  Matches m;
  AddLine(0, 18, 2, &m);
  m.push_back(MakeMatch(18, kNoMatch));
  m.push_back(MakeMatch(19, kNoMatch));
  const FrameEvaluationResult r = EvaluateFrames(m, Ab(), Ab(), Identity(20));
  EXPECT_EQ(r.num_no_match, 2);
  EXPECT_EQ(r.num_evaluated, 18);
  EXPECT_EQ(r.num_correct, 16);
  EXPECT_NEAR(r.precision, 8.0 / 9.0, 1e-12);
  EXPECT_NEAR(r.recall, 0.8, 1e-12);
  EXPECT_NEAR(r.f1, 16.0 / 19.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.mean_abs_frame_error, 2.0);
  EXPECT_DOUBLE_EQ(r.median_abs_frame_error, 2.0);
  EXPECT_EQ(r.max_abs_frame_error, 2);
  EXPECT_DOUBLE_EQ(r.within_tolerance, 1.0);
  FrameEvaluationOptions tight;
  tight.frame_tolerance = 1;
  EXPECT_DOUBLE_EQ(
      EvaluateFrames(m, Ab(), Ab(), Identity(20), tight).within_tolerance, 0.0);
  EXPECT_NE(r.Report().find("precision 0.889 recall 0.800"), std::string::npos)
      << r.Report();
}

TEST(FrameEvaluation, EmptyMatchSet) {
  // Nothing evaluated: precision 0/0 := 0; recall 0/20 = 0; no alignment.
  const FrameEvaluationResult r = EvaluateFrames({}, Ab(), Ab());
  EXPECT_EQ(r.num_recall_frames, 20);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.f1, 0.0);
  EXPECT_FALSE(r.has_alignment);
  EXPECT_EQ(r.Report().find("alignment"), std::string::npos);
}

TEST(FrameEvaluation, UnlabelledUnmatchableAndSeveralMatches) {
  // Reference A [0,4], B [5,9]. Observation A [0,4], C [5,7] (C not in the
  // reference), 8..9 unlabelled, B [10,14].
  // Points: (0,0) correct, (0,5) A vs B wrong, (1,1) correct (given twice:
  // 1 duplicate), (5,5) C vs B wrong, (8,8) obs unlabelled, (10,7) B correct,
  // obs 11 kNoMatch.
  // Evaluated 5, correct 3 -> P = 3/5. Labelled obs frames 5 + 3 + 5 = 13;
  // without C: 10; recalled: 0, 1, 10 -> R = 3/10, F1 = 2 (0.18) / 0.9 = 0.4.
  // Counting C frames: R = 3/13.
  // True alignment identity on obs 0..9, -1 from 10: errors of (0,0) 0,
  // (0,5) 5, (1,1) 0, (5,5) 0, (8,8) 0 -> mean 1, median 0, max 5.
  const io::RunLabels ref = Labels({{0, 0, 4}, {1, 5, 9}});
  const io::RunLabels obs = Labels({{0, 0, 4}, {2, 5, 7}, {1, 10, 14}});
  const Matches m = {MakeMatch(0, 0),
                     MakeMatch(0, 5),
                     MakeMatch(1, 1),
                     MakeMatch(1, 1),
                     MakeMatch(5, 5),
                     MakeMatch(8, 8),
                     MakeMatch(10, 7),
                     MakeMatch(11, kNoMatch)};
  std::vector<int> truth = Identity(10);
  truth.resize(15, -1);
  const FrameEvaluationResult r = EvaluateFrames(m, ref, obs, truth);
  EXPECT_EQ(r.num_matches, 8);
  EXPECT_EQ(r.num_duplicates, 1);
  EXPECT_EQ(r.num_no_match, 1);
  EXPECT_EQ(r.num_unlabelled, 1);
  EXPECT_EQ(r.num_evaluated, 5);
  EXPECT_EQ(r.num_correct, 3);
  EXPECT_EQ(r.num_labelled_obs_frames, 13);
  EXPECT_EQ(r.num_recall_frames, 10);
  EXPECT_EQ(r.num_recalled_frames, 3);
  EXPECT_NEAR(r.precision, 0.6, 1e-12);
  EXPECT_NEAR(r.recall, 0.3, 1e-12);
  EXPECT_NEAR(r.f1, 0.4, 1e-12);
  EXPECT_EQ(r.num_aligned, 5);
  EXPECT_DOUBLE_EQ(r.mean_abs_frame_error, 1.0);
  EXPECT_DOUBLE_EQ(r.median_abs_frame_error, 0.0);
  EXPECT_EQ(r.max_abs_frame_error, 5);
  EXPECT_DOUBLE_EQ(r.within_tolerance, 1.0);  // 5 <= 5

  FrameEvaluationOptions all;
  all.count_unmatchable_frames = true;
  const FrameEvaluationResult a = EvaluateFrames(m, ref, obs, {}, all);
  EXPECT_EQ(a.num_recall_frames, 13);
  EXPECT_NEAR(a.recall, 3.0 / 13.0, 1e-12);
  EXPECT_FALSE(a.has_alignment);
}

TEST(FrameEvaluation, MedianOfEvenCount) {
  // Errors 1 and 4 -> median 2.5, mean 2.5.
  const Matches m = {MakeMatch(0, 1), MakeMatch(1, 5)};
  const FrameEvaluationResult r = EvaluateFrames(m, Ab(), Ab(), Identity(20));
  EXPECT_DOUBLE_EQ(r.median_abs_frame_error, 2.5);
  EXPECT_DOUBLE_EQ(r.mean_abs_frame_error, 2.5);
}

TEST(FrameEvaluation, RejectsBadInput) {
  EXPECT_THROW(EvaluateFrames({MakeMatch(-1, 0)}, Ab(), Ab()),
               std::invalid_argument);
  EXPECT_THROW(EvaluateFrames({MakeMatch(0, -3)}, Ab(), Ab()),
               std::invalid_argument);
  EXPECT_THROW(EvaluateFrames({}, Ab(), Ab(), {0, -2}), std::invalid_argument);
  EXPECT_THROW(EvaluateFrames({}, Labels({{0, 0, 5}, {1, 5, 9}}), Ab()),
               std::invalid_argument);
  FrameEvaluationOptions options;
  options.frame_tolerance = -1;
  std::string why;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("frame_tolerance = -1"), std::string::npos) << why;
  EXPECT_THROW(EvaluateFrames({}, Ab(), Ab(), {}, options),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::eval
