#pragma once

// FHDOF: Feature Histogram ∘ Dense Optical Flow (paper, section "Feature
// Histogram Dense Optical Flow"). For every frame t:
//   FH(t)    = number of keypoints per cell of a grid_cols x grid_rows grid
//              (default 64 x 36), detected in frame t;
//   DOF(t)   = magnitude of the dense flow from frame t-1 to frame t,
//              resampled to the same grid (see dense_flow.h);
//   FHDOF(t) = FH(t) ∘ DOF(t)   (Schur / element-wise product),
// flattened row-major (index = row * grid_cols + col) into grid_rows *
// grid_cols floats. Features that do not move (zero flow) vanish.
//
// Reading of the paper's sizes (see feature_histogram.h): frames are
// 1920x1080, 15x15 px patches and a 64x36 matrix; 64x36 patches of 15x15 px
// tile 960x540, so detection runs at the histogram's working size 960x540
// (`histogram.working_width/height`; frames of any size are resized to it).
// Cells are always the frame divided into grid_cols x grid_rows equal parts.
//
// First-frame rule: frame 0 has no predecessor, so its flow and descriptor are
// zero (`first_frame = kZero`, default). `kCopySecond` instead repeats frame
// 1's descriptor for frame 0 in batch extraction (FrameFeatureExtractor::
// Finalize); the streaming Push() always emits zeros for frame 0.
//
// Departures from the paper (all options): the detector type (the paper: SURF;
// any density works, as the paper says), and the flow's working size, algorithm
// and grid resampling (dense_flow.h).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/features/dense_flow.h"
#include "artis/features/feature_histogram.h"
#include "artis/features/keypoint_detector.h"
#include "artis/util/enum_names.h"
#include "artis/util/options_access.h"

namespace artis::features {

enum class FirstFrameRule {
  kZero,        ///< Frame 0's descriptor is all zeros (no flow without a
                ///< predecessor).
  kCopySecond,  ///< Batch extraction copies frame 1's descriptor into frame 0.
};
/// The one name table of FirstFrameRule (util/enum_names.h).
inline constexpr util::EnumName<FirstFrameRule> kFirstFrameRuleNames[] = {
    {FirstFrameRule::kZero, "zero"},
    {FirstFrameRule::kCopySecond, "copy_second"}};
constexpr util::EnumNameTable<FirstFrameRule> EnumNames(FirstFrameRule) {
  return kFirstFrameRuleNames;
}
/// "zero" | "copy_second"; throws std::invalid_argument otherwise.
inline FirstFrameRule FirstFrameRuleFromString(const std::string& name) {
  return util::EnumFromString<FirstFrameRule>(name, "first-frame rule");
}
inline std::string FirstFrameRuleToString(FirstFrameRule rule) {
  return util::EnumToString(rule);
}

struct FhdofOptions {
  /// Keypoint detector giving the feature density (paper: SURF, OpenCV's
  /// default hessian threshold 100, 4 octaves, 3 layers).
  KeypointDetectorOptions detector;
  /// Feature histogram: grid (paper: 64 x 36), detection working size
  /// (paper reading: 960 x 540) and patch size (15; 0 = grid set freely).
  FeatureHistogramOptions histogram;
  /// Dense flow (algorithm, working size, Farnebäck parameters, resampling).
  DenseFlowOptions flow;
  /// What frame 0 gets (see the header comment).
  FirstFrameRule first_frame = FirstFrameRule::kZero;
  /// Run keypoint detection and flow of one frame on two threads (an
  /// implementation choice; results are identical either way).
  bool parallel_stages = true;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    // Flat names: the keys of a feature file's `options` attribute.
    v.Field(
        "detector",
        util::Member(&FhdofOptions::detector, &KeypointDetectorOptions::type),
        "keypoint detector (paper: surf)");
    v.Field("hessian_threshold",
            util::Member(&FhdofOptions::detector,
                         &KeypointDetectorOptions::hessian_threshold),
            "SURF Hessian threshold");
    v.Field("n_octaves",
            util::Member(&FhdofOptions::detector,
                         &KeypointDetectorOptions::n_octaves),
            "SURF octaves");
    v.Field("n_octave_layers",
            util::Member(&FhdofOptions::detector,
                         &KeypointDetectorOptions::n_octave_layers),
            "SURF layers per octave");
    v.Field("fast_threshold",
            util::Member(&FhdofOptions::detector,
                         &KeypointDetectorOptions::fast_threshold),
            "FAST/AGAST threshold");
    v.Field("max_keypoints",
            util::Member(&FhdofOptions::detector,
                         &KeypointDetectorOptions::max_keypoints),
            "ORB/GFTT keypoint limit");
    v.Field("grid_cols",
            util::Member(&FhdofOptions::histogram,
                         &FeatureHistogramOptions::grid_cols),
            "grid columns (paper: 64)");
    v.Field("grid_rows",
            util::Member(&FhdofOptions::histogram,
                         &FeatureHistogramOptions::grid_rows),
            "grid rows (paper: 36)");
    v.Field(
        "working_width",
        util::Member(&FhdofOptions::histogram,
                     &FeatureHistogramOptions::working_width),
        "detection working width (paper reading: 960 = 64 patches of 15 px)");
    v.Field("working_height",
            util::Member(&FhdofOptions::histogram,
                         &FeatureHistogramOptions::working_height),
            "detection working height (paper reading: 540 = 36 x 15 px)");
    v.Field("patch_size",
            util::Member(&FhdofOptions::histogram,
                         &FeatureHistogramOptions::patch_size),
            "cell side in working pixels (paper: 15); working size must be "
            "grid x patch; 0 = set grid and working size freely");
    v.Field("normalize_histogram",
            util::Member(&FhdofOptions::histogram,
                         &FeatureHistogramOptions::normalize),
            "histogram cells sum to 1 (paper: raw counts)");
    v.Nested("", &FhdofOptions::flow);  // flow, flow_width, ...
    v.Field("grid_resize",
            util::Member(&FhdofOptions::flow, &DenseFlowOptions::resize),
            "flow magnitude to grid: linear (paper) or area");
    v.Field("magnitude_in_source_pixels",
            util::Member(&FhdofOptions::flow,
                         &DenseFlowOptions::magnitude_in_source_pixels),
            "scale flow magnitude to input-frame pixels");
    v.Field("first_frame",
            &FhdofOptions::first_frame,
            "what frame 0 gets: zero, or (batch) frame 1's descriptor");
    v.Field("parallel_stages",
            &FhdofOptions::parallel_stages,
            "detect and compute flow of a frame on two threads");
  }

