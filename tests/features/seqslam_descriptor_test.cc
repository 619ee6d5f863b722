#include "artis/features/seqslam_descriptor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace artis::features {
namespace {

TEST(SeqslamDescriptor, DefaultsAreOpenSeqSlams) {
  SeqslamDescriptorOptions options;
  EXPECT_TRUE(options.Check());
  EXPECT_EQ(SeqslamDescriptorDimension(options), 2048);
}

TEST(SeqslamDescriptor, HalfAndHalfPatchIsWorkedByHand) {
  // Every 8x8 patch: left half 0, right half 2. mean 1, std (N-1) =
  // sqrt(64 / 63) = 1.00791, z = -+0.99216 -> round -> 126 / 128.
  cv::Mat image(32, 64, CV_8UC1);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 64; ++c)
      image.at<uint8_t>(r, c) = (c % 8) < 4 ? 10 : 12;
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(image, SeqslamDescriptorOptions{}, &d);
  ASSERT_EQ(d.size(), 2048);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 64; ++c)
      EXPECT_EQ(d[r * 64 + c], (c % 8) < 4 ? 126.0f : 128.0f);

  SeqslamDescriptorOptions unrounded;
  unrounded.round_output = false;
  ComputeSeqslamDescriptor(image, unrounded, &d);
  const float z = static_cast<float>(1.0 / std::sqrt(64.0 / 63.0));
  EXPECT_NEAR(d[0], 127.0f - z, 1e-5);
  EXPECT_NEAR(d[7], 127.0f + z, 1e-5);
}

TEST(SeqslamDescriptor, ConstantPatchGivesZero) {
  cv::Mat image(32, 64, CV_8UC1, cv::Scalar(77));
  image(cv::Rect(8, 0, 8, 8)).setTo(cv::Scalar(0));
  image.at<uint8_t>(3, 9) = 40;  // patch (0, 1) is not constant
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(image, SeqslamDescriptorOptions{}, &d);
  EXPECT_EQ(d[0], 0.0f);
  EXPECT_EQ(d[63 + 31 * 64], 0.0f);
  EXPECT_GT(d[3 * 64 + 9], 127.0f);  // the one bright pixel of its patch
  EXPECT_EQ(d[8],
            127.0f + std::round((0.0 - 40.0 / 64) /
                                std::sqrt((40.0 * 40 - 40.0 * 40 / 64) / 63)));
}

TEST(SeqslamDescriptor, MatchesDirectFormulaOnRandomImage) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 255);
  cv::Mat image(32, 64, CV_8UC1);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 64; ++c)
      image.at<uint8_t>(r, c) = static_cast<uint8_t>(u(rng));
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(image, SeqslamDescriptorOptions{}, &d);
  for (int pr = 0; pr < 32; pr += 8) {
    for (int pc = 0; pc < 64; pc += 8) {
      double mean = 0, ss = 0;
      for (int r = pr; r < pr + 8; ++r)
        for (int c = pc; c < pc + 8; ++c)
          mean += image.at<uint8_t>(r, c) / 64.0;
      for (int r = pr; r < pr + 8; ++r)
        for (int c = pc; c < pc + 8; ++c)
          ss += std::pow(image.at<uint8_t>(r, c) - mean, 2);
      const double sd = std::sqrt(ss / 63);
      for (int r = pr; r < pr + 8; ++r)
        for (int c = pc; c < pc + 8; ++c)
          ASSERT_EQ(d[r * 64 + c],
                    127 + std::round((image.at<uint8_t>(r, c) - mean) / sd));
    }
  }
  // Values of a rounded descriptor are integers in [119, 135] (|z| <= 63/8).
  EXPECT_GE(d.minCoeff(), 119.0f);
  EXPECT_LE(d.maxCoeff(), 135.0f);
}

TEST(SeqslamDescriptor, ColourGrayAndResize) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 255);
  cv::Mat gray(64, 128, CV_8UC1);
  for (int r = 0; r < gray.rows; ++r)
    for (int c = 0; c < gray.cols; ++c)
      gray.at<uint8_t>(r, c) = static_cast<uint8_t>(u(rng));
  cv::Mat bgr, bgra;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  cv::cvtColor(gray, bgra, cv::COLOR_GRAY2BGRA);
  Eigen::RowVectorXf a, b, c;
  SeqslamDescriptorOptions options;
  ComputeSeqslamDescriptor(gray, options, &a);
  ComputeSeqslamDescriptor(bgr, options, &b);
  ComputeSeqslamDescriptor(bgra, options, &c);
  ASSERT_EQ(a.size(), 2048);  // resized from 128 x 64
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  // Resizing by hand to 64 x 32 first gives (up to OpenCV's rounding of .5 in
  // the 8-bit resize) the same descriptor.
  cv::Mat small;
  cv::resize(gray, small, cv::Size(64, 32), 0, 0, cv::INTER_AREA);
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(small, options, &d);
  EXPECT_GT((d.array() == a.array()).cast<float>().mean(), 0.9f);
}

