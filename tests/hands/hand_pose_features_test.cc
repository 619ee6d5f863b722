#include "artis/hands/hand_pose_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::hands {
namespace {

constexpr float kPi = 3.14159265358979323846f;

std::array<cv::Point3f, 21> RandomHand(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::array<cv::Point3f, 21> l;
  for (auto& p : l) p = cv::Point3f(u(rng), u(rng), u(rng));
  l[0] = cv::Point3f(0, 0, 0);
  l[9] = cv::Point3f(0.1f, -1.0f, 0.2f);
  return l;
}

std::array<cv::Point3f, 21> Similar(const std::array<cv::Point3f, 21>& l,
                                    float angle,
                                    float scale,
                                    cv::Point2f t) {
  std::array<cv::Point3f, 21> out;
  const float c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < 21; ++i) {
    out[i] = cv::Point3f(scale * (c * l[i].x - s * l[i].y) + t.x,
                         scale * (s * l[i].x + c * l[i].y) + t.y,
                         scale * l[i].z + 7.0f);
  }
  return out;
}

Hand MakeHand(const std::array<cv::Point3f, 21>& l,
              bool right,
              float handedness) {
  Hand h;
  h.landmarks = l;
  h.right = right;
  h.handedness = handedness;
  h.presence = 1.0f;
  return h;
}

TEST(HandPose, InvariantToPositionScaleAndRotation) {
  const auto a = RandomHand(3);
  const auto b = Similar(a, 0.7f, 3.5f, {100, 50});
  float da[55], db[55];
  NormalisedHandPose(a, da);
  NormalisedHandPose(b, db);
  for (int i = 0; i < 55; ++i) EXPECT_NEAR(da[i], db[i], 1e-5) << i;
  // Landmark 9 (index 8 of landmarks 1..20) lies at (0, -1).
  EXPECT_NEAR(da[2 * 8], 0.0f, 1e-6);
  EXPECT_NEAR(da[2 * 8 + 1], -1.0f, 1e-6);
}

TEST(HandPose, HandWorkedNormalisationAndAngles) {
  // A hand pointing right (+x): wrist at the origin, landmark 9 at (10, 0).
  std::array<cv::Point3f, 21> l;
  for (int i = 0; i < 21; ++i) l[i] = cv::Point3f(0, 0, 0);
  // Index finger 0-5-6-7-8: straight along +x, then a right-angle bend at
  // the PIP (6) towards +y, straight to the tip.
  l[5] = {8, 0, 0};
  l[6] = {12, 0, 0};
  l[7] = {12, 3, 0};
  l[8] = {12, 5, 0};
  l[9] = {10, 0, 0};
  l[13] = {10, 5, 0};
  float d[55];
  NormalisedHandPose(l, d);
  // (10, 5) -> rotated by -90 degrees and divided by 10: (0.5, -1).
  EXPECT_NEAR(d[2 * 12], 0.5f, 1e-6);
  EXPECT_NEAR(d[2 * 12 + 1], -1.0f, 1e-6);
  EXPECT_NEAR(d[2 * 8], 0.0f, 1e-6);
  EXPECT_NEAR(d[2 * 8 + 1], -1.0f, 1e-6);
  // Index angles at MCP (straight), PIP (90 degrees), DIP (straight).
  const float* angles = d + 40;
  EXPECT_NEAR(angles[3], 0.0f, 1e-6);
  EXPECT_NEAR(angles[4], kPi / 2, 1e-6);
  EXPECT_NEAR(angles[5], 0.0f, 1e-6);
}

TEST(HandPose, SlotsFromHandedness) {
  const auto l = RandomHand(1);
  std::vector<Hand> hands = {MakeHand(l, true, 0.9f), MakeHand(l, false, 0.2f)};
  EXPECT_EQ(AssignHandSlots(hands), (std::array<int, 2>{1, 0}));
  // Both claim "right": the surer one keeps it.
  hands = {MakeHand(l, true, 0.6f), MakeHand(l, true, 0.95f)};
  EXPECT_EQ(AssignHandSlots(hands), (std::array<int, 2>{0, 1}));
  EXPECT_EQ(AssignHandSlots({}), (std::array<int, 2>{-1, -1}));
}

