#include "artis/online/action_tracker.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "artis/online/anticipation.h"
#include "synthetic_runs.h"

namespace artis::online {
namespace {

io::RunLabels Abc() {
  io::RunLabels l;
  l.segments = {{"A", 0, 9, -1}, {"B", 10, 19, -1}, {"C", 20, 29, -1}};
  return l;
}

const std::vector<std::string> kNames = {"A", "B", "C"};

Matches Pieces(const std::vector<std::pair<int, int>>& obs_to_ref_start) {
  // Ten frames per piece: obs 10 k + i -> ref start + i.
  Matches m;
  for (size_t k = 0; k < obs_to_ref_start.size(); ++k) {
    for (int i = 0; i < 10; ++i) {
      Match x;
      x.obs_frame = obs_to_ref_start[k].first + i;
      x.ref_frame = obs_to_ref_start[k].second + i;
      m.push_back(x);
    }
  }
  return m;
}

TEST(TrackMatches, ReferenceOrderHandWorked) {
  // Identity matches. Hysteresis 5: A becomes current at frame 4, B at 14, C
  // at 24. Before A: next = the first segment's action. On A (not yet
  // visited) next = first pending other action = B; on B next = C; on C
  // nothing is pending and C has no successor.
  const auto e =
      TrackMatches(Pieces({{0, 0}, {10, 10}, {20, 20}}), 30, Abc(), kNames, 30);
  ASSERT_EQ(e.size(), 30u);
  EXPECT_EQ(e[3].action, "");
  EXPECT_EQ(e[3].next_action, "A");
  EXPECT_EQ(e[4].action, "A");
  EXPECT_EQ(e[4].next_action, "B");
  EXPECT_EQ(e[13].action, "A");
  EXPECT_EQ(e[14].action, "B");
  EXPECT_EQ(e[14].next_action, "C");
  EXPECT_EQ(e[24].action, "C");
  EXPECT_EQ(e[24].next_action, "");
  EXPECT_EQ(e[24].ref_frame, 24);
  // Both transitions announced on the frame before; current action wrong on
  // the 4 hysteresis frames of each segment: 18 of 30.
  std::vector<std::string> cur, next;
  for (const auto& x : e) {
    cur.push_back(x.action);
    next.push_back(x.next_action);
  }
  const AnticipationReport r = EvaluateAnticipation(Abc(), cur, next);
  EXPECT_EQ(r.num_transitions, 2);
  EXPECT_EQ(r.num_anticipated, 2);
  EXPECT_EQ(r.correct_frames, 18);
}

TEST(TrackMatches, ReorderedObservationFollowsFirstPending) {
  // The observation does A C B: obs 10..19 -> ref C, obs 20..29 -> ref B.
  // On A next = B (the reference's next; wrong for A -> C); on C next = B
  // (skipped, pending: right for C -> B); on B nothing else is pending, so
  // B's reference successor C.
  io::RunLabels obs;
  obs.segments = {{"A", 0, 9, -1}, {"C", 10, 19, -1}, {"B", 20, 29, -1}};
  const auto e =
      TrackMatches(Pieces({{0, 0}, {10, 20}, {20, 10}}), 30, Abc(), kNames, 30);
  EXPECT_EQ(e[9].next_action, "B");
  EXPECT_EQ(e[14].action, "C");
  EXPECT_EQ(e[19].next_action, "B");
  EXPECT_EQ(e[24].action, "B");
  EXPECT_EQ(e[24].next_action, "C");
  std::vector<std::string> cur, next;
  for (const auto& x : e) {
    cur.push_back(x.action);
    next.push_back(x.next_action);
  }
  const AnticipationReport r = EvaluateAnticipation(obs, cur, next);
  EXPECT_EQ(r.num_transitions, 2);
  EXPECT_EQ(r.num_anticipated, 1);
}

TEST(TrackMatches, UnmatchedFramesAndFirstMatchRule) {
  // Only obs 0..4 matched (to ref 10..14: B); frames 5..9 have no match and
  // keep the current action; a second match for frame 0 is ignored.
  Matches m;
  for (int o = 0; o < 5; ++o) {
    Match x;
    x.obs_frame = o;
    x.ref_frame = 10 + o;
    m.push_back(x);
  }
  Match extra;
  extra.obs_frame = 0;
  extra.ref_frame = 0;
  m.push_back(extra);
  Match outside;
  outside.obs_frame = 99;  // past obs_frames: ignored
  outside.ref_frame = 0;
  m.push_back(outside);
  const auto e = TrackMatches(m, 10, Abc(), kNames, 30);
  ASSERT_EQ(e.size(), 10u);
  EXPECT_EQ(e[0].ref_frame, 10);
  EXPECT_EQ(e[4].action, "B");
  EXPECT_EQ(e[7].ref_frame, kNoMatch);
  EXPECT_FALSE(e[7].announced);
  EXPECT_EQ(e[7].action, "B");
  Match bad;
  bad.obs_frame = 0;
  bad.ref_frame = 30;
  EXPECT_THROW(TrackMatches({bad}, 1, Abc(), kNames, 30),
               std::invalid_argument);
  // Labels past the reference's end.
  EXPECT_THROW(TrackMatches({}, 1, Abc(), kNames, 25), std::invalid_argument);
}

TEST(ActionTracker, SameEstimatesAsTheRecognizer) {
  // The recognizer's own matches through a separate tracker give the same
  // actions, next actions, progress and time to next, frame by frame.
  const auto models = test::MakeActions(4, 32, 20, 3);
  test::RunSpec spec;
  spec.order = {0, 1, 2, 3};
  spec.lengths = {60, 50, 70, 40};
  spec.seed = 5;
  io::RunLabels ref_labels;
  const Descriptors reference = test::MakeRun(models, spec, &ref_labels);
  spec.order = {0, 2, 1, 3};
  spec.lengths = {55, 65, 45, 50};
  spec.noise = 0.3f;
  spec.seed = 6;
  io::RunLabels obs_labels;
  const Descriptors obs = test::MakeRun(models, spec, &obs_labels);
  const auto names = test::ActionNames(4);
  OnlineRecognizer recognizer(reference, ref_labels, names);
  std::vector<std::string> actions;
  const io::RunLabels resolved = ResolveReferenceActions(
      ref_labels, names, static_cast<int>(reference.rows()), &actions);
  ActionTracker tracker(resolved,
                        actions,
                        static_cast<int>(reference.rows()),
                        recognizer.options());
  int changes = 0;
  std::string last;
  for (Eigen::Index t = 0; t < obs.rows(); ++t) {
    const Estimate e = recognizer.Push(obs.row(t));
    Match m;
    m.obs_frame = e.frame;
    m.ref_frame = e.ref_frame;
    m.score = e.score;
    Estimate f;
    tracker.Update(m, e.confidence, &f);
    ASSERT_EQ(f.action, e.action) << "frame " << t;
    ASSERT_EQ(f.next_action, e.next_action) << "frame " << t;
    ASSERT_EQ(f.segment, e.segment) << "frame " << t;
    ASSERT_DOUBLE_EQ(f.progress, e.progress) << "frame " << t;
    ASSERT_DOUBLE_EQ(f.speed, e.speed) << "frame " << t;
    changes += e.action != last;
    last = e.action;
  }
  EXPECT_GE(changes, 4);  // the run went through the actions
  // Reset starts over.
  tracker.Reset();
  Estimate f;
  Match m;
  m.obs_frame = 0;
  m.ref_frame = 0;
  tracker.Update(m, 1.0f, &f);
  EXPECT_EQ(f.action, "");
  EXPECT_EQ(f.next_action, "A");
}

}  // namespace
}  // namespace artis::online
