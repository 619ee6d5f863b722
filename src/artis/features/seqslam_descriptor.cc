#include "artis/features/seqslam_descriptor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "artis/util/check.h"

namespace artis::features {

bool SeqslamDescriptorOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GT(width, 0);
  ARTIS_CHECK_OPTION_GT(height, 0);
  ARTIS_CHECK_OPTION_GE(patch_size, 2);
  ARTIS_CHECK_OPTION_LE(patch_size, 128);
  ARTIS_CHECK_OPTION(patch_size <= width && patch_size <= height,
                     patch_size,
                     "must not exceed width and height");
  return true;
}

int SeqslamDescriptorDimension(const SeqslamDescriptorOptions& options) {
  return options.width * options.height;
}

namespace {

// Gray image as CV_64F (integer-valued when round_gray).
cv::Mat GrayDouble(const cv::Mat& image,
                   const SeqslamDescriptorOptions& options) {
  cv::Mat gray;
  const int channels = image.channels();
  if (channels == 1) {
    image.convertTo(gray, CV_64F);
  } else if (options.gray_weights == SeqslamGrayWeights::kOpenCv) {
    if (options.round_gray) {
      cv::Mat g8;
      cv::cvtColor(
          image, g8, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      g8.convertTo(gray, CV_64F);
    } else {
      cv::Mat f, g32;  // cvtColor has no CV_64F
      image.convertTo(f, CV_32F);
      cv::cvtColor(
          f, g32, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      g32.convertTo(gray, CV_64F);
    }
  } else {
    // Matlab rgb2gray: 0.2989 R + 0.5870 G + 0.1140 B, evaluated left to right
    // in double (as numpy's dot of the port), rounded for uint8 input.
    gray.create(image.rows, image.cols, CV_64F);
    for (int r = 0; r < image.rows; ++r) {
      const uint8_t* p = image.ptr<uint8_t>(r);
      double* g = gray.ptr<double>(r);
      for (int c = 0; c < image.cols; ++c, p += channels) {
        const double v = 0.2989 * p[2] + 0.5870 * p[1] + 0.1140 * p[0];
        g[c] = options.round_gray ? std::round(v) : v;
      }
    }
  }
  if (gray.cols != options.width || gray.rows != options.height) {
    cv::Mat resized;
    cv::resize(gray,
               resized,
               cv::Size(options.width, options.height),
               0,
               0,
               options.resize == SeqslamResize::kArea ? cv::INTER_AREA
                                                      : cv::INTER_LANCZOS4);
    gray = resized;
    if (options.round_gray) {
      // Matlab's imresize of a uint8 image returns uint8.
      for (int r = 0; r < gray.rows; ++r) {
        double* p = gray.ptr<double>(r);
        for (int c = 0; c < gray.cols; ++c)
          p[c] = std::min(255.0, std::max(0.0, std::round(p[c])));
      }
    }
  }
  return gray;
}

// numpy's pairwise summation (pairwise_sum in loops_utils.h): 8 interleaved
// accumulators for 8 <= n <= 128, a plain loop below 8, halving above 128.
double PairwiseSum(const double* a, int n) {
  if (n < 8) {
    double res = 0.0;
    for (int i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= 128) {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = a[j];
    int i = 8;
    for (; i < n - (n % 8); i += 8) {
      for (int j = 0; j < 8; ++j) r[j] += a[i + j];
    }
    double res =
        ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  int n2 = n / 2;
  n2 -= n2 % 8;
  return PairwiseSum(a, n2) + PairwiseSum(a + n2, n - n2);
}

}  // namespace

void ComputeSeqslamDescriptor(const cv::Mat& image,
                              const SeqslamDescriptorOptions& options,
                              float* out) {
  ThrowIfInvalid(options, "SeqslamDescriptorOptions");
  ARTIS_THROW_CHECK(!image.empty(), "ComputeSeqslamDescriptor: empty image");
  ARTIS_THROW_CHECK(
      image.depth() == CV_8U,
      "ComputeSeqslamDescriptor: expected an 8-bit image, got OpenCV depth "
          << image.depth());
  ARTIS_THROW_CHECK(
      image.channels() == 1 || image.channels() == 3 || image.channels() == 4,
      "ComputeSeqslamDescriptor: expected 1, 3 or 4 channels, got "
          << image.channels());
  ARTIS_THROW_CHECK(out != nullptr, "ComputeSeqslamDescriptor: null output");
  cv::Mat gray = GrayDouble(image, options);
  const int w = options.width;
  const int h = options.height;
  const int s = options.patch_size;
  const int n = s * s;
  std::vector<double> patch(n), dev(n);
  for (int pr = 0; pr + s <= h; pr += s) {
    for (int pc = 0; pc + s <= w; pc += s) {
      // Mean as numpy sums a strided 2-D view: row by row, pairwise within a
      // row.
      double sum = 0.0;
      for (int r = 0; r < s; ++r) {
        const double* row = gray.ptr<double>(pr + r) + pc;
        std::copy(row, row + s, patch.begin() + r * s);
        sum += PairwiseSum(row, s);
      }
      const double mean = sum / n;
      for (int k = 0; k < n; ++k) {
        const double d = patch[k] - mean;
        dev[k] = d * d;
      }
      const double sd = std::sqrt(PairwiseSum(dev.data(), n) / (n - 1));
      for (int r = 0; r < s; ++r) {
        double* row = gray.ptr<double>(pr + r) + pc;
        for (int c = 0; c < s; ++c) {
          if (!(sd > 0.0)) {
            row[c] = 0.0;  // Matlab: 0/0 = NaN, stored in uint8 as 0.
            continue;
          }
          const double z = (patch[r * s + c] - mean) / sd;
          row[c] = options.round_output
                       ? std::min(255.0, std::max(0.0, 127.0 + std::round(z)))
                       : 127.0 + z;
        }
      }
    }
  }
  for (int r = 0; r < h; ++r) {
    const double* p = gray.ptr<double>(r);
    for (int c = 0; c < w; ++c)
      out[static_cast<size_t>(r) * w + c] = static_cast<float>(p[c]);
  }
}

void ComputeSeqslamDescriptor(const cv::Mat& image,
                              const SeqslamDescriptorOptions& options,
                              Eigen::RowVectorXf* descriptor) {
  ARTIS_THROW_CHECK(descriptor != nullptr,
                    "ComputeSeqslamDescriptor: null output");
  ThrowIfInvalid(options, "SeqslamDescriptorOptions");
  descriptor->resize(SeqslamDescriptorDimension(options));
  ComputeSeqslamDescriptor(image, options, descriptor->data());
}

}  // namespace artis::features
