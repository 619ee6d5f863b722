#include "artis/features/extractor.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "artis/features/seqslam_descriptor.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::features {
namespace {
namespace fs = std::filesystem;

// Writes an MJPG AVI of `n` frames: a textured square moving right on a
// textured background.
std::string WriteTestVideo(const std::string& path,
                           int n,
                           cv::Size size = {320, 180}) {
  cv::RNG rng(11);
  cv::Mat background(size, CV_8UC3);
  rng.fill(background, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(background, background, cv::Size(0, 0), 1.0);
  cv::Mat square(48, 48, CV_8UC3);
  rng.fill(square, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(square, square, cv::Size(0, 0), 1.0);
  cv::VideoWriter w(path,
                    cv::CAP_FFMPEG,
                    cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                    25.0,
                    size);
  EXPECT_TRUE(w.isOpened());
  for (int k = 0; k < n; ++k) {
    cv::Mat f = background.clone();
    square.copyTo(f(cv::Rect(40 + (5 * k) % 200, 60, 48, 48)));
    w.write(f);
  }
  return path;
}

ExtractorOptions FastFhdof() {
  ExtractorOptions o;
  ApplyOptionsJson(
      R"({"detector": "fast", "fast_threshold": 20, "grid_cols": 32,
                       "grid_rows": 18, "working_width": 320, "working_height": 180,
                       "patch_size": 10, "flow_width": 0})",
      &o);
  return o;
}

// A trivial registered method: mean intensity; throws at frame `throw_at`.
class MeanExtractor : public FrameFeatureExtractor {
 public:
  explicit MeanExtractor(int throw_at) : throw_at_(throw_at) {}
  int dim() const override { return 1; }
  std::string method() const override { return "test-mean"; }
  std::string OptionsJson() const override { return "{}"; }
  void PushPrepared(const PreparedFrame& p, float* out) override {
    if (frames_++ == throw_at_)
      throw std::runtime_error("test extractor failed");
    out[0] = static_cast<float>(cv::mean(p.images[0])[0]);
  }
  void Reset() override { frames_ = 0; }

 private:
  int throw_at_;
  int frames_ = 0;
};

TEST(Extractor, CreateFhdofWithDefaults) {
  ExtractorOptions o;
  auto e = FrameFeatureExtractor::Create(o);
  EXPECT_EQ(e->method(), "fhdof");
  EXPECT_EQ(e->dim(), 64 * 36);
  EXPECT_EQ(e->grid(), cv::Size(64, 36));
  const auto j = nlohmann::json::parse(e->OptionsJson());
  EXPECT_EQ(j["grid_cols"], 64);
  EXPECT_EQ(j["flow"], "farneback");
  EXPECT_EQ(j["winsize"], 15);
  EXPECT_DOUBLE_EQ(j["poly_sigma"].get<double>(), 1.2);
}

TEST(Extractor, UnknownMethodListsRegisteredOnes) {
  ExtractorOptions o;
  o.method = "nope";
  try {
    FrameFeatureExtractor::Create(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fhdof"), std::string::npos)
        << e.what();
  }
}

TEST(Extractor, OptionsJsonRoundTripAndErrors) {
  ExtractorOptions o;
  ApplyOptionsJson(
      R"({"grid_cols": 16, "grid_rows": 9, "patch_size": 0, "flow": "dis", "dis_preset": "ultrafast",
                       "grid_resize": "area", "first_frame": "copy_second", "poly_sigma": 1.5,
                       "poly_n": 7, "detector": "orb", "max_keypoints": 100})",
      &o);
  EXPECT_EQ(o.fhdof.histogram.grid_cols, 16);
  EXPECT_EQ(o.fhdof.histogram.patch_size, 0);
  EXPECT_EQ(o.fhdof.flow.algorithm, FlowAlgorithm::kDis);
  EXPECT_EQ(o.fhdof.flow.dis_preset, DisPreset::kUltrafast);
  EXPECT_EQ(o.fhdof.flow.resize, GridResize::kArea);
  EXPECT_EQ(o.fhdof.first_frame, FirstFrameRule::kCopySecond);
  EXPECT_EQ(o.fhdof.detector.type, DetectorType::kOrb);
  EXPECT_EQ(o.fhdof.detector.max_keypoints, 100);
  // Everything OptionsJson() writes is read back to the same options.
  const std::string json = FhdofOptionsToJson(o.fhdof);
  ExtractorOptions back;
  ApplyOptionsJson(json, &back);
  EXPECT_EQ(FhdofOptionsToJson(back.fhdof), json);

