#include <gtest/gtest.h>

#include <algorithm>

#include "artis/deep/cnn_features.h"
#include "artis/deep/cnn_frame_features.h"
#include "artis/features/feature_cache.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "artis/tracking/step_tracker.h"
#include "artis/util/check.h"
#include "synthetic_runs.h"
#include "test_util/test_util.h"

namespace artis::online {
namespace {

// Five synthetic actions; the observation (another speed, more noise) does
// step 3 between steps 0 and 1.
struct MovedStepTask {
  std::vector<std::string> names;
  Descriptors reference;
  io::RunLabels ref_labels;
  Descriptors observation;
  io::RunLabels obs_labels;
};

MovedStepTask MakeMovedStepTask() {
  const auto models = test::MakeActions(5, 48, 30, 7);
  MovedStepTask task;
  task.names = test::ActionNames(5);
  test::RunSpec ref;
  ref.order = {0, 1, 2, 3, 4};
  ref.lengths = {80, 100, 70, 90, 80};
  ref.noise = 0.1f;
  ref.seed = 11;
  task.reference = test::MakeRun(models, ref, &task.ref_labels);
  test::RunSpec obs;
  obs.order = {0, 3, 1, 2, 4};
  obs.lengths = {60, 110, 90, 60, 100};
  obs.noise = 0.15f;
  obs.warp = 1.2f;
  obs.seed = 5;
  task.observation = test::MakeRun(models, obs, &task.obs_labels);
  return task;
}

// OnlineMethod::kTrack delegates to tracking::StepTracker: on a run with the
// steps in another order it reports the true current action on most frames,
// with one probability per action; the paper's methods report one-hot
// probabilities at their current action.
TEST(OnlineTrack, FollowsAnotherOrderWithActionProbabilities) {
  const MovedStepTask task = MakeMovedStepTask();
  const auto& [names, reference, ref_labels, observation, obs_labels] = task;
  const std::vector<int> truth = obs_labels.FrameActions(observation.rows());

  OnlineRecognizerOptions o;
  o.method = OnlineMethodFromString("track");
  // The default confidence (posterior x the evidence's running agreement) is
  // at most the posterior; with kPosterior it is the posterior.
  OnlineRecognizerOptions op = o;
  op.tracker.confidence = tracking::ConfidenceMode::kPosterior;
  OnlineRecognizer r(reference, ref_labels, names, op);
  OnlineRecognizer rd(reference, ref_labels, names, o);
  int ok = 0;
  for (int t = 0; t < observation.rows(); ++t) {
    const Estimate e = r.Push(observation.row(t));
    const Estimate d = rd.Push(observation.row(t));
    EXPECT_EQ(d.action_id, e.action_id);
    EXPECT_LE(d.confidence, e.confidence + 1e-6);
    EXPECT_GT(d.confidence, 0.0);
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

// tracker.fixed_lag L carried through the on-line API: frame by frame the
// estimate's lagged step is tracking::StepTracker's (same reference, labels
// and options) — frame t − L (-1 for the first L frames), its action (index
// and name), smoothed probability and confidence (the probability times the
// factor of the frame's confidence), the probability at a few frames checked
// against TrackSequence's forward-backward posterior of the prefix (the known
// answer of StepTrackerTest.FixedLagEqualsTheSmoothedPosteriorOfThePrefix);
// the causal outputs are those without the lag. The paper's methods have no
// lag (fixed_lag 0, lagged_frame -1) whatever tracker.fixed_lag says.
TEST(OnlineTrack, FixedLagEqualsTheStepTrackersLaggedOutput) {
  const MovedStepTask task = MakeMovedStepTask();
  const auto& [names, reference, ref_labels, observation, obs_labels] = task;
  const int kActions = static_cast<int>(names.size());
  const int n = static_cast<int>(observation.rows());
  const std::vector<int> truth = obs_labels.FrameActions(n);

  OnlineRecognizerOptions plain_options;
  plain_options.method = OnlineMethod::kTrack;
  OnlineRecognizer plain(reference, ref_labels, names, plain_options);
  std::vector<Estimate> causal;
  for (int t = 0; t < n; ++t) causal.push_back(plain.Push(observation.row(t)));
  for (const Estimate& e : causal) {
    EXPECT_EQ(e.fixed_lag, 0);
    EXPECT_EQ(e.lagged_frame, -1);
    EXPECT_EQ(e.lagged_action_id, -1);
    EXPECT_EQ(e.lagged_action, "");
    EXPECT_EQ(e.lagged_confidence, 0.0);
  }

  for (int lag : {1, 5, 12}) {
    OnlineRecognizerOptions o = plain_options;
    o.tracker.fixed_lag = lag;
    OnlineRecognizer r(reference, ref_labels, names, o);
    const io::RunLabels& labels = r.reference_labels();
    tracking::StepTracker tracker(reference, labels, kActions, o.tracker);
    std::vector<Estimate> es;
    int lagged_ok = 0, causal_ok = 0;
    for (int t = 0; t < n; ++t) {
      const Estimate e = r.Push(observation.row(t));
      const tracking::StepEstimate s = tracker.Step(observation.row(t));
      ASSERT_EQ(e.fixed_lag, lag);
      ASSERT_EQ(e.lagged_frame, s.lagged_frame) << "lag " << lag << " t " << t;
      ASSERT_EQ(e.lagged_frame, t < lag ? -1 : t - lag);
      ASSERT_EQ(e.lagged_action_id, s.lagged_action_id)
          << "lag " << lag << " t " << t;
      ASSERT_EQ(e.lagged_action,
                s.lagged_action_id >= 0 ? names[s.lagged_action_id] : "");
      ASSERT_EQ(e.lagged_probability, s.lagged_probability)
          << "lag " << lag << " t " << t;
      ASSERT_EQ(e.lagged_confidence, s.lagged_confidence)
          << "lag " << lag << " t " << t;
      if (e.lagged_action_id >= 0 && e.action_id >= 0 &&
          e.action_probabilities[e.action_id] > 0.0) {
        ASSERT_NEAR(e.lagged_confidence,
                    e.lagged_probability * e.confidence /
                        e.action_probabilities[e.action_id],
                    1e-6)  // Estimate::confidence is a float
            << "lag " << lag << " t " << t;
      }
      // The lag leaves the causal outputs as they are.
      ASSERT_EQ(e.action_id, causal[t].action_id);
      ASSERT_EQ(e.ref_frame, causal[t].ref_frame);
      ASSERT_EQ(e.next_action_id, causal[t].next_action_id);
      if (t >= lag) {
        lagged_ok += e.lagged_action_id == truth[t - lag];
        causal_ok += causal[t - lag].action_id == truth[t - lag];
      }
      es.push_back(e);
    }
    for (int t : {lag, lag + 3, 150, 300, n - 1}) {
      tracking::TrackResult tr;
      tracking::TrackSequence(reference,
                              observation.topRows(t + 1),
                              labels,
                              kActions,
                              o.tracker,
                              &tr);
      const Eigen::VectorXf post = tr.posterior.col(t - lag);
      std::vector<double> p(kActions, 0.0);
      for (const io::Segment& seg : labels.segments)
        p[seg.action_id] += post.segment(seg.start, seg.length()).sum();
      const int best =
          static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
      EXPECT_EQ(es[t].lagged_action_id, best) << "lag " << lag << " t " << t;
      EXPECT_NEAR(es[t].lagged_probability, p[best], 1e-4)
          << "lag " << lag << " t " << t;
    }
    EXPECT_GE(lagged_ok, causal_ok) << "lag " << lag;
    EXPECT_GE(static_cast<double>(lagged_ok) / (n - lag), 0.9) << "lag " << lag;
    // Reset starts the lag again.
    r.Reset();
    EXPECT_EQ(r.Push(observation.row(0)).lagged_frame, -1);
  }

  OnlineRecognizerOptions paper;
  paper.method = OnlineMethod::kSeqslam;
  paper.tracker.fixed_lag = 5;
  OnlineRecognizer s(reference, ref_labels, names, paper);
  for (int t = 0; t < n; ++t) {
    const Estimate e = s.Push(observation.row(t));
    ASSERT_EQ(e.fixed_lag, 0);
    ASSERT_EQ(e.lagged_frame, -1);
    ASSERT_EQ(e.lagged_action_id, -1);
    ASSERT_EQ(e.lagged_probability, 0.0);
    ASSERT_EQ(e.lagged_confidence, 0.0);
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

// The default features are a stack (docs/TRACKER.md): FromReference()
// extracts the reference's stacked features like the batch tools
// (features::LoadOrExtractFeatures), Push(frame) computes the same blocks
// frame by frame, and the tracker follows the reference played back. The
// blocks here are model-free (seqslam,hofmbh; the same stack code path as
// the default cnn,hofmbh, whose dimension is checked when the CNN model is
// present).
TEST(OnlineTrack, FromReferenceExtractsStackFeatures) {
  EXPECT_EQ(OnlineRecognizerOptions::DefaultTrackFeatures().method, "stack");
  try {
    deep::ResolveModelPath("efficientnet_lite0.onnx");
    deep::RegisterCnnFrameFeatures();
    EXPECT_EQ(features::FrameFeatureExtractor::Create(
                  OnlineRecognizerOptions::DefaultTrackFeatures())
                  ->dim(),
              1280 + 300);
  } catch (const artis::IoError&) {
    // No model: only the model-free stack below.
  }
  const std::string dir = artis::test::SourcePath("data/demo/kallax/");
  const auto actions = io::ReadActionList(dir + "actions.txt");
  const auto labels = io::ReadRunLabels(dir + "run00.csv", actions);
  OnlineRecognizerOptions options;
  options.method = OnlineMethod::kTrack;
  options.track_features.method = "stack";
  options.track_features.method_options_json =
      R"({"methods": "seqslam,hofmbh"})";
  auto from_video = OnlineRecognizer::FromReference(
      dir + "run00.mp4", labels, actions, options);
  EXPECT_EQ(from_video->reference_frames(), 346);
  EXPECT_EQ(from_video->dim(), 2048 + 300);
  features::FeatureCacheOptions cache;
  cache.progress = false;
  io::FeatureFileMeta meta;
  const Descriptors f = features::LoadOrExtractFeatures(
      dir + "run00.mp4", options.track_features, cache, &meta);
  const std::string path = artis::test::TempDir() + "/run00.stack.h5";
  io::WriteFeatureFile(path, f, meta);
  auto from_file =
      OnlineRecognizer::FromReference(path, labels, actions, options);
  constexpr int kFrames = 120;
  io::RunLabels head;  // the labels of the frames pushed
  for (auto seg : labels.segments) {
    if (seg.start >= kFrames) break;
    seg.end = std::min(seg.end, kFrames - 1);
    head.segments.push_back(seg);
  }
  AnticipationEvaluator eval(head);
  auto source = io::VideoSource::Open(dir + "run00.mp4");
  cv::Mat frame;
  for (int t = 0; t < kFrames && source->Read(&frame); ++t) {
    const Estimate a = from_video->Push(frame);
    const Estimate b = from_file->Push(frame);
    ASSERT_EQ(a.ref_frame, b.ref_frame) << "frame " << t;
    ASSERT_EQ(a.action_id, b.action_id) << "frame " << t;
    eval.Add(a);
  }
  EXPECT_GE(eval.Finish().current_accuracy, 0.9) << eval.Finish().Report();
}

}  // namespace
}  // namespace artis::online
