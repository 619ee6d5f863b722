#pragma once

// Helpers shared by the pipeline's sources (not installed).

#include <nlohmann/json.hpp>
#include <string>

#include "artis/eval/calibration.h"

namespace artis::pipeline::internal {

/// `v` with `digits` decimals; empty when not finite.
std::string Fmt(double v, int digits = 3);

/// A CSV field, quoted when it holds a comma, quote or newline.
std::string CsvField(const std::string& s);

nlohmann::json CalibrationToJson(const eval::CalibrationResult& r);
eval::CalibrationResult CalibrationFromJson(const nlohmann::json& j);

/// PairResult::online_json parsed; null when empty.
nlohmann::json OnlineJson(const std::string& text);

}  // namespace artis::pipeline::internal
