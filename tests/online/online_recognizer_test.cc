#include "artis/online/online_recognizer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "artis/features/feature_cache.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/matching/seqslam_search.h"
#include "artis/online/anticipation.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/difference_matrix.h"
#include "synthetic_runs.h"
#include "test_util/test_util.h"

namespace artis::online {
namespace {

using test::MakeActions;
using test::MakeRun;
using test::RunSpec;

constexpr int kActions = 5;
constexpr int kDim = 48;

struct Fixture {
  std::vector<test::ActionModel> models =
      MakeActions(kActions, kDim, /*keys_per_action=*/30, /*seed=*/7);
  std::vector<std::string> names = test::ActionNames(kActions);
  io::RunLabels ref_labels;
  Descriptors reference;

  Fixture() {
    RunSpec spec;
    spec.order = {0, 1, 2, 3, 4};
    spec.lengths = {80, 100, 70, 90, 80};
    spec.noise = 0.1f;
    spec.seed = 11;
    reference = MakeRun(models, spec, &ref_labels);
  }
};

std::vector<Estimate> RunAll(OnlineRecognizer* r, const Descriptors& obs) {
  std::vector<Estimate> out;
  for (Eigen::Index t = 0; t < obs.rows(); ++t)
    out.push_back(r->Push(obs.row(t)));
  return out;
}

AnticipationReport Score(const io::RunLabels& labels,
                         const std::vector<Estimate>& estimates,
                         int warmup) {
  AnticipationOptions o;
  o.warmup_frames = warmup;
  AnticipationEvaluator eval(labels, o);
  for (const auto& e : estimates) eval.Add(e);
  return eval.Finish();
}

TEST(OnlineRecognizer, SelfMatchFindsCurrentAction) {
  Fixture fx;
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names);
  const auto estimates = RunAll(&r, fx.reference);
  const AnticipationReport rep = Score(fx.ref_labels, estimates, 20);
  EXPECT_GE(rep.current_accuracy, 0.9) << rep.Report();
  // Against itself, the matched frame is the frame itself once the window
  // is full.
  int exact = 0;
  for (int t = 10; t < static_cast<int>(estimates.size()); ++t)
    exact += std::abs(estimates[t].ref_frame - t) <= 1;
  EXPECT_GE(exact, 0.95 * (estimates.size() - 10));
  // In the reference order, every transition is announced ahead.
  EXPECT_EQ(rep.num_transitions, 4);
  EXPECT_EQ(rep.num_anticipated, 4) << rep.Report();
  EXPECT_GE(rep.mean_frames_early, 50.0) << rep.Report();
  // Progress and time to the next action follow the reference.
  const Estimate& mid = estimates[220];  // segment C = [180, 249]
  EXPECT_EQ(mid.action, "C");
  EXPECT_EQ(mid.next_action, "D");
  EXPECT_NEAR(mid.progress, 221.0 / 420.0, 0.02);
  EXPECT_NEAR(mid.frames_to_next, 250 - 220, 3.0);
  EXPECT_NEAR(mid.seconds_to_next, (250 - 220) / 30.0, 0.1);
  EXPECT_GT(mid.confidence, 0.0f);
  EXPECT_LE(mid.confidence, 1.0f);
  // After the last segment there is no next action.
  EXPECT_EQ(estimates.back().action, "E");
  EXPECT_EQ(estimates.back().next_action, "");
}

TEST(OnlineRecognizer, OtherPersonRun) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 1, 2, 3, 4};
  spec.lengths = {72, 110, 63, 99, 88};  // speeds 0.9 .. 1.1
  spec.noise = 0.3f;
  spec.warp = 1.15f;
  spec.seed = 99;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  for (const OnlineMethod method :
       {OnlineMethod::kFhdof, OnlineMethod::kSeqslam}) {
    OnlineRecognizerOptions o;
    o.method = method;
    OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
    const auto estimates = RunAll(&r, obs);
    const AnticipationReport rep = Score(obs_labels, estimates, 20);
    EXPECT_GE(rep.current_accuracy, 0.9) << OnlineMethodToString(method) << "\n"
                                         << rep.Report();
    std::printf("%s, other person: %s",
                OnlineMethodToString(method).c_str(),
                rep.Report().c_str());
    EXPECT_EQ(rep.num_anticipated, 4) << rep.Report();
  }
}

