#include "artis/hands/hand_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "artis/deep/cnn_features.h"
#include "artis/hands/palm_decoding.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::hands {
namespace {

namespace fs = std::filesystem;
constexpr float kPi = 3.14159265358979323846f;

bool ModelsPresent(const HandTrackerOptions& o) {
  try {
    ResolveHandModelPath(o.palm_model);
    ResolveHandModelPath(o.landmark_model);
    return true;
  } catch (const IoError&) {
    return false;
  }
}

#define REQUIRE_MODELS(options)                                \
  if (!ModelsPresent(options))                                 \
  GTEST_SKIP() << "hand models absent in " << deep::ModelDir() \
               << "; run scripts/export_hand_models.py"

// Reads frame `index` (0-based) of a video.
cv::Mat ReadFrame(const std::string& path, int index) {
  auto source = io::VideoSource::Open(path);
  cv::Mat frame;
  for (int i = 0; i <= index; ++i) {
    if (!source->Read(&frame)) return {};
  }
  return frame.clone();
}

TEST(PalmAnchors, MediaPipeLayout) {
  const std::vector<Anchor> a = GenerateSsdAnchors(SsdAnchorOptions{});
  ASSERT_EQ(a.size(), 2016u);  // 24*24*2 + 12*12*6
  EXPECT_FLOAT_EQ(a[0].x_center, 0.5f / 24);
  EXPECT_FLOAT_EQ(a[1].x_center, 0.5f / 24);  // two anchors a cell
  EXPECT_FLOAT_EQ(a[2].x_center, 1.5f / 24);
  EXPECT_FLOAT_EQ(a[48].y_center, 1.5f / 24);  // second row
  EXPECT_FLOAT_EQ(a[1152].x_center, 0.5f / 12);
  EXPECT_FLOAT_EQ(a[1157].x_center, 0.5f / 12);  // six a cell
  EXPECT_FLOAT_EQ(a[1158].x_center, 1.5f / 12);
  EXPECT_FLOAT_EQ(a[2015].x_center, 11.5f / 12);
  EXPECT_FLOAT_EQ(a[2015].y_center, 11.5f / 12);
  EXPECT_FLOAT_EQ(a[2015].w, 1.0f);
}

TEST(PalmDecoding, BoxesKeypointsAndScore) {
  std::vector<Anchor> anchors(2);
  anchors[0] = {0.25f, 0.5f, 1, 1};
  anchors[1] = {0.75f, 0.5f, 1, 1};
  std::vector<float> reg(2 * 18, 0.0f);
  reg[0] = 19.2f;                         // x offset 0.1
  reg[1] = -9.6f;                         // y offset -0.05
  reg[2] = 38.4f;                         // w 0.2
  reg[3] = 57.6f;                         // h 0.3
  reg[4] = 9.6f;                          // keypoint 0 x offset 0.05
  const float logits[2] = {2.0f, -3.0f};  // sigmoid 0.881, 0.047
  const auto d = DecodePalmDetections(reg.data(), logits, anchors, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].score, 1 / (1 + std::exp(-2.0f)), 1e-6);
  EXPECT_NEAR(d[0].xmin, 0.35f - 0.1f, 1e-6);
  EXPECT_NEAR(d[0].ymin, 0.45f - 0.15f, 1e-6);
  EXPECT_NEAR(d[0].width, 0.2f, 1e-6);
  EXPECT_NEAR(d[0].height, 0.3f, 1e-6);
  EXPECT_NEAR(d[0].keypoints[0], 0.3f, 1e-6);
  EXPECT_NEAR(d[0].keypoints[1], 0.5f, 1e-6);
}

TEST(PalmDecoding, WeightedNmsAveragesACluster) {
  PalmDetection a, b, c;
  a.xmin = 0.0f, a.ymin = 0.0f, a.width = 1.0f, a.height = 1.0f, a.score = 0.9f;
  b.xmin = 0.1f, b.ymin = 0.0f, b.width = 1.0f, b.height = 1.0f, b.score = 0.6f;
  c.xmin = 5.0f, c.ymin = 5.0f, c.width = 1.0f, c.height = 1.0f, c.score = 0.7f;
  a.keypoints[0] = 1.0f;
  b.keypoints[0] = 2.0f;
  // IoU(a, b) = 0.9 / 1.1 > 0.3: one cluster; c alone.
  const auto out = WeightedNonMaxSuppression({b, c, a}, 0.3f);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0].score, 0.9f);
  EXPECT_NEAR(out[0].xmin, 0.6f * 0.1f / 1.5f, 1e-6);
  EXPECT_NEAR(out[0].width, 1.0f, 1e-6);
  EXPECT_NEAR(out[0].keypoints[0], (0.9f * 1 + 0.6f * 2) / 1.5f, 1e-6);
  EXPECT_FLOAT_EQ(out[1].score, 0.7f);
  EXPECT_FLOAT_EQ(out[1].xmin, 5.0f);
  EXPECT_EQ(WeightedNonMaxSuppression({a, b, c}, 0.3f, 1).size(), 1u);
}

