#include "artis/hands/hand_motion_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/features/motion_histograms.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::hands {
namespace {

using features::ComputeMotionHistograms;
using features::MotionRegionDimension;

Hand MakeHand(cv::RotatedRect crop, bool right) {
  Hand h;
  h.crop = crop;
  h.right = right;
  h.handedness = right ? 0.9f : 0.1f;
  h.presence = 1.0f;
  return h;
}

// A smooth, non-uniform flow (a rotation plus a ramp) so that every region
// has its own histogram.
cv::Mat SyntheticFlow(cv::Size size) {
  cv::Mat flow(size, CV_32FC2);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      flow.at<cv::Vec2f>(y, x) = cv::Vec2f(
          0.1f * (y - 30) + 0.02f * x, -0.1f * (x - 40) + 0.03f * y * y / 60);
  return flow;
}

// One frame pair, no temporal stack: the region histograms are exactly
// ComputeMotionHistograms' on the same rects.
HandMotionOptions OnePair() {
  HandMotionOptions o;
  o.motion.histograms.temporal_cells = 1;
  o.motion.histograms.frames_per_cell = 1;
  return o;
}

std::vector<float> Histograms(const cv::Mat& flow,
                              const cv::Rect& rect,
                              const HandMotionOptions& o) {
  std::vector<float> h(MotionRegionDimension(o.motion.histograms));
  ComputeMotionHistograms(flow, {rect}, o.motion.histograms, h.data());
  return h;
}

TEST(HandMotion, HandBoxWorkedByHand) {
  const cv::Size frame(320, 240);
  // A 40 x 40 square at 45 degrees: half-diagonal 20 * sqrt(2) = 28.28,
  // x in [71.72, 128.28] -> [71, 129), y in [51.72, 108.28] -> [51, 109).
  EXPECT_EQ(HandBox(cv::RotatedRect({100, 80}, {40, 40}, 45), 1.0f, frame),
            cv::Rect(71, 51, 58, 58));
  // Scale 0.5 about the centre, no rotation: 20 x 20.
  EXPECT_EQ(HandBox(cv::RotatedRect({100, 80}, {40, 40}, 0), 0.5f, frame),
            cv::Rect(90, 70, 20, 20));
  // Clipped to the frame: x, y in [-5, 15) -> [0, 15).
  EXPECT_EQ(HandBox(cv::RotatedRect({5, 5}, {20, 20}, 0), 1.0f, frame),
            cv::Rect(0, 0, 15, 15));
  // Wholly outside: empty.
  EXPECT_TRUE(
      HandBox(cv::RotatedRect({-50, 5}, {20, 20}, 0), 1.0f, frame).empty());
}

TEST(HandMotion, SlotsEqualHistogramsOfTheHandBoxesInFlowPixels) {
  const HandMotionOptions o = OnePair();
  const int r = MotionRegionDimension(o.motion.histograms);
  ASSERT_EQ(r, 4 * 25);
  // The frame is 320 x 240, the flow 80 x 60 (a quarter): boxes scale by 1/4.
  const cv::Size frame(320, 240);
  const cv::Mat flow = SyntheticFlow({80, 60});
  // Right hand: 80 x 80 at (160, 120), no rotation -> frame box
  // (120, 80, 80, 80) -> flow box (30, 20, 20, 20). Left hand: rotated.
  const Hand right = MakeHand(cv::RotatedRect({160, 120}, {80, 80}, 0), true);
  const Hand left = MakeHand(cv::RotatedRect({70, 60}, {60, 50}, 30), false);
  HandMotionDescriptor d(o);
  ASSERT_EQ(d.dim(), 2 * (1 + r));
  std::vector<float> out(d.dim(), -1.0f);
  d.PushFlow(flow, frame, {right, left}, out.data());
  const std::vector<float> want_right =
      Histograms(flow, cv::Rect(30, 20, 20, 20), o);
  const cv::Rect left_box = features::ScaleRectToFlow(
      HandBox(left.crop, 1.0f, frame), frame, flow.size());
  const std::vector<float> want_left = Histograms(flow, left_box, o);
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(out[1 + r], 1.0f);
  double mass = 0;
  for (int i = 0; i < r; ++i) {
    EXPECT_FLOAT_EQ(out[1 + i], want_left[i]) << i;
    EXPECT_FLOAT_EQ(out[2 + r + i], want_right[i]) << i;
    mass += out[1 + i] + out[2 + r + i];
  }
  EXPECT_GT(mass, 1.0);  // not trivially zero
  // The two slots differ (different regions of a non-uniform flow).
  EXPECT_NE(want_left, want_right);
}

TEST(HandMotion, AbsentHandGivesAZeroSlotAndFlag) {
  const HandMotionOptions o = OnePair();
  const int r = MotionRegionDimension(o.motion.histograms);
  const cv::Size frame(320, 240);
  const cv::Mat flow = SyntheticFlow({80, 60});
  HandMotionDescriptor d(o);
  std::vector<float> out(d.dim(), -1.0f);
  // Only a right hand: the left slot is all zero.
  d.PushFlow(flow,
             frame,
             {MakeHand(cv::RotatedRect({160, 120}, {80, 80}, 0), true)},
             out.data());
  for (int i = 0; i < 1 + r; ++i) EXPECT_EQ(out[i], 0.0f) << i;
  EXPECT_EQ(out[1 + r], 1.0f);
  // No hands: everything zero.
  d.PushFlow(flow, frame, {}, out.data());
  for (float v : out) EXPECT_EQ(v, 0.0f);
  // No flow yet (a video's first frame) with a hand: present, zero histogram.
  d.Reset();
  d.PushFlow(cv::Mat(),
             frame,
             {MakeHand(cv::RotatedRect({160, 120}, {80, 80}, 0), false)},
             out.data());
  EXPECT_EQ(out[0], 1.0f);
  for (int i = 1; i < d.dim(); ++i) EXPECT_EQ(out[i], 0.0f) << i;
}

TEST(HandMotion, AbsentInTheCurrentFrameIsZeroDespiteTheTemporalStack) {
  HandMotionOptions o;  // IDT's 3 temporal cells of 5 pairs
  const int r = MotionRegionDimension(o.motion.histograms);
  ASSERT_EQ(r, 300);
  const cv::Size frame(320, 240);
  const cv::Mat flow = SyntheticFlow({80, 60});
  const Hand right = MakeHand(cv::RotatedRect({160, 120}, {80, 80}, 0), true);
  HandMotionDescriptor d(o);
  ASSERT_EQ(d.dim(), 602);
  std::vector<float> out(d.dim());
  for (int i = 0; i < 4; ++i) d.PushFlow(flow, frame, {right}, out.data());
  double mass = 0;
  for (int i = 0; i < r; ++i) mass += out[2 + r + i];
  EXPECT_GT(mass, 1.0);
  d.PushFlow(flow, frame, {}, out.data());
  for (float v : out) EXPECT_EQ(v, 0.0f);
}

TEST(HandMotion, WholeFrameIsPrepended) {
  HandMotionOptions o = OnePair();
  o.whole_frame = true;
  const int r = MotionRegionDimension(o.motion.histograms);
  const cv::Size frame(320, 240);
  const cv::Mat flow = SyntheticFlow({80, 60});
  HandMotionDescriptor d(o);
  ASSERT_EQ(d.dim(), r + 2 * (1 + r));
  std::vector<float> out(d.dim());
  d.PushFlow(flow,
             frame,
             {MakeHand(cv::RotatedRect({160, 120}, {80, 80}, 0), true)},
             out.data());
  const std::vector<float> whole = Histograms(flow, cv::Rect(0, 0, 80, 60), o);
  const std::vector<float> hand = Histograms(flow, cv::Rect(30, 20, 20, 20), o);
  for (int i = 0; i < r; ++i) {
    EXPECT_FLOAT_EQ(out[i], whole[i]) << i;
    EXPECT_EQ(out[r + 1 + i], 0.0f) << i;  // left slot absent
    EXPECT_FLOAT_EQ(out[2 * r + 2 + i], hand[i]) << i;
  }
  EXPECT_EQ(out[r], 0.0f);
  EXPECT_EQ(out[2 * r + 1], 1.0f);
}

TEST(HandMotion, OptionsCheckAndJson) {
  HandMotionOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.box_scale = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("box_scale"), std::string::npos) << why;
  o = HandMotionOptions();
  o.motion.num_regions = 3;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("num_regions"), std::string::npos) << why;

  const HandMotionOptions p = HandMotionOptionsFromJson(
      R"({"whole_frame": true, "box_scale": 1.5, "grid_cols": 3,
          "max_num_hands": 1, "flow_width": 160})");
  EXPECT_TRUE(p.whole_frame);
  EXPECT_FLOAT_EQ(p.box_scale, 1.5f);
  EXPECT_EQ(p.motion.histograms.grid_cols, 3);
  EXPECT_EQ(p.motion.flow.width, 160);
  EXPECT_EQ(p.tracker.max_num_hands, 1);
  const HandMotionOptions q =
      HandMotionOptionsFromJson(HandMotionOptionsToJson(p));
  EXPECT_EQ(HandMotionOptionsToJson(q), HandMotionOptionsToJson(p));
  EXPECT_THROW(HandMotionOptionsFromJson(R"({"nope": 1})"),
               std::invalid_argument);
  EXPECT_THROW(HandMotionOptionsFromJson(R"({"num_regions": 2})"),
               std::invalid_argument);
  EXPECT_THROW(HandMotionOptionsFromJson(R"({"velocity_window": 2})"),
               std::invalid_argument);
  EXPECT_THROW(HandMotionOptionsFromJson(R"({"box_scale": -1})"),
               std::invalid_argument);
  EXPECT_THROW(HandMotionOptionsFromJson(R"({"whole_frame": 1})"),
               std::invalid_argument);
}

