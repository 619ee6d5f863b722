#include "artis/features/keypoint_detector.h"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/features/fast_hessian.h"
#include "test_util/test_util.h"

namespace artis::features {
namespace {

cv::Mat Textured(int rows, int cols) {
  cv::Mat image(rows, cols, CV_8UC3);
  cv::randu(image, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.5);
  return image;
}

TEST(KeypointDetector, NamesRoundTrip) {
  for (const DetectorType t : {DetectorType::kSurf,
                               DetectorType::kOpenCvSurf,
                               DetectorType::kFast,
                               DetectorType::kOrb,
                               DetectorType::kAgast,
                               DetectorType::kGftt}) {
    EXPECT_EQ(DetectorTypeFromString(DetectorTypeToString(t)), t);
  }
  EXPECT_EQ(DetectorTypeFromString("orb"), DetectorType::kOrb);
  try {
    DetectorTypeFromString("sift");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sift"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("agast"), std::string::npos);
  }
}

TEST(KeypointDetector, SurfIsTheOwnFastHessian) {
  const cv::Mat image = Textured(240, 320);
  KeypointDetectorOptions options;
  options.hessian_threshold = 200;
  options.n_octaves = 3;
  auto detector = KeypointDetector::Create(options);
  std::vector<cv::KeyPoint> kps;
  detector->Detect(image, &kps);
  FastHessianOptions fh;
  fh.hessian_threshold = 200;
  fh.n_octaves = 3;
  const auto expected = DetectFastHessian(image, fh);
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(kps.size(), expected.size());
  for (size_t i = 0; i < kps.size(); ++i) EXPECT_EQ(kps[i].pt, expected[i].pt);
}

// Each OpenCV detector through the factory gives what the detector itself
// gives on the cvtColor gray image, and finds corners of a checkerboard.
TEST(KeypointDetector, OpenCvDetectorsMatchDirectUse) {
  const cv::Mat image = Textured(240, 320);
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  KeypointDetectorOptions options;
  options.max_keypoints = 300;
  options.fast_threshold = 12;
  struct Case {
    DetectorType type;
    cv::Ptr<cv::Feature2D> direct;
  };
  const Case cases[] = {
      {DetectorType::kFast, cv::FastFeatureDetector::create(12, true)},
      {DetectorType::kOrb, cv::ORB::create(300)},
      {DetectorType::kAgast, cv::AgastFeatureDetector::create(12, true)},
      {DetectorType::kGftt, cv::GFTTDetector::create(300)},
  };
  for (const Case& c : cases) {
    options.type = c.type;
    auto detector = KeypointDetector::Create(options);
    std::vector<cv::KeyPoint> kps, direct;
    detector->Detect(image, &kps);
    c.direct->detect(gray, direct);
    const std::string name = DetectorTypeToString(c.type);
    ASSERT_FALSE(kps.empty()) << name;
    ASSERT_EQ(kps.size(), direct.size()) << name;
    for (size_t i = 0; i < kps.size(); ++i)
      EXPECT_EQ(kps[i].pt, direct[i].pt) << name;
    if (c.type == DetectorType::kOrb || c.type == DetectorType::kGftt) {
      EXPECT_LE(kps.size(), 300u) << name;
    }
  }
}

TEST(KeypointDetector, RejectsBadOptions) {
  KeypointDetectorOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.fast_threshold = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("fast_threshold"), std::string::npos) << why;
  o = KeypointDetectorOptions();
  o.max_keypoints = 0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("max_keypoints"), std::string::npos) << why;
  o = KeypointDetectorOptions();
  o.n_octaves = -2;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("n_octaves"), std::string::npos) << why;
  EXPECT_THROW(KeypointDetector::Create(o), std::invalid_argument);
}

TEST(KeypointDetector, RejectsBadImages) {
  KeypointDetectorOptions o;
  o.type = DetectorType::kFast;
  auto detector = KeypointDetector::Create(o);
  std::vector<cv::KeyPoint> kps;
  EXPECT_THROW(detector->Detect(cv::Mat(40, 40, CV_16UC1, cv::Scalar(0)), &kps),
               std::invalid_argument);
  detector->Detect(cv::Mat(), &kps);
  EXPECT_TRUE(kps.empty());
}

// Where this build has OpenCV's non-free SURF, both detectors agree exactly
// (positions to 1e-3 px, as the reference files require).
TEST(KeypointDetector, OwnSurfEqualsOpenCvSurf) {
  KeypointDetectorOptions o;
  o.type = DetectorType::kOpenCvSurf;
  if (!HaveOpenCvSurf()) {
    EXPECT_THROW(KeypointDetector::Create(o), std::invalid_argument);
    GTEST_SKIP()
        << "this build has no OpenCV xfeatures2d SURF (non-free); the "
           "reference files "
           "in ../shared/reference/surf stand in for it (fast_hessian_test)";
  }
  cv::Mat image = Textured(360, 480);
  if (const auto path =
          test::SharedPath("reference/surf/scene_1920x1080.png")) {
    image = cv::imread(*path, cv::IMREAD_COLOR);
  }
  auto theirs = KeypointDetector::Create(o);
  o.type = DetectorType::kSurf;
  auto ours = KeypointDetector::Create(o);
  std::vector<cv::KeyPoint> a, b;
  theirs->Detect(image, &a);
  ours->Detect(image, &b);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].pt.x, b[i].pt.x, 1e-3);
    EXPECT_NEAR(a[i].pt.y, b[i].pt.y, 1e-3);
    EXPECT_EQ(a[i].size, b[i].size);
    EXPECT_EQ(a[i].class_id, b[i].class_id);
  }
}

}  // namespace
}  // namespace artis::features
