#include "drawing.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "random_streams.h"

namespace artis::synth::internal {

cv::Mat SmoothNoise(std::mt19937* rng,
                    cv::Size size,
                    int cells_x,
                    int cells_y) {
  cv::Mat grid(cells_y + 3, cells_x + 3, CV_32F);
  for (int y = 0; y < grid.rows; ++y)
    for (int x = 0; x < grid.cols; ++x)
      grid.at<float>(y, x) = static_cast<float>(Uniform(rng, -1, 1));
  cv::Mat out;
  cv::resize(grid, out, size, 0, 0, cv::INTER_CUBIC);
  return out;
}

cv::Mat MakeTexture(Texture texture,
                    const float* colour,
                    cv::Size size,
                    std::mt19937* rng,
                    double rings_per_side) {
  size.width = std::max(size.width, 2);
  size.height = std::max(size.height, 2);
  cv::Mat out(size, CV_8UC3);
  const cv::Mat low = SmoothNoise(rng, size, 4, 2);
  const double rings = rings_per_side * Uniform(rng, 0.75, 1.3);
  const double phase = Uniform(rng, 0, 2 * kPi);
  std::mt19937 fine(static_cast<uint32_t>((*rng)()));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = (x + 0.5) / size.width, v = (y + 0.5) / size.height;
      const double n = low.at<float>(y, x);
      const double speck = (static_cast<double>(fine() % 1000) / 1000.0 - 0.5);
      double f = 1.0;
      switch (texture) {
        case Texture::kWood: {
          const double g = std::sin(2 * kPi * (v * rings + 0.08 * rings * n) +
                                    phase + 0.6 * std::sin(2 * kPi * u * 1.5));
          f = 0.88 + 0.1 * g * g * (g > 0 ? 1 : -1) + 0.05 * speck;
          break;
        }
        case Texture::kLaminate:
          f = 0.96 + 0.03 * n + 0.03 * speck;
          break;
        case Texture::kHardboard:
          f = 0.9 + 0.06 * n + 0.14 * speck;
          break;
        case Texture::kStripes:
          f = (static_cast<int>(std::floor(u * 9)) % 2 == 0) ? 1.0 : 0.45;
          f += 0.05 * speck;
          break;
        case Texture::kMetal:
          f = 0.75 + 0.25 * std::exp(-std::pow((v - 0.35) * 6, 2)) +
              0.04 * speck;
          break;
      }
      cv::Vec3b& px = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        px[c] = cv::saturate_cast<uchar>(colour[c] * f);
    }
  }
  return out;
}

void DrawImage(const cv::Mat& img,
               const cv::Mat& mask,
               const Affine& px_from_tex,
               cv::Mat* frame) {
  const Vec corners[4] = {
      {0, 0},
      {static_cast<double>(img.cols), 0},
      {0, static_cast<double>(img.rows)},
      {static_cast<double>(img.cols), static_cast<double>(img.rows)}};
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Vec& c : corners) {
    const Vec p = Apply(px_from_tex, c);
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
    y1 = std::max(y1, p.y);
  }
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(x0)) - 1,
                               static_cast<int>(std::floor(y0)) - 1),
                     cv::Point(static_cast<int>(std::ceil(x1)) + 2,
                               static_cast<int>(std::ceil(y1)) + 2));
  const cv::Rect roi = box & cv::Rect(0, 0, frame->cols, frame->rows);
  if (roi.width <= 0 || roi.height <= 0) return;
  const Affine m =
      Translate({-static_cast<double>(roi.x), -static_cast<double>(roi.y)}) *
      px_from_tex;
  const cv::Matx23d m23(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2));
  cv::Mat warped, warped_mask;
  cv::warpAffine(
      img, warped, m23, roi.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpAffine(mask,
                 warped_mask,
                 m23,
                 roi.size(),
                 cv::INTER_NEAREST,
                 cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  cv::Mat dst = (*frame)(roi);
  warped.copyTo(dst, warped_mask);
}

// Darkens the frame under `mask` (a held part's shadow) by `strength`.
void DrawShadow(const cv::Mat& mask,
                const Affine& px_from_tex,
                double strength,
                cv::Mat* frame) {
  const cv::Rect full(0, 0, frame->cols, frame->rows);
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Vec c :
       {Vec{0, 0},
        Vec{static_cast<double>(mask.cols), 0},
        Vec{0, static_cast<double>(mask.rows)},
        Vec{static_cast<double>(mask.cols), static_cast<double>(mask.rows)}}) {
    const Vec p = Apply(px_from_tex, c);
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  const cv::Rect roi =
      cv::Rect(cv::Point(static_cast<int>(std::floor(x0)) - 1,
                         static_cast<int>(std::floor(y0)) - 1),
               cv::Point(static_cast<int>(std::ceil(x1)) + 2,
                         static_cast<int>(std::ceil(y1)) + 2)) &
      full;
  if (roi.width <= 0 || roi.height <= 0) return;
  const Affine m =
      Translate({-static_cast<double>(roi.x), -static_cast<double>(roi.y)}) *
      px_from_tex;
  const cv::Matx23d m23(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2));
  cv::Mat warped;
  cv::warpAffine(mask,
                 warped,
                 m23,
                 roi.size(),
                 cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  cv::Mat keep;
  warped.convertTo(keep, CV_32F, -strength / 255.0, 1.0);
  cv::Mat keep3;
  cv::merge(std::vector<cv::Mat>{keep, keep, keep}, keep3);
  cv::Mat dst = (*frame)(roi), f;
  dst.convertTo(f, CV_32FC3);
  f = f.mul(keep3);
  f.convertTo(dst, CV_8UC3);
}

}  // namespace artis::synth::internal
