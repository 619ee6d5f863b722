#include "artis/hands/hand_crop_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::hands {
namespace {

bool ModelsPresent() {
  try {
    ResolveHandModelPath("palm_detection_full.onnx");
    ResolveHandModelPath("hand_landmark_lite.onnx");
    deep::ResolveModelPath("efficientnet_lite0.onnx");
    return true;
  } catch (const IoError&) {
    return false;
  }
}

#define REQUIRE_MODELS()                                              \
  if (!ModelsPresent())                                               \
  GTEST_SKIP() << "hand or CNN models absent in " << deep::ModelDir() \
               << "; run scripts/export_hand_models.py / export_models.py"

cv::Mat ReadFrame(const std::string& path, int index) {
  auto source = io::VideoSource::Open(path);
  cv::Mat frame;
  for (int i = 0; i <= index; ++i) {
    if (!source->Read(&frame)) return {};
  }
  return frame.clone();
}

Hand MakeHand(cv::RotatedRect crop, bool right) {
  Hand h;
  h.crop = crop;
  h.right = right;
  h.handedness = right ? 0.9f : 0.1f;
  h.presence = 1.0f;
  return h;
}

TEST(PalmTiles, GridWorkedByHand) {
  // 320 x 240, 2 x 2, overlap 0.25: tiles of 1.25 / 2 = 0.625 of the frame
  // (200 x 150), flush with the edges: x in {0, 120}, y in {0, 90}.
  const auto t = PalmTiles(cv::Size(320, 240), 2, 0.25f);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], cv::Rect2f(0, 0, 200, 150));
  EXPECT_EQ(t[1], cv::Rect2f(120, 0, 200, 150));
  EXPECT_EQ(t[2], cv::Rect2f(0, 90, 200, 150));
  EXPECT_EQ(t[3], cv::Rect2f(120, 90, 200, 150));
  // 3 x 3: 320 * 1.25 / 3 = 133.33 wide, x = 0, 93.33, 186.67.
  const auto u = PalmTiles(cv::Size(320, 240), 3, 0.25f);
  ASSERT_EQ(u.size(), 9u);
  EXPECT_NEAR(u[1].x, 93.333f, 1e-3f);
  EXPECT_NEAR(u[2].x + u[2].width, 320.0f, 1e-3f);
  EXPECT_NEAR(u[8].y + u[8].height, 240.0f, 1e-3f);
  EXPECT_NEAR(u[4].width, 133.333f, 1e-3f);
  // One tile: the whole frame.
  const auto w = PalmTiles(cv::Size(320, 240), 1, 0.25f);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], cv::Rect2f(0, 0, 320, 240));
  HandTrackerOptions o;
  o.palm_tiles = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("palm_tiles"), std::string::npos) << why;
  o.palm_tiles = 2;
  o.palm_tile_overlap = 1.0f;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("palm_tile_overlap"), std::string::npos) << why;
}