TEST(OnlineRecognizer, SwappedActionsNextFollowsObservedOrder) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 2, 1, 3, 4};  // A C B D E: B and C swapped
  spec.lengths = {80, 70, 100, 90, 80};
  spec.noise = 0.2f;
  spec.seed = 5;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  {
    OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names);
    const auto estimates = RunAll(&r, obs);
    const AnticipationReport rep = Score(obs_labels, estimates, 20);
    ASSERT_EQ(rep.num_transitions, 4);
    // A -> C cannot be foreseen (the reference says B) ...
    EXPECT_FALSE(rep.transitions[0].anticipated) << rep.Report();
    EXPECT_EQ(rep.transitions[0].announced_next, "B");
    // ... but on C the skipped B is pending, and after B comes D.
    EXPECT_TRUE(rep.transitions[1].anticipated) << rep.Report();
    EXPECT_EQ(rep.transitions[1].to_action, "B");
    EXPECT_GE(rep.transitions[1].frames_early, 40);
    EXPECT_TRUE(rep.transitions[2].anticipated) << rep.Report();
    EXPECT_EQ(rep.transitions[2].to_action, "D");
    EXPECT_TRUE(rep.transitions[3].anticipated) << rep.Report();
    EXPECT_GE(rep.current_accuracy, 0.85) << rep.Report();
    EXPECT_EQ(estimates[120].action, "C");
    EXPECT_EQ(estimates[120].next_action, "B");
  }
  {
    // The plain reference order announces D after C instead.
    OnlineRecognizerOptions o;
    o.next_action_rule = NextActionRule::kReferenceSuccessor;
    OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
    const auto estimates = RunAll(&r, obs);
    const AnticipationReport rep = Score(obs_labels, estimates, 20);
    EXPECT_FALSE(rep.transitions[1].anticipated);
    EXPECT_EQ(rep.transitions[1].announced_next, "D");
  }
}

// The paper's drawer: a pair of steps done twice (A B A B C D E against the
// reference A B C D E). A revisited step is followed by its reference
// successor.
TEST(OnlineRecognizer, RepeatedStepsFollowTheReferenceSuccessor) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 1, 0, 1, 2, 3, 4};
  spec.lengths = {80, 100, 80, 100, 70, 90, 80};
  spec.noise = 0.2f;
  spec.seed = 13;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names);
  const auto estimates = RunAll(&r, obs);
  const AnticipationReport rep = Score(obs_labels, estimates, 20);
  ASSERT_EQ(rep.num_transitions, 6);
  EXPECT_TRUE(rep.transitions[0].anticipated) << rep.Report();   // A -> B
  EXPECT_FALSE(rep.transitions[1].anticipated) << rep.Report();  // B -> A
  EXPECT_EQ(rep.transitions[1].announced_next, "C");
  EXPECT_TRUE(rep.transitions[2].anticipated) << rep.Report();  // A -> B
  EXPECT_TRUE(rep.transitions[3].anticipated) << rep.Report();  // B -> C
  EXPECT_TRUE(rep.transitions[4].anticipated) << rep.Report();  // C -> D
  EXPECT_TRUE(rep.transitions[5].anticipated) << rep.Report();  // D -> E
  EXPECT_GE(rep.current_accuracy, 0.9) << rep.Report();
}

void ExpectSame(const Estimate& a, const Estimate& b) {
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.ref_frame, b.ref_frame);
  if (!std::isnan(a.score) || !std::isnan(b.score)) {
    EXPECT_EQ(a.score, b.score);
  }
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.next_action, b.next_action);
  EXPECT_EQ(a.progress, b.progress);
  EXPECT_EQ(a.speed, b.speed);
}