  auto expect_error = [](const std::string& j, const std::string& needle) {
    ExtractorOptions x;
    try {
      ApplyOptionsJson(j, &x);
      FAIL() << j;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << e.what();
    }
  };
  // Names the key and the nearest valid one.
  expect_error(R"({"gridcols": 3})", "did you mean 'grid_cols'");
  expect_error(R"({"grid_cols": "3"})", "grid_cols");
  expect_error(R"({"grid_cols": 3.5})", "integer");
  expect_error(R"({"flow": "lk"})", "farneback");
  expect_error(R"([1, 2])", "object");
  expect_error(R"({"a": )", "JSON");
  // Other methods keep their options as JSON.
  ExtractorOptions other;
  other.method = "tpdf";
  ApplyOptionsJson(R"({"layer": "pool5"})", &other);
  ApplyOptionsJson(R"({"batch": 4})", &other);
  EXPECT_EQ(nlohmann::json::parse(other.method_options_json),
            nlohmann::json::parse(R"({"layer": "pool5", "batch": 4})"));
}

TEST(Extractor, RegistryAcceptsLaterModules) {
  RegisterExtractor("test-mean", [](const ExtractorOptions& o) {
    const auto j = nlohmann::json::parse(o.method_options_json);
    return std::make_unique<MeanExtractor>(j.value("throw_at", -1));
  });
  const auto names = RegisteredExtractors();
  EXPECT_NE(std::find(names.begin(), names.end(), "test-mean"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "fhdof"), names.end());
  ExtractorOptions o;
  o.method = "test-mean";
  auto e = FrameFeatureExtractor::Create(o);
  const Eigen::RowVectorXf row = e->Push(cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
  ASSERT_EQ(row.size(), 1);
  EXPECT_FLOAT_EQ(row[0], 7.0f);
}

// "seqslam" wraps ComputeSeqslamDescriptor with options from JSON.
TEST(Extractor, SeqslamMethod) {
  ExtractorOptions o;
  o.method = "seqslam";
  auto e = FrameFeatureExtractor::Create(o);
  EXPECT_EQ(e->dim(), 64 * 32);
  EXPECT_EQ(e->grid(), cv::Size(64, 32));
  cv::Mat frame(96, 160, CV_8UC3);
  cv::RNG(3).fill(frame, cv::RNG::UNIFORM, 0, 256);
  Eigen::RowVectorXf expected;
  ComputeSeqslamDescriptor(frame, SeqslamDescriptorOptions(), &expected);
  EXPECT_EQ(e->Push(frame), expected);
  ApplyOptionsJson(
      R"({"width": 32, "height": 16, "resize": "lanczos", "gray_weights": "opencv"})",
      &o);
  auto small = FrameFeatureExtractor::Create(o);
  EXPECT_EQ(small->dim(), 32 * 16);
  EXPECT_EQ(nlohmann::json::parse(small->OptionsJson())["resize"], "lanczos");
  ExtractorOptions bad;
  bad.method = "seqslam";
  ApplyOptionsJson(R"({"widht": 3})", &bad);
  EXPECT_THROW(FrameFeatureExtractor::Create(bad), std::invalid_argument);
}

TEST(Extractor, StreamingMatchesFrameByFrameThreadedOrNot) {
  const std::string path = WriteTestVideo(test::TempDir() + "/square.avi", 12);
  auto extractor = FrameFeatureExtractor::Create(FastFhdof());
  // Reference: frame by frame on this thread.
  Descriptors expected(12, extractor->dim());
  {
    auto source = io::VideoSource::Open(path);
    cv::Mat f;
    int k = 0;
    while (source->Read(&f)) extractor->Push(f, expected.row(k++).data());
    ASSERT_EQ(k, 12);
  }
  EXPECT_GT(expected.maxCoeff(), 0.0f);
  EXPECT_EQ(expected.row(0).cwiseAbs().maxCoeff(), 0.0f);  // first-frame rule
  for (bool threaded : {true, false}) {
    for (int queue : {1, 3}) {
      auto source = io::VideoSource::Open(path);
      Descriptors got;
      std::vector<int> seen;
      PipelineOptions p;
      p.threaded = threaded;
      p.queue_size = queue;
      ExtractTimings timings;
      ExtractFeatures(
          source.get(),
          extractor.get(),
          &got,
          [&](int done, int total) {
            seen.push_back(done);
            EXPECT_EQ(total, 12);
          },
          p,
          &timings);
      ASSERT_EQ(got.rows(), 12);
      EXPECT_EQ(got, expected) << "threaded " << threaded << " queue " << queue;
      EXPECT_EQ(seen.size(), 12u);
      EXPECT_EQ(seen.back(), 12);
      EXPECT_EQ(timings.frames, 12);
      EXPECT_GT(timings.total_s, 0.0);
    }
  }
}

TEST(Extractor, CopySecondFirstFrameRule) {
  const std::string path = WriteTestVideo(test::TempDir() + "/square2.avi", 5);
  ExtractorOptions o = FastFhdof();
  o.fhdof.first_frame = FirstFrameRule::kCopySecond;
  auto e = FrameFeatureExtractor::Create(o);
  auto source = io::VideoSource::Open(path);
  Descriptors d;
  ExtractFeatures(source.get(), e.get(), &d);
  ASSERT_EQ(d.rows(), 5);
  EXPECT_GT(d.row(1).maxCoeff(), 0.0f);
  EXPECT_EQ(d.row(0), d.row(1));
}

TEST(Extractor, ExtractorErrorsPropagateAndStopTheDecoder) {
  const std::string path = WriteTestVideo(test::TempDir() + "/square3.avi", 20);
  RegisterExtractor("test-mean", [](const ExtractorOptions& o) {
    const auto j = nlohmann::json::parse(o.method_options_json);
    return std::make_unique<MeanExtractor>(j.value("throw_at", -1));
  });
  ExtractorOptions o;
  o.method = "test-mean";
  ApplyOptionsJson(R"({"throw_at": 3})", &o);
  auto e = FrameFeatureExtractor::Create(o);
  auto source = io::VideoSource::Open(path);
  Descriptors d;
  EXPECT_THROW(ExtractFeatures(source.get(), e.get(), &d), std::runtime_error);
}

TEST(Extractor, TruncatedVideoGivesIoErrorNamingTheFile) {
  const std::string dir = test::TempDir();
  const std::string full = WriteTestVideo(dir + "/full.avi", 60);
  const std::string cut = dir + "/cut.avi";
  {
    std::ifstream in(full, std::ios::binary);
    std::string bytes(fs::file_size(full) / 2, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  auto e = FrameFeatureExtractor::Create(FastFhdof());
  auto source = io::VideoSource::Open(cut);
  Descriptors d;
  try {
    ExtractFeatures(source.get(), e.get(), &d);
    FAIL() << "no error";
  } catch (const IoError& err) {
    EXPECT_NE(std::string(err.what()).find("cut.avi"), std::string::npos)
        << err.what();
  }
}

// The damaged sample (broken index, "not coded" packets) decodes fully; a
// truncated copy is an IoError, not a crash.
TEST(Extractor, DamagedSampleVideo) {
  ARTIS_REQUIRE_SHARED(path, "data/video-samples/Megamind_bugy.avi");
  ExtractorOptions o = FastFhdof();
  o.fhdof.histogram.working_width = 320;  // Megamind is 720 x 528
  o.fhdof.histogram.working_height = 180;
  o.fhdof.flow.width = 160;
  auto e = FrameFeatureExtractor::Create(o);
  {
    auto source = io::VideoSource::Open(path);
    Descriptors d;
    ExtractFeatures(source.get(), e.get(), &d);
    EXPECT_EQ(d.rows(), 270);
    EXPECT_TRUE(d.allFinite());
    EXPECT_GT(d.maxCoeff(), 0.0f);
  }
  const std::string cut = test::TempDir() + "/Megamind_cut.avi";
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(fs::file_size(path) / 3, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  Descriptors d;
  try {
    auto source = io::VideoSource::Open(cut);
    ExtractFeatures(source.get(), e.get(), &d);
    FAIL() << "no error";
  } catch (const IoError& err) {
    EXPECT_NE(std::string(err.what()).find("Megamind_cut.avi"),
              std::string::npos)
        << err.what();
  }
}

}  // namespace
}  // namespace artis::features
