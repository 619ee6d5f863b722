#pragma once

// MediaPipe Hands (0.10.14's legacy hand_landmark_tracking_cpu graph) through
// OpenCV's cv::dnn: palm detection (only when fewer than max_num_hands are
// tracked), the rotated hand crop from the palm (wrist -> middle-finger MCP,
// scale 2.6, shift_y -0.5), 21 landmarks + presence + handedness on a
// 224 x 224 crop, and the next frame's crop from this frame's landmarks
// (scale 2.0, shift_y -0.1). Models from scripts/export_hand_models.py.
//
//   HandTracker tracker(options);
//   std::vector<Hand> hands = tracker.Track(frame);   // per video frame
//
// Landmarks are returned in image pixels.

#include <array>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/hands/palm_decoding.h"
#include "artis/io/video_source.h"

namespace artis::hands {

/// MediaPipe's NormalizedRect: centre and size as fractions of the image
/// width / height, rotation in radians (clockwise in image coordinates).
struct NormalizedRect {
  float x_center = 0, y_center = 0, width = 0, height = 0, rotation = 0;
};

/// One tracked hand in one frame.
struct Hand {
  /// The crop the landmarks were computed on (pixels; angle in degrees, as
  /// cv::RotatedRect).
  cv::RotatedRect crop;
  /// The same crop as MediaPipe's NormalizedRect.
  NormalizedRect rect;
  /// 21 landmarks (MediaPipe's order: 0 wrist, 1-4 thumb, 5-8 index, 9-12
  /// middle, 13-16 ring, 17-20 pinky): x, y in image pixels; z relative to
  /// the wrist in the same pixel scale (MediaPipe's z times the image width).
  std::array<cv::Point3f, 21> landmarks;
  /// Hand presence (sigmoid) of the landmark model.
  float presence = 0;
  /// Model handedness score: MediaPipe's probability of its label "Left",
  /// which assumes a mirrored (selfie) image, i.e. the probability that this
  /// is the person's RIGHT hand in an unmirrored camera image.
  float handedness = 0;
  /// handedness > 0.5 (person's right hand, unmirrored image).
  bool right = false;
  /// The crop came from a palm detection in this frame (not from tracking).
  bool from_detection = false;
  /// Palm score of the detection the track started from.
  float palm_score = 0;
  /// Track identity: kept while the hand is tracked from frame to frame.
  int track_id = -1;
};

struct HandTrackerOptions {
  /// ONNX models; bare names are looked up in deep::ModelDirs()
  /// ($ARTIS_MODEL_DIR, an installed tree's share/artis/models, the source
  /// tree's models/).
  /// MediaPipe's default (model_complexity 1) palm detector.
  std::string palm_model = "palm_detection_full.onnx";
  /// Departure from MediaPipe's default hand_landmark_full.onnx: the lite
  /// model (its model_complexity 0) costs 0.6x the full one's time, which
  /// two tracked hands need to reach 15 fps (docs/HANDS.md, hands_bench).
  std::string landmark_model = "hand_landmark_lite.onnx";
  /// MediaPipe Hands defaults.
  int max_num_hands = 2;
  float min_detection_confidence = 0.5f;
  /// Landmark presence below this drops the track (MediaPipe's legacy
  /// min_tracking_confidence).
  float min_tracking_confidence = 0.5f;
  /// true: palm detection on every frame (MediaPipe's static_image_mode).
  bool static_image_mode = false;
  /// Palm NMS (IoU) and the association of palm crops with tracked crops.
  float nms_threshold = 0.3f;
  float association_iou = 0.5f;
  /// Palm box -> hand crop (palm_detection_detection_to_roi.pbtxt).
  float palm_scale = 2.6f;
  float palm_shift_y = -0.5f;
  /// Landmarks -> next frame's crop (hand_landmark_landmarks_to_roi.pbtxt).
  float landmark_scale = 2.0f;
  float landmark_shift_y = -0.1f;
  /// cv::setNumThreads before each forward (0 = leave OpenCV's setting).
  int threads = 0;
  /// Departure for small hands (docs/HANDS.md, "Recall"): besides the whole
  /// frame, run the palm detector on a palm_tiles x palm_tiles grid of
  /// overlapping tiles (each letterboxed to 192 x 192 on its own, i.e. at
  /// about palm_tiles / (1 + palm_tile_overlap) times the whole frame's
  /// resolution) and merge every detection with the same weighted NMS.
  /// 1 (default) = MediaPipe: the whole frame only.
  int palm_tiles = 1;
  /// Overlap of neighbouring tiles as a fraction of a tile's size: each
  /// tile is (1 + palm_tile_overlap) / palm_tiles of the frame.
  float palm_tile_overlap = 0.25f;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h); flat names
  /// as in the hands methods' options.
  template <class V>
  static void Visit(V& v) {
    using T = HandTrackerOptions;
    v.Field("palm_model",
            &T::palm_model,
            "palm detector ONNX model (a path or a name in the model folder)");
    v.Field(
        "landmark_model",
        &T::landmark_model,
        "hand landmark ONNX model (MediaPipe's lite: 0.6x the full's time)");
    v.Field("max_num_hands",
            &T::max_num_hands,
            "hands tracked at most (MediaPipe: 2)");
    v.Field("min_detection_confidence",
            &T::min_detection_confidence,
            "palm detection score threshold (MediaPipe: 0.5)");
    v.Field("min_tracking_confidence",
            &T::min_tracking_confidence,
            "landmark presence below this drops the track (MediaPipe: 0.5)");
    v.Field("static_image_mode",
            &T::static_image_mode,
            "palm detection on every frame (MediaPipe's static_image_mode)");
    v.Field("nms_threshold",
            &T::nms_threshold,
            "IoU of the palm detector's weighted NMS (MediaPipe: 0.3)");
    v.Field("association_iou",
            &T::association_iou,
            "IoU above which a palm crop is a tracked hand's (MediaPipe: "
            "0.5)");
    v.Field("palm_scale",
            &T::palm_scale,
            "palm box -> hand crop scale (MediaPipe: 2.6)");
    v.Field("palm_shift_y",
            &T::palm_shift_y,
            "palm box -> hand crop shift along the hand, in box heights "
            "(MediaPipe: -0.5)");
    v.Field("landmark_scale",
            &T::landmark_scale,
            "landmarks -> next frame's crop scale (MediaPipe: 2.0)");
    v.Field("landmark_shift_y",
            &T::landmark_shift_y,
            "landmarks -> next frame's crop shift, in box heights (MediaPipe: "
            "-0.1)");
    v.Field("threads",
            &T::threads,
            "OpenCV threads before each forward (0 = unchanged)");
    v.Field("palm_tiles",
            &T::palm_tiles,
            "palm detection also on a tiles x tiles grid (1 = MediaPipe's "
            "whole frame only)");
    v.Field("palm_tile_overlap",
            &T::palm_tile_overlap,
            "overlap of neighbouring tiles (fraction of a tile)");
  }
};

