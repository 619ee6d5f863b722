#pragma once

// Dense optical flow (DOF) magnitude on a coarse grid: the second factor of
// FHDOF (paper, section "Feature Histogram Dense Optical Flow", "Dense optical
// flow"). The paper computes Farnebäck's polynomial-expansion flow between
// consecutive 1920x1080 frames, takes the per-pixel magnitude (the direction is
// dropped) and rescales the magnitude matrix to 64x36 with bilinear
// interpolation.
//
// Departures from the paper, each an option:
//  * `width`/`height`: the flow is computed at a working size. The paper's
//    setting is full resolution (width = height = 0). The default 320 px wide
//    (320x180 for 16:9 input) is a measured departure: on the 2-core
//    machine Farnebäck at 1920x1080 costs ~457 ms a frame (~550 CPU-ms in
//    bench/fhdof_bench), at 320x180 ~12 CPU-ms, 480x270 ~31, 640x360 ~44;
//    only 320 wide leaves room for >= 30 fps FHDOF with SURF detection
//    (~13 CPU-ms at 960x540) and 1080p decoding (~5 CPU-ms) on 2 cores. The
//    64x36 grid the magnitude is resampled to is coarser than any of these.
//  * `magnitude_in_source_pixels`: with a reduced working size the magnitude is
//    scaled back to pixels of the input frame, so that descriptors stay
//    comparable to the paper-faithful setting (on by default; a no-op at full
//    resolution).
//  * `resize`: bilinear (the paper; OpenCV INTER_LINEAR, which at large
//    reduction factors samples rather than averages) or area averaging
//    (INTER_AREA).
//  * `algorithm`: Farnebäck (the paper) or OpenCV's DIS flow.

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "artis/util/enum_names.h"

namespace artis::features {

enum class FlowAlgorithm {
  kFarneback,  ///< cv::calcOpticalFlowFarneback, the paper's choice.
  kDis,        ///< cv::DISOpticalFlow (Kroeger et al. 2016).
};
/// The one name table of FlowAlgorithm (util/enum_names.h).
inline constexpr util::EnumName<FlowAlgorithm> kFlowAlgorithmNames[] = {
    {FlowAlgorithm::kFarneback, "farneback"}, {FlowAlgorithm::kDis, "dis"}};
constexpr util::EnumNameTable<FlowAlgorithm> EnumNames(FlowAlgorithm) {
  return kFlowAlgorithmNames;
}
/// "farneback" | "dis"; throws std::invalid_argument otherwise.
inline FlowAlgorithm FlowAlgorithmFromString(const std::string& name) {
  return util::EnumFromString<FlowAlgorithm>(name, "flow algorithm");
}
inline std::string FlowAlgorithmToString(FlowAlgorithm algorithm) {
  return util::EnumToString(algorithm);
}

/// How the magnitude image is resampled to the grid.
enum class GridResize {
  kBilinear,  ///< cv::INTER_LINEAR, the paper's "bilinear interpolation".
  kArea,      ///< cv::INTER_AREA: mean over each cell's pixels.
};
/// The one name table of GridResize (util/enum_names.h).
inline constexpr util::EnumName<GridResize> kGridResizeNames[] = {
    {GridResize::kBilinear, "linear"},
    {GridResize::kArea, "area"},
    {GridResize::kBilinear, "bilinear", true}};
constexpr util::EnumNameTable<GridResize> EnumNames(GridResize) {
  return kGridResizeNames;
}
/// "linear" | "bilinear" | "area"; throws std::invalid_argument otherwise.
inline GridResize GridResizeFromString(const std::string& name) {
  return util::EnumFromString<GridResize>(name, "grid resize");
}
inline std::string GridResizeToString(GridResize resize) {
  return util::EnumToString(resize);
}

/// cv::DISOpticalFlow presets.
enum class DisPreset { kUltrafast, kFast, kMedium };
/// The one name table of DisPreset (util/enum_names.h).
inline constexpr util::EnumName<DisPreset> kDisPresetNames[] = {
    {DisPreset::kUltrafast, "ultrafast"},
    {DisPreset::kFast, "fast"},
    {DisPreset::kMedium, "medium"}};
constexpr util::EnumNameTable<DisPreset> EnumNames(DisPreset) {
  return kDisPresetNames;
}
/// "ultrafast" | "fast" | "medium"; throws std::invalid_argument otherwise.
inline DisPreset DisPresetFromString(const std::string& name) {
  return util::EnumFromString<DisPreset>(name, "DIS preset");
}
inline std::string DisPresetToString(DisPreset preset) {
  return util::EnumToString(preset);
}

struct DenseFlowOptions {
  /// Flow algorithm.
  FlowAlgorithm algorithm = FlowAlgorithm::kFarneback;
  /// Working width of the flow in pixels; 0 = the input's width (paper). When
  /// only one of width/height is 0 it follows the input's aspect ratio.
  int width = 320;
  /// Working height of the flow in pixels; 0 = follow the aspect ratio (or the
  /// input's height when width is 0 too).
  int height = 0;

