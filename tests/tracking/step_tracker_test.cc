#include "artis/tracking/step_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace artis::tracking {
namespace {

// A task of kSteps steps; step k is a smooth path through a few random key
// descriptors. The reference does them in order; the observation ("another
// person": other speed per step, other noise, a constant offset) does a
// block moved, a repeat, a skip and some foreign frames. The generator knows
// the reference frame of every observation frame (kNoMatch for foreign
// frames).
constexpr int kSteps = 6;
constexpr int kDim = 32;

struct Task {
  std::vector<std::vector<Eigen::RowVectorXf>> keys;
  Task() {
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0.0f, 1.0f);
    keys.resize(kSteps);
    for (auto& k : keys) {
      for (int q = 0; q < 4; ++q) {
        Eigen::RowVectorXf v(kDim);
        for (int i = 0; i < kDim; ++i) v[i] = g(rng);
        k.push_back(v);
      }
    }
  }
  Eigen::RowVectorXf At(int step, double u) const {
    const double x = u * 3.0;
    const int k0 = std::min(static_cast<int>(x), 2);
    const float a = static_cast<float>(x - k0);
    return (1.0f - a) * keys[step][k0] + a * keys[step][k0 + 1];
  }
};

const int kRefLength[kSteps] = {40, 50, 35, 45, 40, 38};

struct ObsRun {
  Descriptors x;
  std::vector<int> truth;   // reference frame or kNoMatch
  std::vector<int> action;  // step or -1
};

int RefStart(int step) {
  int s = 0;
  for (int k = 0; k < step; ++k) s += kRefLength[k];
  return s;
}

Descriptors MakeReference(const Task& task, io::RunLabels* labels) {
  std::mt19937 rng(1);
  std::normal_distribution<float> g(0.0f, 0.15f);
  const int m = RefStart(kSteps);
  Descriptors r(m, kDim);
  labels->segments.clear();
  for (int k = 0; k < kSteps; ++k) {
    const int L = kRefLength[k];
    for (int f = 0; f < L; ++f) {
      r.row(RefStart(k) + f) = task.At(k, f / (L - 1.0));
      for (int i = 0; i < kDim; ++i) r(RefStart(k) + f, i) += g(rng);
    }
    labels->segments.push_back(
        {std::string(1, char('A' + k)), RefStart(k), RefStart(k) + L - 1, k});
  }
  return r;
}

// Observation: A, D, E (block moved before B C), B, B (repeat), C, F
// skipped; 20 foreign frames after D.
ObsRun MakeObservation(const Task& task, int foreign) {
  const std::vector<int> order = {0, 3, 4, 1, 1, 2};
  const std::vector<double> speed = {0.8, 1.25, 1.0, 0.7, 1.4, 0.9};
  std::mt19937 rng(9);
  std::normal_distribution<float> g(0.0f, 0.25f);
  std::normal_distribution<float> big(0.0f, 1.0f);
  Eigen::RowVectorXf offset(kDim);
  for (int i = 0; i < kDim; ++i) offset[i] = 0.2f * big(rng);
  ObsRun run;
  std::vector<Eigen::RowVectorXf> rows;
  for (size_t s = 0; s < order.size(); ++s) {
    const int k = order[s];
    const int L = kRefLength[k];
    const int n = static_cast<int>(std::lround(L / speed[s]));
    for (int f = 0; f < n; ++f) {
      const double u = f / (n - 1.0);
      Eigen::RowVectorXf v = task.At(k, u) + offset;
      for (int i = 0; i < kDim; ++i) v[i] += g(rng);
      rows.push_back(v);
      run.truth.push_back(RefStart(k) +
                          static_cast<int>(std::lround(u * (L - 1))));
      run.action.push_back(k);
    }
    if (k == 3) {
      for (int f = 0; f < foreign; ++f) {
        Eigen::RowVectorXf v(kDim);
        for (int i = 0; i < kDim; ++i) v[i] = big(rng);
        rows.push_back(v);
        run.truth.push_back(kNoMatch);
        run.action.push_back(-1);
      }
    }
  }
  run.x.resize(static_cast<int>(rows.size()), kDim);
  for (size_t t = 0; t < rows.size(); ++t) run.x.row(t) = rows[t];
  return run;
}

// Frames whose matched position is within `tol` reference frames of the
// truth, over the frames that have one, skipping `lag` frames after every
// change of step (an on-line filter needs a few frames to see a jump).
double PositionAccuracy(const std::vector<int>& got,
                        const ObsRun& run,
                        int tol,
                        int lag) {
  int ok = 0, total = 0, since = 0;
  for (size_t t = 0; t < got.size(); ++t) {
    since = t > 0 && run.action[t] != run.action[t - 1] ? 0 : since + 1;
    if (run.truth[t] == kNoMatch || since < lag) continue;
    ++total;
    ok += got[t] != kNoMatch && std::abs(got[t] - run.truth[t]) <= tol;
  }
  return total > 0 ? static_cast<double>(ok) / total : 0.0;
}