TEST(HandRect, TransformShiftsAlongTheRotatedAxisAndSquares) {
  NormalizedRect r;
  r.x_center = 0.5f, r.y_center = 0.5f, r.width = 0.1f, r.height = 0.2f;
  NormalizedRect t = TransformRect(r, {100, 100}, 2.0f, -0.5f);
  EXPECT_NEAR(t.x_center, 0.5f, 1e-6);
  EXPECT_NEAR(t.y_center, 0.4f, 1e-6);  // up by half the height
  EXPECT_NEAR(t.width, 0.4f, 1e-6);     // long side 0.2, times 2
  EXPECT_NEAR(t.height, 0.4f, 1e-6);
  r.rotation = kPi / 2;  // hand pointing right: "up" is +x
  t = TransformRect(r, {100, 100}, 2.0f, -0.5f);
  EXPECT_NEAR(t.x_center, 0.6f, 1e-6);
  EXPECT_NEAR(t.y_center, 0.5f, 1e-6);
  // Non-square image: square in pixels.
  r.rotation = 0;
  t = TransformRect(r, {200, 100}, 1.0f, 0.0f);
  EXPECT_NEAR(t.width * 200, t.height * 100, 1e-4);
  EXPECT_NEAR(t.height * 100, 20.0f, 1e-4);
}

TEST(HandTrackerOptions, CheckNamesTheField) {
  HandTrackerOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.max_num_hands = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("max_num_hands"), std::string::npos) << why;
  o = {};
  o.min_detection_confidence = 1.5f;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("min_detection_confidence"), std::string::npos) << why;
  EXPECT_THROW(ResolveHandModelPath("no_such_hand_model.onnx"), IoError);
}

void WriteBlob(const std::string& path, const cv::Mat& blob) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(blob.ptr<float>()),
            static_cast<std::streamsize>(blob.total() * sizeof(float)));
}

std::vector<std::vector<double>> ReadRows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