TEST(PalmTiles, RegionDetectionMapsBackToTheFrame) {
  REQUIRE_MODELS();
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  const cv::Mat frame = ReadFrame(box, 38);
  ASSERT_FALSE(frame.empty());
  HandTracker tracker;
  const auto whole = tracker.DetectPalms(frame);
  ASSERT_GE(whole.size(), 1u);
  // The whole frame as a region, then the NMS: the default path.
  const cv::Rect2f all(0, 0, frame.cols, frame.rows);
  const auto region =
      WeightedNonMaxSuppression(tracker.DetectPalmsInRegion(frame, all), 0.3f);
  ASSERT_EQ(region.size(), whole.size());
  for (size_t k = 0; k < whole.size(); ++k) {
    EXPECT_FLOAT_EQ(region[k].score, whole[k].score);
    EXPECT_NEAR(region[k].xmin, whole[k].xmin, 1e-6f);
    EXPECT_NEAR(region[k].ymin, whole[k].ymin, 1e-6f);
    EXPECT_NEAR(region[k].width, whole[k].width, 1e-6f);
    EXPECT_NEAR(region[k].keypoints[5], whole[k].keypoints[5], 1e-6f);
  }
  // The frame pasted at (100, 50) into a black canvas twice its size: the
  // palm detector on that region sees the very tensor of the whole frame
  // (the letterbox border is black in both), so its detections are the whole
  // frame's, mapped to the canvas: x' = (100 + x w) / 2w, y' = (50 + y h) / 2h.
  cv::Mat canvas(frame.rows * 2, frame.cols * 2, frame.type(), cv::Scalar(0));
  frame.copyTo(canvas(cv::Rect(100, 50, frame.cols, frame.rows)));
  const auto pasted = WeightedNonMaxSuppression(
      tracker.DetectPalmsInRegion(canvas,
                                  cv::Rect2f(100, 50, frame.cols, frame.rows)),
      0.3f);
  ASSERT_EQ(pasted.size(), whole.size());
  const float w = frame.cols, h = frame.rows;
  for (size_t k = 0; k < whole.size(); ++k) {
    EXPECT_NEAR(pasted[k].score, whole[k].score, 1e-5f);
    EXPECT_NEAR(pasted[k].xmin, (100 + whole[k].xmin * w) / (2 * w), 1e-5f);
    EXPECT_NEAR(pasted[k].ymin, (50 + whole[k].ymin * h) / (2 * h), 1e-5f);
    EXPECT_NEAR(pasted[k].width, whole[k].width / 2, 1e-5f);
    EXPECT_NEAR(pasted[k].height, whole[k].height / 2, 1e-5f);
    for (int j = 0; j < 7; ++j) {
      EXPECT_NEAR(pasted[k].keypoints[2 * j],
                  (100 + whole[k].keypoints[2 * j] * w) / (2 * w),
                  1e-5f);
      EXPECT_NEAR(pasted[k].keypoints[2 * j + 1],
                  (50 + whole[k].keypoints[2 * j + 1] * h) / (2 * h),
                  1e-5f);
    }
  }
  const PalmDetection& p = whole[0];
  auto nearest = [&](const std::vector<PalmDetection>& dets) {
    const PalmDetection* best = nullptr;
    float best_d = 1e9f;
    for (const PalmDetection& d : dets) {
      const float dx = d.xmin + d.width / 2 - (p.xmin + p.width / 2);
      const float dy = d.ymin + d.height / 2 - (p.ymin + p.height / 2);
      if (dx * dx + dy * dy < best_d) {
        best_d = dx * dx + dy * dy;
        best = &d;
      }
    }
    return best;
  };
  // palm_tiles 2: the whole frame's and the tiles' detections merged; the
  // palm is still there, and nothing is lost (at least the whole frame's).
  HandTrackerOptions tiled;
  tiled.palm_tiles = 2;
  HandTracker t2(tiled);
  const auto merged = t2.DetectPalms(frame);
  const PalmDetection* m = nearest(merged);
  ASSERT_NE(m, nullptr);
  // (the tiles' boxes of the same palm are averaged in: within 5 %).
  EXPECT_NEAR(m->xmin + m->width / 2, p.xmin + p.width / 2, 0.05f);
  EXPECT_NEAR(m->ymin + m->height / 2, p.ymin + p.height / 2, 0.05f);
}

TEST(HandCrop, SquareCropWorkedByHand) {
  const cv::Size frame(320, 240);
  // A 40 x 20 box at (100, 50): side max(40, 0.25 * 240 = 60) = 60 about
  // the centre (120, 60): (90, 30).
  EXPECT_EQ(SquareCrop(cv::Rect(100, 50, 40, 20), frame, 0.25f),
            cv::Rect(90, 30, 60, 60));
  // No minimum: the long side, 40.
  EXPECT_EQ(SquareCrop(cv::Rect(100, 50, 40, 20), frame, 0.0f),
            cv::Rect(100, 40, 40, 40));
  // At the top-right corner: shifted inside (x 315 - 30 -> 260, y -> 0).
  EXPECT_EQ(SquareCrop(cv::Rect(300, 0, 30, 10), frame, 0.25f),
            cv::Rect(260, 0, 60, 60));
  // Larger than the frame's height: the shorter side, 240, centred in x.
  EXPECT_EQ(SquareCrop(cv::Rect(10, 10, 300, 200), frame, 0.25f),
            cv::Rect(40, 0, 240, 240));
  EXPECT_TRUE(SquareCrop(cv::Rect(), frame, 0.25f).empty());
}

