#pragma once

// MediaPipe's palm-detector post-processing (mediapipe/modules/palm_detection/
// palm_detection_cpu.pbtxt, 0.10.x): SSD anchors (SsdAnchorsCalculator),
// box/keypoint decoding (TensorsToDetectionsCalculator) and weighted
// non-maximum suppression (NonMaxSuppressionCalculator, WEIGHTED, IoU).
// Coordinates are normalised to the model's (letterboxed) input square.

#include <array>
#include <string>
#include <vector>

namespace artis::hands {

/// SsdAnchorsCalculatorOptions of the palm detector (fixed_anchor_size: only
/// the centres matter; every anchor is 1 x 1).
struct SsdAnchorOptions {
  int input_size_width = 192;
  int input_size_height = 192;
  double min_scale = 0.1484375;
  double max_scale = 0.75;
  double anchor_offset_x = 0.5;
  double anchor_offset_y = 0.5;
  std::vector<int> strides = {8, 16, 16, 16};
  /// One aspect ratio (1.0) plus the interpolated one (1.0): 2 anchors per
  /// layer and cell.
  double interpolated_scale_aspect_ratio = 1.0;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h); the
  /// defaults are palm_detection_cpu.pbtxt's.
  template <class V>
  static void Visit(V& v) {
    using T = SsdAnchorOptions;
    v.Field("input_size_width", &T::input_size_width, "model input width");
    v.Field("input_size_height", &T::input_size_height, "model input height");
    v.Field("min_scale", &T::min_scale, "smallest anchor scale");
    v.Field("max_scale", &T::max_scale, "largest anchor scale");
    v.Field("anchor_offset_x",
            &T::anchor_offset_x,
            "anchor centre offset in a cell (x, cells)");
    v.Field("anchor_offset_y",
            &T::anchor_offset_y,
            "anchor centre offset in a cell (y, cells)");
    v.Field("strides", &T::strides, "stride of each feature layer");
    v.Field("interpolated_scale_aspect_ratio",
            &T::interpolated_scale_aspect_ratio,
            "aspect ratio of the interpolated anchor");
  }
};

struct Anchor {
  float x_center = 0, y_center = 0, w = 1, h = 1;
};

/// The anchors in the model's output order (2016 for the defaults).
std::vector<Anchor> GenerateSsdAnchors(const SsdAnchorOptions& options);

/// One palm: box and 7 keypoints (0 = wrist centre, 2 = middle-finger MCP),
/// normalised coordinates, and the sigmoid score.
struct PalmDetection {
  float xmin = 0, ymin = 0, width = 0, height = 0;
  std::array<float, 14> keypoints{};  // x0, y0, x1, y1, ...
  float score = 0;
};

/// TensorsToDetectionsCalculatorOptions of the palm detector.
struct PalmDecodingOptions {
  int num_coords = 18;
  int num_keypoints = 7;
  float x_scale = 192, y_scale = 192, w_scale = 192, h_scale = 192;
  float score_clipping_thresh = 100;
  /// min_detection_confidence of MediaPipe Hands.
  float min_score_thresh = 0.5f;
  /// NonMaxSuppressionCalculatorOptions.min_suppression_threshold (IoU).
  float min_suppression_threshold = 0.3f;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h); the
  /// defaults are palm_detection_cpu.pbtxt's.
  template <class V>
  static void Visit(V& v) {
    using T = PalmDecodingOptions;
    v.Field("num_coords",
            &T::num_coords,
            "regressor values per anchor (box 4 + 2 per keypoint)");
    v.Field("num_keypoints", &T::num_keypoints, "keypoints per palm");
    v.Field("x_scale", &T::x_scale, "divisor of the x offsets (input width)");
    v.Field("y_scale", &T::y_scale, "divisor of the y offsets (input height)");
    v.Field("w_scale", &T::w_scale, "divisor of the box widths");
    v.Field("h_scale", &T::h_scale, "divisor of the box heights");
    v.Field("score_clipping_thresh",
            &T::score_clipping_thresh,
            "logits are clipped to +-this before the sigmoid");
    v.Field("min_score_thresh",
            &T::min_score_thresh,
            "score a detection needs (MediaPipe Hands' "
            "min_detection_confidence)");
    v.Field("min_suppression_threshold",
            &T::min_suppression_threshold,
            "IoU above which the weighted NMS merges two detections");
  }
};

/// Decodes raw regressors (anchors x num_coords) and logits (anchors) into
/// the detections whose score passes min_score_thresh, in anchor order.
std::vector<PalmDetection> DecodePalmDetections(
    const float* regressors,
    const float* logits,
    const std::vector<Anchor>& anchors,
    const PalmDecodingOptions& options);

/// MediaPipe's WeightedNonMaxSuppression: highest score first; every
/// remaining detection with IoU > threshold joins its cluster, whose box and
/// keypoints become the score-weighted mean (the score stays the top one's).
std::vector<PalmDetection> WeightedNonMaxSuppression(
    std::vector<PalmDetection> detections,
    float min_suppression_threshold,
    int max_detections = -1);

/// Intersection over union of two detections' boxes.
float BoxIou(const PalmDetection& a, const PalmDetection& b);

}  // namespace artis::hands