class CausalTest : public ::testing::TestWithParam<OnlineMethod> {};

TEST_P(CausalTest, PrefixGivesTheSameEstimates) {
  Fixture fx;
  OnlineRecognizerOptions o;
  o.method = GetParam();
  o.pooling.window = 10;
  o.consistency.min_chain_length = 5;
  RunSpec spec;
  spec.order = {0, 2, 1, 3, 4};
  spec.lengths = {60, 50, 70, 60, 60};
  spec.noise = 0.2f;
  spec.seed = 3;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  OnlineRecognizer full(fx.reference, fx.ref_labels, fx.names, o);
  const auto all = RunAll(&full, obs);
  // A prefix, followed by different frames: the estimates of the prefix's
  // frames cannot change.
  const int prefix = 150;
  OnlineRecognizer part(fx.reference, fx.ref_labels, fx.names, o);
  std::vector<Estimate> head;
  for (int t = 0; t < prefix; ++t) head.push_back(part.Push(obs.row(t)));
  for (int t = 0; t < prefix; ++t) ExpectSame(all[t], head[t]);
  const Estimate after = part.Push(obs.row(obs.rows() - 1));
  EXPECT_EQ(after.frame, prefix);
  // Reset() starts a new run from scratch.
  part.Reset();
  EXPECT_EQ(part.Latest().frame, -1);
  for (int t = 0; t < 40; ++t) ExpectSame(all[t], part.Push(obs.row(t)));
  int matched = 0;
  for (const auto& e : all) matched += e.ref_frame != kNoMatch;
  EXPECT_GT(matched, obs.rows() / 2);
}

INSTANTIATE_TEST_SUITE_P(Methods,
                         CausalTest,
                         ::testing::Values(OnlineMethod::kFhdof,
                                           OnlineMethod::kSeqslam,
                                           OnlineMethod::kTpdf));

// The on-line FHDOF pipeline reproduces the off-line stages on the columns
// seen so far: causal square enhancement and the trailing search.
TEST(OnlineRecognizer, MatchesOfflineCausalPipeline) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 1, 3, 2, 4};
  spec.lengths = {50, 60, 40, 50, 40};
  spec.noise = 0.3f;
  spec.seed = 8;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  OnlineRecognizerOptions o;
  // Accept every best trajectory: without subtract_min the scores may be
  // negative and the ratio meaningless.
  o.search.max_ratio = std::numeric_limits<double>::infinity();
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
  const auto estimates = RunAll(&r, obs);

  MatrixXf D, E;
  similarity::ComputeDifferenceMatrix(fx.reference, obs, o.difference, &D);
  similarity::ContrastEnhancementOptions eo = o.enhancement;
  eo.subtract_min = false;  // a constant shift: the argmin is the same
  similarity::EnhanceContrast(D, eo, &E);
  Matches offline;
  matching::SeqslamSearch(E, o.search, &offline);
  ASSERT_EQ(offline.size(), estimates.size());
  int same = 0, compared = 0;
  for (size_t t = 0; t < offline.size(); ++t) {
    if (offline[t].ref_frame == kNoMatch) {
      EXPECT_EQ(estimates[t].ref_frame, kNoMatch) << t;
      continue;
    }
    ++compared;
    same += offline[t].ref_frame == estimates[t].ref_frame;
  }
  EXPECT_GT(compared, 200);
  EXPECT_EQ(same, compared);
}

