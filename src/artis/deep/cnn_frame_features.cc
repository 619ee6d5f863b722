#include "artis/deep/cnn_frame_features.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::deep {
namespace {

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
    // frame_stride: the network on frames 0, k, 2k, ...; the last
    // descriptor held in between.
    const int stride = effective_.frame_stride;
    if (stride > 1 && frame_ % stride != 0) {
      std::copy(held_.begin(), held_.end(), out);
    } else {
      net_.ExtractInput(prepared.images[0], out);
      if (stride > 1) held_.assign(out, out + net_.dim());
    }
    ++frame_;
  }

  void Reset() override { frame_ = 0; }

 private:
  CnnFeatureExtractor net_;
  CnnFeatureOptions effective_;
  int64_t frame_ = 0;        // frames pushed since Reset()
  std::vector<float> held_;  // the last computed descriptor (frame_stride)
};

}  // namespace

void ApplyCnnOptionsJson(const std::string& json, CnnFeatureOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr, "ApplyCnnOptionsJson: options is null");
  util::ApplyOptionsJsonText(json, options, "cnn options");
}

std::string CnnOptionsToJson(const CnnFeatureOptions& o) {
  return util::OptionsToJson(o).dump();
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
