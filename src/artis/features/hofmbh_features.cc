#include "artis/features/hofmbh_features.h"

#include <nlohmann/json.hpp>

#include "artis/util/check.h"

namespace artis::features {
namespace {

using Json = nlohmann::json;

int JsonInt(const Json& v, const std::string& key) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.get<int>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (d == static_cast<double>(static_cast<int>(d)))
      return static_cast<int>(d);
  }
  throw std::invalid_argument("hofmbh option \"" + key +
                              "\" must be an integer, got " + v.dump());
}

double JsonDouble(const Json& v, const std::string& key) {
  ARTIS_THROW_CHECK(
      v.is_number(),
      "hofmbh option \"" << key << "\" must be a number, got " << v.dump());
  return v.get<double>();
}

bool JsonBool(const Json& v, const std::string& key) {
  ARTIS_THROW_CHECK(v.is_boolean(),
                    "hofmbh option \""
                        << key << "\" must be true or false, got " << v.dump());
  return v.get<bool>();
}

std::string JsonString(const Json& v, const std::string& key) {
  ARTIS_THROW_CHECK(
      v.is_string(),
      "hofmbh option \"" << key << "\" must be a string, got " << v.dump());
  return v.get<std::string>();
}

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
      o.flow.algorithm = FlowAlgorithmFromString(JsonString(v, k));
    } else if (k == "flow_width") {
      o.flow.width = JsonInt(v, k);
    } else if (k == "flow_height") {
      o.flow.height = JsonInt(v, k);
    } else if (k == "pyr_scale") {
      o.flow.pyr_scale = JsonDouble(v, k);
    } else if (k == "levels") {
      o.flow.levels = JsonInt(v, k);
    } else if (k == "winsize") {
      o.flow.winsize = JsonInt(v, k);
    } else if (k == "iterations") {
      o.flow.iterations = JsonInt(v, k);
    } else if (k == "poly_n") {
      o.flow.poly_n = JsonInt(v, k);
    } else if (k == "poly_sigma") {
      o.flow.poly_sigma = JsonDouble(v, k);
    } else if (k == "gaussian_window") {
      o.flow.gaussian_window = JsonBool(v, k);
    } else if (k == "dis_preset") {
      o.flow.dis_preset = DisPresetFromString(JsonString(v, k));
    } else if (k == "bins") {
      h.bins = JsonInt(v, k);
    } else if (k == "min_flow") {
      h.min_flow = JsonDouble(v, k);
    } else if (k == "grid_cols") {
      h.grid_cols = JsonInt(v, k);
    } else if (k == "grid_rows") {
      h.grid_rows = JsonInt(v, k);
    } else if (k == "temporal_cells") {
      h.temporal_cells = JsonInt(v, k);
    } else if (k == "frames_per_cell") {
      h.frames_per_cell = JsonInt(v, k);
    } else if (k == "hof") {
      h.hof = JsonBool(v, k);
    } else if (k == "mbhx") {
      h.mbhx = JsonBool(v, k);
    } else if (k == "mbhy") {
      h.mbhy = JsonBool(v, k);
    } else if (k == "normalization") {
      h.normalization = MotionNormalizationFromString(JsonString(v, k));
    } else if (k == "num_regions") {
      o.num_regions = JsonInt(v, k);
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