TEST(HandCrop, UnionOfTheHandBoxes) {
  const cv::Size frame(320, 240);
  // Axis-aligned crops: HandBox = the crop itself.
  const Hand a = MakeHand(
      cv::RotatedRect(cv::Point2f(100, 100), cv::Size2f(40, 40), 0), false);
  const Hand b = MakeHand(
      cv::RotatedRect(cv::Point2f(170, 120), cv::Size2f(20, 60), 0), true);
  EXPECT_EQ(HandsUnionBox({a}, frame, 1.0f), cv::Rect(80, 80, 40, 40));
  EXPECT_EQ(HandsUnionBox({a, b}, frame, 1.0f), cv::Rect(80, 80, 100, 70));
  // Scaled 1.5 about each centre: a -> 60 x 60 at (70, 70).
  EXPECT_EQ(HandsUnionBox({a}, frame, 1.5f), cv::Rect(70, 70, 60, 60));
  EXPECT_TRUE(HandsUnionBox({}, frame, 1.0f).empty());
}

TEST(HandCrop, MotionBoxOfAMovedSquare) {
  // A 20 x 10 bright block moves 10 px right: the pixels that changed are
  // x 30..39 (left, uncovered) and 50..59 (right, newly covered), y 40..49.
  cv::Mat a(100, 160, CV_8UC1, cv::Scalar(50));
  cv::Mat b = a.clone();
  a(cv::Rect(30, 40, 20, 10)).setTo(200);
  b(cv::Rect(40, 40, 20, 10)).setTo(200);
  EXPECT_EQ(MotionBox(a, b, 15, 0.002f, 0.0f), cv::Rect(30, 40, 30, 10));
  // 200 moving pixels of 16000 = 1.25 %: below a 2 % minimum -> empty.
  EXPECT_TRUE(MotionBox(a, b, 15, 0.02f, 0.0f).empty());
  // A difference below the threshold does not move.
  cv::Mat c = a.clone();
  c(cv::Rect(0, 0, 160, 100)) += 10;
  EXPECT_TRUE(MotionBox(a, c, 15, 0.0f, 0.0f).empty());
  EXPECT_TRUE(MotionBox(cv::Mat(), b, 15, 0.0f, 0.0f).empty());
}

TEST(HandCrop, SelectorHoldsThenFollowsMotionThenTheFrame) {
  HandCropOptions o;
  o.hold_frames = 2;
  o.motion_width = 160;
  HandCropSelector s(o);
  const cv::Size frame(320, 240);
  auto gray_with_block = [&](int x) {
    cv::Mat f(240, 320, CV_8UC3, cv::Scalar::all(50));
    f(cv::Rect(x, 100, 40, 40)).setTo(cv::Scalar::all(220));
    cv::Mat g;
    s.Prepare(f, &g);
    return g;
  };
  ASSERT_EQ(gray_with_block(0).size(), cv::Size(160, 120));
  const Hand a = MakeHand(
      cv::RotatedRect(cv::Point2f(100, 100), cv::Size2f(80, 80), 0), false);
  HandCropSource src;
  // Frame 0: a hand -> its box (80 x 80 at (60, 60), squared: the same).
  EXPECT_EQ(s.Next({a}, frame, gray_with_block(0), &src),
            cv::Rect(60, 60, 80, 80));
  EXPECT_EQ(src, HandCropSource::kHands);
  // Frames 1, 2: no hand -> held.
  EXPECT_EQ(s.Next({}, frame, gray_with_block(0), &src),
            cv::Rect(60, 60, 80, 80));
  EXPECT_EQ(src, HandCropSource::kHeld);
  EXPECT_EQ(s.Next({}, frame, gray_with_block(20), &src),
            cv::Rect(60, 60, 80, 80));
  EXPECT_EQ(src, HandCropSource::kHeld);
  // Frame 3: the block moved from x 20 to 40 (frame pixels): changed x
  // 20..39 and 60..79, y 100..139 -> box (20, 100, 60, 40) at full size
  // (quantiles 0.05 / 0.95 trim it by about 5 %), square of side 60.
  const cv::Rect m = s.Next({}, frame, gray_with_block(40), &src);
  EXPECT_EQ(src, HandCropSource::kMotion);
  EXPECT_EQ(m.width, m.height);
  EXPECT_NEAR(m.x + m.width / 2.0, 50, 4);
  EXPECT_NEAR(m.y + m.height / 2.0, 120, 4);
  EXPECT_NEAR(m.width, 60, 6);
  // Frame 4: nothing moved -> the whole frame.
  EXPECT_EQ(s.Next({}, frame, gray_with_block(40), &src),
            cv::Rect(0, 0, 320, 240));
  EXPECT_EQ(src, HandCropSource::kFrame);
  // Without the motion fallback: the whole frame at once after the hold.
  HandCropOptions nm = o;
  nm.motion_fallback = false;
  nm.hold_frames = 0;
  HandCropSelector t(nm);
  cv::Mat none;
  t.Prepare(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), &none);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(t.Next({}, frame, none, &src), cv::Rect(0, 0, 320, 240));
  EXPECT_EQ(src, HandCropSource::kFrame);
}