TEST(OnlineRecognizer, HalfFloatReferenceAgrees) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 1, 2, 3, 4};
  spec.lengths = {72, 110, 63, 99, 88};
  spec.noise = 0.3f;
  spec.seed = 21;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  OnlineRecognizerOptions o;
  OnlineRecognizer exact(fx.reference, fx.ref_labels, fx.names, o);
  o.reference_precision = ReferencePrecision::kFloat16;
  o.num_threads = 2;  // also the threaded row split
  OnlineRecognizer half(fx.reference, fx.ref_labels, fx.names, o);
  int same = 0, close = 0;
  for (Eigen::Index t = 0; t < obs.rows(); ++t) {
    const Estimate a = exact.Push(obs.row(t));
    const Estimate b = half.Push(obs.row(t));
    same += a.ref_frame == b.ref_frame;
    close += std::abs(a.ref_frame - b.ref_frame) <= 1;
    if (a.ref_frame != kNoMatch && a.ref_frame == b.ref_frame) {
      EXPECT_NEAR(a.score, b.score, 1e-2 * std::abs(a.score) + 1e-3) << t;
    }
  }
  EXPECT_GE(same, 0.98 * obs.rows());
  EXPECT_GE(close, 0.995 * obs.rows());
  o.method = OnlineMethod::kTpdf;
  EXPECT_FALSE(o.Check());
}

TEST(OnlineRecognizer, TpdfSelfMatch) {
  Fixture fx;
  OnlineRecognizerOptions o;
  o.method = OnlineMethod::kTpdf;
  o.pooling.window = 10;
  o.consistency.min_chain_length = 5;
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
  const auto estimates = RunAll(&r, fx.reference);
  const AnticipationReport rep = Score(fx.ref_labels, estimates, 30);
  EXPECT_GE(rep.current_accuracy, 0.9) << rep.Report();
  // The pooled window [t - 9, t] of the reference is its own best match.
  EXPECT_EQ(estimates[200].ref_frame, 200);
  EXPECT_GT(estimates[200].score, 0.99f);
}

TEST(OnlineRecognizer, MemoryIsConstant) {
  Fixture fx;
  for (const OnlineMethod method :
       {OnlineMethod::kFhdof, OnlineMethod::kSeqslam}) {
    OnlineRecognizerOptions o;
    o.method = method;
    OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
    const BufferSizes before = r.buffer_sizes();
    for (int t = 0; t < 100; ++t) r.Push(fx.reference.row(t % 420));
    const BufferSizes warm = r.buffer_sizes();
    for (int t = 0; t < 10000; ++t) r.Push(fx.reference.row((t * 7) % 420));
    const BufferSizes after = r.buffer_sizes();
    EXPECT_EQ(r.frames(), 10100);
    EXPECT_EQ(warm.total_floats, after.total_floats);
    EXPECT_EQ(before.difference_columns, after.difference_columns);
    EXPECT_EQ(after.enhanced_columns, 11u);
    EXPECT_EQ(after.difference_columns,
              method == OnlineMethod::kFhdof ? 11u : 1u);
    EXPECT_EQ(r.Latest().frame, 10099);
  }
  // TPDF: W frame features and the consistency search's few columns.
  OnlineRecognizerOptions o;
  o.method = OnlineMethod::kTpdf;
  o.pooling.window = 10;
  o.pooling.solver = deep::RankPoolingSolver::kApproximate;
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names, o);
  for (int t = 0; t < 100; ++t) r.Push(fx.reference.row(t % 420));
  const BufferSizes warm = r.buffer_sizes();
  for (int t = 0; t < 10000; ++t) r.Push(fx.reference.row((t * 7) % 420));
  EXPECT_EQ(warm.total_floats, r.buffer_sizes().total_floats);
  EXPECT_EQ(r.buffer_sizes().frame_features, 10u);
}

TEST(OnlineRecognizer, LatestFromAnotherThread) {
  Fixture fx;
  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names);
  std::atomic<bool> done{false};
  constexpr int kFrames = 1500;
  std::thread producer([&] {
    for (int t = 0; t < kFrames; ++t) r.Push(fx.reference.row(t % 420));
    done = true;
  });
  int last = -1, reads = 0;
  bool ok = true;
  while (!done || last < kFrames - 1) {
    const Estimate e = r.Latest();
    ok = ok && e.frame >= last;  // never goes back
    ok = ok && (e.action_id < 0 || e.action == fx.names[e.action_id]);
    last = e.frame;
    ++reads;
    if (done && last == kFrames - 1) break;
  }
  producer.join();
  EXPECT_TRUE(ok);
  EXPECT_EQ(r.Latest().frame, kFrames - 1);
  EXPECT_GT(reads, 0);
}

