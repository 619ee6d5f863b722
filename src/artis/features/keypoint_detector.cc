#include "artis/features/keypoint_detector.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/features/fast_hessian.h"
#include "artis/util/check.h"

#ifdef ARTIS_HAVE_XFEATURES2D
#include <opencv2/xfeatures2d/nonfree.hpp>
#endif

namespace artis::features {

namespace {

FastHessianOptions ToFastHessian(const KeypointDetectorOptions& o) {
  FastHessianOptions f;
  f.hessian_threshold = o.hessian_threshold;
  f.n_octaves = o.n_octaves;
  f.n_octave_layers = o.n_octave_layers;
  return f;
}

void CheckImage(const cv::Mat& image) {
  ARTIS_THROW_CHECK(
      image.empty() || (image.depth() == CV_8U && image.dims == 2 &&
                        (image.channels() == 1 || image.channels() == 3 ||
                         image.channels() == 4)),
      "KeypointDetector::Detect: image must be 8-bit with 1, 3 or 4 channels, "
      "got "
          << cv::typeToString(image.type()));
}

class SurfDetector final : public KeypointDetector {
 public:
  explicit SurfDetector(const KeypointDetectorOptions& options)
      : detector_(ToFastHessian(options)) {}
  void Detect(const cv::Mat& image,
              std::vector<cv::KeyPoint>* keypoints) override {
    detector_.Detect(image, keypoints);
  }

 private:
  FastHessianDetector detector_;
};

// Any OpenCV Feature2D; colour input is converted to gray first (BGR2GRAY /
// BGRA2GRAY), so every detector sees the same image.
class OpenCvDetector final : public KeypointDetector {
 public:
  explicit OpenCvDetector(cv::Ptr<cv::Feature2D> detector)
      : detector_(std::move(detector)) {}
  void Detect(const cv::Mat& image,
              std::vector<cv::KeyPoint>* keypoints) override {
    ARTIS_THROW_CHECK(keypoints != nullptr,
                      "KeypointDetector::Detect: keypoints is null");
    CheckImage(image);
    keypoints->clear();
    if (image.empty()) return;
    const cv::Mat* gray = &image;
    if (image.channels() != 1) {
      cv::cvtColor(
          image,
          gray_,
          image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      gray = &gray_;
    }
    detector_->detect(*gray, *keypoints);
  }

 private:
  cv::Ptr<cv::Feature2D> detector_;
  cv::Mat gray_;
};

}  // namespace

bool KeypointDetectorOptions::Check(std::string* why) const {
  if (!ToFastHessian(*this).Check(why)) return false;
  ARTIS_CHECK_OPTION_GE(fast_threshold, 1);
  ARTIS_CHECK_OPTION_LE(fast_threshold, 255);
  ARTIS_CHECK_OPTION_GE(max_keypoints, 1);
  return true;
}

bool HaveOpenCvSurf() {
#ifdef ARTIS_HAVE_XFEATURES2D
  try {
    return !cv::xfeatures2d::SURF::create().empty();
  } catch (const cv::Exception&) {
    return false;  // xfeatures2d built without OPENCV_ENABLE_NONFREE
  }
#else
  return false;
#endif
}

std::unique_ptr<KeypointDetector> KeypointDetector::Create(
    const KeypointDetectorOptions& options) {
  ThrowIfInvalid(options, "KeypointDetectorOptions");
  switch (options.type) {
    case DetectorType::kSurf:
      return std::make_unique<SurfDetector>(options);
    case DetectorType::kOpenCvSurf: {
#ifdef ARTIS_HAVE_XFEATURES2D
      cv::Ptr<cv::Feature2D> surf;
      try {
        surf = cv::xfeatures2d::SURF::create(options.hessian_threshold,
                                             options.n_octaves,
                                             options.n_octave_layers);
      } catch (const cv::Exception& e) {
        throw std::invalid_argument(
            std::string("DetectorType::kOpenCvSurf: this OpenCV's xfeatures2d "
                        "has no SURF "
                        "(built without OPENCV_ENABLE_NONFREE): ") +
            e.what());
      }
      return std::make_unique<OpenCvDetector>(std::move(surf));
#else
      throw std::invalid_argument(
          "DetectorType::kOpenCvSurf: ARTiS was built without OpenCV "
          "xfeatures2d; use kSurf "
          "(ARTiS's own detector, identical keypoints)");
#endif
    }
    case DetectorType::kFast:
      return std::make_unique<OpenCvDetector>(cv::FastFeatureDetector::create(
          options.fast_threshold, /*nonmaxSuppression=*/true));
    case DetectorType::kOrb:
      return std::make_unique<OpenCvDetector>(
          cv::ORB::create(options.max_keypoints));
    case DetectorType::kAgast:
      return std::make_unique<OpenCvDetector>(cv::AgastFeatureDetector::create(
          options.fast_threshold, /*nonmaxSuppression=*/true));
    case DetectorType::kGftt:
      return std::make_unique<OpenCvDetector>(
          cv::GFTTDetector::create(options.max_keypoints));
  }
  throw std::invalid_argument(
      "KeypointDetector::Create: unknown DetectorType " +
      std::to_string(static_cast<int>(options.type)));
}

}  // namespace artis::features