/// Resolves a model name with deep::ResolveModelPath (an existing path, else
/// each of deep::ModelDirs()); throws IoError naming the paths tried and
/// scripts/export_hand_models.py.
std::string ResolveHandModelPath(const std::string& name);

class HandTracker {
 public:
  explicit HandTracker(const HandTrackerOptions& options = {});
  ~HandTracker();
  HandTracker(const HandTracker&) = delete;
  HandTracker& operator=(const HandTracker&) = delete;

  /// Feeds the next frame of a video (8-bit BGR or gray); returns the hands
  /// found in it (at most max_num_hands).
  std::vector<Hand> Track(const cv::Mat& frame);
  /// Forgets the tracks (next Track() runs palm detection).
  void Reset();

  /// The palm detector alone on one image (8-bit BGR or gray): detections
  /// after weighted NMS, in normalised image coordinates (letterbox
  /// removed). `input` (optional) receives the 1x3x192x192 tensor of the
  /// whole frame. With palm_tiles > 1 the tiles' detections (PalmTiles())
  /// join the whole frame's before the NMS.
  std::vector<PalmDetection> DetectPalms(const cv::Mat& frame,
                                         cv::Mat* input = nullptr);
  /// The palm detector on the axis-aligned region `roi` (pixels) of `frame`
  /// only, letterboxed to 192 x 192: detections before NMS, in normalised
  /// coordinates of the whole frame.
  std::vector<PalmDetection> DetectPalmsInRegion(const cv::Mat& frame,
                                                 const cv::Rect2f& roi,
                                                 cv::Mat* input = nullptr);
  /// The landmark model alone on the crop `rect` of `frame`. `input`
  /// (optional) receives the 1x3x224x224 tensor, `raw` (optional) the 63
  /// raw landmark outputs (crop pixels).
  Hand Landmarks(const cv::Mat& frame,
                 const NormalizedRect& rect,
                 cv::Mat* input = nullptr,
                 std::vector<float>* raw = nullptr);

  /// Palm detection -> hand crop (MediaPipe's palm_detection_detection_to_roi).
  NormalizedRect PalmToRect(const PalmDetection& palm, cv::Size image) const;
  /// Landmarks -> next crop (MediaPipe's hand_landmark_landmarks_to_roi).
  NormalizedRect LandmarksToRect(const Hand& hand, cv::Size image) const;

  /// Frames on which the palm detector ran since construction / Reset().
  int palm_runs() const { return palm_runs_; }
  const HandTrackerOptions& options() const { return options_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  HandTrackerOptions options_;
  int palm_runs_ = 0;
};

/// Every frame's hands of a whole video (streamed; only the hands are kept):
/// result[i] = HandTracker::Track of frame i. `progress` (optional) is called
/// with the frames done.
std::vector<std::vector<Hand>> TrackVideo(
    io::VideoSource* source,
    const HandTrackerOptions& options = {},
    const std::function<void(int)>& progress = {});

/// MediaPipe's ImageToTensor on the CPU: the rotated rect (pixels) of an
/// 8-bit RGB image warped to width x height (warpPerspective, bilinear, on the
/// 8-bit pixels), then scaled to [0, 1], as a 1x3xHxW float blob.
/// `border_zero`: BORDER_CONSTANT 0, else BORDER_REPLICATE.
cv::Mat RectToTensor(const cv::Mat& rgb,
                     const cv::RotatedRect& rect,
                     int width,
                     int height,
                     bool border_zero);

/// The palm detector's tiles of a frame of `image` pixels: a tiles x tiles
/// grid, each tile (1 + overlap) / tiles of the frame's width and height
/// (at most the frame), the first and last flush with the frame's edges,
/// evenly spaced between; row-major. tiles = 1: the whole frame.
std::vector<cv::Rect2f> PalmTiles(cv::Size image, int tiles, float overlap);

/// NormalizedRect -> pixel cv::RotatedRect (angle in degrees).
cv::RotatedRect ToRotatedRect(const NormalizedRect& rect, cv::Size image);

/// MediaPipe's RectTransformationCalculator (shift, square_long, scale).
NormalizedRect TransformRect(const NormalizedRect& rect,
                             cv::Size image,
                             float scale,
                             float shift_y);

}  // namespace artis::hands