TEST(HandMotion, RegisteredMethodOnAClip) {
  try {
    ResolveHandModelPath("palm_detection_full.onnx");
    ResolveHandModelPath("hand_landmark_lite.onnx");
  } catch (const IoError&) {
    GTEST_SKIP() << "hand models absent in " << deep::ModelDir();
  }
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  RegisterHandFrameFeatures();  // registers hofmbh_hands too
  features::ExtractorOptions options;
  options.method = "hofmbh_hands";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  EXPECT_EQ(extractor->method(), "hofmbh_hands");
  ASSERT_EQ(extractor->dim(), 602);
  constexpr int r = 300;
  // The "hands" method on the same frames says which slots hold a hand (the
  // same tracker options, the same slot assignment).
  features::ExtractorOptions pose_options;
  pose_options.method = "hands";
  auto pose = features::FrameFeatureExtractor::Create(pose_options);
  auto source = io::VideoSource::Open(box);
  cv::Mat frame;
  int frames = 0, with_hand = 0;
  for (; frames < 40 && source->Read(&frame); ++frames) {
    const Eigen::RowVectorXf d = extractor->Push(frame);
    const Eigen::RowVectorXf p = pose->Push(frame);
    for (int s = 0; s < 2; ++s) {
      const float present = d[s * (1 + r)];
      ASSERT_EQ(present, p[s * kSlotDim])
          << "frame " << frames << " slot " << s;
      const float norm2 = d.segment(s * (1 + r) + 1, r).squaredNorm();
      if (present == 0.0f || frames == 0) {
        // No hand, or no flow yet (first frame): a zero slot.
        EXPECT_EQ(norm2, 0.0f) << "frame " << frames << " slot " << s;
      } else {
        // RootSIFT: each of HOF, MBHx, MBHy has unit L2 norm.
        EXPECT_NEAR(norm2, 3.0f, 1e-3f) << "frame " << frames << " slot " << s;
        ++with_hand;
      }
    }
  }
  EXPECT_EQ(frames, 40);
  // box.mp4: one hand holds the box from the start (frame 20 seen by eye).
  EXPECT_GE(with_hand, 30);
}

}  // namespace
}  // namespace artis::hands
