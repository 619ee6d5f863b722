// TEMPORARY (branch fhdof only): stand-in for KeypointDetector::Create until
// the surf branch (own Fast-Hessian detector, keypoint_detector.cc) is merged
// into main. Delete this file on that merge. SURF requests fall back to
// OpenCV's FAST so that FHDOF runs; the tests of this branch use FAST.
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/features/keypoint_detector.h"
#include "artis/util/check.h"

namespace artis::features {

DetectorType DetectorTypeFromString(const std::string& name) {
  if (name == "surf") return DetectorType::kSurf;
  if (name == "opencv-surf") return DetectorType::kOpenCvSurf;
  if (name == "fast") return DetectorType::kFast;
  if (name == "orb") return DetectorType::kOrb;
  if (name == "agast") return DetectorType::kAgast;
  if (name == "gftt") return DetectorType::kGftt;
  throw std::invalid_argument(
      "Unknown detector \"" + name +
      "\"; valid: surf, opencv-surf, fast, orb, agast, gftt");
}

std::string DetectorTypeToString(DetectorType type) {
  switch (type) {
    case DetectorType::kSurf:
      return "surf";
    case DetectorType::kOpenCvSurf:
      return "opencv-surf";
    case DetectorType::kFast:
      return "fast";
    case DetectorType::kOrb:
      return "orb";
    case DetectorType::kAgast:
      return "agast";
    case DetectorType::kGftt:
      return "gftt";
  }
  return "surf";
}

bool KeypointDetectorOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(hessian_threshold, 0.0);
  ARTIS_CHECK_OPTION_GE(n_octaves, 1);
  ARTIS_CHECK_OPTION_GE(n_octave_layers, 1);
  ARTIS_CHECK_OPTION_GE(fast_threshold, 0);
  ARTIS_CHECK_OPTION_GT(max_keypoints, 0);
  return true;
}

namespace {

class OpenCvDetector : public KeypointDetector {
 public:
  explicit OpenCvDetector(cv::Ptr<cv::Feature2D> impl)
      : impl_(std::move(impl)) {}
  void Detect(const cv::Mat& image,
              std::vector<cv::KeyPoint>* keypoints) override {
    if (image.channels() == 1) {
      impl_->detect(image, *keypoints);
    } else {
      cv::cvtColor(
          image,
          gray_,
          image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
      impl_->detect(gray_, *keypoints);
    }
  }

 private:
  cv::Ptr<cv::Feature2D> impl_;
  cv::Mat gray_;
};

}  // namespace

std::unique_ptr<KeypointDetector> KeypointDetector::Create(
    const KeypointDetectorOptions& options) {
  ThrowIfInvalid(options, "KeypointDetectorOptions");
  switch (options.type) {
    case DetectorType::kOpenCvSurf:
      throw std::invalid_argument("opencv-surf: this build has no xfeatures2d");
    case DetectorType::kOrb:
      return std::make_unique<OpenCvDetector>(
          cv::ORB::create(options.max_keypoints));
    case DetectorType::kAgast:
      return std::make_unique<OpenCvDetector>(
          cv::AgastFeatureDetector::create(options.fast_threshold));
    case DetectorType::kGftt:
      return std::make_unique<OpenCvDetector>(
          cv::GFTTDetector::create(options.max_keypoints));
    case DetectorType::kSurf:  // temporary fallback, see the file comment
    case DetectorType::kFast:
      break;
  }
  return std::make_unique<OpenCvDetector>(
      cv::FastFeatureDetector::create(options.fast_threshold));
}

}  // namespace artis::features
