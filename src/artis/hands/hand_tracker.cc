#include "artis/hands/hand_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/deep/cnn_features.h"
#include "artis/util/check.h"

namespace artis::hands {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr int kPalmInput = 192;
constexpr int kLandmarkInput = 224;

float NormalizeRadians(float angle) {
  return angle - 2 * kPi * std::floor((angle - (-kPi)) / (2 * kPi));
}

// Letterbox padding (left, top, right, bottom) of MediaPipe's PadRoi with
// keep_aspect_ratio; widens / heightens `rect` (pixels) to the tensor's aspect.
std::array<float, 4> PadRoi(int tensor_w, int tensor_h, cv::RotatedRect* rect) {
  const float tensor_aspect = static_cast<float>(tensor_h) / tensor_w;
  const float roi_aspect = rect->size.height / rect->size.width;
  float h_pad = 0, v_pad = 0;
  if (tensor_aspect > roi_aspect) {
    const float new_height = rect->size.width * tensor_aspect;
    v_pad = (1.0f - roi_aspect / tensor_aspect) / 2.0f;
    rect->size.height = new_height;
  } else {
    const float new_width = rect->size.height / tensor_aspect;
    h_pad = (1.0f - tensor_aspect / roi_aspect) / 2.0f;
    rect->size.width = new_width;
  }
  return {h_pad, v_pad, h_pad, v_pad};
}

cv::Mat ToRgb(const cv::Mat& frame) {
  ARTIS_THROW_CHECK(!frame.empty() && frame.depth() == CV_8U,
                    "HandTracker: frame must be a non-empty 8-bit image");
  cv::Mat rgb;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
  } else if (frame.channels() == 1) {
    cv::cvtColor(frame, rgb, cv::COLOR_GRAY2RGB);
  } else if (frame.channels() == 4) {
    cv::cvtColor(frame, rgb, cv::COLOR_BGRA2RGB);
  } else {
    ARTIS_THROW_CHECK(
        false, "HandTracker: frame has " << frame.channels() << " channels");
  }
  return rgb;
}

float RectIou(const NormalizedRect& a, const NormalizedRect& b) {
  const float ax0 = a.x_center - a.width / 2, ax1 = a.x_center + a.width / 2;
  const float ay0 = a.y_center - a.height / 2, ay1 = a.y_center + a.height / 2;
  const float bx0 = b.x_center - b.width / 2, bx1 = b.x_center + b.width / 2;
  const float by0 = b.y_center - b.height / 2, by1 = b.y_center + b.height / 2;
  const float iw = std::min(ax1, bx1) - std::max(ax0, bx0);
  const float ih = std::min(ay1, by1) - std::max(ay0, by0);
  if (iw <= 0 || ih <= 0) return 0.0f;
  const float inter = iw * ih;
  const float uni = a.width * a.height + b.width * b.height - inter;
  return uni > 0 ? inter / uni : 0.0f;
}

cv::dnn::Net LoadNet(const std::string& path) {
  cv::dnn::Net net = cv::dnn::readNetFromONNX(path);
  ARTIS_THROW_CHECK(!net.empty(), "HandTracker: cannot read " << path);
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  return net;
}

}  // namespace

bool HandTrackerOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!palm_model.empty(), palm_model, "must not be empty");
  ARTIS_CHECK_OPTION(
      !landmark_model.empty(), landmark_model, "must not be empty");
  ARTIS_CHECK_OPTION_GE(max_num_hands, 1);
  ARTIS_CHECK_OPTION_GE(min_detection_confidence, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_detection_confidence, 1.0f);
  ARTIS_CHECK_OPTION_GE(min_tracking_confidence, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_tracking_confidence, 1.0f);
  ARTIS_CHECK_OPTION_GE(nms_threshold, 0.0f);
  ARTIS_CHECK_OPTION_LE(nms_threshold, 1.0f);
  ARTIS_CHECK_OPTION_GE(association_iou, 0.0f);
  ARTIS_CHECK_OPTION_LE(association_iou, 1.0f);
  ARTIS_CHECK_OPTION_GT(palm_scale, 0.0f);
  ARTIS_CHECK_OPTION_GT(landmark_scale, 0.0f);
  ARTIS_CHECK_OPTION_GE(threads, 0);
  ARTIS_CHECK_OPTION_GE(palm_tiles, 1);
  ARTIS_CHECK_OPTION_LE(palm_tiles, 8);
  ARTIS_CHECK_OPTION_GE(palm_tile_overlap, 0.0f);
  ARTIS_CHECK_OPTION_LT(palm_tile_overlap, 1.0f);
  return true;
}

