#include "artis/deep/cnn_frame_features.h"

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/util/check.h"

namespace artis::deep {
namespace {

using Json = nlohmann::json;

const std::vector<std::string>& Keys() {
  static const std::vector<std::string> kKeys = {"model_path",
                                                 "config_path",
                                                 "framework",
                                                 "output_layer",
                                                 "input_width",
                                                 "input_height",
                                                 "scale",
                                                 "mean",
                                                 "std",
                                                 "swap_rb",
                                                 "center_crop",
                                                 "batch_size",
                                                 "backend",
                                                 "target",
                                                 "threads",
                                                 "convolution"};
  return kKeys;
}

cv::Scalar ScalarFromJson(const Json& v, const std::string& key) {
  if (v.is_number()) return cv::Scalar::all(v.get<double>());
  ARTIS_THROW_CHECK(v.is_array() && v.size() == 3,
                    "cnn options: \""
                        << key << "\" must be a number or 3 numbers, got "
                        << v.dump());
  for (const auto& x : v) {
    ARTIS_THROW_CHECK(
        x.is_number(),
        "cnn options: \"" << key << "\" must hold numbers, got " << v.dump());
  }
  return cv::Scalar(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

template <typename T>
T Get(const Json& v, const std::string& key) {
  try {
    return v.get<T>();
  } catch (const Json::exception&) {
    throw std::invalid_argument("cnn options: \"" + key +
                                "\" has the wrong type: " + v.dump());
  }
}

class CnnFrameFeatureExtractor : public features::FrameFeatureExtractor {
 public:
  explicit CnnFrameFeatureExtractor(const CnnFeatureOptions& options)
      : net_(options) {
    effective_ = options;
    effective_.model_path = net_.model_path();
    effective_.config_path = net_.config_path();
    effective_.output_layer = net_.output_layer();
  }

  int dim() const override { return net_.dim(); }
  std::string method() const override { return "cnn"; }
  std::string OptionsJson() const override {
    return CnnOptionsToJson(effective_);
  }

  void Prepare(const cv::Mat& frame,
               features::PreparedFrame* prepared) const override {
    prepared->input_size = frame.size();
    prepared->images.resize(1);
    net_.MakeInput({frame}, &prepared->images[0]);
  }

  void PushPrepared(const features::PreparedFrame& prepared,
                    float* out) override {
    ARTIS_THROW_CHECK(prepared.images.size() == 1,
                      "cnn: PushPrepared needs a frame from Prepare()");
    net_.ExtractInput(prepared.images[0], out);
  }

  void Reset() override {}

 private:
  CnnFeatureExtractor net_;
  CnnFeatureOptions effective_;
};

}  // namespace

void ApplyCnnOptionsJson(const std::string& json, CnnFeatureOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr, "ApplyCnnOptionsJson: options is null");
  Json j;
  try {
    j = Json::parse(json.empty() ? "{}" : json);
  } catch (const Json::exception& e) {
    throw std::invalid_argument("cnn options: malformed JSON " + json + ": " +
                                e.what());
  }
  ARTIS_THROW_CHECK(j.is_object(),
                    "cnn options: expected a JSON object, got " << json);
  for (const auto& [key, v] : j.items()) {
    if (key == "model_path") {
      options->model_path = Get<std::string>(v, key);
    } else if (key == "config_path") {
      options->config_path = Get<std::string>(v, key);
    } else if (key == "framework") {
      options->framework = Get<std::string>(v, key);
    } else if (key == "output_layer") {
      options->output_layer = Get<std::string>(v, key);
    } else if (key == "input_width") {
      options->input_width = Get<int>(v, key);
    } else if (key == "input_height") {
      options->input_height = Get<int>(v, key);
    } else if (key == "scale") {
      options->scale = Get<double>(v, key);
    } else if (key == "mean") {
      options->mean = ScalarFromJson(v, key);
    } else if (key == "std") {
      options->std = ScalarFromJson(v, key);
    } else if (key == "swap_rb") {
      options->swap_rb = Get<bool>(v, key);
    } else if (key == "center_crop") {
      options->center_crop = Get<bool>(v, key);
    } else if (key == "batch_size") {
      options->batch_size = Get<int>(v, key);
    } else if (key == "backend") {
      options->backend = Get<std::string>(v, key);
    } else if (key == "target") {
      options->target = Get<std::string>(v, key);
    } else if (key == "threads") {
      options->threads = Get<int>(v, key);
    } else if (key == "convolution") {
      options->convolution = Get<std::string>(v, key);
    } else {
      std::string valid;
      for (const auto& k : Keys()) valid += (valid.empty() ? "" : ", ") + k;
      throw std::invalid_argument("cnn options: unknown key \"" + key +
                                  "\" (valid: " + valid + ")");
    }
  }
}

std::string CnnOptionsToJson(const CnnFeatureOptions& o) {
  Json j;
  j["model_path"] = o.model_path;
  j["config_path"] = o.config_path;
  j["framework"] = o.framework;
  j["output_layer"] = o.output_layer;
  j["input_width"] = o.input_width;
  j["input_height"] = o.input_height;
  j["scale"] = o.scale;
  j["mean"] = {o.mean[0], o.mean[1], o.mean[2]};
  j["std"] = {o.std[0], o.std[1], o.std[2]};
  j["swap_rb"] = o.swap_rb;
  j["center_crop"] = o.center_crop;
  j["batch_size"] = o.batch_size;
  j["backend"] = o.backend;
  j["target"] = o.target;
  j["threads"] = o.threads;
  j["convolution"] = o.convolution;
  return j.dump();
}

void RegisterCnnFrameFeatures() {
  static std::once_flag once;
  std::call_once(once, [] {
    features::RegisterExtractor(
        "cnn", [](const features::ExtractorOptions& options) {
          CnnFeatureOptions o;
          ApplyCnnOptionsJson(options.method_options_json, &o);
          return std::make_unique<CnnFrameFeatureExtractor>(o);
        });
  });
}

}  // namespace artis::deep
