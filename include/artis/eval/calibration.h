#pragma once

// Calibration of a reported confidence (see docs/EVALUATION.md,
// "Calibration"): does "0.9" mean that 9 of 10 such frames are right?
//
// Input per frame: a confidence in [0, 1] and whether the frame was right (1),
// wrong (0) or is not counted (-1, e.g. an unlabelled frame). "Right" is
// decided by the caller; artis_eval uses the estimate's current action
// against the observation's label (ActionCorrectness).
//  * high-confidence accuracy: right / frames among counted frames with
//    confidence >= high_confidence (0.9); NaN when there are none;
//    high_share = those frames / counted frames;
//  * reliability table: counted frames in `bins` equal bins of [0, 1]
//    (bin k holds k/B <= c < (k+1)/B, the last bin also c = 1), with their
//    mean confidence and accuracy (NaN for an empty bin);
//  * expected calibration error = sum over bins of frames/total ×
//    |accuracy − mean confidence| (0 without frames).
// Confidences outside [0, 1] are clamped; NaN counts as 0.

#include <limits>
#include <string>
#include <vector>

#include "artis/io/labels.h"

namespace artis::eval {

struct CalibrationOptions {
  /// The confidence a frame must reach to count as "high".
  double high_confidence = 0.9;
  /// Bins of the reliability table.
  int bins = 10;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("high_confidence",
            &CalibrationOptions::high_confidence,
            "on-line calibration: share and accuracy of the frames reported "
            "with at least this confidence");
    v.Field("bins", &CalibrationOptions::bins, "bins of the reliability table");
  }
};

struct CalibrationBin {
  double lower = 0.0;
  double upper = 0.0;
  int frames = 0;
  int right = 0;
  double confidence_sum = 0.0;
  double mean_confidence = std::numeric_limits<double>::quiet_NaN();
  double accuracy = std::numeric_limits<double>::quiet_NaN();
};

struct CalibrationResult {
  double high_confidence = 0.9;
  int frames = 0;  ///< Counted frames.
  int right = 0;
  int high_frames = 0;
  int high_right = 0;
  double high_share = 0.0;
  double high_accuracy = std::numeric_limits<double>::quiet_NaN();
  double expected_calibration_error = 0.0;
  std::vector<CalibrationBin> bins;

  /// Recomputes the ratios from the counts (after summing results).
  void UpdateRatios();
  /// Adds the counts of `other` (same options) and updates the ratios.
  void Add(const CalibrationResult& other);
  std::string Report() const;
};

/// Throws std::invalid_argument on invalid options, different lengths or a
/// `right` value other than -1, 0, 1.
CalibrationResult EvaluateCalibration(const std::vector<double>& confidence,
                                      const std::vector<int>& right,
                                      const CalibrationOptions& options = {});

/// Per frame of `predicted` (action names, "" = none): 1 when the frame is
/// labelled and the name equals its label's action, 0 when labelled and not,
/// -1 when unlabelled.
std::vector<int> ActionCorrectness(const std::vector<std::string>& predicted,
                                   const io::RunLabels& labels);

}  // namespace artis::eval