  // ---- Farnebäck (cv::calcOpticalFlowFarneback); defaults are the values
  // of OpenCV's samples/python/opt_flow.py and the common tutorial setting.
  /// Image scale between pyramid levels (< 1); 0.5 = classical pyramid.
  double pyr_scale = 0.5;
  /// Number of pyramid levels including the initial image (1 = no pyramid).
  int levels = 3;
  /// Averaging window size in pixels; larger = more robust, blurrier flow.
  int winsize = 15;
  /// Iterations of the algorithm at each pyramid level.
  int iterations = 3;
  /// Pixel neighbourhood of the polynomial expansion (OpenCV: 5 or 7).
  int poly_n = 5;
  /// Gaussian sigma of the polynomial expansion (1.1 for poly_n 5, 1.5 for 7).
  double poly_sigma = 1.2;
  /// OPTFLOW_FARNEBACK_GAUSSIAN: Gaussian instead of box averaging window.
  bool gaussian_window = false;

  // ---- DIS (cv::DISOpticalFlow).
  /// Preset of cv::DISOpticalFlow::create.
  DisPreset dis_preset = DisPreset::kFast;

  // ---- Magnitude to grid.
  /// How the magnitude image is resampled to the grid.
  GridResize resize = GridResize::kBilinear;
  /// Scale magnitudes to pixels of the input frame (input width / working
  /// width); a no-op at full resolution.
  bool magnitude_in_source_pixels = true;

  /// The one description of every field (util/options_visit.h); the
  /// working-size resampling fields are fhdof's (FhdofOptions::Visit).
  template <class V>
  static void Visit(V& v) {
    // Flat names (the keys of feature files' `options`), shared by the
    // methods that compute flow (fhdof, hofmbh).
    v.Field("flow",
            &DenseFlowOptions::algorithm,
            "dense flow: farneback (paper) or dis");
    v.Field("flow_width",
            &DenseFlowOptions::width,
            "flow working width; 0 = native (paper)");
    v.Field("flow_height",
            &DenseFlowOptions::height,
            "flow working height; 0 = aspect ratio");
    v.Field(
        "pyr_scale", &DenseFlowOptions::pyr_scale, "Farneback pyramid scale");
    v.Field("levels", &DenseFlowOptions::levels, "Farneback pyramid levels");
    v.Field("winsize", &DenseFlowOptions::winsize, "Farneback window size");
    v.Field("iterations",
            &DenseFlowOptions::iterations,
            "Farneback iterations per level");
    v.Field("poly_n",
            &DenseFlowOptions::poly_n,
            "Farneback polynomial neighbourhood (5 or 7)");
    v.Field("poly_sigma",
            &DenseFlowOptions::poly_sigma,
            "Farneback polynomial sigma");
    v.Field("gaussian_window",
            &DenseFlowOptions::gaussian_window,
            "Farneback Gaussian window");
    v.Field("dis_preset", &DenseFlowOptions::dis_preset, "DIS preset");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Computes the flow magnitude between consecutive frames and resamples it to
/// a grid. Keeps the previous frame and all scratch buffers between calls: no
/// allocation after the first frame in this class (OpenCV's Farnebäck
/// allocates its internal pyramid per call). Not thread-safe.
class DenseFlow {
 public:
  explicit DenseFlow(const DenseFlowOptions& options);
  ~DenseFlow();
  DenseFlow(const DenseFlow&) = delete;
  DenseFlow& operator=(const DenseFlow&) = delete;

  /// The working size of the flow for an input of `input_size`.
  cv::Size WorkingSize(const cv::Size& input_size) const;

  /// Converts `frame` (8-bit, 1/3/4 channels) to the gray image at the working
  /// size that Push() takes; thread-safe (const), so a decode thread can run
  /// it.
  void Prepare(const cv::Mat& frame, cv::Mat* gray) const;

  /// Feeds the next prepared gray frame (CV_8UC1 at the working size, from
  /// Prepare()) and writes the magnitude of the flow from the previous frame
  /// to this one, resampled to `grid` (cols x rows), into `out`
  /// (CV_32FC1, grid.height x grid.width; reallocated only if needed). The
  /// first frame after construction or Reset() has no predecessor: returns
  /// false and fills `out` with zeros. `input_width` is the width of the
  /// original frame (for magnitude_in_source_pixels).
  bool PushPrepared(const cv::Mat& gray,
                    int input_width,
                    const cv::Size& grid,
                    cv::Mat* out);

  /// Prepare() + PushPrepared() in one call.
  bool Push(const cv::Mat& frame, const cv::Size& grid, cv::Mat* out);

  /// Feeds the next prepared gray frame like PushPrepared() but only computes
  /// the flow field (no magnitude grid): afterwards flow() holds the flow from
  /// the previous frame to this one. Returns false (and leaves flow() empty)
  /// on a first frame. Used by descriptors that need the direction too
  /// (motion_histograms.h).
  bool PushPreparedFlow(const cv::Mat& gray);

  /// The flow field of the last successful push: CV_32FC2 (dx, dy) in pixels
  /// of the working size, from the previous frame to the current one; empty
  /// before the first pair.
  const cv::Mat& flow() const { return flow_; }

  /// Forgets the previous frame (start of a new sequence).
  void Reset();

  const DenseFlowOptions& options() const { return options_; }

 private:
  // Flow from prev_ to `gray` into flow_ (both at the working size).
  void ComputeFlow(const cv::Mat& gray);

  DenseFlowOptions options_;
  cv::Mat prev_;
  cv::Mat push_gray_;
  cv::Mat flow_;
  cv::Mat magnitude_;
  bool has_prev_ = false;
  struct Dis;
  std::unique_ptr<Dis> dis_;
};

}  // namespace artis::features
