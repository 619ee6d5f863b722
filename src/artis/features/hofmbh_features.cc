#include "artis/features/hofmbh_features.h"

#include <nlohmann/json.hpp>

#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::features {

std::string HofMbhOptionsToJson(const HofMbhOptions& options) {
  return util::OptionsToJson(options).dump();
}

HofMbhOptions HofMbhOptionsFromJson(const std::string& text) {
  HofMbhOptions o;
  util::ApplyOptionsJsonText(text, &o, "hofmbh options");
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
