#include "artis/eval/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "eval_test_labels.h"

namespace artis::eval {
namespace {

TEST(Calibration, HandWorked) {
  // Counted frames (right != -1): 0.95 right, 0.92 wrong, 0.5 right, 0.1
  // wrong, 1.0 right; 0.85 is not counted.
  // >= 0.9: 0.95, 0.92, 1.0 -> 3 of 5 frames, 2 right.
  // Bins of 0.1: [0.9, 1] holds 0.95, 0.92, 1.0 (1.0 in the last bin): mean
  // 2.87 / 3, accuracy 2/3; [0.5, 0.6): 0.5, right; [0.1, 0.2): 0.1, wrong.
  // ECE = 3/5 |2/3 - 2.87/3| + 1/5 |1 - 0.5| + 1/5 |0 - 0.1|
  //     = 0.6 * 0.29 + 0.1 + 0.02 = 0.294.
  const CalibrationResult r = EvaluateCalibration(
      {0.95, 0.92, 0.5, 0.1, 1.0, 0.85}, {1, 0, 1, 0, 1, -1});
  EXPECT_EQ(r.frames, 5);
  EXPECT_EQ(r.right, 3);
  EXPECT_EQ(r.high_frames, 3);
  EXPECT_EQ(r.high_right, 2);
  EXPECT_DOUBLE_EQ(r.high_share, 0.6);
  EXPECT_DOUBLE_EQ(r.high_accuracy, 2.0 / 3.0);
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.bins[9].frames, 3);
  EXPECT_NEAR(r.bins[9].mean_confidence, 2.87 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.bins[9].accuracy, 2.0 / 3.0);
  EXPECT_EQ(r.bins[5].frames, 1);
  EXPECT_DOUBLE_EQ(r.bins[5].accuracy, 1.0);
  EXPECT_EQ(r.bins[1].frames, 1);
  EXPECT_EQ(r.bins[0].frames, 0);
  EXPECT_TRUE(std::isnan(r.bins[0].accuracy));
  EXPECT_NEAR(r.expected_calibration_error, 0.294, 1e-12);
}

TEST(Calibration, PerfectlyCalibratedAndNoHighFrames) {
  // 8 frames at 0.25 of which 2 right: accuracy = confidence, ECE 0.
  const CalibrationResult r = EvaluateCalibration(std::vector<double>(8, 0.25),
                                                  {1, 1, 0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(r.expected_calibration_error, 0.0, 1e-12);
  EXPECT_EQ(r.high_frames, 0);
  EXPECT_TRUE(std::isnan(r.high_accuracy));
  EXPECT_DOUBLE_EQ(r.high_share, 0.0);
  // Out-of-range and NaN confidences are clamped (NaN = 0).
  const CalibrationResult c =
      EvaluateCalibration({1.5, -0.2, std::nan("")}, {1, 0, 0});
  EXPECT_EQ(c.high_frames, 1);
  EXPECT_EQ(c.bins[0].frames, 2);
}

TEST(Calibration, AddPoolsCounts) {
  CalibrationResult a = EvaluateCalibration({0.95, 0.2}, {1, 0});
  const CalibrationResult b = EvaluateCalibration({0.91, 0.3}, {0, 1});
  a.Add(b);
  EXPECT_EQ(a.frames, 4);
  EXPECT_EQ(a.high_frames, 2);
  EXPECT_DOUBLE_EQ(a.high_accuracy, 0.5);
  EXPECT_EQ(a.bins[9].frames, 2);
  CalibrationResult empty;
  empty.Add(b);
  EXPECT_EQ(empty.frames, 2);
  CalibrationOptions five;
  five.bins = 5;
  EXPECT_THROW(a.Add(EvaluateCalibration({0.5}, {1}, five)),
               std::invalid_argument);
}

TEST(Calibration, ActionCorrectnessAndBadInput) {
  const io::RunLabels labels = test::Labels({{0, 1, 2}, {1, 4, 5}});
  // Frames: 0 unlabelled, 1-2 A, 3 unlabelled, 4-5 B; frame 6 past the
  // labels.
  EXPECT_EQ(ActionCorrectness({"A", "A", "B", "", "B", "", "B"}, labels),
            (std::vector<int>{-1, 1, 0, -1, 1, 0, -1}));
  EXPECT_THROW(EvaluateCalibration({0.5, 0.5}, {1}), std::invalid_argument);
  EXPECT_THROW(EvaluateCalibration({0.5}, {2}), std::invalid_argument);
  CalibrationOptions o;
  o.bins = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("bins"), std::string::npos) << why;
  o.bins = 10;
  o.high_confidence = 1.5;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_THROW(EvaluateCalibration({0.5}, {1}, o), std::invalid_argument);
}

}  // namespace
}  // namespace artis::eval
