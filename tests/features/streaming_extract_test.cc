// The streaming ExtractFeatures (rows to a sink, e.g. FeatureFileWriter) gives
// the same rows as the batch form, first-frame rule included.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "test_util/test_util.h"

namespace artis::features {
namespace {

// An image folder of `n` frames with a moving bright square.
std::string MakeFrames(int n) {
  const std::string dir = test::TempDir();
  for (int k = 0; k < n; ++k) {
    cv::Mat img(90, 160, CV_8UC3, cv::Scalar(30, 40, 50));
    cv::rectangle(img,
                  cv::Rect(10 + 5 * k, 20 + 2 * k, 30, 30),
                  cv::Scalar(220, 210, 200),
                  cv::FILLED);
    char name[32];
    std::snprintf(name, sizeof(name), "/f%03d.png", k);
    cv::imwrite(dir + name, img);
  }
  return dir;
}

Descriptors Streamed(const std::string& dir, const ExtractorOptions& o) {
  auto e = FrameFeatureExtractor::Create(o);
  auto src = io::VideoSource::Open(dir);
  std::vector<float> rows;
  const int n = ExtractFeatures(src.get(), e.get(), [&](const float* r) {
    rows.insert(rows.end(), r, r + e->dim());
  });
  Descriptors d(n, e->dim());
  std::copy(rows.begin(), rows.end(), d.data());
  return d;
}

Descriptors Batch(const std::string& dir, const ExtractorOptions& o) {
  auto e = FrameFeatureExtractor::Create(o);
  auto src = io::VideoSource::Open(dir);
  Descriptors d;
  ExtractFeatures(src.get(), e.get(), &d);
  return d;
}

TEST(StreamingExtract, SameRowsAsBatchForEveryFirstFrameRule) {
  const std::string dir = MakeFrames(12);
  for (const char* rule : {"zero", "copy_second"}) {
    ExtractorOptions o;
    ApplyOptionsJson(std::string(R"({"first_frame": ")") + rule +
                         R"(", "working_width": 160, "working_height": 90,
                             "grid_cols": 16, "grid_rows": 9, "patch_size": 0,
                             "flow_width": 0})",
                     &o);
    const Descriptors b = Batch(dir, o);
    const Descriptors s = Streamed(dir, o);
    ASSERT_EQ(b.rows(), 12) << rule;
    EXPECT_EQ(s, b) << rule;
    if (std::string(rule) == "copy_second") {
      EXPECT_EQ(Descriptors(s.row(0)), Descriptors(s.row(1)));
    }
  }
  ExtractorOptions seqslam;
  seqslam.method = "seqslam";
  EXPECT_EQ(Streamed(dir, seqslam), Batch(dir, seqslam));
}

TEST(StreamingExtract, OneFrameWithTheCopySecondRule) {
  const std::string dir = MakeFrames(1);
  ExtractorOptions o;
  ApplyOptionsJson(R"({"first_frame": "copy_second", "working_width": 160,
                       "working_height": 90, "grid_cols": 16, "grid_rows": 9,
                       "patch_size": 0, "flow_width": 0})",
                   &o);
  EXPECT_EQ(Streamed(dir, o), Batch(dir, o));
}

}  // namespace
}  // namespace artis::features
