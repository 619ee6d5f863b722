#pragma once

// Feature histogram (FH) of the paper's FHDOF method: the number of keypoints
// that fall in each cell of a regular grid over the frame.
//
// Reading of the paper. It says "1920 x 1080 pixel frames", "15 x 15 pixel
// patches" and "a 64 x 36 density distribution matrix". 1920 / 15 = 128, so
// the three numbers only agree at a 960 x 540 working size (960 / 15 = 64,
// 540 / 15 = 36), i.e. the frames were halved before detection. We therefore
// make all three explicit:
//  * working_width x working_height: the size frames are resized to before
//    keypoint detection (used by the FHDOF extractor, not by the binning);
//  * grid_cols x grid_rows: the histogram; it is what defines the cells here.
//    A keypoint at (x, y) of a frame of size W x H lies in cell
//    (col, row) = (floor(x * grid_cols / W), floor(y * grid_rows / H)), so the
//    histogram does not depend on the frame size the keypoints were found at;
//  * patch_size: the cell side in working-size pixels. When > 0, Check()
//    demands working size == grid x patch (the paper's 960 x 540 = 64 x 36 x 15
//    reading); set it to 0 to choose the grid freely (cells = frame / grid).
// Keypoints outside [0, W) x [0, H) are ignored (counted in
// FeatureHistogramStats::outside). Keypoints exactly on a cell border belong
// to the cell to the right / below.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace artis::features {

struct FeatureHistogramOptions {
  /// Number of cells across (the paper's 64).
  int grid_cols = 64;
  /// Number of cells down (the paper's 36).
  int grid_rows = 36;
  /// Width frames are resized to before detection (paper reading: 960).
  int working_width = 960;
  /// Height frames are resized to before detection (paper reading: 540).
  int working_height = 540;
  /// Cell side in working-size pixels (the paper's 15). 0 = not enforced;
  /// otherwise working_width == grid_cols * patch_size and
  /// working_height == grid_rows * patch_size must hold.
  int patch_size = 15;
  /// Divide the counts by the number of keypoints inside the frame, so that
  /// the cells sum to 1 (0 everywhere without keypoints). The paper uses raw
  /// counts (false).
  bool normalize = false;

  bool Check(std::string* why = nullptr) const;
};

/// Row-major grid_rows x grid_cols histogram (row = image row band).
using FeatureHistogram =
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// What the binning saw.
struct FeatureHistogramStats {
  int inside = 0;  ///< keypoints counted
  int outside =
      0;  ///< keypoints outside the frame or with non-finite coordinates
};

/// Counts `keypoints` (coordinates in a frame of size frame_size) per grid
/// cell into *histogram (resized to grid_rows x grid_cols). Throws
/// std::invalid_argument on bad options or a non-positive frame size.
void ComputeFeatureHistogram(const std::vector<cv::KeyPoint>& keypoints,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             FeatureHistogram* histogram,
                             FeatureHistogramStats* stats = nullptr);

/// Same for bare points (x, y).
void ComputeFeatureHistogram(const std::vector<cv::Point2f>& points,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             FeatureHistogram* histogram,
                             FeatureHistogramStats* stats = nullptr);

/// Same, writing a CV_32F grid_rows x grid_cols cv::Mat.
void ComputeFeatureHistogram(const std::vector<cv::KeyPoint>& keypoints,
                             const cv::Size& frame_size,
                             const FeatureHistogramOptions& options,
                             cv::Mat* histogram,
                             FeatureHistogramStats* stats = nullptr);

}  // namespace artis::features
