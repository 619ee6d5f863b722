// Known answers across two different runs: the on-line recognizer with
// run00 of the bundled demo task (data/demo/kallax) as reference, fed the
// frames of run01 (another person, other speeds and macro order) one at a
// time, scored against run01's ground truth: the exact alignment
// run01.align.csv (run01 frame -> run00 frame) and the labels run01.csv.
//
// Thresholds sit a little below what the code achieves today (measured
// figures in the comments), and the alignment is also compared with the
// trivial baseline, the linear time warp (the diagonal).
#include <gtest/gtest.h>

#include <cstdlib>
#include <ostream>

#include "artis/io/labels.h"
#include "artis/io/video_source.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "test_util/test_util.h"

namespace artis::online {
namespace {

constexpr int kTolerance = 5;  // frames

struct Expected {
  OnlineMethod method;
  double min_near;      // truth frames whose estimate is within kTolerance
  double min_accuracy;  // current-action accuracy on run01's labels
  double min_anticipation;
  double min_over_diagonal;  // min_near minus the diagonal's fraction
};

// Stable ctest names (gtest_discover_tests puts the printed parameter in).
void PrintTo(const Expected& e, std::ostream* os) {
  *os << OnlineMethodToString(e.method);
}

class DemoKnownAnswer : public ::testing::TestWithParam<Expected> {};

TEST_P(DemoKnownAnswer, OtherRunAgainstGroundTruth) {
  const Expected want = GetParam();
  const std::string dir = test::SourcePath("data/demo/kallax/");
  const auto actions = io::ReadActionList(dir + "actions.txt");
  const auto ref_labels = io::ReadRunLabels(dir + "run00.csv", actions);
  const auto obs_labels = io::ReadRunLabels(dir + "run01.csv", actions);
  const std::vector<int> truth = test::ReadAlignment(dir + "run01.align.csv");
  OnlineRecognizerOptions options;
  options.method = want.method;
  auto r = OnlineRecognizer::FromReference(
      dir + "run00.mp4", ref_labels, actions, options);
  ASSERT_EQ(r->reference_frames(), 346);

  auto source = io::VideoSource::Open(dir + "run01.mp4");
  AnticipationEvaluator eval(obs_labels);
  cv::Mat frame;
  int t = 0, truth_frames = 0, near = 0, diag_near = 0;
  while (source->Read(&frame)) {
    const Estimate e = r->Push(frame);
    ASSERT_EQ(e.frame, t);
    eval.Add(e);
    ASSERT_LT(t, static_cast<int>(truth.size()));
    if (truth[t] >= 0) {
      ++truth_frames;
      near += e.ref_frame != kNoMatch &&
              std::abs(e.ref_frame - truth[t]) <= kTolerance;
      const int diagonal =
          t * r->reference_frames() / static_cast<int>(truth.size());
      diag_near += std::abs(diagonal - truth[t]) <= kTolerance;
    }
    ++t;
  }
  ASSERT_EQ(t, static_cast<int>(truth.size()));
  const AnticipationReport report = eval.Finish();
  const double near_fraction = static_cast<double>(near) / truth_frames;
  const double diag_fraction = static_cast<double>(diag_near) / truth_frames;
  std::printf(
      "%s: %.3f of %d truth frames within %d (diagonal %.3f); "
      "current accuracy %.3f; anticipation %d/%d\n",
      OnlineMethodToString(want.method).c_str(),
      near_fraction,
      truth_frames,
      kTolerance,
      diag_fraction,
      report.current_accuracy,
      report.num_anticipated,
      report.num_transitions);
  EXPECT_GE(near_fraction, want.min_near);
  EXPECT_GE(near_fraction, diag_fraction + want.min_over_diagonal)
      << "diagonal: " << diag_fraction;
  EXPECT_GE(report.current_accuracy, want.min_accuracy) << report.Report();
  EXPECT_GE(report.anticipation_rate, want.min_anticipation) << report.Report();
}

INSTANTIATE_TEST_SUITE_P(
    Methods,
    DemoKnownAnswer,
    // Measured (2026-12, defaults): fhdof 0.245 of the 273 truth frames
    // within 5 (diagonal 0.231), current-action accuracy 0.341, 3 of 7
    // transitions anticipated; seqslam 0.341, 0.267, 2 of 7. Thresholds: one
    // transition fewer fails.
    ::testing::Values(Expected{OnlineMethod::kFhdof, 0.22, 0.30, 0.42, -0.02},
                      Expected{OnlineMethod::kSeqslam, 0.31, 0.24, 0.28, 0.08}),
    [](const auto& info) { return OnlineMethodToString(info.param.method); });

}  // namespace
}  // namespace artis::online