TEST(HandPose, DescriptorNoHandVelocityAndPair) {
  HandPoseDescriptor desc;  // velocity_window 2
  std::vector<float> out(kHandPoseDim);
  desc.Push({}, {100, 80}, out.data());
  for (float v : out) EXPECT_EQ(v, 0.0f);
  // A right hand (size 10, pointing up) moving +10 px a frame in x.
  std::array<cv::Point3f, 21> l = RandomHand(2);
  for (auto& p : l) p = cv::Point3f(p.x * 10, p.y * 10, p.z * 10);
  l[9] = {0, -10, 0};
  for (int f = 0; f < 3; ++f) {
    std::array<cv::Point3f, 21> m = l;
    for (auto& p : m) p.x += 10.0f * f + 50.0f;
    desc.Push({MakeHand(m, true, 0.9f)}, {100, 80}, out.data());
    const float* left = out.data();
    const float* right = out.data() + kSlotDim;
    EXPECT_EQ(left[0], 0.0f);
    EXPECT_EQ(right[0], 1.0f);
    EXPECT_NEAR(right[56], 0.0f, 1e-6);   // cos of -90 degrees
    EXPECT_NEAR(right[57], -1.0f, 1e-6);  // sin
    EXPECT_NEAR(right[58], (50.0f + 10.0f * f) / 100.0f, 1e-6);
    EXPECT_NEAR(right[60], std::log(0.1f), 1e-5);
    // Frame 1: the hand was absent 2 frames ago -> 0. Frame 2: 0.1 a frame.
    EXPECT_NEAR(right[61], f == 2 ? 0.1f : 0.0f, 1e-6) << f;
    EXPECT_NEAR(right[63], 0.0f, 1e-6);
    EXPECT_EQ(out[2 * kSlotDim], 0.0f);  // no pair
  }
  // Two hands: left wrist (0, 0), right wrist (30, 40), sizes 10.
  std::array<cv::Point3f, 21> a = l, b = l;
  for (auto& p : b) p += cv::Point3f(30, 40, 0);
  desc.Reset();
  desc.Push({MakeHand(b, true, 0.9f), MakeHand(a, false, 0.1f)},
            {100, 80},
            out.data());
  const float* pair = out.data() + 2 * kSlotDim;
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(out[kSlotDim], 1.0f);
  EXPECT_EQ(pair[0], 1.0f);
  EXPECT_NEAR(pair[1], 3.0f, 1e-5);
  EXPECT_NEAR(pair[2], 4.0f, 1e-5);
  EXPECT_NEAR(pair[3], 5.0f, 1e-5);
  EXPECT_NEAR(pair[4], 1.0f, 1e-6);
  EXPECT_NEAR(pair[5], 0.0f, 1e-6);
}

TEST(HandPose, VelocityPerVideoFrameWhenPushedEveryKthFrame) {
  // Pushed every 3rd frame (the hands method's frame_stride 3): the window
  // of 2 frames spans ceil(2 / 3) = 1 push, i.e. 3 frames, and the velocity
  // stays per video frame: +10 px a frame = 0.1 image widths a frame.
  HandPoseDescriptor desc({}, 3);
  std::vector<float> out(kHandPoseDim);
  std::array<cv::Point3f, 21> l = RandomHand(2);
  for (auto& p : l) p = cv::Point3f(p.x * 10, p.y * 10, p.z * 10);
  l[9] = {0, -10, 0};
  for (int push = 0; push < 3; ++push) {
    std::array<cv::Point3f, 21> m = l;
    for (auto& p : m) p.x += 10.0f * (3 * push) + 20.0f;
    desc.Push({MakeHand(m, true, 0.9f)}, {100, 80}, out.data());
    EXPECT_NEAR(out[kSlotDim + 61], push == 0 ? 0.0f : 0.1f, 1e-6) << push;
  }
  EXPECT_THROW(HandPoseDescriptor({}, 0), std::invalid_argument);
}

TEST(HandFeatures, OptionsJson) {
  HandFeatureOptions o;
  ApplyHandOptionsJson(
      R"({"max_num_hands": 1, "landmark_model": "hand_landmark_full.onnx",
          "velocity_window": 4})",
      &o);
  EXPECT_EQ(o.tracker.max_num_hands, 1);
  EXPECT_EQ(o.tracker.landmark_model, "hand_landmark_full.onnx");
  EXPECT_EQ(o.pose.velocity_window, 4);
  HandFeatureOptions back;
  ApplyHandOptionsJson(HandOptionsToJson(o), &back);
  EXPECT_EQ(HandOptionsToJson(back), HandOptionsToJson(o));
  EXPECT_THROW(ApplyHandOptionsJson(R"({"bogus": 1})", &o),
               std::invalid_argument);
  EXPECT_THROW(ApplyHandOptionsJson(R"({"max_num_hands": "two"})", &o),
               std::invalid_argument);
  o.pose.velocity_window = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("velocity_window"), std::string::npos) << why;
  HandFeatureOptions stride;
  ApplyHandOptionsJson(R"({"frame_stride": 2})", &stride);
  EXPECT_EQ(stride.frame_stride, 2);
  stride.frame_stride = 0;
  EXPECT_FALSE(stride.Check(&why));
  EXPECT_NE(why.find("frame_stride"), std::string::npos) << why;
}

// The models the hand methods load (exported by the set-up).
bool HandModelsPresent() {
  try {
    ResolveHandModelPath("palm_detection_full.onnx");
    ResolveHandModelPath("hand_landmark_lite.onnx");
  } catch (const IoError&) {
    return false;
  }
  return true;
}

