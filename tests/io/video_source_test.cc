#include "artis/io/video_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::io {
namespace {
namespace fs = std::filesystem;

// Frame k shows the number k as a grey level band so that frames can be
// identified after lossy encoding.
cv::Mat MakeFrame(int k, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(20, 20, 20));
  const int x = (k * 7) % (size.width - 16);
  cv::rectangle(img,
                cv::Rect(x, 4, 16, size.height - 8),
                cv::Scalar(230, 230, 230),
                cv::FILLED);
  return img;
}

int BandPosition(const cv::Mat& frame) {
  cv::Mat gray;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = frame;
  }
  cv::Mat col;
  cv::reduce(gray, col, 0, cv::REDUCE_AVG, CV_32F);
  int first = -1;
  for (int x = 0; x < col.cols; ++x) {
    if (col.at<float>(0, x) > 128) {
      first = x;
      break;
    }
  }
  return first;
}

std::string WriteVideo(const std::string& path,
                       int frames,
                       cv::Size size = {160, 96}) {
  cv::VideoWriter w(path,
                    cv::CAP_FFMPEG,
                    cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                    25.0,
                    size);
  EXPECT_TRUE(w.isOpened()) << path;
  for (int k = 0; k < frames; ++k) w.write(MakeFrame(k, size));
  w.release();
  return path;
}

TEST(NaturalLess, OrdersDigitRunsNumerically) {
  EXPECT_TRUE(NaturalLess("img2.png", "img10.png"));
  EXPECT_FALSE(NaturalLess("img10.png", "img2.png"));
  EXPECT_TRUE(NaturalLess("a", "b"));
  EXPECT_TRUE(NaturalLess("img", "img1"));
  EXPECT_TRUE(NaturalLess("run9_x", "run10_a"));
  EXPECT_FALSE(NaturalLess("same", "same"));
  EXPECT_TRUE(NaturalLess("f99999999999999999999",
                          "f100000000000000000000"));  // no overflow
}

TEST(VideoSourceOptions, ChecksNameTheField) {
  VideoSourceOptions o;
  EXPECT_TRUE(o.Check());
  o.stride = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why, "stride = 0 must be >= 1");
  o = VideoSourceOptions();
  o.start_frame = 5;
  o.end_frame = 5;
  EXPECT_FALSE(o.Check());
  o.width = -1;
  EXPECT_THROW(VideoSource::Open("whatever.mp4", o), std::invalid_argument);
}

TEST(VideoSource, ReadsAVideoFileFrameByFrame) {
  const std::string path = WriteVideo(test::TempDir() + "/v.mp4", 30);
  auto src = VideoSource::Open(path);
  EXPECT_EQ(src->frame_count(), 30);
  EXPECT_NEAR(src->fps(), 25.0, 1e-6);
  EXPECT_EQ(src->native_size(), cv::Size(160, 96));
  EXPECT_EQ(src->frame_size(), cv::Size(160, 96));
  cv::Mat f;
  int n = 0;
  while (src->Read(&f)) {
    EXPECT_EQ(src->index(), n);
    EXPECT_EQ(f.type(), CV_8UC3);
    EXPECT_NEAR(BandPosition(f), (n * 7) % 144, 2) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, 30);
  EXPECT_FALSE(src->Read(&f));
}

TEST(VideoSource, RangeStrideResizeGray) {
  const std::string path = WriteVideo(test::TempDir() + "/v.mp4", 30);
  VideoSourceOptions o;
  o.start_frame = 3;
  o.end_frame = 20;
  o.stride = 4;
  o.width = 80;  // height follows the aspect ratio
  o.grayscale = true;
  auto src = VideoSource::Open(path, o);
  EXPECT_EQ(src->frame_count(), 5);  // 3, 7, 11, 15, 19
  EXPECT_EQ(src->frame_size(), cv::Size(80, 48));
  std::vector<int> indices;
  cv::Mat f;
  while (src->Read(&f)) {
    indices.push_back(src->index());
    EXPECT_EQ(f.type(), CV_8UC1);
    EXPECT_EQ(f.size(), cv::Size(80, 48));
    EXPECT_NEAR(BandPosition(f) * 2, (src->index() * 7) % 144, 3);
  }
  EXPECT_EQ(indices, (std::vector<int>{3, 7, 11, 15, 19}));
}