TEST(OnlineRecognizer, SharesTheOfflineMatcherOptions) {
  matching::MatcherOptions m;
  m.method = matching::MatchMethod::kSeqslam;
  m.fhdof.search.ds = 8;
  m.fhdof.enhancement.window = 6;
  m.tpdf.pooling.window = 12;
  m.seqslam.search.vmax = 1.5;
  const OnlineRecognizerOptions o = OnlineOptionsFromMatcher(m);
  EXPECT_EQ(o.method, OnlineMethod::kSeqslam);
  EXPECT_EQ(o.search.ds, 8);
  EXPECT_EQ(o.enhancement.window, 6);
  EXPECT_EQ(o.enhancement.mode, similarity::ContrastMode::kSquareCausal);
  EXPECT_EQ(o.search.placement, matching::TrajectoryPlacement::kTrailing);
  EXPECT_EQ(o.seqslam.enhancement.mode, similarity::ContrastMode::kReference1d);
  EXPECT_EQ(o.seqslam.search.placement,
            matching::TrajectoryPlacement::kTrailing);
  EXPECT_DOUBLE_EQ(o.seqslam.search.vmax, 1.5);
  EXPECT_EQ(o.pooling.window, 12);
  EXPECT_TRUE(o.Check());
}

TEST(OnlineRecognizer, RejectsMisuse) {
  Fixture fx;
  OnlineRecognizerOptions o;
  std::string why;
  o.enhancement.mode = similarity::ContrastMode::kSquare;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("not causal"), std::string::npos) << why;
  o = OnlineRecognizerOptions();
  o.search.placement = matching::TrajectoryPlacement::kCentred;
  EXPECT_FALSE(o.Check());
  EXPECT_THROW(OnlineRecognizer(fx.reference, fx.ref_labels, fx.names, o),
               std::invalid_argument);
  o = OnlineRecognizerOptions();
  o.hysteresis_frames = 0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("hysteresis_frames"), std::string::npos) << why;

  OnlineRecognizer r(fx.reference, fx.ref_labels, fx.names);
  EXPECT_THROW(r.Push(Eigen::RowVectorXf::Zero(kDim + 1)),
               std::invalid_argument);
  Eigen::RowVectorXf bad = Eigen::RowVectorXf::Zero(kDim);
  bad[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(r.Push(bad), std::invalid_argument);
  EXPECT_EQ(r.frames(), 0);

  io::RunLabels outside = fx.ref_labels;
  outside.segments.back().end = 1000;
  EXPECT_THROW(OnlineRecognizer(fx.reference, outside, fx.names),
               std::invalid_argument);
  EXPECT_THROW(OnlineRecognizer(fx.reference, fx.ref_labels, {"A", "B"}),
               std::invalid_argument);
  // Without an action list the actions come from the labels.
  OnlineRecognizer implicit(fx.reference, fx.ref_labels, {});
  EXPECT_EQ(implicit.actions(), fx.names);
  EXPECT_EQ(OnlineMethodFromString("tpdf"), OnlineMethod::kTpdf);
  EXPECT_THROW(OnlineMethodFromString("dtw"), std::invalid_argument);
}

}  // namespace
}  // namespace artis::online

