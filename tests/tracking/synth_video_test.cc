// Known answers from rendered video: the synthetic KALLAX task (artis_synth's
// renderer), the observation by another person with a block of steps moved,
// a step repeated and a step skipped (RearrangeRunPlan), then 30 frames of
// another task (LACK side table) inserted; per-frame features extracted from
// the rendered frames; the tracker's on-line and off-line positions against
// the generator's alignment.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "artis/features/extractor.h"
#include "artis/synth/run_plan_edit.h"
#include "artis/synth/synthetic_task.h"
#include "artis/tracking/step_tracker.h"

namespace artis::tracking {
namespace {

constexpr int kForeignAt = 40;      // observation frames before the insert
constexpr int kForeignFrames = 30;  // frames of another task

synth::SyntheticTaskOptions SynthOptions() {
  synth::SyntheticTaskOptions o;
  o.task = "kallax";
  o.width = 160;
  o.height = 90;
  o.min_step_frames = 24;
  o.max_step_frames = 40;
  o.runs = 2;
  return o;
}

features::ExtractorOptions Features() {
  features::ExtractorOptions o;
  // FHDOF (the paper's descriptor): at this size the patch-normalised
  // thumbnails ("seqslam") place 0.55 of the off-line frames within 4, the
  // flow histograms ("hofmbh") 0.82, FHDOF 0.96.
  o.method = "fhdof";
  return o;
}

struct Rendered {
  Descriptors reference, observation;
  io::RunLabels labels;
  int num_actions = 0;
  std::vector<int> truth;     // reference frame per observation frame
  std::vector<int> action;    // action per observation frame (-1: none)
  std::vector<int> position;  // index into the observation's steps (-1)
  std::vector<char> done;     // the on-line done set after the last frame
  std::vector<char> foreign;
};

const Rendered& Render() {
  static const Rendered r = [] {
    Rendered out;
    const synth::SyntheticTaskOptions o = SynthOptions();
    const synth::TaskSpec task = synth::GetTaskSpec(o.task);
    const synth::SyntheticRunPlan ref = synth::PlanRun(o, 0);
    // Reference order 0: left panel, right panel, screw left, screw right,
    // bottom, rear, nails, set aside. Observation (person 1): bottom and
    // rear moved to the front, "screw left" done twice, the nails skipped.
    const synth::SyntheticRunPlan obs = synth::RearrangeRunPlan(
        synth::PlanRun(o, 1), {4, 5, 0, 1, 2, 2, 3, 7}, 8);
    std::vector<std::string> actions;
    for (const auto& a : task.actions) actions.push_back(a.name);
    out.labels = ref.Labels(actions);
    out.num_actions = static_cast<int>(actions.size());
    const std::vector<int> align = synth::GroundTruthAlignment(obs, ref);

    auto extractor = features::FrameFeatureExtractor::Create(Features());
    const synth::SyntheticTaskRenderer rr(o, ref);
    cv::Mat frame;
    out.reference.resize(rr.num_frames(), extractor->dim());
    for (int f = 0; f < rr.num_frames(); ++f) {
      rr.RenderFrame(f, &frame);
      out.reference.row(f) = extractor->Push(frame);
    }
    extractor->Reset();
    synth::SyntheticTaskOptions other = o;
    other.task = "lack_side";
    const synth::SyntheticTaskRenderer foreign(other, 1);
    const synth::SyntheticTaskRenderer ro(o, obs);
    const int n = ro.num_frames() + kForeignFrames;
    out.observation.resize(n, extractor->dim());
    int src = 0;
    for (int t = 0; t < n; ++t) {
      const bool is_foreign =
          t >= kForeignAt && t < kForeignAt + kForeignFrames;
      if (is_foreign) {
        foreign.RenderFrame(foreign.num_frames() / 3 + (t - kForeignAt),
                            &frame);
        out.truth.push_back(kNoMatch);
        out.action.push_back(-1);
        out.position.push_back(-1);
      } else {
        ro.RenderFrame(src, &frame);
        out.truth.push_back(align[src]);
        const int pos = obs.StepAt(src);
        out.action.push_back(pos >= 0 ? obs.steps[pos].action : -1);
        out.position.push_back(pos);
        ++src;
      }
      out.foreign.push_back(is_foreign);
      out.observation.row(t) = extractor->Push(frame);
    }
    return out;
  }();
  return r;
}

// Frames whose position is within `tol` reference frames of the truth (over
// the task's frames with a reference frame), skipping `lag` frames after each
// change of action or a foreign insert.
double PositionAccuracy(const std::vector<int>& got,
                        const Rendered& r,
                        int tol,
                        int lag) {
  int ok = 0, total = 0, since = 0;
  for (size_t t = 0; t < got.size(); ++t) {
    since = t > 0 && (r.action[t] != r.action[t - 1] ||
                      r.foreign[t] != r.foreign[t - 1])
                ? 0
                : since + 1;
    if (r.truth[t] == kNoMatch || since < lag) continue;
    ++total;
    ok += got[t] != kNoMatch && std::abs(got[t] - r.truth[t]) <= tol;
  }
  return total > 0 ? static_cast<double>(ok) / total : 0.0;
}

// Same over the frames of one step of the observation (its position in the
// rearranged plan).
double StepAccuracy(const std::vector<int>& got,
                    const Rendered& r,
                    int position,
                    int tol,
                    int lag) {
  int ok = 0, total = 0, seen = 0;
  for (size_t t = 0; t < got.size(); ++t) {
    if (r.position[t] != position || seen++ < lag) continue;
    ++total;
    ok += got[t] != kNoMatch && std::abs(got[t] - r.truth[t]) <= tol;
  }
  return total > 0 ? static_cast<double>(ok) / total : 0.0;
}

double ForeignAsNone(const std::vector<int>& got, const Rendered& r, int lag) {
  int ok = 0, total = 0;
  for (size_t t = 0; t < got.size(); ++t) {
    if (!r.foreign[t] || t < static_cast<size_t>(kForeignAt + lag)) continue;
    ++total;
    ok += got[t] == kNoMatch;
  }
  return total > 0 ? static_cast<double>(ok) / total : 0.0;
}

StepTrackerOptions Options() {
  StepTrackerOptions o;
  // "Like no reference frame" needs absolute similarities (as in
  // step_tracker_test's NoneStateTakesForeignFrames).
  o.emission.zscore = ZScore::kRow;
  o.emission.none_z = 0.5;
  return o;
}

TEST(SynthVideo, OfflineAndOnlinePathsFollowTheGenerator) {
  const Rendered& r = Render();
  ASSERT_GT(r.reference.rows(), 100);
  TrackResult res;
  TrackSequence(r.reference, r.observation, r.labels, r.num_actions, {}, &res);
  std::vector<int> offline, online, linear;
  for (const Match& m : res.matches) offline.push_back(m.ref_frame);
  for (const StepEstimate& e : res.online) online.push_back(e.ref_frame);
  const int n = static_cast<int>(r.observation.rows());
  const int m = static_cast<int>(r.reference.rows());
  for (int t = 0; t < n; ++t) linear.push_back(t * (m - 1) / (n - 1));
  const double off = PositionAccuracy(offline, r, 4, 0);
  const double on = PositionAccuracy(online, r, 4, 8);
  const double lin = PositionAccuracy(linear, r, 4, 8);
  RecordProperty("offline", std::to_string(off));
  RecordProperty("online", std::to_string(on));
  std::printf("within 4 frames: off-line %.3f, on-line %.3f, linear %.3f\n",
              off,
              on,
              lin);
  EXPECT_GE(off, 0.9);
  EXPECT_GE(on, 0.8);
  EXPECT_LT(lin, 0.3);  // the task is not solvable by the diagonal
  // The moved block (positions 0, 1: bottom, rear, before everything), the
  // repeat (position 5: "screw the left joint" a second time, a jump back)
  // and the step after the skip (position 7: set aside, right after "screw
  // the right joint", the nails skipped), each on its own.
  for (int position : {0, 1, 5, 7}) {
    EXPECT_GE(StepAccuracy(offline, r, position, 4, 0), 0.8) << position;
    EXPECT_GE(StepAccuracy(online, r, position, 4, 8), 0.7) << position;
  }
  // Done: every segment but the nails' (hammer, segment 4 of the reference).
  StepTracker tracker(r.reference, r.labels, r.num_actions);
  for (int t = 0; t < r.observation.rows(); ++t)
    tracker.Step(r.observation.row(t));
  ASSERT_EQ(r.labels.segments.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(static_cast<bool>(tracker.done()[k]), k != 4)
        << r.labels.segments[k].action;
  }
}

TEST(SynthVideo, NoneStateTakesTheInsertedForeignFrames) {
  const Rendered& r = Render();
  TrackResult res;
  TrackSequence(
      r.reference, r.observation, r.labels, r.num_actions, Options(), &res);
  std::vector<int> offline, online;
  for (const Match& m : res.matches) offline.push_back(m.ref_frame);
  for (const StepEstimate& e : res.online) online.push_back(e.ref_frame);
  const double off = ForeignAsNone(offline, r, 0);
  const double on = ForeignAsNone(online, r, 3);
  std::printf("foreign frames as none: off-line %.3f, on-line %.3f\n", off, on);
  EXPECT_GE(off, 0.9);
  EXPECT_GE(on, 0.7);
  // Without the none state they are matched somewhere.
  StepTrackerOptions o = Options();
  o.emission.none_z = -100.0;
  TrackSequence(r.reference, r.observation, r.labels, r.num_actions, o, &res);
  offline.clear();
  for (const Match& m : res.matches) offline.push_back(m.ref_frame);
  EXPECT_EQ(ForeignAsNone(offline, r, 0), 0.0);
}

}  // namespace
}  // namespace artis::tracking