  bool Check(std::string* why = nullptr) const;
};

/// The intermediate images of one frame (what Prepare() makes from a decoded
/// frame; reused between frames).
struct FhdofPreparedFrame {
  cv::Mat detection_gray;  ///< CV_8UC1 at the detection working size.
  cv::Mat flow_gray;       ///< CV_8UC1 at the flow working size.
  int input_width = 0;     ///< Width of the decoded frame.
};

/// Streams frames and emits one FHDOF descriptor per frame. Keeps the previous
/// frame and scratch buffers; not thread-safe (Prepare() is).
class FhdofExtractor {
 public:
  explicit FhdofExtractor(const FhdofOptions& options);
  ~FhdofExtractor();
  FhdofExtractor(const FhdofExtractor&) = delete;
  FhdofExtractor& operator=(const FhdofExtractor&) = delete;

  /// grid_rows * grid_cols.
  int dim() const {
    return options_.histogram.grid_rows * options_.histogram.grid_cols;
  }

  /// Converts a decoded frame (8-bit, 1/3/4 channels) to the working images.
  /// Const and thread-safe: a decode thread may run it.
  void Prepare(const cv::Mat& frame, FhdofPreparedFrame* prepared) const;
  /// Feeds the next prepared frame; writes dim() floats to `out`. Returns
  /// false (and zeros) for the first frame of a sequence.
  bool PushPrepared(const FhdofPreparedFrame& prepared, float* out);
  /// Prepare() + PushPrepared().
  bool Push(const cv::Mat& frame, float* out);
  /// Starts a new sequence (the next frame is a first frame).
  void Reset();

  /// Per-stage time of the last PushPrepared(), in milliseconds (detection
  /// and flow run concurrently when parallel_stages).
  double last_detection_ms() const { return last_detection_ms_; }
  double last_flow_ms() const { return last_flow_ms_; }

  const FhdofOptions& options() const { return options_; }

 private:
  FhdofOptions options_;
  std::unique_ptr<KeypointDetector> detector_;
  DenseFlow flow_;
  std::vector<cv::KeyPoint> keypoints_;
  cv::Mat histogram_;
  cv::Mat magnitude_;
  FhdofPreparedFrame push_prepared_;
  double last_detection_ms_ = 0.0;
  double last_flow_ms_ = 0.0;
  struct Worker;
  std::unique_ptr<Worker> worker_;
};

}  // namespace artis::features