double ForeignAsNone(const std::vector<int>& got, const ObsRun& run, int lag) {
  int ok = 0, total = 0, since = 0;
  for (size_t t = 0; t < got.size(); ++t) {
    since = t > 0 && run.action[t] != run.action[t - 1] ? 0 : since + 1;
    if (run.truth[t] != kNoMatch || since < lag) continue;
    ++total;
    ok += got[t] == kNoMatch;
  }
  return total > 0 ? static_cast<double>(ok) / total : 0.0;
}

class StepTrackerTest : public ::testing::Test {
 protected:
  Task task;
  io::RunLabels labels;
  Descriptors reference = MakeReference(task, &labels);
};

TEST_F(StepTrackerTest, OnlineFollowsMovedBlockRepeatAndSkip) {
  const ObsRun run = MakeObservation(task, 0);
  StepTracker tracker(reference, labels, kSteps);
  std::vector<int> got, action;
  for (int t = 0; t < run.x.rows(); ++t) {
    const StepEstimate e = tracker.Step(run.x.row(t));
    got.push_back(e.ref_frame);
    action.push_back(e.action_id);
    ASSERT_EQ(e.action_probabilities.size(), static_cast<size_t>(kSteps));
    double sum = e.none_probability;
    for (double p : e.action_probabilities) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
  EXPECT_GE(PositionAccuracy(got, run, 5, 6), 0.9);
  int ok = 0;
  for (size_t t = 0; t < action.size(); ++t) ok += action[t] == run.action[t];
  EXPECT_GE(static_cast<double>(ok) / action.size(), 0.9);
  // Every step that was done is marked done; F (skipped) is not.
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(tracker.done()[k]) << k;
  EXPECT_FALSE(tracker.done()[5]);
}

TEST_F(StepTrackerTest, OfflinePathEqualsTheGeneratorsAlignment) {
  const ObsRun run = MakeObservation(task, 0);
  for (OfflinePath path : {OfflinePath::kViterbi, OfflinePath::kPosterior}) {
    StepTrackerOptions o;
    o.offline_path = path;
    TrackResult r;
    TrackSequence(reference, run.x, labels, kSteps, o, &r);
    ASSERT_EQ(r.matches.size(), static_cast<size_t>(run.x.rows()));
    std::vector<int> got;
    for (const Match& m : r.matches) got.push_back(m.ref_frame);
    EXPECT_GE(PositionAccuracy(got, run, 3, 0), 0.95)
        << OfflinePathToString(path);
    // The smoothed posterior is a distribution per frame.
    for (int t = 0; t < run.x.rows(); ++t) {
      EXPECT_NEAR(r.posterior.col(t).sum() + r.none_posterior[t], 1.0, 1e-4);
    }
  }
}

// The reference stored as float16 (half the memory traffic of the per-frame
// GEMV): the same known answers as float32, on line and off line, and the
// same positions as the float32 tracker on all but a few frames, within one
// reference frame.
TEST_F(StepTrackerTest, Float16ReferenceFollowsTheSamePath) {
  const ObsRun run = MakeObservation(task, 0);
  StepTrackerOptions o32;
  o32.emission.reference_precision = ReferencePrecision::kFloat32;
  StepTrackerOptions o16 = o32;
  o16.emission.reference_precision = ReferencePrecision::kFloat16;
  TrackResult r32, r16;
  TrackSequence(reference, run.x, labels, kSteps, o32, &r32);
  TrackSequence(reference, run.x, labels, kSteps, o16, &r16);
  const int n = static_cast<int>(run.x.rows());
  std::vector<int> on16, off16;
  int same_online = 0, same_offline = 0, same_action = 0;
  for (int t = 0; t < n; ++t) {
    on16.push_back(r16.online[t].ref_frame);
    off16.push_back(r16.matches[t].ref_frame);
    same_online +=
        std::abs(r16.online[t].ref_frame - r32.online[t].ref_frame) <= 1;
    same_offline +=
        std::abs(r16.matches[t].ref_frame - r32.matches[t].ref_frame) <= 1;
    same_action += r16.online[t].action_id == r32.online[t].action_id;
  }
  EXPECT_GE(PositionAccuracy(on16, run, 5, 6), 0.9);
  EXPECT_GE(PositionAccuracy(off16, run, 3, 0), 0.95);
  EXPECT_GE(same_online, n - 2) << "of " << n;
  EXPECT_GE(same_offline, n - 2) << "of " << n;
  EXPECT_GE(same_action, n - 1) << "of " << n;
  EXPECT_LT((r16.posterior - r32.posterior).cwiseAbs().maxCoeff(), 0.05f);
}

TEST_F(StepTrackerTest, NoneStateTakesForeignFrames) {
  // "Like no reference frame" needs absolute similarities: z against each
  // reference frame's own distribution (kRow). With the default per-column
  // z every frame has a best match and "none" rarely wins.
  const ObsRun run = MakeObservation(task, 20);
  StepTrackerOptions o;
  o.emission.zscore = ZScore::kRow;
  o.emission.hub_k = 10;
  o.emission.none_z = 0.5;
  // Centring on the reference mean: the 20 foreign frames (large random
  // vectors) would pull the observation's running mean (obs_mean_frames)
  // and blur the on-line positions after them (0.84 within 3 frames).
  o.emission.obs_mean_frames = 0;
  TrackResult r;
  TrackSequence(reference, run.x, labels, kSteps, o, &r);
  std::vector<int> offline, online;
  for (const Match& m : r.matches) offline.push_back(m.ref_frame);
  for (const StepEstimate& e : r.online) online.push_back(e.ref_frame);
  EXPECT_GE(ForeignAsNone(offline, run, 0), 0.9);
  EXPECT_GE(ForeignAsNone(online, run, 3), 0.8);
  // ... and the steps around them are still followed.
  EXPECT_GE(PositionAccuracy(offline, run, 3, 0), 0.9);
  EXPECT_GE(PositionAccuracy(online, run, 3, 6), 0.85);
  // Without the none state (it can never win) the foreign frames are matched.
  o.emission.none_z = -100.0;
  TrackSequence(reference, run.x, labels, kSteps, o, &r);
  offline.clear();
  for (const Match& m : r.matches) offline.push_back(m.ref_frame);
  EXPECT_EQ(ForeignAsNone(offline, run, 0), 0.0);
}

TEST_F(StepTrackerTest, WithoutLabelsJumpsLandAnywhere) {
  const ObsRun run = MakeObservation(task, 0);
  StepTrackerOptions o;
  TrackResult r;
  TrackSequence(reference, run.x, io::RunLabels(), 0, o, &r);
  std::vector<int> got;
  for (const Match& m : r.matches) got.push_back(m.ref_frame);
  EXPECT_GE(PositionAccuracy(got, run, 3, 0), 0.9);
  EXPECT_TRUE(r.online.back().action_probabilities.empty());
}

TEST_F(StepTrackerTest, NextActionAndTimeToIt) {
  // The reference itself, played back: the next action is the reference
  // successor, announced before it starts, and the time to it counts down.
  StepTracker tracker(reference, labels, kSteps);
  std::vector<StepEstimate> es;
  for (int t = 0; t < reference.rows(); ++t)
    es.push_back(tracker.Step(reference.row(t)));
  for (int k = 0; k + 1 < kSteps; ++k) {
    const StepEstimate& before = es[RefStart(k + 1) - 1];
    EXPECT_EQ(before.action_id, k);
    EXPECT_EQ(before.next_action_id, k + 1);
    EXPECT_LT(before.frames_to_next, 4.0);
    const StepEstimate& mid = es[RefStart(k) + kRefLength[k] / 2];
    EXPECT_NEAR(mid.frames_to_next, kRefLength[k] - kRefLength[k] / 2, 6.0);
  }
  EXPECT_EQ(es.back().next_action_id, -1);
  EXPECT_NEAR(es.back().progress, 1.0, 0.02);
  EXPECT_NEAR(es.back().tempo, 1.0, 0.1);
  EXPECT_GT(es.back().confidence, 0.9);
}

// The reference's labels with the last kGap frames of every step left
// unlabelled: the gap before the next step, as annotators leave the frames
// between two steps.
constexpr int kGap = 8;
io::RunLabels GappyLabels(const io::RunLabels& labels) {
  io::RunLabels out = labels;
  for (auto& s : out.segments) s.end -= kGap;
  return out;
}

TEST_F(StepTrackerTest, BetweenStepsHoldsTheStepAndAnnouncesTheOneAfterTheGap) {
  // Observation (the reference's own rows): A's labelled frames, then the
  // gap before D (the unlabelled tail of C), then D. In the gap the person
  // is between steps: with announce_in_gaps the current step stays A and D,
  // the step after that gap, is announced, the time to it counting down to
  // the gap's end. after_current alone would name B (the first pending
  // step after A), and without the option the current step leaves A in the
  // gap: the option changes both.
  const io::RunLabels gappy = GappyLabels(labels);
  std::vector<int> rows, gap_rows;
  for (int f = RefStart(0); f <= gappy.segments[0].end; ++f) rows.push_back(f);
  for (int f = gappy.segments[2].end + 1; f < RefStart(3); ++f) {
    rows.push_back(f);
    gap_rows.push_back(static_cast<int>(rows.size()) - 1);
  }
  for (int f = RefStart(3); f <= gappy.segments[3].end; ++f) rows.push_back(f);
  for (const bool on : {true, false}) {
    StepTrackerOptions o;
    o.announce_in_gaps = on;
    StepTracker tracker(reference, gappy, kSteps, o);
    std::vector<StepEstimate> es;
    for (int f : rows) es.push_back(tracker.Step(reference.row(f)));
    // The last gap frame (the frame before D starts), and D's middle.
    const StepEstimate& before = es[gap_rows.back()];
    const StepEstimate& mid = es[gap_rows.back() + kRefLength[3] / 2];
    EXPECT_EQ(mid.action_id, 3) << on;
    if (on) {
      // Once the filter has reached the gap (4 frames), it leads.
      for (size_t i = 4; i < gap_rows.size(); ++i) {
        const StepEstimate& e = es[gap_rows[i]];
        EXPECT_EQ(e.action_id, 0) << i;
        EXPECT_EQ(e.next_action_id, 3) << i;
        const double left = static_cast<double>(gap_rows.size() - i);
        EXPECT_NEAR(e.frames_to_next, left, 1.5) << i;
      }
    } else {
      EXPECT_NE(before.action_id, 0);
    }
  }
  // Labels without gaps: the option changes nothing.
  const ObsRun run = MakeObservation(task, 20);
  StepTrackerOptions on, off;
  on.announce_in_gaps = true;
  off.announce_in_gaps = false;
  StepTracker a(reference, labels, kSteps, on),
      b(reference, labels, kSteps, off);
  for (int t = 0; t < run.x.rows(); ++t) {
    const StepEstimate ea = a.Step(run.x.row(t)), eb = b.Step(run.x.row(t));
    ASSERT_EQ(ea.action_id, eb.action_id) << t;
    ASSERT_EQ(ea.next_action_id, eb.next_action_id) << t;
    ASSERT_EQ(ea.confidence, eb.confidence) << t;
  }
}

TEST_F(StepTrackerTest, SegmentEvidenceIsAddedPerSegment) {
  // z'_i = f z_i + w (P_k - max_j P_j), P_k = mean of the top fraction of
  // segment k's frame z, against the same tracker without it (the plain
  // z pooled: whitening off; with it, SegmentWhiteningPoolsTheWhitenedZOnly).
  const ObsRun run = MakeObservation(task, 0);
  StepTrackerOptions plain;
  plain.segment_pool_weight = 0.0;
  plain.emission.whiten = 0.0;
  StepTrackerOptions pooled;
  pooled.emission.whiten = 0.0;
  pooled.segment_pool_weight = 2.0;
  pooled.segment_pool_frame_weight = 0.5;
  pooled.segment_pool_top = 0.25;
  StepTracker a(reference, labels, kSteps, plain);
  StepTracker b(reference, labels, kSteps, pooled);
  for (int t : {0, 1, 2}) {
    a.Step(run.x.row(t));
    b.Step(run.x.row(t));
  }
  const Eigen::VectorXf& za = a.z();
  const Eigen::VectorXf& zb = b.z();
  std::vector<float> p;
  for (const io::Segment& s : labels.segments) {
    std::vector<float> v(za.data() + s.start, za.data() + s.end + 1);
    std::sort(v.rbegin(), v.rend());
    const int top = std::max(1, static_cast<int>(std::lround(0.25 * v.size())));
    float sum = 0.0f;
    for (int q = 0; q < top; ++q) sum += v[q];
    p.push_back(sum / top);
  }
  const float best = *std::max_element(p.begin(), p.end());
  for (size_t k = 0; k < labels.segments.size(); ++k) {
    const io::Segment& s = labels.segments[k];
    for (int f = s.start; f <= s.end; ++f)
      EXPECT_NEAR(zb[f], 0.5f * za[f] + 2.0f * (p[k] - best), 1e-4) << f;
  }
}

// emission.whiten with whiten_target "segments": the segment pooling reads
// the z of the whitened emission, the frame term stays the plain one.
// Against two FrameEmissions built here: the plain one (whiten 0) and the
// whitened one (target all, the reference's classes; its equality with the
// brute-force mapped descriptors is FrameEmission's
// WhiteningEqualsTheMappedDescriptors; the tracker's own emission computes
// it from the plain rows in one pass, so this is also that derivation's
// known answer): z'_i = f z_plain_i + w (P_k - max_j P_j) with P_k the
// top-fraction mean of segment k's WHITENED z; unlabelled frames keep
// z_plain; the frame's own evidence is the PLAIN z pooled the same way.
TEST_F(StepTrackerTest, SegmentWhiteningPoolsTheWhitenedZOnly) {
  io::RunLabels lab = labels;
  lab.segments[0].start = 5;  // frames 0-4 unlabelled
  const int m = static_cast<int>(reference.rows());
  std::vector<int> classes(m, -1);
  for (const io::Segment& s : lab.segments)
    for (int f = s.start; f <= s.end; ++f) classes[f] = s.action_id;
  StepTrackerOptions o;
  o.emission.reference_precision = ReferencePrecision::kFloat32;
  o.emission.whiten = 0.3;
  o.emission.whiten_rank = 8;
  o.emission.whiten_target = WhitenTarget::kSegments;
  o.segment_pool_weight = 2.0;
  o.segment_pool_frame_weight = 0.5;
  o.segment_pool_top = 0.25;
  StepTracker tracker(reference, lab, kSteps, o);
  ASSERT_TRUE(tracker.segment_whitened());
  FrameEmissionOptions plain_options = o.emission;
  plain_options.whiten = 0.0;
  FrameEmission plain(reference, plain_options);
  FrameEmissionOptions white_options = o.emission;
  white_options.whiten_target = WhitenTarget::kAll;
  FrameEmission white(reference, white_options, classes);
  ASSERT_TRUE(white.whitened());
  // A standalone emission with target "segments": its z is the plain one,
  // its whitened_z the target-all emission's.
  FrameEmission alone(reference, o.emission, classes);
  EXPECT_FALSE(alone.whitened());
  EXPECT_TRUE(alone.segments_whitened());
  const ObsRun run = MakeObservation(task, 0);
  Eigen::VectorXf zp, zw, za;
  double differs = 0.0;
  int evidence_differs = 0;
  for (int t = 0; t < 60; t += 1) {
    const StepEstimate e = tracker.Step(run.x.row(t));
    plain.Score(run.x.row(t), &zp);
    white.Score(run.x.row(t), &zw);
    alone.Score(run.x.row(t), &za);
    ASSERT_EQ(tracker.segment_z().size(), m);
    for (int i = 0; i < m; ++i) {
      ASSERT_NEAR(tracker.segment_z()[i], zw[i], 1e-4) << t << " " << i;
      ASSERT_NEAR(za[i], zp[i], 1e-5) << t << " " << i;
      ASSERT_NEAR(alone.whitened_z()[i], zw[i], 1e-4) << t << " " << i;
      differs = std::max(differs, static_cast<double>(std::abs(zw[i] - zp[i])));
    }
    const auto pool = [&](const Eigen::VectorXf& zz) {
      std::vector<float> p;
      for (const io::Segment& s : lab.segments) {
        std::vector<float> v(zz.data() + s.start, zz.data() + s.end + 1);
        std::sort(v.rbegin(), v.rend());
        const int top =
            std::max(1, static_cast<int>(std::lround(0.25 * v.size())));
        float sum = 0.0f;
        for (int q = 0; q < top; ++q) sum += v[q];
        p.push_back(sum / top);
      }
      return p;
    };
    const std::vector<float> p = pool(zw), plain_p = pool(zp);
    const int best =
        static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    const int plain_best = static_cast<int>(
        std::max_element(plain_p.begin(), plain_p.end()) - plain_p.begin());
    evidence_differs += best != plain_best;
    for (int f = 0; f < 5; ++f)
      ASSERT_NEAR(tracker.z()[f], zp[f], 1e-5) << t << " " << f;
    for (size_t k = 0; k < lab.segments.size(); ++k) {
      const io::Segment& s = lab.segments[k];
      for (int f = s.start; f <= s.end; ++f)
        ASSERT_NEAR(
            tracker.z()[f], 0.5f * zp[f] + 2.0f * (p[k] - p[best]), 2e-4)
            << t << " " << f;
    }
    // One segment per action: the evidence is the best plain pooled
    // segment's.
    EXPECT_EQ(e.evidence_action_id, lab.segments[plain_best].action_id) << t;
  }
  // The whitening does change the z (else the test shows nothing), and on
  // some frames which segment pools best.
  EXPECT_GT(differs, 0.1);
  EXPECT_GT(evidence_differs, 0);
  // whiten 0 with target "segments", or no labels: no second emission.
  StepTrackerOptions off = o;
  off.emission.whiten = 0.0;
  EXPECT_FALSE(StepTracker(reference, lab, kSteps, off).segment_whitened());
  EXPECT_FALSE(
      StepTracker(reference, io::RunLabels(), kSteps, o).segment_whitened());
}

// The reference's own rows of the given steps, one whole segment after the
// other (exact matches: the tracker's state is certain at each stint's end);
// returns the estimate on the last frame of each stint.
std::vector<StepEstimate> PlayStints(StepTracker* tracker,
                                     const Descriptors& reference,
                                     const std::vector<int>& steps) {
  std::vector<StepEstimate> last;
  for (int k : steps) {
    StepEstimate e;
    for (int f = RefStart(k); f < RefStart(k) + kRefLength[k]; ++f)
      e = tracker->Step(reference.row(f));
    last.push_back(e);
  }
  return last;
}

TEST_F(StepTrackerTest, NextRulesByHand) {
  // Stints A, D, E, B (A..F = 0..5). At each stint's end the current step
  // is that stint's and it is done. Hand-worked:
  //   first_pending (first not done, reference order): B, B, B, C;
  //   after_current (first not done after the current one, cyclic): B, E,
  //   F, C.
  const std::vector<int> stints = {0, 3, 4, 1};
  StepTrackerOptions first;
  first.next_rule = NextRule::kFirstPending;
  StepTrackerOptions after;
  after.next_rule = NextRule::kAfterCurrent;
  StepTracker a(reference, labels, kSteps, first);
  StepTracker b(reference, labels, kSteps, after);
  const std::vector<StepEstimate> ea = PlayStints(&a, reference, stints);
  const std::vector<StepEstimate> eb = PlayStints(&b, reference, stints);
  const std::vector<int> want_first = {1, 1, 1, 2}, want_after = {1, 4, 5, 2};
  for (size_t s = 0; s < stints.size(); ++s) {
    EXPECT_EQ(ea[s].action_id, stints[s]) << s;
    EXPECT_EQ(eb[s].action_id, stints[s]) << s;
    EXPECT_EQ(ea[s].next_action_id, want_first[s]) << s;
    EXPECT_EQ(eb[s].next_action_id, want_after[s]) << s;
  }
}

TEST_F(StepTrackerTest, NextHysteresisDebouncesTheAnnouncement) {
  // Stints A, D (after_current). next_hysteresis 5: D has held far longer
  // than 5 frames at its end, so the next action is taken from D: E. 1000:
  // D has not held long enough, the announcement is still A's: B — while
  // the current action is D in both.
  for (const auto& [h, want] :
       std::vector<std::pair<int, int>>{{1, 4}, {5, 4}, {1000, 1}}) {
    StepTrackerOptions o;
    o.next_rule = NextRule::kAfterCurrent;
    o.next_hysteresis = h;
    StepTracker t(reference, labels, kSteps, o);
    const std::vector<StepEstimate> e = PlayStints(&t, reference, {0, 3});
    EXPECT_EQ(e.back().action_id, 3) << h;
    EXPECT_EQ(e.back().next_action_id, want) << h;
  }
}

TEST_F(StepTrackerTest, OrderPriorWeighsDoneAgainstDistance) {
  // Stints A, C, B: at B's end, done = {A, B, C}; from B (posterior ~ all on
  // B) the cyclic candidates are C (1 step on, done: weight 0.1), D (2 steps:
  // decay), E (decay^2), F (decay^3), A (done, 0.1 decay^4). decay 0.5: D
  // (0.5 > 0.1) is next; decay 0.05: C (0.1 > 0.05), the done successor.
  for (const auto& [decay, want] :
       std::vector<std::pair<double, int>>{{0.5, 3}, {0.05, 2}}) {
    StepTrackerOptions o;
    o.next_rule = NextRule::kOrderPrior;
    o.next_order_decay = decay;
    o.jump_done_weight = 0.1;
    StepTracker t(reference, labels, kSteps, o);
    const std::vector<StepEstimate> e = PlayStints(&t, reference, {0, 2, 1});
    EXPECT_EQ(e.back().action_id, 1);
    EXPECT_EQ(e.back().next_action_id, want) << "decay " << decay;
  }
}

TEST_F(StepTrackerTest, LandingOrderByHand) {
  // After stint A (current A, done {A}), jump_order_decay 0.5, no uniform
  // part: segment k's start frames (jump_spread 5) hold w_k / 5 / sum w with
  // w = B 1, C 0.5, D 0.25, E 0.125, F 0.0625, A (a whole cycle away, done)
  // 0.5^5 x 0.1; with decay 1 every pending start alike (B = C = ... = F).
  StepTrackerOptions o;
  o.jump_order_decay = 0.5;
  o.jump_uniform = 0.0;
  o.jump_done_weight = 0.1;
  StepTracker t(reference, labels, kSteps, o);
  PlayStints(&t, reference, {0});
  const double w[kSteps] = {
      0.1 * std::pow(0.5, 5), 1, 0.5, 0.25, 0.125, 0.0625};
  double sum = 0.0;
  for (double v : w) sum += v;
  for (int k = 0; k < kSteps; ++k) {
    EXPECT_NEAR(t.landing()[RefStart(k)], w[k] / 5 / sum, 1e-12) << k;
    EXPECT_NEAR(t.landing()[RefStart(k) + 5], 0.0, 1e-12) << k;
  }
  o.jump_order_decay = 1.0;
  StepTracker flat(reference, labels, kSteps, o);
  PlayStints(&flat, reference, {0});
  for (int k = 2; k < kSteps; ++k)
    EXPECT_NEAR(
        flat.landing()[RefStart(k)], flat.landing()[RefStart(1)], 1e-12);
  EXPECT_NEAR(flat.landing()[0], 0.1 * flat.landing()[RefStart(1)], 1e-12);
}

TEST_F(StepTrackerTest, AgreementConfidenceByHand) {
  // confidence = posterior of the current action x a, a_0 = 0.5,
  // a += (1[evidence action == current] - a) / agreement_frames per frame;
  // on the reference played back the evidence always agrees, so a after n
  // frames = 1 - 0.5 (1 - 1/T)^n.
  StepTrackerOptions o;
  o.confidence = ConfidenceMode::kAgreement;
  o.agreement_frames = 10.0;
  StepTrackerOptions p = o;
  p.confidence = ConfidenceMode::kPosterior;
  StepTracker agree(reference, labels, kSteps, o);
  StepTracker post(reference, labels, kSteps, p);
  double a = 0.5;
  for (int t = 0; t < 60; ++t) {
    const StepEstimate e = agree.Step(reference.row(t));
    const StepEstimate q = post.Step(reference.row(t));
    ASSERT_EQ(e.evidence_action_id, t < kRefLength[0] ? 0 : 1) << t;
    EXPECT_GT(e.evidence_margin, 0.0) << t;
    a += ((e.evidence_action_id == e.action_id ? 1.0 : 0.0) - a) / 10.0;
    EXPECT_NEAR(q.confidence, q.action_probabilities[q.action_id], 1e-12);
    EXPECT_NEAR(e.confidence, q.confidence * a, 1e-9) << t;
    if (e.action_id == e.evidence_action_id && t < kRefLength[0]) {
      EXPECT_NEAR(a, 1.0 - 0.5 * std::pow(0.9, t + 1), 1e-12) << t;
    }
  }
  // Frames whose evidence points elsewhere than the current step lower it:
  // B's frames while the tracker (hysteresis) still holds A.
  StepTrackerOptions slow = o;
  slow.hysteresis = 1000;
  StepTracker held(reference, labels, kSteps, slow);
  double before = 0.0, after = 0.0;
  for (int t = 0; t < kRefLength[0] + 20; ++t) {
    const StepEstimate e = held.Step(reference.row(t));
    if (t == kRefLength[0] - 1)
      before = e.confidence / e.action_probabilities[0];
    if (t == kRefLength[0] + 19) {
      EXPECT_EQ(e.action_id, 0);
      EXPECT_EQ(e.evidence_action_id, 1);
      after = e.confidence / e.action_probabilities[0];
    }
  }
  // 20 disagreeing frames: a -> a (1 - 1/10)^20.
  EXPECT_NEAR(after, before * std::pow(0.9, 20), 1e-9);
}

// Fixed lag L: the estimate reported at frame t for frame t - L is the
// smoothed posterior given frames 0..t, i.e. TrackSequence's forward-backward
// posterior over the prefix 0..t at its column t - L (the known answer), and
// on the synthetic task it is right at least as often as the causal filter.
TEST_F(StepTrackerTest, FixedLagEqualsTheSmoothedPosteriorOfThePrefix) {
  const ObsRun run = MakeObservation(task, 0);
  const int n = static_cast<int>(run.x.rows());
  for (int lag : {1, 5, 12}) {
    StepTrackerOptions o;
    o.fixed_lag = lag;
    StepTracker tracker(reference, labels, kSteps, o);
    std::vector<StepEstimate> es;
    for (int t = 0; t < n; ++t) es.push_back(tracker.Step(run.x.row(t)));
    for (int t = 0; t < lag; ++t) EXPECT_EQ(es[t].lagged_frame, -1);
    for (int t : {lag, lag + 3, 60, 130, n - 1}) {
      ASSERT_EQ(es[t].lagged_frame, t - lag);
      TrackResult r;
      TrackSequence(reference, run.x.topRows(t + 1), labels, kSteps, o, &r);
      const Eigen::VectorXf post = r.posterior.col(t - lag);
      std::vector<double> p(kSteps, 0.0);
      for (const io::Segment& s : labels.segments)
        p[s.action_id] += post.segment(s.start, s.length()).sum();
      const int best =
          static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
      EXPECT_EQ(es[t].lagged_action_id, best) << "lag " << lag << " t " << t;
      EXPECT_NEAR(es[t].lagged_probability, p[best], 1e-4)
          << "lag " << lag << " t " << t;
    }
    // The lag leaves the causal outputs as they are.
    StepTracker plain(reference, labels, kSteps);
    int lagged_ok = 0, online_ok = 0;
    for (int t = 0; t < n; ++t) {
      const StepEstimate e = plain.Step(run.x.row(t));
      EXPECT_EQ(e.action_id, es[t].action_id);
      EXPECT_EQ(e.ref_frame, es[t].ref_frame);
      EXPECT_EQ(e.lagged_frame, -1);
      if (t + lag < n) {
        lagged_ok += es[t + lag].lagged_action_id == run.action[t];
        online_ok += es[t].action_id == run.action[t];
      }
    }
    EXPECT_GE(lagged_ok, online_ok) << "lag " << lag;
    EXPECT_GE(static_cast<double>(lagged_ok) / (n - lag), 0.95)
        << "lag " << lag;
  }
}

// lagged_confidence is lagged_probability times the factor of the same
// frame's confidence: with kAgreement the running agreement (recomputed here
// from the estimates: a_0 = 0.5, a += ([evidence == action] - a) /
// agreement_frames on frames with both), so lagged_confidence /
// lagged_probability == confidence / posterior of the current action; with
// kPosterior the lagged probability itself; 0 without a lagged step.
TEST_F(StepTrackerTest, LaggedConfidenceIsTheLaggedPosteriorTimesTheFactor) {
  const ObsRun run = MakeObservation(task, 0);
  const int n = static_cast<int>(run.x.rows());
  constexpr int kLag = 7;
  StepTrackerOptions o;
  o.fixed_lag = kLag;
  o.agreement_frames = 10.0;
  ASSERT_EQ(o.confidence, ConfidenceMode::kAgreement);  // the default
  StepTrackerOptions p = o;
  p.confidence = ConfidenceMode::kPosterior;
  StepTracker agree(reference, labels, kSteps, o);
  StepTracker post(reference, labels, kSteps, p);
  double a = 0.5, lowest = 1.0;
  int checked = 0;
  for (int t = 0; t < n; ++t) {
    const StepEstimate e = agree.Step(run.x.row(t));
    const StepEstimate q = post.Step(run.x.row(t));
    if (e.action_id >= 0 && e.evidence_action_id >= 0)
      a += ((e.evidence_action_id == e.action_id ? 1.0 : 0.0) - a) / 10.0;
    if (t < kLag) {
      ASSERT_EQ(e.lagged_frame, -1);
      EXPECT_EQ(e.lagged_confidence, 0.0) << t;
      EXPECT_EQ(q.lagged_confidence, 0.0) << t;
      continue;
    }
    ASSERT_GE(e.lagged_action_id, 0) << t;
    // kPosterior: exactly the lagged probability.
    EXPECT_EQ(q.lagged_confidence, q.lagged_probability) << t;
    // kAgreement: the lagged probability times the running agreement ...
    EXPECT_NEAR(e.lagged_confidence, e.lagged_probability * a, 1e-12) << t;
    // ... which is the factor of this frame's confidence.
    ASSERT_GE(e.action_id, 0) << t;
    const double posterior = e.action_probabilities[e.action_id];
    ASSERT_GT(posterior, 0.0) << t;
    EXPECT_NEAR(e.lagged_confidence,
                e.lagged_probability * (e.confidence / posterior),
                1e-12)
        << t;
    // The mode changes only the confidences, not the lagged step.
    EXPECT_EQ(e.lagged_action_id, q.lagged_action_id) << t;
    EXPECT_EQ(e.lagged_probability, q.lagged_probability) << t;
    EXPECT_LE(e.lagged_confidence, e.lagged_probability) << t;
    lowest = std::min(lowest, e.lagged_confidence / e.lagged_probability);
    ++checked;
  }
  EXPECT_EQ(checked, n - kLag);
  // The factor is not trivially 1 on this run (it starts at 0.5).
  EXPECT_LT(lowest, 0.9);
  // Without a lag: no lagged confidence.
  StepTracker plain(reference, labels, kSteps);
  for (int t = 0; t < 20; ++t)
    EXPECT_EQ(plain.Step(run.x.row(t)).lagged_confidence, 0.0);
}

// Segment exits by hand: reference segments [0, 1] and [4, 5] with a gap
// 2..3; with segment_exit_landing 1 every forward move out of a segment (1 ->
// 2, 3) and out of the gap into the next segment (3 -> 4, 2 -> 4, 5) keeps
// no local weight; the moves inside a run keep theirs.
TEST(StepTrackerSegmentExits, ByHand) {
  Descriptors ref = Descriptors::Random(6, 4);
  io::RunLabels lab;
  lab.segments = {{"A", 0, 1, 0}, {"B", 4, 5, 1}};
  StepTrackerOptions o;
  o.segment_exit_landing = 1.0;
  o.jump_uniform = 0.0;
  StepTracker tracker(ref, lab, 2, o);
  const Eigen::VectorXd zero_landing = Eigen::VectorXd::Zero(6);
  const Eigen::MatrixXd t = tracker.transition().Dense(zero_landing);
  EXPECT_GT(t(0, 1), 0.0);
  EXPECT_EQ(t(1, 2), 0.0);
  EXPECT_EQ(t(1, 3), 0.0);
  EXPECT_GT(t(2, 3), 0.0);
  EXPECT_EQ(t(2, 4), 0.0);
  EXPECT_EQ(t(3, 4), 0.0);
  EXPECT_EQ(t(3, 5), 0.0);
  EXPECT_GT(t(4, 5), 0.0);
  // Off: the same moves keep their local weight.
  StepTracker plain(ref, lab, 2, StepTrackerOptions());
  const Eigen::MatrixXd u = plain.transition().Dense(zero_landing);
  EXPECT_GT(u(1, 2), 0.0);
  EXPECT_GT(u(3, 4), 0.0);
  EXPECT_NEAR(u(0, 1), t(0, 1), 1e-15);
}

// With every step end landing, the synthetic task (a moved block, a repeat,
// a skip) is still followed: the person's order comes from the evidence and
// the landing, not from the reference's order.
TEST_F(StepTrackerTest, SegmentExitsFollowTheMovedBlock) {
  const ObsRun run = MakeObservation(task, 0);
  StepTrackerOptions o;
  o.segment_exit_landing = 1.0;
  StepTracker tracker(reference, labels, kSteps, o);
  std::vector<int> got;
  int ok = 0;
  for (int t = 0; t < run.x.rows(); ++t) {
    const StepEstimate e = tracker.Step(run.x.row(t));
    got.push_back(e.ref_frame);
    ok += e.action_id == run.action[t];
  }
  EXPECT_GE(PositionAccuracy(got, run, 5, 6), 0.9);
  EXPECT_GE(static_cast<double>(ok) / run.x.rows(), 0.9);
  TrackResult r;
  TrackSequence(reference, run.x, labels, kSteps, o, &r);
  got.clear();
  for (const Match& m : r.matches) got.push_back(m.ref_frame);
  EXPECT_GE(PositionAccuracy(got, run, 3, 0), 0.95);
}

TEST(StepTrackerOptions, CheckNamesTheField) {
  StepTrackerOptions o;
  o.emission.beta = 0.0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("beta"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.hysteresis = 0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("hysteresis"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.segment_pool_top = 0.0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("segment_pool_top"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.emission.obs_mean_frames = -1;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("obs_mean_frames"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.next_order_decay = 0.0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("next_order_decay"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.next_hysteresis = 0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("next_hysteresis"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.jump_order_decay = 1.5;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("jump_order_decay"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.agreement_frames = 0.5;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("agreement_frames"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.segment_exit_landing = 1.5;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("segment_exit_landing"), std::string::npos) << why;
  o = StepTrackerOptions();
  o.fixed_lag = -1;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("fixed_lag"), std::string::npos) << why;
  EXPECT_EQ(NextRuleFromString("order_prior"), NextRule::kOrderPrior);
  EXPECT_EQ(ConfidenceModeFromString("posterior"), ConfidenceMode::kPosterior);
  EXPECT_EQ(OfflinePathFromString("posterior"), OfflinePath::kPosterior);
  EXPECT_THROW(OfflinePathFromString("x"), std::invalid_argument);
}

}  // namespace
}  // namespace artis::tracking
