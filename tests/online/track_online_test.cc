#include <gtest/gtest.h>

#include "artis/matching/matcher.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/online/online_recognizer.h"
#include "synthetic_runs.h"

namespace artis::online {
namespace {

// OnlineMethod::kTrack delegates to tracking::StepTracker: on a run with the
// steps in another order it reports the true current action on most frames,
// with one probability per action; the paper's methods report one-hot
// probabilities at their current action.
TEST(OnlineTrack, FollowsAnotherOrderWithActionProbabilities) {
  const auto models = test::MakeActions(5, 48, 30, 7);
  const auto names = test::ActionNames(5);
  io::RunLabels ref_labels, obs_labels;
  test::RunSpec ref;
  ref.order = {0, 1, 2, 3, 4};
  ref.lengths = {80, 100, 70, 90, 80};
  ref.noise = 0.1f;
  ref.seed = 11;
  const Descriptors reference = test::MakeRun(models, ref, &ref_labels);
  test::RunSpec obs;
  obs.order = {0, 3, 1, 2, 4};
  obs.lengths = {60, 110, 90, 60, 100};
  obs.noise = 0.15f;
  obs.warp = 1.2f;
  obs.seed = 5;
  const Descriptors observation = test::MakeRun(models, obs, &obs_labels);
  const std::vector<int> truth = obs_labels.FrameActions(observation.rows());

  OnlineRecognizerOptions o;
  o.method = OnlineMethodFromString("track");
  OnlineRecognizer r(reference, ref_labels, names, o);
  int ok = 0;
  for (int t = 0; t < observation.rows(); ++t) {
    const Estimate e = r.Push(observation.row(t));
    ok += e.action_id == truth[t];
    ASSERT_EQ(e.action_probabilities.size(), names.size());
    double sum = 0.0;
    for (double p : e.action_probabilities) sum += p;
    EXPECT_LE(sum, 1.0 + 1e-6);
    EXPECT_NEAR(e.confidence, e.action_probabilities[e.action_id], 1e-6);
  }
  EXPECT_GE(static_cast<double>(ok) / observation.rows(), 0.9);

  OnlineRecognizerOptions paper;
  paper.method = OnlineMethod::kSeqslam;
  OnlineRecognizer s(reference, ref_labels, names, paper);
  for (int t = 0; t < observation.rows(); ++t) {
    const Estimate e = s.Push(observation.row(t));
    ASSERT_EQ(e.action_probabilities.size(), names.size());
    double sum = 0.0;
    for (double p : e.action_probabilities) sum += p;
    if (e.action_id < 0) {
      EXPECT_EQ(sum, 0.0);
    } else {
      EXPECT_EQ(e.action_probabilities[e.action_id], 1.0);
      EXPECT_EQ(sum, 1.0);
    }
  }
}

TEST(OnlineTrack, OptionsFromTheMatchersTrackGroup) {
  matching::MatcherOptions m;
  matching::ApplyMatcherOptionsJson(
      R"({"method": "track", "track": {"emission": {"beta": 3.5}}})", &m);
  const OnlineRecognizerOptions o = OnlineOptionsFromMatcher(m);
  EXPECT_EQ(o.method, OnlineMethod::kTrack);
  EXPECT_EQ(o.tracker.emission.beta, 3.5);
  EXPECT_EQ(o.track_features.method, matching::kTrackFeatureMethod);
}

}  // namespace
}  // namespace artis::online