std::string ResolveHandModelPath(const std::string& name) {
  ARTIS_THROW_CHECK(!name.empty(), "ResolveHandModelPath: empty model name");
  try {
    return deep::ResolveModelPath(name);
  } catch (const IoError& e) {
    throw IoError(std::string(e.what()) +
                  "; run scripts/export_hand_models.py to create the hand "
                  "models");
  }
}

cv::RotatedRect ToRotatedRect(const NormalizedRect& rect, cv::Size image) {
  return cv::RotatedRect(
      cv::Point2f(rect.x_center * image.width, rect.y_center * image.height),
      cv::Size2f(rect.width * image.width, rect.height * image.height),
      rect.rotation * 180.0f / kPi);
}

NormalizedRect TransformRect(const NormalizedRect& rect,
                             cv::Size image,
                             float scale,
                             float shift_y) {
  NormalizedRect out = rect;
  const float iw = static_cast<float>(image.width);
  const float ih = static_cast<float>(image.height);
  float width = rect.width, height = rect.height;
  const float rotation = rect.rotation;
  const float shift_x = 0.0f;
  if (rotation == 0.0f) {
    out.x_center = rect.x_center + width * shift_x;
    out.y_center = rect.y_center + height * shift_y;
  } else {
    const float x_shift = (iw * width * shift_x * std::cos(rotation) -
                           ih * height * shift_y * std::sin(rotation)) /
                          iw;
    const float y_shift = (iw * width * shift_x * std::sin(rotation) +
                           ih * height * shift_y * std::cos(rotation)) /
                          ih;
    out.x_center = rect.x_center + x_shift;
    out.y_center = rect.y_center + y_shift;
  }
  const float long_side = std::max(width * iw, height * ih);
  width = long_side / iw;
  height = long_side / ih;
  out.width = width * scale;
  out.height = height * scale;
  return out;
}

cv::Mat RectToTensor(const cv::Mat& rgb,
                     const cv::RotatedRect& rect,
                     int width,
                     int height,
                     bool border_zero) {
  cv::Mat src_points;
  cv::boxPoints(rect, src_points);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  float dst_corners[8] = {0.0f, h, 0.0f, 0.0f, w, 0.0f, w, h};
  const cv::Mat dst_points(4, 2, CV_32F, dst_corners);
  const cv::Mat projection =
      cv::getPerspectiveTransform(src_points, dst_points);
  cv::Mat warped;
  cv::warpPerspective(rgb,
                      warped,
                      projection,
                      cv::Size(width, height),
                      cv::INTER_LINEAR,
                      border_zero ? cv::BORDER_CONSTANT : cv::BORDER_REPLICATE,
                      cv::Scalar::all(0));
  return cv::dnn::blobFromImage(warped, 1.0 / 255.0);
}

struct HandTracker::Impl {
  cv::dnn::Net palm;
  cv::dnn::Net landmark;
  std::vector<Anchor> anchors;
  PalmDecodingOptions decoding;
  // Tracks carried to the next frame.
  struct Track {
    NormalizedRect rect;
    int id = -1;
    float palm_score = 0;
  };
  std::vector<Track> tracks;
  int next_id = 0;
};

HandTracker::HandTracker(const HandTrackerOptions& options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  ThrowIfInvalid(options_, "HandTrackerOptions");
  impl_->palm = LoadNet(ResolveHandModelPath(options_.palm_model));
  impl_->landmark = LoadNet(ResolveHandModelPath(options_.landmark_model));
  impl_->anchors = GenerateSsdAnchors(SsdAnchorOptions{});
  impl_->decoding.min_score_thresh = options_.min_detection_confidence;
  impl_->decoding.min_suppression_threshold = options_.nms_threshold;
}

HandTracker::~HandTracker() = default;

void HandTracker::Reset() {
  impl_->tracks.clear();
  palm_runs_ = 0;
}