// The C++ pipeline (cv::dnn on the converted ONNX) against MediaPipe's
// original .tflite models run by LiteRT, on the same input tensors, and the
// post-processing against an independent numpy version of MediaPipe's.
TEST(HandTracker, MatchesTheTfliteOriginals) {
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  for (const std::string landmark_model :
       {"hand_landmark_lite", "hand_landmark_full"}) {
    HandTrackerOptions options;
    options.landmark_model = landmark_model + ".onnx";
    REQUIRE_MODELS(options);
    const fs::path tflite = fs::path(deep::ModelDir()) / "hand_tflite" /
                            (landmark_model + ".tflite");
    if (!fs::exists(tflite)) GTEST_SKIP() << tflite << " absent";
    std::string python = test::SourcePath(".venv/bin/python");
    if (const char* env = std::getenv("ARTIS_PYTHON")) python = env;
    if (!fs::exists(python)) GTEST_SKIP() << "no Python at " << python;

    HandTracker tracker(options);
    const std::string dir = test::TempDir() + "/" + landmark_model;
    fs::create_directories(dir);
    struct Case {
      std::vector<PalmDetection> palms;
      std::vector<Hand> hands;
    };
    std::vector<Case> cases;
    int k = 0;
    for (int index : {38, 342, 418}) {
      const cv::Mat frame = ReadFrame(box, index);
      ASSERT_FALSE(frame.empty());
      Case c;
      cv::Mat input;
      c.palms = tracker.DetectPalms(frame, &input);
      ASSERT_FALSE(c.palms.empty()) << "no palm in box.mp4 frame " << index;
      WriteBlob(dir + "/palm_" + std::to_string(k) + ".bin", input);
      {
        // Letterbox of 640 x 480 in 192 x 192: 1/8 top and bottom.
        std::ofstream meta(dir + "/palm_" + std::to_string(k) + ".txt");
        const float v =
            (1.0f - static_cast<float>(frame.rows) / frame.cols) / 2;
        meta << "palm_detection_full 0 " << v << " 0 " << v << "\n";
      }
      // Crop from the palm, then the tracked crop from its landmarks.
      NormalizedRect rect = tracker.PalmToRect(c.palms[0], frame.size());
      for (int step = 0; step < 2; ++step) {
        Hand hand = tracker.Landmarks(frame, rect, &input);
        const std::string name = dir + "/lm_" + std::to_string(2 * k + step);
        WriteBlob(name + ".bin", input);
        std::ofstream meta(name + ".txt");
        meta.precision(9);
        meta << landmark_model << " " << rect.x_center << " " << rect.y_center
             << " " << rect.width << " " << rect.height << " " << rect.rotation
             << " " << frame.cols << " " << frame.rows << "\n";
        c.hands.push_back(hand);
        rect = tracker.LandmarksToRect(hand, frame.size());
      }
      cases.push_back(c);
      ++k;
    }
    const std::string cmd = "\"" + python + "\" \"" +
                            test::SourcePath("tests/hands/hands_reference.py") +
                            "\" \"" + deep::ModelDir() + "\" \"" + dir + "\"";
    const int rc = std::system(cmd.c_str());
    if (WIFEXITED(rc) && WEXITSTATUS(rc) == 77) {
      GTEST_SKIP() << "LiteRT not installed in " << python;
    }
    ASSERT_EQ(rc, 0) << cmd;
    for (int i = 0; i < k; ++i) {
      const auto ref = ReadRows(dir + "/palm_" + std::to_string(i) + ".ref");
      const auto& palms = cases[i].palms;
      ASSERT_EQ(ref.size(), palms.size()) << "case " << i;
      for (size_t d = 0; d < palms.size(); ++d) {
        ASSERT_EQ(ref[d].size(), 19u);
        EXPECT_NEAR(palms[d].score, ref[d][0], 1e-4);
        EXPECT_NEAR(palms[d].xmin, ref[d][1], 2e-5);
        EXPECT_NEAR(palms[d].ymin, ref[d][2], 2e-5);
        EXPECT_NEAR(palms[d].width, ref[d][3], 2e-5);
        EXPECT_NEAR(palms[d].height, ref[d][4], 2e-5);
        for (int j = 0; j < 14; ++j) {
          EXPECT_NEAR(palms[d].keypoints[j], ref[d][5 + j], 2e-5);
        }
      }
      for (int step = 0; step < 2; ++step) {
        const auto lm =
            ReadRows(dir + "/lm_" + std::to_string(2 * i + step) + ".ref");
        ASSERT_EQ(lm.size(), 22u);
        const Hand& hand = cases[i].hands[step];
        EXPECT_NEAR(hand.presence, lm[0][0], 1e-4);
        EXPECT_NEAR(hand.handedness, lm[0][1], 1e-4);
        for (int j = 0; j < 21; ++j) {
          // Pixels of a 640 x 480 frame.
          EXPECT_NEAR(hand.landmarks[j].x, lm[1 + j][0], 0.02) << j;
          EXPECT_NEAR(hand.landmarks[j].y, lm[1 + j][1], 0.02) << j;
          EXPECT_NEAR(hand.landmarks[j].z, lm[1 + j][2], 0.02) << j;
        }
      }
    }
  }
}

// box.mp4: one hand holding a box, the arm from the left edge of the frame.
TEST(HandTracker, FindsTheHandInARealClip) {
  ARTIS_REQUIRE_SHARED(box, "data/video-samples/box.mp4");
  HandTrackerOptions options;
  REQUIRE_MODELS(options);
  HandTracker tracker(options);
  auto source = io::VideoSource::Open(box);
  cv::Mat frame;
  int index = 0;
  std::vector<Hand> at38;
  while (index <= 40 && source->Read(&frame)) {
    const auto hands = tracker.Track(frame);
    if (index == 38) at38 = hands;
    ++index;
  }
  ASSERT_EQ(at38.size(), 1u);
  // TrackVideo gives the same hands frame by frame.
  io::VideoSourceOptions range;
  range.end_frame = 39;
  auto again = io::VideoSource::Open(box, range);
  const auto all = TrackVideo(again.get(), options);
  ASSERT_EQ(all.size(), 39u);
  ASSERT_EQ(all[38].size(), 1u);
  EXPECT_EQ(all[38][0].landmarks[5].x, at38[0].landmarks[5].x);
  const Hand& h = at38[0];
  EXPECT_GT(h.presence, 0.5f);
  // Wrist near the top-left, fingers to the right (hand-read from the frame).
  EXPECT_NEAR(h.landmarks[0].x, 280, 40);
  EXPECT_NEAR(h.landmarks[0].y, 70, 40);
  EXPECT_GT(h.landmarks[12].x, h.landmarks[0].x);
}

}  // namespace
}  // namespace artis::hands
