#pragma once

// The "hofmbh" frame-feature method: HOF + MBHx + MBHy on a grid of the whole
// frame (motion_histograms.h), as a FrameFeatureExtractor, with its options as
// a flat JSON object (keys of HofMbhOptionsToJson: the flow's -- flow,
// flow_width, flow_height, pyr_scale, levels, winsize, iterations, poly_n,
// poly_sigma, gaussian_window, dis_preset -- and the histograms' -- bins,
// min_flow, grid_cols, grid_rows, temporal_cells, frames_per_cell, hof, mbhx,
// mbhy, normalization -- and num_regions).
//
// Regions: SetRegions() gives boxes (pixels of the decoded frame) for the next
// pushed frames, e.g. per-frame hand boxes; the descriptor then holds
// num_regions region slots, in the order given (missing ones zero). Without
// regions (the default) the one region is the whole frame.

#include <memory>
#include <string>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/features/motion_histograms.h"

namespace artis::features {

std::string HofMbhOptionsToJson(const HofMbhOptions& options);
/// Parses a flat JSON object over the defaults; throws std::invalid_argument
/// on unknown keys (listing the valid ones), bad types and bad values.
HofMbhOptions HofMbhOptionsFromJson(const std::string& json);

class HofMbhFrameExtractor : public FrameFeatureExtractor {
 public:
  explicit HofMbhFrameExtractor(const HofMbhOptions& options);

  int dim() const override { return impl_.dim(); }
  std::string method() const override { return "hofmbh"; }
  std::string OptionsJson() const override;
  void Prepare(const cv::Mat& frame, PreparedFrame* prepared) const override;
  void PushPrepared(const PreparedFrame& prepared, float* out) override;
  void Reset() override { impl_.Reset(); }

  /// Boxes (pixels of the decoded frame) for the following frames, at most
  /// num_regions; empty = the whole frame.
  void SetRegions(const std::vector<cv::Rect>& regions);

 private:
  HofMbhExtractor impl_;
  std::vector<cv::Rect> regions_;
};

/// Factory of the registered "hofmbh" method (options from
/// method_options_json).
std::unique_ptr<FrameFeatureExtractor> CreateHofMbhFrameExtractor(
    const ExtractorOptions& options);

}  // namespace artis::features