TEST(SeqslamDescriptor, GrayWeightsAndThePortsConstantPatchArtefact) {
  // BGR (10, 20, 200): Matlab 0.2989*200 + 0.5870*20 + 0.1140*10 = 72.66 -> 73.
  cv::Mat image(32, 64, CV_8UC3, cv::Scalar(10, 20, 200));
  image.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 0);
  SeqslamDescriptorOptions options;
  options.round_output = false;
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(image, options, &d);
  // Patch (0, 0): one 0 among 63 x 73: z of a 73 pixel = (73 - 73*63/64) / std.
  const double mean = 73.0 * 63 / 64;
  const double sd = std::sqrt((63 * std::pow(73 - mean, 2) + mean * mean) / 63);
  EXPECT_NEAR(d[1], 127.0 + (73 - mean) / sd, 1e-4);
  // A constant gray 8 image: Matlab's weights give 7.9992 unrounded; summed in
  // numpy's order the patch mean is not exactly 7.9992, so the port sees a std
  // of ~1e-15 and writes 126 or 128 where Matlab (rounded gray, std 0) writes
  // 0.
  cv::Mat eight(32, 64, CV_8UC3, cv::Scalar(8, 8, 8));
  ComputeSeqslamDescriptor(eight, SeqslamDescriptorOptions{}, &d);
  EXPECT_EQ(d.cwiseAbs().maxCoeff(), 0.0f);
  SeqslamDescriptorOptions port;
  port.round_gray = false;
  ComputeSeqslamDescriptor(eight, port, &d);
  EXPECT_TRUE(d[0] == 126.0f || d[0] == 128.0f) << d[0];
  EXPECT_EQ(d.minCoeff(), d.maxCoeff());
  // OpenCV weights on a gray-valued colour image: exactly the gray value,
  // constant -> 0.
  port.gray_weights = SeqslamGrayWeights::kOpenCv;
  ComputeSeqslamDescriptor(eight, port, &d);
  EXPECT_EQ(d.cwiseAbs().maxCoeff(), 0.0f);
}

TEST(SeqslamDescriptor, OtherSizesAndPartialPatches) {
  SeqslamDescriptorOptions options;
  options.width = 20;  // 2 whole patches + 4 columns that keep their gray value
  options.height = 8;
  cv::Mat image(8, 20, CV_8UC1, cv::Scalar(50));
  image.at<uint8_t>(0, 0) = 90;
  Eigen::RowVectorXf d;
  ComputeSeqslamDescriptor(image, options, &d);
  ASSERT_EQ(d.size(), 160);
  EXPECT_EQ(d[8], 0.0f);    // constant patch
  EXPECT_EQ(d[19], 50.0f);  // outside whole patches
  EXPECT_EQ(
      d[1],
      127.0f + std::round(-40.0 / 64 / std::sqrt((1600.0 - 1600.0 / 64) / 63)));
}

TEST(SeqslamDescriptor, RejectsBadInput) {
  Eigen::RowVectorXf d;
  EXPECT_THROW(
      ComputeSeqslamDescriptor(cv::Mat(), SeqslamDescriptorOptions{}, &d),
      std::invalid_argument);
  EXPECT_THROW(
      ComputeSeqslamDescriptor(cv::Mat(32, 64, CV_16UC1, cv::Scalar(1)),
                               SeqslamDescriptorOptions{},
                               &d),
      std::invalid_argument);
  EXPECT_THROW(ComputeSeqslamDescriptor(cv::Mat(32, 64, CV_8UC2, cv::Scalar(1)),
                                        SeqslamDescriptorOptions{},
                                        &d),
               std::invalid_argument);
  SeqslamDescriptorOptions bad;
  bad.patch_size = 1;
  std::string why;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("patch_size"), std::string::npos) << why;
  EXPECT_THROW(ComputeSeqslamDescriptor(
                   cv::Mat(32, 64, CV_8UC1, cv::Scalar(1)), bad, &d),
               std::invalid_argument);
}

}  // namespace
}  // namespace artis::features
