#include "artis/features/fast_hessian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_util/test_util.h"

namespace artis::features {
namespace {

// One line of a reference file: x y size response octave class_id angle.
struct RefKeypoint {
  double x, y, size, response;
  int octave, class_id;
};

std::vector<RefKeypoint> ReadReference(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<RefKeypoint> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream s(line);
    RefKeypoint k{};
    double angle = 0;
    s >> k.x >> k.y >> k.size >> k.response >> k.octave >> k.class_id >> angle;
    EXPECT_FALSE(s.fail()) << path << ": bad line \"" << line << "\"";
    out.push_back(k);
  }
  return out;
}

bool Matches(const RefKeypoint& r, const cv::KeyPoint& k) {
  return std::abs(r.x - k.pt.x) <= 1e-3 && std::abs(r.y - k.pt.y) <= 1e-3 &&
         r.size == k.size && r.octave == k.octave && r.class_id == k.class_id &&
         std::abs(r.response - k.response) <= 1e-5 * std::abs(r.response);
}

struct ReferenceCase {
  std::string image;  // NAME of NAME.png
  double threshold;
  int octaves;
  int layers;
};

std::string Stem(const ReferenceCase& c) {
  std::ostringstream s;
  s << c.image << ".t" << c.threshold << ".o" << c.octaves << ".l" << c.layers;
  return s.str();
}

std::vector<ReferenceCase> AllCases() {
  const char* images[] = {"blobs_640x480",
                          "box_f200",
                          "box_f200_1920x1080",
                          "cup_f100",
                          "flat_100x100",
                          "gesture_A1P2T1_f40",
                          "gesture_A3P3T2_f30",
                          "noise_320x240",
                          "scene_1920x1080",
                          "small_64x48",
                          "tiny_30x22"};
  const ReferenceCase configs[] = {{"", 100, 4, 3},
                                   {"", 100, 5, 2},
                                   {"", 1000, 4, 3},
                                   {"", 400, 4, 3},
                                   {"", 50, 3, 4}};
  std::vector<ReferenceCase> out;
  for (const char* image : images) {
    for (ReferenceCase c : configs) {
      c.image = image;
      out.push_back(c);
    }
  }
  return out;
}

class FastHessianReferenceTest
    : public ::testing::TestWithParam<ReferenceCase> {};

// The real OpenCV 4.6 SURF::detect keypoints: same count, each matched in
// order (both sorted by OpenCV's total order on response, size, octave, y, x).
TEST_P(FastHessianReferenceTest, ReproducesOpenCvSurf) {
  const ReferenceCase& c = GetParam();
  ARTIS_REQUIRE_SHARED(image_path, "reference/surf/" + c.image + ".png");
  ARTIS_REQUIRE_SHARED(ref_path, "reference/surf/" + Stem(c) + ".txt");
  const cv::Mat image = cv::imread(image_path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << image_path;
  const std::vector<RefKeypoint> ref = ReadReference(ref_path);

  FastHessianOptions options;
  options.hessian_threshold = c.threshold;
  options.n_octaves = c.octaves;
  options.n_octave_layers = c.layers;
  FastHessianDetector detector(options);
  std::vector<cv::KeyPoint> kps;
  detector.Detect(image, &kps);
  ASSERT_EQ(kps.size(), ref.size()) << Stem(c);
  int mismatches = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    if (!Matches(ref[i], kps[i])) {
      if (++mismatches <= 5) {
        ADD_FAILURE() << Stem(c) << " keypoint " << i << ": expected ("
                      << ref[i].x << ", " << ref[i].y << ") size "
                      << ref[i].size << " response " << ref[i].response
                      << " octave " << ref[i].octave << " class "
                      << ref[i].class_id << ", got (" << kps[i].pt.x << ", "
                      << kps[i].pt.y << ") size " << kps[i].size << " response "
                      << kps[i].response << " octave " << kps[i].octave
                      << " class " << kps[i].class_id;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << Stem(c);

  // A second call on the same detector (reused buffers) gives the same answer.
  std::vector<cv::KeyPoint> again;
  detector.Detect(image, &again);
  ASSERT_EQ(again.size(), kps.size());
  for (size_t i = 0; i < kps.size(); ++i) {
    EXPECT_EQ(again[i].pt, kps[i].pt);
    EXPECT_EQ(again[i].response, kps[i].response);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllReferenceFiles,
    FastHessianReferenceTest,
    ::testing::ValuesIn(AllCases()),
    [](const ::testing::TestParamInfo<ReferenceCase>& info) {
      std::string name = Stem(info.param);
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(FastHessian, FlatImageHasNoKeypoints) {
  const cv::Mat flat(200, 300, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(DetectFastHessian(flat).empty());
}

TEST(FastHessian, EmptyAndTinyImages) {
  EXPECT_TRUE(DetectFastHessian(cv::Mat()).empty());
  // min(H, W) <= 22: no NMS row survives the margins.
  cv::Mat tiny(22, 200, CV_8UC1);
  cv::randu(tiny, 0, 256);
  EXPECT_TRUE(DetectFastHessian(tiny).empty());
}

// A bright disc on black is a dark-on-bright... no: a bright blob gives
// negative second derivatives in x and y, so the trace is negative
// (class_id -1); a dark blob on white gives +1. The strongest keypoint sits
// at the centre and its scale grows with the blob.
TEST(FastHessian, BlobGivesKeypointAtCentreWithTraceSign) {
  for (const bool bright : {true, false}) {
    cv::Mat image(240, 320, CV_8UC1, cv::Scalar(bright ? 0 : 255));
    const cv::Point2f centre(160.5f,
                             120.5f);  // disc over pixels 150..170 / 110..130
    cv::circle(image,
               cv::Point(160, 120),
               10,
               cv::Scalar(bright ? 255 : 0),
               cv::FILLED);
    cv::GaussianBlur(image, image, cv::Size(0, 0), 1.5);
    const auto kps = DetectFastHessian(image);
    ASSERT_FALSE(kps.empty());
    const cv::KeyPoint& best = kps.front();
    EXPECT_NEAR(best.pt.x, centre.x - 0.5f, 1.0) << "bright=" << bright;
    EXPECT_NEAR(best.pt.y, centre.y - 0.5f, 1.0) << "bright=" << bright;
    EXPECT_EQ(best.class_id, bright ? -1 : 1);
    EXPECT_GT(best.size, 20.0f);
    EXPECT_LT(best.size, 60.0f);
    EXPECT_EQ(best.angle, -1.0f);
  }
}

TEST(FastHessian, ColourInputEqualsCvtColorGray) {
  cv::Mat colour(180, 260, CV_8UC3);
  cv::randu(colour, 0, 256);
  cv::GaussianBlur(colour, colour, cv::Size(0, 0), 2.0);
  cv::Mat gray, bgra;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(colour, bgra, cv::COLOR_BGR2BGRA);
  const FastHessianOptions options;
  const auto from_colour = DetectFastHessian(colour, options);
  const auto from_gray = DetectFastHessian(gray, options);
  const auto from_bgra = DetectFastHessian(bgra, options);
  ASSERT_FALSE(from_gray.empty());
  ASSERT_EQ(from_colour.size(), from_gray.size());
  ASSERT_EQ(from_bgra.size(), from_gray.size());
  for (size_t i = 0; i < from_gray.size(); ++i) {
    EXPECT_EQ(from_colour[i].pt, from_gray[i].pt);
    EXPECT_EQ(from_colour[i].response, from_gray[i].response);
    EXPECT_EQ(from_bgra[i].pt, from_gray[i].pt);
  }
}

TEST(FastHessian, NonContiguousInputEqualsCopy) {
  cv::Mat big(300, 400, CV_8UC1);
  cv::randu(big, 0, 256);
  cv::GaussianBlur(big, big, cv::Size(0, 0), 1.5);
  const cv::Mat roi = big(cv::Rect(17, 9, 301, 203));
  ASSERT_FALSE(roi.isContinuous());
  const auto a = DetectFastHessian(roi);
  const auto b = DetectFastHessian(roi.clone());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].pt, b[i].pt);
}

TEST(FastHessian, DetectorReusedAcrossSizes) {
  FastHessianDetector detector;
  cv::Mat a(120, 160, CV_8UC1), b(200, 150, CV_8UC1);
  cv::randu(a, 0, 256);
  cv::randu(b, 0, 256);
  std::vector<cv::KeyPoint> ka, kb, ka2;
  detector.Detect(a, &ka);
  detector.Detect(b, &kb);
  detector.Detect(a, &ka2);
  EXPECT_EQ(DetectFastHessian(b).size(), kb.size());
  ASSERT_EQ(ka.size(), ka2.size());
  for (size_t i = 0; i < ka.size(); ++i) EXPECT_EQ(ka[i].pt, ka2[i].pt);
}

TEST(FastHessian, ThresholdIsStrictAndMonotonic) {
  cv::Mat image(240, 320, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
  FastHessianOptions options;
  options.hessian_threshold = 50;
  const auto low = DetectFastHessian(image, options);
  ASSERT_FALSE(low.empty());
  for (const auto& k : low) EXPECT_GT(k.response, 50.0f);
  // Threshold at the strongest response: that keypoint is no longer > it.
  options.hessian_threshold = low.front().response;
  const auto high = DetectFastHessian(image, options);
  for (const auto& k : high) EXPECT_GT(k.response, low.front().response);
  EXPECT_LT(high.size(), low.size());
}

TEST(FastHessian, RejectsBadOptionsNamingTheField) {
  FastHessianOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.n_octaves = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("n_octaves"), std::string::npos) << why;
  o = FastHessianOptions();
  o.n_octave_layers = 0;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("n_octave_layers"), std::string::npos) << why;
  o = FastHessianOptions();
  o.hessian_threshold = -1;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("hessian_threshold"), std::string::npos) << why;
  o.hessian_threshold = std::nan("");
  EXPECT_FALSE(o.Check());
  EXPECT_THROW(FastHessianDetector{o}, std::invalid_argument);
}

TEST(FastHessian, RejectsBadImages) {
  FastHessianDetector detector;
  std::vector<cv::KeyPoint> kps;
  EXPECT_THROW(detector.Detect(cv::Mat(50, 50, CV_32FC1, cv::Scalar(0)), &kps),
               std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat(50, 50, CV_8UC2, cv::Scalar(0)), &kps),
               std::invalid_argument);
  EXPECT_THROW(
      detector.Detect(cv::Mat(50, 50, CV_8UC1, cv::Scalar(0)), nullptr),
      std::invalid_argument);
}

}  // namespace
}  // namespace artis::features
