#include "artis/online/anticipation.h"

#include <gtest/gtest.h>

namespace artis::online {
namespace {

io::RunLabels Labels() {
  io::RunLabels l;
  l.segments = {{"A", 0, 4, 0}, {"B", 5, 9, 1}, {"C", 10, 14, 2}};
  return l;
}

TEST(Anticipation, HandWorkedRun) {
  // Frame:     0    1    2    3    4    5    6    7    8    9    10..14
  // current:   -    A    A    A    A    A    B    B    B    B    C ...
  // next:      ""   X    B    B    B    B    X    X    C    C    "" ...
  std::vector<std::string> cur = {
      "", "A", "A", "A", "A", "A", "B", "B", "B", "B", "C", "C", "C", "C", "C"};
  std::vector<std::string> next = {
      "", "X", "B", "B", "B", "B", "X", "X", "C", "C", "", "", "", "", ""};
  const AnticipationReport r = EvaluateAnticipation(Labels(), cur, next);
  ASSERT_EQ(r.num_transitions, 2);
  EXPECT_TRUE(r.transitions[0].anticipated);
  EXPECT_EQ(r.transitions[0].frame, 5);
  EXPECT_EQ(r.transitions[0].frames_early, 3);  // frames 2, 3, 4
  EXPECT_EQ(r.transitions[1].frames_early, 2);  // frames 8, 9
  EXPECT_EQ(r.num_anticipated, 2);
  EXPECT_DOUBLE_EQ(r.mean_frames_early, 2.5);
  // Wrong: frame 0 (none) and frame 5 (still A).
  EXPECT_EQ(r.labelled_frames, 15);
  EXPECT_EQ(r.correct_frames, 13);
  EXPECT_DOUBLE_EQ(r.current_accuracy, 13.0 / 15.0);
  EXPECT_NE(r.ToJson().find("\"num_anticipated\":2"), std::string::npos);
  EXPECT_NE(r.Report().find("A -> B"), std::string::npos);
}

TEST(Anticipation, MissedSkippedAndUnannounced) {
  AnticipationOptions o;
  o.require_announced = true;
  o.warmup_frames = 2;
  AnticipationEvaluator e(Labels(), o);
  for (int f = 0; f < 4; ++f) e.Add(f, "A", "B", true);
  e.Add(4, "A", "B", false);  // not announced: the streak breaks
  // Frames 5..8 dropped (real time); frame 9 announces C.
  e.Add(9, "B", "C", true);
  // Frames 10..14 never arrive.
  const AnticipationReport r = e.Finish();
  EXPECT_FALSE(r.transitions[0].anticipated);
  EXPECT_EQ(r.transitions[0].announced_next, "B");
  EXPECT_TRUE(r.transitions[1].anticipated);
  EXPECT_EQ(r.transitions[1].frames_early, 1);
  EXPECT_EQ(r.labelled_frames, 13);  // frames 2..14
  EXPECT_EQ(r.correct_frames, 4);    // frames 2, 3, 4 (A) and 9 (B)
  EXPECT_THROW(e.Add(3, "A", "B"), std::invalid_argument);
}

TEST(Anticipation, NoTransitions) {
  io::RunLabels l;
  l.segments = {{"A", 0, 9, 0}};
  const AnticipationReport r = EvaluateAnticipation(
      l, std::vector<std::string>(10, "A"), std::vector<std::string>(10, ""));
  EXPECT_EQ(r.num_transitions, 0);
  EXPECT_TRUE(std::isnan(r.anticipation_rate));
  EXPECT_DOUBLE_EQ(r.current_accuracy, 1.0);
  EXPECT_NE(r.ToJson().find("\"anticipation_rate\":null"), std::string::npos);
}

}  // namespace
}  // namespace artis::online
