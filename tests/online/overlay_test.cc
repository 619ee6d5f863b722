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

// With a fixed lag (Estimate::fixed_lag L > 0) the picture has one more
// text line, "step at t-L: ...", below the current action: the panels and the
// current action's line are as without the lag, everything below is the same
// picture one line (24 pixels at font scale 0.5) lower, and the line shows
// the lagged step ("-" for the first L frames) with its probability and
// confidence.
TEST(OverlayRenderer, FixedLagAddsTheLaggedStepLine) {
  io::RunLabels labels;
  labels.segments = {{"A", 0, 49, 0}, {"B", 50, 99, 1}};
  OverlayOptions o;
  o.panel_height = 90;
  o.history = 10;
  OverlayRenderer plain({"A", "B"}, labels, 100, o);
  OverlayRenderer with_lag({"A", "B"}, labels, 100, o);
  OverlayRenderer before_lag({"A", "B"}, labels, 100, o);
  const cv::Mat camera(90, 160, CV_8UC3, cv::Scalar(10, 200, 30));
  const cv::Mat reference(90, 160, CV_8UC3, cv::Scalar(200, 20, 120));
  Estimate e;
  e.ref_frame = 75;
  e.action = "B";
  e.action_id = 1;
  e.next_action = "A";
  e.next_action_id = 0;
  e.progress = 0.75;
  e.seconds_to_next = 1.5;
  cv::Mat a, b, c, other_name, other_p, other_conf;
  OverlayRenderer name_renderer({"A", "B"}, labels, 100, o);
  OverlayRenderer p_renderer({"A", "B"}, labels, 100, o);
  OverlayRenderer conf_renderer({"A", "B"}, labels, 100, o);
  for (int t = 0; t < 12; ++t) {
    e.frame = t;
    a = plain.Render(camera, reference, e);
    Estimate l = e;
    l.fixed_lag = 10;
    Estimate early = l;  // the first L frames: no lagged step yet
    l.lagged_frame = t - 10;
    l.lagged_action = "A";
    l.lagged_action_id = 0;
    l.lagged_probability = 0.93;
    l.lagged_confidence = 0.62;
    b = with_lag.Render(camera, reference, l);
    c = before_lag.Render(camera, reference, early);
    // The same action id (colour) under another name, another probability.
    Estimate n = l;
    n.lagged_action = "AAAA";
    other_name = name_renderer.Render(camera, reference, n);
    Estimate q = l;
    q.lagged_probability = 0.51;
    other_p = p_renderer.Render(camera, reference, q);
    Estimate k = l;
    k.lagged_confidence = 0.17;
    other_conf = conf_renderer.Render(camera, reference, k);
  }
  constexpr int kLine = 24;
  const int h = o.panel_height;
  ASSERT_EQ(b.cols, a.cols);
  ASSERT_EQ(b.rows, a.rows + kLine);
  ASSERT_EQ(c.size(), b.size());
  // Panels and the current action's line: unchanged.
  const cv::Rect top(0, 0, a.cols, h + kLine + 4);
  EXPECT_EQ(cv::norm(a(top), b(top), cv::NORM_INF), 0.0);
  // Next action, progress bar and strip: one line lower.
  const int below = h + kLine + 6;
  const cv::Rect rest_a(0, below, a.cols, a.rows - below);
  const cv::Rect rest_b(0, below + kLine, a.cols, a.rows - below);
  EXPECT_EQ(cv::norm(a(rest_a), b(rest_b), cv::NORM_INF), 0.0);
  // The lagged line itself shows the step ("-" before), its name and its
  // probability and confidence; nothing else changes with them.
  const cv::Rect lag_line(0, h + kLine + 4, a.cols, kLine);
  EXPECT_GT(cv::norm(b(lag_line), c(lag_line), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(b(lag_line), other_name(lag_line), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(b(lag_line), other_p(lag_line), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(b(lag_line), other_conf(lag_line), cv::NORM_L1), 0.0);
  for (const cv::Mat& m : {c, other_name, other_p, other_conf}) {
    EXPECT_EQ(cv::norm(b(top), m(top), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(b(rest_b), m(rest_b), cv::NORM_INF), 0.0);
  }
}

}  // namespace
}  // namespace artis::online
