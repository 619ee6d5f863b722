#include "artis/features/feature_histogram.h"

#include <cmath>

#include "artis/util/check.h"

namespace artis::features {

bool FeatureHistogramOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(grid_cols, 1);
  ARTIS_CHECK_OPTION_GE(grid_rows, 1);
  ARTIS_CHECK_OPTION_GE(working_width, 1);
  ARTIS_CHECK_OPTION_GE(working_height, 1);
  ARTIS_CHECK_OPTION_GE(patch_size, 0);
  if (patch_size > 0) {
    ARTIS_CHECK_OPTION(
        working_width == grid_cols * patch_size,
        working_width,
        "must equal grid_cols * patch_size = " +
            std::to_string(grid_cols * patch_size) +
            " (or set patch_size = 0 to give the grid directly)");
    ARTIS_CHECK_OPTION(
        working_height == grid_rows * patch_size,
        working_height,
        "must equal grid_rows * patch_size = " +
            std::to_string(grid_rows * patch_size) +
            " (or set patch_size = 0 to give the grid directly)");
  }
  return true;
}

namespace {

template <typename PointOf, typename Container>
void Accumulate(const Container& items,
                PointOf point_of,
                const cv::Size& frame_size,
                const FeatureHistogramOptions& options,
                float* cells,
                FeatureHistogramStats* stats) {
  ThrowIfInvalid(options, "FeatureHistogramOptions");
  ARTIS_THROW_CHECK(frame_size.width > 0 && frame_size.height > 0,
                    "ComputeFeatureHistogram: frame_size must be positive, got "
                        << frame_size.width << " x " << frame_size.height);
  const int gc = options.grid_cols;
  const int gr = options.grid_rows;
  std::fill(cells, cells + static_cast<size_t>(gc) * gr, 0.0f);
  FeatureHistogramStats s;
  const double w = frame_size.width;
  const double h = frame_size.height;
  for (const auto& item : items) {
    const cv::Point2f p = point_of(item);
    const double x = p.x;
    const double y = p.y;
    if (!(x >= 0.0 && x < w && y >= 0.0 && y < h)) {  // also rejects NaN
      ++s.outside;
      continue;
    }
    // Integer-exact for on-border points: x * gc / w with x = k * w / gc.
    const int col = std::min(gc - 1, static_cast<int>(std::floor(x * gc / w)));
    const int row = std::min(gr - 1, static_cast<int>(std::floor(y * gr / h)));
    cells[static_cast<size_t>(row) * gc + col] += 1.0f;
    ++s.inside;
  }
  if (options.normalize && s.inside > 0) {
    const float inv = 1.0f / static_cast<float>(s.inside);
    for (size_t k = 0; k < static_cast<size_t>(gc) * gr; ++k) cells[k] *= inv;
  }
  if (stats != nullptr) *stats = s;
}

}  // namespace

void ComputeFeatureHistogram(const std::vector<cv::KeyPoint>& keypoints,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             FeatureHistogram* histogram,
                             FeatureHistogramStats* stats) {
  ARTIS_THROW_CHECK(histogram != nullptr,
                    "ComputeFeatureHistogram: histogram is null");
  histogram->resize(std::max(options.grid_rows, 0),
                    std::max(options.grid_cols, 0));
  Accumulate(
      keypoints,
      [](const cv::KeyPoint& k) { return k.pt; },
      frame_size,
      options,
      histogram->data(),
      stats);
}

void ComputeFeatureHistogram(const std::vector<cv::Point2f>& points,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             FeatureHistogram* histogram,
                             FeatureHistogramStats* stats) {
  ARTIS_THROW_CHECK(histogram != nullptr,
                    "ComputeFeatureHistogram: histogram is null");
  histogram->resize(std::max(options.grid_rows, 0),
                    std::max(options.grid_cols, 0));
  Accumulate(
      points,
      [](const cv::Point2f& p) { return p; },
      frame_size,
      options,
      histogram->data(),
      stats);
}

void ComputeFeatureHistogram(const std::vector<cv::KeyPoint>& keypoints,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             cv::Mat* histogram,
                             FeatureHistogramStats* stats) {
  ARTIS_THROW_CHECK(histogram != nullptr,
                    "ComputeFeatureHistogram: histogram is null");
  ThrowIfInvalid(options, "FeatureHistogramOptions");
  histogram->create(options.grid_rows, options.grid_cols, CV_32F);
  Accumulate(
      keypoints,
      [](const cv::KeyPoint& k) { return k.pt; },
      frame_size,
      options,
      histogram->ptr<float>(),
      stats);
}

}  // namespace artis::features
