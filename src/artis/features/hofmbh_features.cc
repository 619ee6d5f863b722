#include "artis/features/hofmbh_features.h"

#include <nlohmann/json.hpp>

#include "artis/util/check.h"
#include "json_options.h"

namespace artis::features {
namespace {

using Json = nlohmann::json;

Json ToJson(const HofMbhOptions& o) {
  Json j;
  j["flow"] = FlowAlgorithmToString(o.flow.algorithm);
  j["flow_width"] = o.flow.width;
  j["flow_height"] = o.flow.height;
  j["pyr_scale"] = o.flow.pyr_scale;
  j["levels"] = o.flow.levels;
  j["winsize"] = o.flow.winsize;
  j["iterations"] = o.flow.iterations;
  j["poly_n"] = o.flow.poly_n;
  j["poly_sigma"] = o.flow.poly_sigma;
  j["gaussian_window"] = o.flow.gaussian_window;
  j["dis_preset"] = DisPresetToString(o.flow.dis_preset);
  const MotionHistogramOptions& h = o.histograms;
  j["bins"] = h.bins;
  j["min_flow"] = h.min_flow;
  j["grid_cols"] = h.grid_cols;
  j["grid_rows"] = h.grid_rows;
  j["temporal_cells"] = h.temporal_cells;
  j["frames_per_cell"] = h.frames_per_cell;
  j["hof"] = h.hof;
  j["mbhx"] = h.mbhx;
  j["mbhy"] = h.mbhy;
  j["normalization"] = MotionNormalizationToString(h.normalization);
  j["num_regions"] = o.num_regions;
  return j;
}

}  // namespace

std::string HofMbhOptionsToJson(const HofMbhOptions& options) {
  return ToJson(options).dump();
}

HofMbhOptions HofMbhOptionsFromJson(const std::string& text) {
  Json j;
  try {
    j = Json::parse(text.empty() ? std::string("{}") : text);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(std::string("hofmbh options are not valid "
                                            "JSON: ") +
                                e.what());
  }
  ARTIS_THROW_CHECK(j.is_object(),
                    "hofmbh options must be a JSON object, got " << j.dump());
  HofMbhOptions o;
  MotionHistogramOptions& h = o.histograms;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const Json& v = it.value();
    if (k == "flow") {
      o.flow.algorithm =
          FlowAlgorithmFromString(internal::GetString(v, k, "hofmbh option"));
    } else if (k == "flow_width") {
      o.flow.width = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "flow_height") {
      o.flow.height = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "pyr_scale") {
      o.flow.pyr_scale = internal::GetDouble(v, k, "hofmbh option");
    } else if (k == "levels") {
      o.flow.levels = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "winsize") {
      o.flow.winsize = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "iterations") {
      o.flow.iterations = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "poly_n") {
      o.flow.poly_n = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "poly_sigma") {
      o.flow.poly_sigma = internal::GetDouble(v, k, "hofmbh option");
    } else if (k == "gaussian_window") {
      o.flow.gaussian_window = internal::GetBool(v, k, "hofmbh option");
    } else if (k == "dis_preset") {
      o.flow.dis_preset =
          DisPresetFromString(internal::GetString(v, k, "hofmbh option"));
    } else if (k == "bins") {
      h.bins = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "min_flow") {
      h.min_flow = internal::GetDouble(v, k, "hofmbh option");
    } else if (k == "grid_cols") {
      h.grid_cols = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "grid_rows") {
      h.grid_rows = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "temporal_cells") {
      h.temporal_cells = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "frames_per_cell") {
      h.frames_per_cell = internal::GetInt(v, k, "hofmbh option");
    } else if (k == "hof") {
      h.hof = internal::GetBool(v, k, "hofmbh option");
    } else if (k == "mbhx") {
      h.mbhx = internal::GetBool(v, k, "hofmbh option");
    } else if (k == "mbhy") {
      h.mbhy = internal::GetBool(v, k, "hofmbh option");
    } else if (k == "normalization") {
      h.normalization = MotionNormalizationFromString(
          internal::GetString(v, k, "hofmbh option"));
    } else if (k == "num_regions") {
      o.num_regions = internal::GetInt(v, k, "hofmbh option");
    } else {
      std::string valid;
      const Json defaults = ToJson(HofMbhOptions());
      for (auto jt = defaults.begin(); jt != defaults.end(); ++jt)
        valid += (valid.empty() ? "" : ", ") + jt.key();
      throw std::invalid_argument("Unknown hofmbh option \"" + k +
                                  "\"; valid: " + valid);
    }
  }
  ThrowIfInvalid(o, "HofMbhOptions");
  return o;
}

HofMbhFrameExtractor::HofMbhFrameExtractor(const HofMbhOptions& options)
    : impl_(options) {}

std::string HofMbhFrameExtractor::OptionsJson() const {
  return HofMbhOptionsToJson(impl_.options());
}

void HofMbhFrameExtractor::Prepare(const cv::Mat& frame,
                                   PreparedFrame* prepared) const {
  prepared->images.resize(1);
  impl_.Prepare(frame, &prepared->images[0]);
  prepared->input_size = frame.size();
}

void HofMbhFrameExtractor::PushPrepared(const PreparedFrame& prepared,
                                        float* out) {
  ARTIS_THROW_CHECK(prepared.images.size() == 1,
                    "hofmbh: prepared frame must hold 1 image, got "
                        << prepared.images.size());
  impl_.PushPrepared(prepared.images[0],
                     prepared.input_size,
                     regions_.empty() ? nullptr : &regions_,
                     out);
}

void HofMbhFrameExtractor::SetRegions(const std::vector<cv::Rect>& regions) {
  ARTIS_THROW_CHECK(
      static_cast<int>(regions.size()) <= impl_.options().num_regions,
      "hofmbh: " << regions.size() << " regions, but num_regions = "
                 << impl_.options().num_regions);
  regions_ = regions;
}

std::unique_ptr<FrameFeatureExtractor> CreateHofMbhFrameExtractor(
    const ExtractorOptions& options) {
  return std::make_unique<HofMbhFrameExtractor>(
      HofMbhOptionsFromJson(options.method_options_json));
}

}  // namespace artis::features