TEST(HandCrop, OptionsJson) {
  const HandCropOptions o = HandCropOptionsFromJson(
      R"({"palm_tiles": 3, "hold_frames": 5, "motion_fallback": false,
          "cnn": {"output_layer": "pool"}, "min_side": 0.5,
          "threads": 1, "cnn.threads": 2})");
  EXPECT_EQ(o.tracker.palm_tiles, 3);
  // The tracker's and the CNN's "threads" are two fields.
  EXPECT_EQ(o.tracker.threads, 1);
  EXPECT_EQ(o.cnn.threads, 2);
  EXPECT_EQ(o.hold_frames, 5);
  EXPECT_FALSE(o.motion_fallback);
  EXPECT_EQ(o.cnn.output_layer, "pool");
  EXPECT_FLOAT_EQ(o.min_side, 0.5f);
  const HandCropOptions back =
      HandCropOptionsFromJson(HandCropOptionsToJson(o));
  EXPECT_EQ(back.tracker.palm_tiles, 3);
  EXPECT_EQ(back.hold_frames, 5);
  EXPECT_FALSE(back.motion_fallback);
  EXPECT_EQ(back.cnn.output_layer, "pool");
  EXPECT_EQ(back.cnn.threads, 2);
  EXPECT_EQ(HandCropOptionsToJson(back), HandCropOptionsToJson(o));
  // An unknown key names the options and the nearest key.
  try {
    HandCropOptionsFromJson(R"({"hold_frame": 1})");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cnn_hands options"), std::string::npos) << what;
    EXPECT_NE(what.find("'hold_frames'"), std::string::npos) << what;
  }
  // The CNN's keys live under "cnn" (a flat one is unknown).
  EXPECT_THROW(HandCropOptionsFromJson(R"({"output_layer": "pool"})"),
               std::invalid_argument);
  EXPECT_THROW(HandCropOptionsFromJson(R"({"no_such_key": 1})"),
               std::invalid_argument);
  EXPECT_THROW(HandCropOptionsFromJson(R"({"hold_frames": -1})"),
               std::invalid_argument);
  EXPECT_THROW(HandCropOptionsFromJson(R"({"motion_fallback": 1})"),
               std::invalid_argument);
  EXPECT_THROW(HandCropOptionsFromJson(R"({"palm_tiles": 0})"),
               std::invalid_argument);
}

TEST(HandCrop, RegisteredMethodOnAClip) {
  REQUIRE_MODELS();
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  RegisterHandFrameFeatures();  // registers cnn_hands too
  features::ExtractorOptions options;
  options.method = "cnn_hands";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  EXPECT_EQ(extractor->method(), "cnn_hands");
  ASSERT_EQ(extractor->dim(), 3 + 1280);
  features::ExtractorOptions pose_options;
  pose_options.method = "hands";
  auto pose = features::FrameFeatureExtractor::Create(pose_options);
  // The CNN of the hands' crop at frame 38, computed by hand from the
  // tracker's hands.
  HandTracker tracker;
  deep::CnnFeatureExtractor cnn;
  auto source = io::VideoSource::Open(box);
  cv::Mat frame;
  for (int i = 0; i <= 38 && source->Read(&frame); ++i) {
    const Eigen::RowVectorXf d = extractor->Push(frame);
    const Eigen::RowVectorXf p = pose->Push(frame);
    const std::vector<Hand> hands = tracker.Track(frame);
    // Slot flags as the "hands" method's.
    ASSERT_EQ(d[0], p[0]) << "frame " << i;
    ASSERT_EQ(d[1], p[kSlotDim]) << "frame " << i;
    if (i != 38) continue;
    ASSERT_EQ(hands.size(), 1u);
    EXPECT_EQ(d[2], 0.0f);  // from the hands
    const cv::Rect crop = SquareCrop(
        HandsUnionBox(hands, frame.size(), 1.0f), frame.size(), 0.25f);
    // The crop holds the wrist (about (280, 70), FindsTheHandInARealClip).
    EXPECT_TRUE(crop.contains(cv::Point(280, 70))) << crop;
    std::vector<float> expect(cnn.dim());
    cnn.Extract(frame(crop).clone(), expect.data());
    for (int k = 0; k < cnn.dim(); ++k)
      ASSERT_NEAR(d[3 + k], expect[k], 1e-4f) << k;
    // Not the whole frame's CNN feature.
    std::vector<float> whole(cnn.dim());
    cnn.Extract(frame, whole.data());
    double diff = 0;
    for (int k = 0; k < cnn.dim(); ++k) diff += std::abs(whole[k] - d[3 + k]);
    EXPECT_GT(diff, 1.0);
  }
}

