#include "artis/online/overlay.h"

#include <gtest/gtest.h>

#include <map>

#include "artis/io/video_source.h"
#include "artis/vis/plots.h"
#include "test_util/test_util.h"

namespace artis::online {
namespace {

// ReferenceFrames gives frame k of the video, forwards, backwards and
// repeated, equal to the k-th frame of a plain read.
TEST(ReferenceFrames, FramesByIndexEqualAPlainRead) {
  const std::string video =
      artis::test::SourcePath("data/demo/kallax/run00.mp4");
  const std::vector<int> wanted = {0, 5, 6, 100, 101, 50, 300, 5, 345, 2};
  std::map<int, cv::Mat> truth;
  {
    auto source = io::VideoSource::Open(video);
    cv::Mat frame;
    for (int k = 0; source->Read(&frame); ++k) {
      if (std::find(wanted.begin(), wanted.end(), k) != wanted.end())
        truth[k] = frame.clone();
    }
  }
  ASSERT_EQ(truth.size(), 9u);
  ReferenceFrames frames(video, 4);
  for (const int k : wanted) {
    const cv::Mat got = frames.Get(k);
    ASSERT_FALSE(got.empty()) << k;
    EXPECT_EQ(cv::norm(got, truth[k], cv::NORM_INF), 0.0) << "frame " << k;
  }
  EXPECT_TRUE(frames.Get(346).empty());
  EXPECT_TRUE(frames.Get(-1).empty());
  EXPECT_FALSE(frames.Get(10).empty());  // after the end: reopened
}

// The picture: camera left, reference right, the matched frame's dot in
// the strip in the colour of its reference segment's action.
TEST(OverlayRenderer, DrawsFramesAndTheMatchStrip) {
  io::RunLabels labels;
  labels.segments = {{"A", 0, 49, 0}, {"B", 50, 99, 1}};
  OverlayOptions o;
  o.panel_height = 90;
  o.history = 10;
  OverlayRenderer renderer({"A", "B"}, labels, 100, o);
  const cv::Mat camera(90, 160, CV_8UC3, cv::Scalar(10, 200, 30));
  const cv::Mat reference(90, 160, CV_8UC3, cv::Scalar(200, 20, 120));
  Estimate e;
  e.frame = 0;
  e.ref_frame = 75;
  e.action = "B";
  e.action_id = 1;
  e.next_action = "";
  e.progress = 0.75;
  cv::Mat picture;
  for (int t = 0; t < 12; ++t) {
    e.frame = t;
    picture = renderer.Render(camera, reference, e);
  }
  ASSERT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.cols, 2 * 160);
  EXPECT_EQ(picture.at<cv::Vec3b>(60, 40), cv::Vec3b(10, 200, 30));
  EXPECT_EQ(picture.at<cv::Vec3b>(60, 200), cv::Vec3b(200, 20, 120));
  // Some pixel of the strip has action B's colour (dots and the band).
  const cv::Scalar b = vis::PaletteColor(1);
  const cv::Vec3b colour(static_cast<uchar>(b[0]),
                         static_cast<uchar>(b[1]),
                         static_cast<uchar>(b[2]));
  int hits = 0;
  for (int y = 90; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x)
      hits += picture.at<cv::Vec3b>(y, x) == colour;
  EXPECT_GT(hits, 50);
  EXPECT_THROW(renderer.Render(cv::Mat(), reference, e), std::invalid_argument);
  o.history = 1;
  EXPECT_THROW(OverlayRenderer({"A"}, labels, 100, o), std::invalid_argument);
}

}  // namespace
}  // namespace artis::online