std::vector<cv::Rect2f> PalmTiles(cv::Size image, int tiles, float overlap) {
  ARTIS_THROW_CHECK(tiles >= 1 && overlap >= 0.0f,
                    "PalmTiles: tiles " << tiles << " must be >= 1, overlap "
                                        << overlap << " >= 0");
  const float iw = static_cast<float>(image.width);
  const float ih = static_cast<float>(image.height);
  if (tiles == 1) return {cv::Rect2f(0, 0, iw, ih)};
  const float tw = std::min(iw, iw * (1.0f + overlap) / tiles);
  const float th = std::min(ih, ih * (1.0f + overlap) / tiles);
  std::vector<cv::Rect2f> out;
  for (int r = 0; r < tiles; ++r) {
    for (int c = 0; c < tiles; ++c) {
      out.emplace_back(
          c * (iw - tw) / (tiles - 1), r * (ih - th) / (tiles - 1), tw, th);
    }
  }
  return out;
}

std::vector<PalmDetection> HandTracker::DetectPalmsInRegion(
    const cv::Mat& frame, const cv::Rect2f& region, cv::Mat* input) {
  if (options_.threads > 0) cv::setNumThreads(options_.threads);
  const cv::Mat rgb = ToRgb(frame);
  const float iw = static_cast<float>(rgb.cols);
  const float ih = static_cast<float>(rgb.rows);
  ARTIS_THROW_CHECK(region.width > 0 && region.height > 0,
                    "HandTracker::DetectPalmsInRegion: empty region");
  cv::RotatedRect roi(cv::Point2f(region.x + region.width / 2.0f,
                                  region.y + region.height / 2.0f),
                      cv::Size2f(region.width, region.height),
                      0.0f);
  const std::array<float, 4> pad = PadRoi(kPalmInput, kPalmInput, &roi);
  cv::Mat blob = RectToTensor(rgb, roi, kPalmInput, kPalmInput, true);
  impl_->palm.setInput(blob);
  std::vector<cv::Mat> outs;
  impl_->palm.forward(outs,
                      std::vector<cv::String>{"regressors", "classificators"});
  ARTIS_THROW_CHECK(
      outs.size() == 2 && outs[0].total() == impl_->anchors.size() * 18 &&
          outs[1].total() == impl_->anchors.size(),
      "HandTracker: the palm model's outputs are not 2016 x 18 and 2016");
  std::vector<PalmDetection> dets = DecodePalmDetections(outs[0].ptr<float>(),
                                                         outs[1].ptr<float>(),
                                                         impl_->anchors,
                                                         impl_->decoding);
  // Letterbox removal (region-normalised), then region -> frame coordinates
  // (the identity for the whole frame).
  const float left = pad[0], top = pad[1];
  const float sx = 1.0f - pad[0] - pad[2], sy = 1.0f - pad[1] - pad[3];
  const float ox = region.x / iw, oy = region.y / ih;
  const float fx = region.width / iw, fy = region.height / ih;
  for (PalmDetection& d : dets) {
    d.xmin = ox + fx * (d.xmin - left) / sx;
    d.ymin = oy + fy * (d.ymin - top) / sy;
    d.width *= fx / sx;
    d.height *= fy / sy;
    for (int k = 0; k < 7; ++k) {
      d.keypoints[2 * k] = ox + fx * (d.keypoints[2 * k] - left) / sx;
      d.keypoints[2 * k + 1] = oy + fy * (d.keypoints[2 * k + 1] - top) / sy;
    }
  }
  if (input != nullptr) *input = blob;
  return dets;
}

std::vector<PalmDetection> HandTracker::DetectPalms(const cv::Mat& frame,
                                                    cv::Mat* input) {
  const cv::Rect2f whole(
      0, 0, static_cast<float>(frame.cols), static_cast<float>(frame.rows));
  std::vector<PalmDetection> dets = DetectPalmsInRegion(frame, whole, input);
  if (options_.palm_tiles > 1) {
    for (const cv::Rect2f& tile : PalmTiles(
             frame.size(), options_.palm_tiles, options_.palm_tile_overlap)) {
      std::vector<PalmDetection> more = DetectPalmsInRegion(frame, tile);
      dets.insert(dets.end(), more.begin(), more.end());
    }
  }
  return WeightedNonMaxSuppression(std::move(dets),
                                   impl_->decoding.min_suppression_threshold);
}

