#include "artis/eval/calibration.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "artis/util/check.h"

namespace artis::eval {

bool CalibrationOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(high_confidence >= 0.0 && high_confidence <= 1.0,
                     high_confidence,
                     "must be in [0, 1]");
  ARTIS_CHECK_OPTION_GE(bins, 1);
  return true;
}

void CalibrationResult::UpdateRatios() {
  high_share = frames > 0 ? static_cast<double>(high_frames) / frames : 0.0;
  high_accuracy = high_frames > 0
                      ? static_cast<double>(high_right) / high_frames
                      : std::numeric_limits<double>::quiet_NaN();
  expected_calibration_error = 0.0;
  for (auto& b : bins) {
    if (b.frames > 0) {
      b.mean_confidence = b.confidence_sum / b.frames;
      b.accuracy = static_cast<double>(b.right) / b.frames;
      expected_calibration_error += static_cast<double>(b.frames) / frames *
                                    std::abs(b.accuracy - b.mean_confidence);
    } else {
      b.mean_confidence = b.accuracy = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

void CalibrationResult::Add(const CalibrationResult& other) {
  if (bins.empty()) {
    *this = other;
    return;
  }
  ARTIS_THROW_CHECK(bins.size() == other.bins.size() &&
                        high_confidence == other.high_confidence,
                    "CalibrationResult::Add: results of different options ("
                        << bins.size() << " vs " << other.bins.size()
                        << " bins)");
  frames += other.frames;
  right += other.right;
  high_frames += other.high_frames;
  high_right += other.high_right;
  for (size_t k = 0; k < bins.size(); ++k) {
    bins[k].frames += other.bins[k].frames;
    bins[k].right += other.bins[k].right;
    bins[k].confidence_sum += other.bins[k].confidence_sum;
  }
  UpdateRatios();
}

CalibrationResult EvaluateCalibration(const std::vector<double>& confidence,
                                      const std::vector<int>& right,
                                      const CalibrationOptions& options) {
  ThrowIfInvalid(options, "CalibrationOptions");
  ARTIS_THROW_CHECK(confidence.size() == right.size(),
                    "EvaluateCalibration: " << confidence.size()
                                            << " confidences but "
                                            << right.size() << " right flags");
  CalibrationResult r;
  r.high_confidence = options.high_confidence;
  r.bins.resize(options.bins);
  for (int k = 0; k < options.bins; ++k) {
    r.bins[k].lower = static_cast<double>(k) / options.bins;
    r.bins[k].upper = static_cast<double>(k + 1) / options.bins;
  }
  for (size_t f = 0; f < right.size(); ++f) {
    ARTIS_THROW_CHECK(right[f] >= -1 && right[f] <= 1,
                      "EvaluateCalibration: right[" << f << "] = " << right[f]
                                                    << " (must be -1, 0, 1)");
    if (right[f] < 0) continue;
    const double c =
        std::isnan(confidence[f]) ? 0.0 : std::clamp(confidence[f], 0.0, 1.0);
    const int k = std::min(options.bins - 1,
                           static_cast<int>(std::floor(c * options.bins)));
    ++r.frames;
    r.right += right[f];
    ++r.bins[k].frames;
    r.bins[k].right += right[f];
    r.bins[k].confidence_sum += c;
    if (c >= options.high_confidence) {
      ++r.high_frames;
      r.high_right += right[f];
    }
  }
  r.UpdateRatios();
  return r;
}

std::vector<int> ActionCorrectness(const std::vector<std::string>& predicted,
                                   const io::RunLabels& labels) {
  std::vector<int> out(predicted.size(), -1);
  for (const auto& s : labels.segments) {
    for (int f = std::max(0, s.start);
         f <= s.end && f < static_cast<int>(predicted.size());
         ++f) {
      out[f] = predicted[f] == s.action ? 1 : 0;
    }
  }
  return out;
}

std::string CalibrationResult::Report() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3)
      << "confidence >= " << high_confidence << ": " << high_frames << " of "
      << frames << " frames (" << high_share << "), " << high_accuracy
      << " right; ECE " << expected_calibration_error << "\n";
  for (const auto& b : bins) {
    out << "  [" << b.lower << ", " << b.upper << "): " << b.frames
        << " frames, mean confidence " << b.mean_confidence << ", accuracy "
        << b.accuracy << "\n";
  }
  return out.str();
}

}  // namespace artis::eval
