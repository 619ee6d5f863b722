#include "artis/features/seqslam_descriptor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"

namespace artis::features {

bool SeqslamDescriptorOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GT(width, 0);
  ARTIS_CHECK_OPTION_GT(height, 0);
  ARTIS_CHECK_OPTION_GE(patch_size, 2);
  ARTIS_CHECK_OPTION(patch_size <= width && patch_size <= height,
                     patch_size,
                     "must not exceed width and height");
  return true;
}

int SeqslamDescriptorDimension(const SeqslamDescriptorOptions& options) {
  return options.width * options.height;
}

namespace {

// Gray image as CV_32F (integer-valued when round_gray).
cv::Mat GrayFloat(const cv::Mat& image,
                  const SeqslamDescriptorOptions& options) {
  cv::Mat gray;
  const int channels = image.channels();
  if (channels == 1) {
    image.convertTo(gray, CV_32F);
  } else if (options.round_gray) {
    cv::Mat g8;
    cv::cvtColor(
        image, g8, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    g8.convertTo(gray, CV_32F);
  } else {
    cv::Mat f;
    image.convertTo(f, CV_32F);
    cv::cvtColor(
        f, gray, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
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
        float* p = gray.ptr<float>(r);
        for (int c = 0; c < gray.cols; ++c) {
          p[c] = std::min(255.0f, std::max(0.0f, std::round(p[c])));
        }
      }
    }
  }
  return gray;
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
  const cv::Mat gray = GrayFloat(image, options);
  const int w = options.width;
  const int h = options.height;
  const int s = options.patch_size;
  for (int r = 0; r < h; ++r) {
    const float* p = gray.ptr<float>(r);
    std::copy(p, p + w, out + static_cast<size_t>(r) * w);
  }
  const int n = s * s;
  for (int pr = 0; pr + s <= h; pr += s) {
    for (int pc = 0; pc + s <= w; pc += s) {
      double sum = 0.0;
      for (int r = pr; r < pr + s; ++r)
        for (int c = pc; c < pc + s; ++c)
          sum += out[static_cast<size_t>(r) * w + c];
      const double mean = sum / n;
      double ss = 0.0;
      for (int r = pr; r < pr + s; ++r) {
        for (int c = pc; c < pc + s; ++c) {
          const double d = out[static_cast<size_t>(r) * w + c] - mean;
          ss += d * d;
        }
      }
      const double std = std::sqrt(ss / (n - 1));
      for (int r = pr; r < pr + s; ++r) {
        for (int c = pc; c < pc + s; ++c) {
          float& v = out[static_cast<size_t>(r) * w + c];
          if (!(std > 0.0)) {
            v = 0.0f;  // Matlab: 0/0 = NaN, stored in uint8 as 0.
            continue;
          }
          const double z = (v - mean) / std;
          if (options.round_output) {
            v = static_cast<float>(
                std::min(255.0, std::max(0.0, 127.0 + std::round(z))));
          } else {
            v = static_cast<float>(127.0 + z);
          }
        }
      }
    }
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