NormalizedRect HandTracker::PalmToRect(const PalmDetection& palm,
                                       cv::Size image) const {
  NormalizedRect r;
  r.x_center = palm.xmin + palm.width / 2;
  r.y_center = palm.ymin + palm.height / 2;
  r.width = palm.width;
  r.height = palm.height;
  const float x0 = palm.keypoints[0] * image.width;
  const float y0 = palm.keypoints[1] * image.height;
  const float x1 = palm.keypoints[4] * image.width;
  const float y1 = palm.keypoints[5] * image.height;
  r.rotation = NormalizeRadians(kPi / 2 - std::atan2(-(y1 - y0), x1 - x0));
  return TransformRect(r, image, options_.palm_scale, options_.palm_shift_y);
}

NormalizedRect HandTracker::LandmarksToRect(const Hand& hand,
                                            cv::Size image) const {
  // hand_landmark_landmarks_to_roi: the landmarks 0-3, 5-6, 9-10, 13-14, 17-18.
  static const int kPartial[] = {0, 1, 2, 3, 5, 6, 9, 10, 13, 14, 17, 18};
  const float iw = static_cast<float>(image.width);
  const float ih = static_cast<float>(image.height);
  std::vector<cv::Point2f> pts;  // normalised
  for (int i : kPartial) {
    pts.emplace_back(hand.landmarks[i].x / iw, hand.landmarks[i].y / ih);
  }
  // Rotation from the wrist to the mean of the middle MCP and the mean of the
  // index and ring MCPs (partial indices 0, 6; 4, 8).
  const float x0 = pts[0].x * iw, y0 = pts[0].y * ih;
  float x1 = (pts[4].x + pts[8].x) / 2.f;
  float y1 = (pts[4].y + pts[8].y) / 2.f;
  x1 = (x1 + pts[6].x) / 2.f * iw;
  y1 = (y1 + pts[6].y) / 2.f * ih;
  const float rotation =
      NormalizeRadians(kPi / 2 - std::atan2(-(y1 - y0), x1 - x0));
  const float reverse = NormalizeRadians(-rotation);
  float min_x = 1e30f, max_x = -1e30f, min_y = 1e30f, max_y = -1e30f;
  for (const auto& p : pts) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const float acx = (max_x + min_x) / 2.f, acy = (max_y + min_y) / 2.f;
  min_x = min_y = 1e30f;
  max_x = max_y = -1e30f;
  for (const auto& p : pts) {
    const float ox = (p.x - acx) * iw, oy = (p.y - acy) * ih;
    const float px = ox * std::cos(reverse) - oy * std::sin(reverse);
    const float py = ox * std::sin(reverse) + oy * std::cos(reverse);
    min_x = std::min(min_x, px);
    max_x = std::max(max_x, px);
    min_y = std::min(min_y, py);
    max_y = std::max(max_y, py);
  }
  const float pcx = (max_x + min_x) / 2.f, pcy = (max_y + min_y) / 2.f;
  NormalizedRect r;
  r.x_center =
      (pcx * std::cos(rotation) - pcy * std::sin(rotation) + iw * acx) / iw;
  r.y_center =
      (pcx * std::sin(rotation) + pcy * std::cos(rotation) + ih * acy) / ih;
  r.width = (max_x - min_x) / iw;
  r.height = (max_y - min_y) / ih;
  r.rotation = rotation;
  return TransformRect(
      r, image, options_.landmark_scale, options_.landmark_shift_y);
}