namespace artis::online {
namespace {

// End to end on the rendered demo task (data/demo, made by artis::synth):
// the reference video's own frames, through FromReference() (FHDOF features
// extracted from the video) and Push(frame).
TEST(OnlineRecognizer, VideoReferenceAgainstItself) {
  const std::string dir = artis::test::SourcePath("data/demo/kallax/");
  const auto actions = io::ReadActionList(dir + "actions.txt");
  const auto labels = io::ReadRunLabels(dir + "run00.csv", actions);
  auto r = OnlineRecognizer::FromReference(dir + "run00.mp4", labels, actions);
  EXPECT_EQ(r->reference_frames(), 346);
  EXPECT_EQ(r->dim(), 2304);
  auto source = io::VideoSource::Open(dir + "run00.mp4");
  cv::Mat frame;
  constexpr int kFrames = 180;
  io::RunLabels head;  // the labels of the frames pushed
  for (auto seg : labels.segments) {
    if (seg.start >= kFrames) break;
    seg.end = std::min(seg.end, kFrames - 1);
    head.segments.push_back(seg);
  }
  AnticipationEvaluator eval(head);
  int exact = 0, t = 0;
  while (t < kFrames && source->Read(&frame)) {
    const Estimate e = r->Push(frame);
    EXPECT_EQ(e.frame, t);
    if (t >= 12) exact += std::abs(e.ref_frame - t) <= 2;
    eval.Add(e);
    ++t;
  }
  // Idle stretches (no motion: equal descriptors) leave a few frames
  // ambiguous.
  EXPECT_GE(exact, 0.9 * (t - 12));
  EXPECT_GE(eval.Finish().current_accuracy, 0.8) << eval.Finish().Report();
  EXPECT_EQ(r->Latest().frame, t - 1);
}

// FromReference() computes the reference like the batch tools
// (features::LoadOrExtractFeatures): for SeqSLAM, the video and its feature
// file give the same reference, and a feature file of another method is
// refused with both methods named.
TEST(OnlineRecognizer, FromReferenceVideoEqualsItsFeatureFile) {
  const std::string dir = artis::test::SourcePath("data/demo/kallax/");
  const auto actions = io::ReadActionList(dir + "actions.txt");
  const auto labels = io::ReadRunLabels(dir + "run00.csv", actions);
  OnlineRecognizerOptions options;
  options.method = OnlineMethod::kSeqslam;
  auto from_video = OnlineRecognizer::FromReference(
      dir + "run00.mp4", labels, actions, options);
  features::ExtractorOptions ext;
  ext.method = "seqslam";
  ext.method_options_json =
      features::SeqslamOptionsToJson(options.seqslam.descriptor);
  features::FeatureCacheOptions cache;
  cache.progress = false;
  io::FeatureFileMeta meta;
  const Descriptors f =
      features::LoadOrExtractFeatures(dir + "run00.mp4", ext, cache, &meta);
  EXPECT_EQ(from_video->reference_frames(), f.rows());
  EXPECT_EQ(from_video->dim(), f.cols());
  const std::string path = artis::test::TempDir() + "/run00.seqslam.h5";
  io::WriteFeatureFile(path, f, meta);
  auto from_file =
      OnlineRecognizer::FromReference(path, labels, actions, options);
  auto source = io::VideoSource::Open(dir + "run01.mp4");
  cv::Mat frame;
  for (int t = 0; t < 40 && source->Read(&frame); ++t) {
    const Estimate a = from_video->Push(frame);
    const Estimate b = from_file->Push(frame);
    ASSERT_EQ(a.ref_frame, b.ref_frame) << "frame " << t;
  }
  options.method = OnlineMethod::kFhdof;
  try {
    OnlineRecognizer::FromReference(path, labels, actions, options);
    FAIL() << "a seqslam feature file was accepted for fhdof";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seqslam"), std::string::npos)
        << e.what();
  }
}

// Time stamps: dropping every other frame (the camera delivers half its
// frames, stamped with their capture times) leaves the speed and the time to
// the next action where the full-rate run has them. The sequence search's
// velocities are per pushed frame, so the half-rate run doubles them.
TEST(OnlineRecognizer, StampsKeepSpeedWhenFramesAreDropped) {
  Fixture fx;
  RunSpec spec;
  spec.order = {0, 1, 2, 3, 4};
  spec.lengths = {64, 80, 56, 72, 64};  // 0.8 x the reference: speed 1.25
  spec.noise = 0.1f;
  spec.seed = 5;
  io::RunLabels obs_labels;
  const Descriptors obs = MakeRun(fx.models, spec, &obs_labels);
  const double fps = 30.0;
  OnlineRecognizerOptions full_options;
  full_options.fps = fps;
  full_options.search.vmin = 0.8;
  full_options.search.vmax = 1.6;
  OnlineRecognizer full(fx.reference, fx.ref_labels, fx.names, full_options);
  OnlineRecognizerOptions half_options = full_options;
  half_options.search.vmin = 1.6;
  half_options.search.vmax = 3.2;
  half_options.search.vstep = 0.2;
  OnlineRecognizer half(fx.reference, fx.ref_labels, fx.names, half_options);
  std::vector<Estimate> a(obs.rows()), b(obs.rows());
  for (Eigen::Index t = 0; t < obs.rows(); ++t) {
    a[t] = full.Push(obs.row(t), t / fps);
    EXPECT_DOUBLE_EQ(a[t].stamp, t / fps);
    if (t % 2 == 0) b[t] = half.Push(obs.row(t), t / fps);
  }
  // Compared once both runs' speed rests on a few matches of the current
  // segment (the speed restarts at each new segment: its first 2-3 matches
  // give a rough slope in either run): from 12 frames after the later of
  // the two runs' segment changes.
  int compared = 0, speed_ok = 0, seconds_ok = 0;
  double speed_sum = 0.0;
  Eigen::Index since_a = 0, since_b = 0;
  for (Eigen::Index t = 2; t < obs.rows(); t += 2) {
    if (a[t].segment != a[t - 2].segment) since_a = t;
    if (b[t].segment != b[t - 2].segment) since_b = t;
    if (t < 60 || t - std::max(since_a, since_b) < 12) continue;
    if (a[t].action.empty() || a[t].action != b[t].action) continue;
    if (!std::isfinite(a[t].seconds_to_next) || a[t].seconds_to_next < 0.5)
      continue;
    ++compared;
    speed_sum += a[t].speed;
    speed_ok += std::abs(b[t].speed - a[t].speed) <= 0.1 * a[t].speed;
    seconds_ok += std::abs(b[t].seconds_to_next - a[t].seconds_to_next) <=
                  0.1 * a[t].seconds_to_next;
  }
  ASSERT_GE(compared, 60);
  // The observed speed is the run's (1.25 reference frames per frame).
  EXPECT_NEAR(speed_sum / compared, 1.25, 0.1);
  EXPECT_GE(speed_ok, 0.9 * compared) << speed_ok << " / " << compared;
  EXPECT_GE(seconds_ok, 0.9 * compared) << seconds_ok << " / " << compared;
  std::printf(
      "half rate: speed within 10%% on %d / %d frames, seconds_to_next"
      " on %d / %d\n",
      speed_ok,
      compared,
      seconds_ok,
      compared);
}

// Without stamps the recognizer stamps frame k with k / fps: the same
// estimates as explicit stamps; stamps must not go back in time.
TEST(OnlineRecognizer, DefaultStampsAreFrameOverFps) {
  Fixture fx;
  OnlineRecognizer a(fx.reference, fx.ref_labels, fx.names);
  OnlineRecognizer b(fx.reference, fx.ref_labels, fx.names);
  for (Eigen::Index t = 0; t < 200; ++t) {
    const Estimate x = a.Push(fx.reference.row(t));
    const Estimate y = b.Push(fx.reference.row(t), t / 30.0);
    ASSERT_EQ(x.ref_frame, y.ref_frame);
    ASSERT_NEAR(x.speed, y.speed, 1e-9);
    ASSERT_NEAR(x.stamp, t / 30.0, 1e-12);
    ASSERT_EQ(x.action_probabilities.size(), fx.names.size());
    if (x.action_id >= 0) {
      EXPECT_EQ(x.action_probabilities[x.action_id], 1.0);
    }
  }
  EXPECT_THROW(b.Push(fx.reference.row(200), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace artis::online