TEST(VideoSource, ImageFolderInNaturalOrder) {
  const std::string dir = test::TempDir();
  for (int k : {10, 2, 1, 33}) {
    cv::imwrite(dir + "/img" + std::to_string(k) + ".png",
                MakeFrame(k, {64, 32}));
  }
  std::ofstream(dir + "/notes.txt") << "not an image";
  auto src = VideoSource::Open(dir);
  EXPECT_EQ(src->frame_count(), 4);
  std::vector<int> bands;
  cv::Mat f;
  while (src->Read(&f)) bands.push_back(BandPosition(f));
  EXPECT_EQ(bands, (std::vector<int>{7, 14, (10 * 7) % 48, (33 * 7) % 48}));
}

TEST(VideoSource, ClipListPlaysBackToBack) {
  const std::string dir = test::TempDir();
  WriteVideo(dir + "/a.mp4", 5);
  WriteVideo(dir + "/b.mp4", 7);
  std::ofstream(dir + "/task.txt") << "# two clips\na.mp4\nb.mp4\n";
  for (const auto& src : {VideoSource::Open(dir + "/task.txt"),
                          VideoSource::Open(std::vector<std::string>{
                              dir + "/a.mp4", dir + "/b.mp4"})}) {
    EXPECT_EQ(src->frame_count(), 12);
    cv::Mat f;
    int n = 0;
    std::vector<int> bands;
    while (src->Read(&f)) {
      bands.push_back(BandPosition(f));
      ++n;
    }
    ASSERT_EQ(n, 12);
    EXPECT_NEAR(bands[5], 0, 2);  // second clip starts again at frame 0
    EXPECT_NEAR(bands[6], 7, 2);
  }
  std::ofstream(dir + "/bad.txt") << "a.mp4\nmissing.mp4\n";
  try {
    VideoSource::Open(dir + "/bad.txt");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos)
        << e.what();
  }
}

// Regression (issue 14): a list naming itself recursed until the stack
// overflowed (SIGSEGV).
TEST(VideoSource, ClipListCyclesAreIoErrorsNamingTheList) {
  const std::string dir = test::TempDir();
  WriteVideo(dir + "/a.mp4", 3);
  std::ofstream(dir + "/self.txt") << "a.mp4\nself.txt\n";
  std::ofstream(dir + "/one.txt") << "a.mp4\ntwo.txt\n";
  std::ofstream(dir + "/two.txt") << "./one.txt\n";
  for (const std::string list : {"self.txt", "one.txt", "two.txt"}) {
    try {
      VideoSource::Open(dir + "/" + list);
      FAIL() << list;
    } catch (const IoError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("names itself"), std::string::npos) << what;
      EXPECT_NE(what.find(list), std::string::npos) << what;
    }
  }
  // Deep but acyclic nesting up to the limit is fine; one more level is not.
  std::ofstream(dir + "/l0.txt") << "a.mp4\n";
  for (int k = 1; k <= kMaxClipListDepth; ++k) {
    std::ofstream(dir + "/l" + std::to_string(k) + ".txt")
        << "l" << (k - 1) << ".txt\n";
  }
  EXPECT_EQ(VideoSource::Open(dir + "/l" +
                              std::to_string(kMaxClipListDepth - 1) + ".txt")
                ->frame_count(),
            3);
  try {
    VideoSource::Open(dir + "/l" + std::to_string(kMaxClipListDepth) + ".txt");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper"), std::string::npos)
        << e.what();
  }
  // The same clip twice (not a cycle) stays allowed.
  std::ofstream(dir + "/twice.txt") << "one_clip.txt\none_clip.txt\n";
  std::ofstream(dir + "/one_clip.txt") << "a.mp4\n";
  EXPECT_EQ(VideoSource::Open(dir + "/twice.txt")->frame_count(), 6);
}