TEST(HandFeatures, RegisteredMethodOnAClip) {
  if (!HandModelsPresent())
    GTEST_SKIP() << "hand models absent in " << deep::ModelDir();
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  RegisterHandFrameFeatures();
  RegisterHandFrameFeatures();  // idempotent
  features::ExtractorOptions options;
  options.method = "hands";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  EXPECT_EQ(extractor->dim(), kHandPoseDim);
  EXPECT_EQ(extractor->method(), "hands");
  // A black frame has no hands: all zero.
  const cv::Mat black(240, 320, CV_8UC3, cv::Scalar::all(0));
  const Eigen::RowVectorXf d0 = extractor->Push(black);
  EXPECT_EQ(d0.cwiseAbs().maxCoeff(), 0.0f);
  // box.mp4 frames 0..40: one hand from frame ~30 on (hand-read), in one slot.
  extractor->Reset();
  auto source = io::VideoSource::Open(box);
  cv::Mat frame;
  Eigen::RowVectorXf d;
  for (int i = 0; i <= 38 && source->Read(&frame); ++i)
    d = extractor->Push(frame);
  EXPECT_EQ(d[0] + d[kSlotDim], 1.0f);
  EXPECT_EQ(d[2 * kSlotDim], 0.0f);

  // frame_stride 2: the tracker on even frames, odd frames repeat the row
  // before them; the first frame (the same tracker state, a fresh start)
  // equals the stride-1 row.
  options.method_options_json = R"({"frame_stride": 2})";
  auto strided = features::FrameFeatureExtractor::Create(options);
  extractor->Reset();
  source = io::VideoSource::Open(box);
  Eigen::RowVectorXf previous;
  int hand_rows = 0;
  for (int i = 0; i <= 38 && source->Read(&frame); ++i) {
    const Eigen::RowVectorXf every = extractor->Push(frame);
    const Eigen::RowVectorXf s = strided->Push(frame);
    if (i == 0) {
      EXPECT_EQ(s, every);
    }
    if (i % 2 == 1) {
      EXPECT_EQ(s, previous) << "frame " << i;
    }
    hand_rows += s[0] + s[kSlotDim] > 0 ? 1 : 0;
    previous = s;
  }
  EXPECT_GT(hand_rows, 0);  // the hand is found by the strided tracker too
}

TEST(HandFeatures, MissingBlocksOfTheHandMethodsAndTheirStacks) {
  if (!HandModelsPresent())
    GTEST_SKIP() << "hand models absent in " << deep::ModelDir();
  RegisterHandFrameFeatures();
  features::ExtractorOptions hands;
  hands.method = "hands";
  EXPECT_EQ(features::MissingBlocksOf(hands),
            (std::vector<int>{kSlotDim, kSlotDim, kPairDim}));
  // hofmbh_hands: two slots of presence + the region's histograms.
  features::ExtractorOptions motion;
  motion.method = "hofmbh_hands";
  const std::vector<int> slots = features::MissingBlocksOf(motion);
  ASSERT_EQ(slots.size(), 2u);
  EXPECT_EQ(slots[0], slots[1]);
  EXPECT_EQ(2 * slots[0],
            features::FrameFeatureExtractor::Create(motion)->dim());
  // In a stack, a block without missing parts is one part of its own size.
  features::ExtractorOptions stack;
  stack.method = "stack";
  stack.method_options_json = R"({"methods": "seqslam,hands"})";
  const int seqslam_dim = [] {
    features::ExtractorOptions s;
    s.method = "seqslam";
    return features::FrameFeatureExtractor::Create(s)->dim();
  }();
  EXPECT_EQ(features::MissingBlocksOf(stack),
            (std::vector<int>{seqslam_dim, kSlotDim, kSlotDim, kPairDim}));
  // No hand method: nothing (and no extractor is created).
  stack.method_options_json = R"({"methods": "seqslam,hofmbh"})";
  EXPECT_TRUE(features::MissingBlocksOf(stack).empty());
  features::ExtractorOptions plain;
  plain.method = "seqslam";
  EXPECT_TRUE(features::MissingBlocksOf(plain).empty());

  // The tracker's impute_blocks from them: set where empty, kept where
  // given, left empty with impute_from_features off.
  stack.method_options_json = R"({"methods": "seqslam,hands"})";
  tracking::StepTrackerOptions track;
  matching::ImputeBlocksFromFeatures(stack, &track);
  EXPECT_EQ(track.emission.impute_blocks,
            (std::vector<int>{seqslam_dim, kSlotDim, kSlotDim, kPairDim}));
  track.emission.impute_blocks = {seqslam_dim, 134};
  matching::ImputeBlocksFromFeatures(stack, &track);
  EXPECT_EQ(track.emission.impute_blocks, (std::vector<int>{seqslam_dim, 134}));
  tracking::StepTrackerOptions off;
  off.emission.impute_from_features = false;
  matching::ImputeBlocksFromFeatures(stack, &off);
  EXPECT_TRUE(off.emission.impute_blocks.empty());
}

}  // namespace
}  // namespace artis::hands
