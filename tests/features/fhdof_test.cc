#include "artis/features/fhdof.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <vector>

namespace artis::features {
namespace {

// Slightly blurred noise: FAST keypoints in every 10x10 cell.
cv::Mat BlockTexture(cv::Size size, uint32_t seed) {
  cv::Mat noise(size, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

// A static textured background with a textured 48x48 square at (x, y).
class MovingSquare {
 public:
  MovingSquare()
      : background_(BlockTexture({320, 180}, 7)),
        square_(BlockTexture({48, 48}, 8)) {}
  cv::Mat Frame(int x, int y) const {
    cv::Mat f;
    cv::cvtColor(background_, f, cv::COLOR_GRAY2BGR);
    cv::Mat sq;
    cv::cvtColor(square_, sq, cv::COLOR_GRAY2BGR);
    sq.copyTo(f(cv::Rect(x, y, 48, 48)));
    return f;
  }

 private:
  cv::Mat background_;
  cv::Mat square_;
};

FhdofOptions TestOptions() {
  FhdofOptions o;
  o.detector.type = DetectorType::kFast;  // deterministic, any density works
  o.detector.fast_threshold = 20;
  o.histogram.grid_cols = 32;  // 10 px cells on 320x180
  o.histogram.grid_rows = 18;
  o.histogram.working_width = 320;  // native
  o.histogram.working_height = 180;
  o.histogram.patch_size = 10;
  o.flow.width = 0;  // native
  return o;
}

TEST(Fhdof, OptionsCheck) {
  FhdofOptions o;
  EXPECT_TRUE(o.Check());
  EXPECT_EQ(o.histogram.grid_cols * o.histogram.grid_rows, 64 * 36);
  o.histogram.grid_cols = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("grid_cols"), std::string::npos) << why;
  o = FhdofOptions();
  o.flow.levels = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_THROW(FhdofExtractor{o}, std::invalid_argument);
  EXPECT_EQ(FirstFrameRuleFromString("copy_second"),
            FirstFrameRule::kCopySecond);
  EXPECT_THROW(FirstFrameRuleFromString("dup"), std::invalid_argument);
}

TEST(Fhdof, DefaultsReadThePaper) {
  const FhdofOptions o;  // 64 x 36 patches of 15 x 15 px tile 960 x 540
  EXPECT_EQ(o.histogram.working_width, 960);
  EXPECT_EQ(o.histogram.working_height, 540);
  EXPECT_EQ(o.histogram.working_width / o.histogram.grid_cols, 15);
  EXPECT_EQ(o.detector.type, DetectorType::kSurf);
  EXPECT_EQ(o.flow.algorithm, FlowAlgorithm::kFarneback);
  FhdofExtractor e(o);
  EXPECT_EQ(e.dim(), 64 * 36);
  FhdofPreparedFrame p;
  e.Prepare(cv::Mat(1080, 1920, CV_8UC3, cv::Scalar(1, 2, 3)), &p);
  EXPECT_EQ(p.detection_gray.size(), cv::Size(960, 540));
  EXPECT_EQ(p.flow_gray.size(), cv::Size(320, 180));
}

TEST(Fhdof, FirstFrameIsZeroAndStillFramesAreZero) {
  FhdofExtractor fhdof(TestOptions());
  ASSERT_EQ(fhdof.dim(), 32 * 18);
  const MovingSquare scene;
  std::vector<float> d(fhdof.dim(), -1.0f);
  EXPECT_FALSE(fhdof.Push(scene.Frame(100, 60), d.data()));
  EXPECT_TRUE(
      std::all_of(d.begin(), d.end(), [](float v) { return v == 0.0f; }));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(fhdof.Push(scene.Frame(100, 60), d.data()));
    for (int r = 0; r < 18; ++r) {
      for (int c = 0; c < 32; ++c) {
        // Outermost ring: Farnebäck's border effect (see
        // NonZeroOnlyWhereFeaturesMove).
        const bool border = r == 0 || c == 0 || r == 17 || c == 31;
        EXPECT_LT(d[r * 32 + c], border ? 0.1f : 1e-3f) << r << ", " << c;
      }
    }
  }
  fhdof.Reset();
  EXPECT_FALSE(fhdof.Push(scene.Frame(110, 60), d.data()));
}

// The square moves 3 px right a frame: FHDOF is non-zero around the square
// and zero in every cell far from it, although the static background is
// full of keypoints.
TEST(Fhdof, NonZeroOnlyWhereFeaturesMove) {
  for (bool parallel : {true, false}) {
    FhdofOptions o = TestOptions();
    o.parallel_stages = parallel;
    FhdofExtractor fhdof(o);
    const MovingSquare scene;
    std::vector<float> d(fhdof.dim());
    fhdof.Push(scene.Frame(100, 60), d.data());
    ASSERT_TRUE(fhdof.Push(scene.Frame(103, 60), d.data()));
    // The square covers x in [103, 151), y in [60, 108): cells 10..15 x 6..10.
    double inside = 0.0;
    double far_max = 0.0;
    double border_max = 0.0;
    for (int r = 0; r < 18; ++r) {
      for (int c = 0; c < 32; ++c) {
        const float v = d[r * 32 + c];
        EXPECT_GE(v, 0.0f);
        const bool in_square = c >= 10 && c <= 15 && r >= 6 && r <= 10;
        // Farnebäck's windows spread the motion by about a cell; 3 cells
        // away the flow is zero. In the outermost ring of cells Farnebäck's
        // border handling leaves a tiny flow (< 0.02 px) even on still
        // content, so those cells are checked against a looser bound.
        const bool far = c < 10 - 3 || c > 15 + 3 || r < 6 - 3 || r > 10 + 3;
        const bool border = r == 0 || c == 0 || r == 17 || c == 31;
        if (in_square) inside += v;
        if (far && !border) far_max = std::max<double>(far_max, v);
        if (border) border_max = std::max<double>(border_max, v);
      }
    }
    EXPECT_GT(inside, 10.0 * 30) << "parallel " << parallel;
    EXPECT_LT(far_max, 1e-3) << "parallel " << parallel;
    EXPECT_LT(border_max, 0.1) << "parallel " << parallel;
    // Background keypoints exist there: FH alone would not be zero.
    std::vector<cv::KeyPoint> kps;
    KeypointDetector::Create(o.detector)->Detect(scene.Frame(103, 60), &kps);
    FeatureHistogram h;
    ComputeFeatureHistogram(kps, {320, 180}, o.histogram, &h);
    EXPECT_GT(h(2, 2), 0.0f);
    EXPECT_LT(d[2 * 32 + 2], 1e-3f);
  }
}

TEST(Fhdof, DescriptorIsTheSchurProduct) {
  const FhdofOptions o = TestOptions();
  FhdofExtractor fhdof(o);
  DenseFlow flow(o.flow);
  auto detector = KeypointDetector::Create(o.detector);
  const MovingSquare scene;
  std::vector<float> d(fhdof.dim());
  FeatureHistogram h;
  cv::Mat magnitude;
  cv::Mat gray;
  for (int k = 0; k < 3; ++k) {
    const cv::Mat frame = scene.Frame(100 + 4 * k, 60 + k);
    fhdof.Push(frame, d.data());
    flow.Push(frame, {32, 18}, &magnitude);
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::KeyPoint> kps;
    detector->Detect(gray, &kps);
    ComputeFeatureHistogram(kps, frame.size(), o.histogram, &h);
    for (int i = 0; i < fhdof.dim(); ++i) {
      ASSERT_FLOAT_EQ(d[i], h.data()[i] * magnitude.ptr<float>()[i])
          << "frame " << k << " cell " << i;
    }
  }
}

TEST(Fhdof, GridAndResolutionOptions) {
  const MovingSquare scene;
  FhdofOptions o = TestOptions();
  o.histogram.grid_cols = 16;
  o.histogram.grid_rows = 9;
  o.histogram.patch_size = 20;
  FhdofExtractor coarse(o);
  EXPECT_EQ(coarse.dim(), 16 * 9);
  o = TestOptions();
  o.histogram.working_width = 160;  // half resolution for detection and flow
  o.histogram.working_height = 90;
  o.histogram.patch_size = 0;
  o.flow.width = 160;
  FhdofExtractor half(o);
  EXPECT_EQ(half.dim(), 32 * 18);
  FhdofPreparedFrame p;
  half.Prepare(scene.Frame(100, 60), &p);
  EXPECT_EQ(p.detection_gray.size(), cv::Size(160, 90));
  EXPECT_EQ(p.flow_gray.size(), cv::Size(160, 90));
  EXPECT_EQ(p.input_width, 320);
  for (FhdofExtractor* e : {&coarse, &half}) {
    std::vector<float> d(e->dim());
    e->Push(scene.Frame(100, 60), d.data());
    e->Push(scene.Frame(103, 60), d.data());
    EXPECT_GT(*std::max_element(d.begin(), d.end()), 0.0f);
  }
  // Flow larger than detection: the flow image comes from the frame.
  o.flow.width = 0;
  FhdofExtractor mixed(o);
  mixed.Prepare(scene.Frame(100, 60), &p);
  EXPECT_EQ(p.detection_gray.size(), cv::Size(160, 90));
  EXPECT_EQ(p.flow_gray.size(), cv::Size(320, 180));
}

TEST(Fhdof, RejectsBadFrames) {
  FhdofExtractor fhdof(TestOptions());
  std::vector<float> d(fhdof.dim());
  EXPECT_THROW(fhdof.Push(cv::Mat(), d.data()), std::invalid_argument);
  EXPECT_THROW(fhdof.Push(cv::Mat(180, 320, CV_32FC1, cv::Scalar(0)), d.data()),
               std::invalid_argument);
  EXPECT_THROW(fhdof.Push(cv::Mat(180, 320, CV_8UC2, cv::Scalar(0)), d.data()),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::features