void ExpectIoErrorNaming(const std::string& spec,
                         const std::string& must_contain) {
  try {
    auto src = VideoSource::Open(spec);
    cv::Mat f;
    while (src->Read(&f)) {
    }
    FAIL() << "no error for " << spec;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos)
        << e.what();
  }
}

TEST(VideoSource, BadInputsGiveIoErrorsNamingThePath) {
  const std::string dir = test::TempDir();
  ExpectIoErrorNaming(dir + "/missing.mp4", "missing.mp4");
  std::ofstream(dir + "/empty.mp4").close();
  ExpectIoErrorNaming(dir + "/empty.mp4", "empty.mp4");
  std::ofstream(dir + "/garbage.avi") << std::string(5000, 'x');
  ExpectIoErrorNaming(dir + "/garbage.avi", "garbage.avi");
  fs::create_directories(dir + "/noimages");
  std::ofstream(dir + "/noimages/readme.md") << "#";
  ExpectIoErrorNaming(dir + "/noimages", "noimages");
  fs::create_directories(dir + "/badimage");
  std::ofstream(dir + "/badimage/0.png") << "not a png";
  ExpectIoErrorNaming(dir + "/badimage", "0.png");
}

TEST(VideoSource, TruncatedVideoIsDetected) {
  const std::string dir = test::TempDir();
  // AVI with MJPG declares its frame count in the header; cut it in half.
  const std::string full = dir + "/full.avi";
  {
    cv::VideoWriter w(full,
                      cv::CAP_FFMPEG,
                      cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                      25.0,
                      cv::Size(160, 96));
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 60; ++k) w.write(MakeFrame(k, {160, 96}));
  }
  const auto size = fs::file_size(full);
  const std::string cut = dir + "/cut.avi";
  {
    std::ifstream in(full, std::ios::binary);
    std::string bytes(size / 2, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  ExpectIoErrorNaming(cut, "cut.avi");
  // Opting in reads what is there.
  VideoSourceOptions o;
  o.allow_truncated = true;
  auto src = VideoSource::Open(cut, o);
  cv::Mat f;
  int n = 0;
  while (src->Read(&f)) ++n;
  EXPECT_GT(n, 10);
  EXPECT_LT(n, 60);
}

// Megamind_bugy.avi has a damaged index (no packet flagged as a key frame,
// 88 empty "not coded" packets) but every frame decodes sequentially, as with
// the ffmpeg command line: VideoSource must read all 270 frames without
// seeking, and a truncated copy must be reported.
TEST(VideoSource, DamagedSampleVideo) {
  ARTIS_REQUIRE_SHARED(path, "data/video-samples/Megamind_bugy.avi");
  VideoSourceOptions o;
  o.start_frame = 100;  // skipping must not seek
  auto src = VideoSource::Open(path, o);
  EXPECT_EQ(src->frame_count(), 170);
  cv::Mat f;
  int n = 0;
  while (src->Read(&f)) {
    ASSERT_EQ(f.size(), cv::Size(720, 528));
    ++n;
  }
  EXPECT_EQ(n, 170);
  const std::string cut = test::TempDir() + "/Megamind_cut.avi";
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(fs::file_size(path) / 3, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  ExpectIoErrorNaming(cut, "Megamind_cut.avi");
}

TEST(VideoSource, RealGestureClip) {
  ARTIS_REQUIRE_SHARED(path, "data/gestures/PS7A1P1T1.avi");
  auto src = VideoSource::Open(path);
  EXPECT_EQ(src->native_size(), cv::Size(640, 480));
  EXPECT_NEAR(src->fps(), 29.97, 0.01);
  cv::Mat f;
  int n = 0;
  while (src->Read(&f)) ++n;
  EXPECT_EQ(n, src->frame_count());
  EXPECT_GE(n, 61);
}

}  // namespace
}  // namespace artis::io
