#pragma once

// OptionCodec (options_visit.h) for OpenCV types that options structs hold:
// cv::Scalar as 3 numbers [c0, c1, c2] (a single number sets all three).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "artis/util/options_visit.h"

namespace artis::util {

template <>
struct OptionCodec<cv::Scalar> {
  static constexpr OptionKind kKind = OptionKind::kFloatList;
  static std::vector<std::string> Choices() { return {}; }
  static nlohmann::json ToJson(const cv::Scalar& v) {
    return nlohmann::json::array({v[0], v[1], v[2]});
  }
  static void FromJson(const nlohmann::json& j, cv::Scalar* v) {
    if (j.is_number()) {
      *v = cv::Scalar::all(j.get<double>());
      return;
    }
    std::vector<double> x;
    try {
      OptionCodec<std::vector<double>>::FromJson(j, &x);
    } catch (const std::invalid_argument&) {
      x.clear();
    }
    if (x.size() == 1) {
      *v = cv::Scalar::all(x[0]);
    } else if (x.size() == 3) {
      *v = cv::Scalar(x[0], x[1], x[2]);
    } else {
      throw std::invalid_argument("expected a number or 3 numbers");
    }
  }
};

}  // namespace artis::util
