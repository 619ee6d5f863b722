#include "artis/features/feature_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::features {
namespace {
namespace fs = std::filesystem;

std::string WriteMovingSquareVideo(const std::string& path, int frames) {
  cv::VideoWriter w(path,
                    cv::CAP_FFMPEG,
                    cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                    25.0,
                    cv::Size(192, 108));
  EXPECT_TRUE(w.isOpened());
  for (int k = 0; k < frames; ++k) {
    cv::Mat img(108, 192, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::randu(img(cv::Rect(20 + 3 * k, 30, 40, 40)), 0, 255);
    w.write(img);
  }
  return path;
}

ExtractorOptions SeqslamOptions() {
  ExtractorOptions o;
  o.method = "seqslam";
  return o;
}

TEST(FeatureCache, ExtractsOnceThenReusesTheCache) {
  const std::string dir = test::TempDir();
  const std::string video = WriteMovingSquareVideo(dir + "/clip.avi", 12);
  FeatureCacheOptions cache;
  cache.cache_dir = dir + "/cache";
  cache.progress = false;
  bool from_cache = true;
  io::FeatureFileMeta meta;
  const Descriptors a =
      LoadOrExtractFeatures(video, SeqslamOptions(), cache, &meta, &from_cache);
  EXPECT_FALSE(from_cache);
  EXPECT_EQ(a.rows(), 12);
  EXPECT_EQ(a.cols(), 64 * 32);
  EXPECT_EQ(meta.method, "seqslam");
  const std::string path = FeatureCachePath(video, SeqslamOptions(), cache);
  EXPECT_TRUE(fs::exists(path)) << path;
  const Descriptors b =
      LoadOrExtractFeatures(video, SeqslamOptions(), cache, &meta, &from_cache);
  EXPECT_TRUE(from_cache);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.f);
  // Other options -> another cache entry.
  FeatureCacheOptions strided = cache;
  strided.video.stride = 2;
  EXPECT_NE(FeatureCachePath(video, SeqslamOptions(), strided), path);
  const Descriptors c = LoadOrExtractFeatures(
      video, SeqslamOptions(), strided, &meta, &from_cache);
  EXPECT_FALSE(from_cache);
  EXPECT_EQ(c.rows(), 6);
  ExtractorOptions fhdof;
  EXPECT_NE(FeatureCachePath(video, fhdof, cache), path);
  // A changed video invalidates the entry.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  WriteMovingSquareVideo(video, 10);
  EXPECT_NE(FeatureCachePath(video, SeqslamOptions(), cache), path);
  EXPECT_EQ(LoadOrExtractFeatures(video, SeqslamOptions(), cache).rows(), 10);
}

TEST(FeatureCache, OneFileThroughTwoPathsHasOneKey) {
  const std::string dir = test::TempDir();
  fs::create_directories(dir + "/a/b");
  const std::string video = WriteMovingSquareVideo(dir + "/a/clip.avi", 3);
  fs::create_directory_symlink(dir + "/a", dir + "/link");
  FeatureCacheOptions cache;
  cache.cache_dir = dir + "/cache";
  const std::string key = FeatureCachePath(video, SeqslamOptions(), cache);
  EXPECT_EQ(FeatureCachePath(dir + "/a/b/../clip.avi", SeqslamOptions(), cache),
            key);
  EXPECT_EQ(FeatureCachePath(dir + "/link/clip.avi", SeqslamOptions(), cache),
            key);
  // Another file of the same size and time is another key.
  fs::copy_file(video, dir + "/a/b/clip.avi");
  fs::last_write_time(dir + "/a/b/clip.avi", fs::last_write_time(video));
  EXPECT_NE(FeatureCachePath(dir + "/a/b/clip.avi", SeqslamOptions(), cache),
            key);
}

TEST(FeatureCache, ReadsFeatureFilesAndChecksTheirMethod) {
  const std::string dir = test::TempDir();
  const std::string video = WriteMovingSquareVideo(dir + "/clip.avi", 6);
  FeatureCacheOptions cache;
  cache.progress = false;
  io::FeatureFileMeta meta;
  const Descriptors d =
      LoadOrExtractFeatures(video, SeqslamOptions(), cache, &meta);
  io::WriteFeatureFile(dir + "/clip.h5", d, meta);
  EXPECT_TRUE(IsFeatureFile(dir + "/clip.h5"));
  EXPECT_FALSE(IsFeatureFile(video));
  const Descriptors back =
      LoadOrExtractFeatures(dir + "/clip.h5", SeqslamOptions(), cache);
  EXPECT_EQ(back.rows(), 6);
  try {
    LoadOrExtractFeatures(dir + "/clip.h5", ExtractorOptions(), cache);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'seqslam'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'fhdof'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      LoadOrExtractFeatures(dir + "/missing.avi", SeqslamOptions(), cache),
      IoError);
}

}  // namespace
}  // namespace artis::features