Hand HandTracker::Landmarks(const cv::Mat& frame,
                            const NormalizedRect& rect,
                            cv::Mat* input,
                            std::vector<float>* raw) {
  if (options_.threads > 0) cv::setNumThreads(options_.threads);
  const cv::Mat rgb = ToRgb(frame);
  const cv::Size image = rgb.size();
  cv::RotatedRect roi = ToRotatedRect(rect, image);
  const std::array<float, 4> pad = PadRoi(kLandmarkInput, kLandmarkInput, &roi);
  cv::Mat blob = RectToTensor(rgb, roi, kLandmarkInput, kLandmarkInput, false);
  impl_->landmark.setInput(blob);
  std::vector<cv::Mat> outs;
  impl_->landmark.forward(
      outs, std::vector<cv::String>{"landmarks", "presence", "handedness"});
  ARTIS_THROW_CHECK(
      outs.size() == 3 && outs[0].total() == 63,
      "HandTracker: the landmark model's outputs are not 63, 1, 1");
  Hand hand;
  hand.rect = rect;
  hand.crop = ToRotatedRect(rect, image);
  hand.presence = outs[1].ptr<float>()[0];
  hand.handedness = outs[2].ptr<float>()[0];
  hand.right = hand.handedness > 0.5f;
  const float* l = outs[0].ptr<float>();
  if (raw != nullptr) raw->assign(l, l + 63);
  const float lr = 1.0f - pad[0] - pad[2], tb = 1.0f - pad[1] - pad[3];
  const float c = std::cos(rect.rotation), s = std::sin(rect.rotation);
  for (int i = 0; i < 21; ++i) {
    // TensorsToLandmarks (/224), letterbox removal, LandmarkProjection.
    const float nx = (l[3 * i] / kLandmarkInput - pad[0]) / lr;
    const float ny = (l[3 * i + 1] / kLandmarkInput - pad[1]) / tb;
    const float nz = l[3 * i + 2] / kLandmarkInput / lr;
    const float x = nx - 0.5f, y = ny - 0.5f;
    const float px = (c * x - s * y) * rect.width + rect.x_center;
    const float py = (s * x + c * y) * rect.height + rect.y_center;
    const float pz = nz * rect.width;
    hand.landmarks[i] =
        cv::Point3f(px * image.width, py * image.height, pz * image.width);
  }
  if (input != nullptr) *input = blob;
  return hand;
}

std::vector<Hand> HandTracker::Track(const cv::Mat& frame) {
  const cv::Size image = frame.size();
  std::vector<Impl::Track> rects;  // later entries have priority
  const bool detect =
      options_.static_image_mode ||
      static_cast<int>(impl_->tracks.size()) < options_.max_num_hands;
  if (detect) {
    std::vector<PalmDetection> palms = DetectPalms(frame);
    ++palm_runs_;
    if (static_cast<int>(palms.size()) > options_.max_num_hands) {
      palms.resize(options_.max_num_hands);
    }
    for (const PalmDetection& p : palms) {
      Impl::Track t;
      t.rect = PalmToRect(p, image);
      t.id = -1;
      t.palm_score = p.score;
      rects.push_back(t);
    }
  }
  if (!options_.static_image_mode) {
    // AssociationNormRectCalculator: a tracked crop replaces every palm crop
    // it overlaps with IoU > association_iou.
    for (const Impl::Track& tracked : impl_->tracks) {
      rects.erase(std::remove_if(rects.begin(),
                                 rects.end(),
                                 [&](const Impl::Track& r) {
                                   return RectIou(r.rect, tracked.rect) >
                                          options_.association_iou;
                                 }),
                  rects.end());
      rects.push_back(tracked);
    }
  }
  // Tracked crops first, then new palms, at most max_num_hands.
  std::stable_partition(rects.begin(), rects.end(), [](const Impl::Track& r) {
    return r.id >= 0;
  });
  if (static_cast<int>(rects.size()) > options_.max_num_hands) {
    rects.resize(options_.max_num_hands);
  }
  std::vector<Hand> hands;
  std::vector<Impl::Track> next;
  for (Impl::Track& r : rects) {
    Hand hand = Landmarks(frame, r.rect);
    if (hand.presence < options_.min_tracking_confidence) continue;
    hand.from_detection = r.id < 0;
    if (r.id < 0) r.id = impl_->next_id++;
    hand.track_id = r.id;
    hand.palm_score = r.palm_score;
    Impl::Track t;
    t.rect = LandmarksToRect(hand, image);
    t.id = r.id;
    t.palm_score = r.palm_score;
    next.push_back(t);
    hands.push_back(hand);
  }
  impl_->tracks = std::move(next);
  return hands;
}

std::vector<std::vector<Hand>> TrackVideo(
    io::VideoSource* source,
    const HandTrackerOptions& options,
    const std::function<void(int)>& progress) {
  ARTIS_THROW_CHECK(source != nullptr, "TrackVideo: source is null");
  HandTracker tracker(options);
  std::vector<std::vector<Hand>> out;
  cv::Mat frame;
  while (source->Read(&frame)) {
    out.push_back(tracker.Track(frame));
    if (progress) progress(static_cast<int>(out.size()));
  }
  return out;
}

}  // namespace artis::hands