// descriptor_flags false leaves the three flag values out: on the same clip
// frames the descriptor is the default descriptor's last CNN-dim values (the
// crop's CNN feature), the tracker and the crop choice unchanged.
TEST(HandCrop, WithoutFlagsIsTheDefaultsCnnPart) {
  REQUIRE_MODELS();
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  RegisterHandFrameFeatures();
  features::ExtractorOptions with;
  with.method = "cnn_hands";
  features::ExtractorOptions without = with;
  without.method_options_json = R"({"descriptor_flags": false})";
  auto a = features::FrameFeatureExtractor::Create(with);
  auto b = features::FrameFeatureExtractor::Create(without);
  ASSERT_EQ(a->dim(), 3 + 1280);
  ASSERT_EQ(b->dim(), 1280);
  EXPECT_EQ(HandCropDimension(1280, false), 1280);
  EXPECT_EQ(HandCropDimension(1280), 3 + 1280);
  // The option is in the stored options and round-trips.
  EXPECT_NE(b->OptionsJson().find("\"descriptor_flags\":false"),
            std::string::npos)
      << b->OptionsJson();
  EXPECT_FALSE(HandCropOptionsFromJson(b->OptionsJson()).descriptor_flags);
  EXPECT_TRUE(HandCropOptions().descriptor_flags);
  EXPECT_THROW(HandCropOptionsFromJson(R"({"descriptor_flags": 0})"),
               std::invalid_argument);
  auto source = io::VideoSource::Open(box);
  cv::Mat frame;
  int with_hand = 0;
  for (int i = 0; i <= 38 && source->Read(&frame); ++i) {
    const Eigen::RowVectorXf d = a->Push(frame);
    const Eigen::RowVectorXf e = b->Push(frame);
    ASSERT_EQ(e.size(), 1280);
    with_hand += d[0] + d[1] > 0.0f ? 1 : 0;
    double norm = 0;
    for (int k = 0; k < 1280; ++k) {
      ASSERT_NEAR(e[k], d[3 + k], 1e-6f) << "frame " << i << " value " << k;
      norm += static_cast<double>(e[k]) * e[k];
    }
    EXPECT_GT(norm, 0.0) << "frame " << i;
  }
  // Frames with a hand (flags set) were among them: the flags were not all
  // zero, so leaving them out changed the layout, not only the dimension.
  EXPECT_GT(with_hand, 0);
}

// Both tracked methods share one Prepare/PushPrepared skeleton
// (tracked_frame_extractor.h): the frame and a side image, and a refusal that
// names the method when the layout is wrong.
TEST(HandCrop, TrackedMethodsShareThePreparedLayout) {
  REQUIRE_MODELS();
  RegisterHandFrameFeatures();
  const cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(40, 90, 160));
  for (const std::string method : {"cnn_hands", "hofmbh_hands"}) {
    features::ExtractorOptions options;
    options.method = method;
    auto extractor = features::FrameFeatureExtractor::Create(options);
    EXPECT_EQ(extractor->method(), method);
    features::PreparedFrame prepared;
    extractor->Prepare(frame, &prepared);
    ASSERT_EQ(prepared.images.size(), 2u) << method;
    EXPECT_EQ(prepared.input_size, frame.size()) << method;
    EXPECT_EQ(prepared.images[0].data, frame.data) << method;  // not a copy
    EXPECT_FALSE(prepared.images[1].empty()) << method;
    EXPECT_EQ(prepared.images[1].channels(), 1) << method;  // a gray image
    std::vector<float> out(extractor->dim());
    extractor->PushPrepared(prepared, out.data());
    prepared.images.resize(1);
    try {
      extractor->PushPrepared(prepared, out.data());
      ADD_FAILURE() << method << ": a one-image frame was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(method + ": prepared frame must "
                                                    "hold 2 images, got 1"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace artis::hands
