#pragma once

// ARTiS's own Fast-Hessian (SURF) keypoint detector. It reproduces the
// detection path of OpenCV 4.6's cv::xfeatures2d::SURF::detect (which Debian's
// OpenCV lacks because SURF is non-free), keypoint for keypoint:
//
//  * input: 8-bit, 1, 3 or 4 channels; colour goes through
//    cv::cvtColor(BGR2GRAY / BGRA2GRAY) exactly as OpenCV's SURF does;
//  * integral image (wrapping 32-bit, so frames above ~8.4 Mpx stay correct);
//  * box-filter Hessian at sizes (9 + 6 l) << o, l = 0 .. n_octave_layers + 1,
//    o = 0 .. n_octaves - 1, sampled every 2^o px, with OpenCV's per-lobe
//    normalisation, cvRound box scaling and float/double evaluation order (the
//    lobes differ from the paper by Bay et al.: e.g. Dxx lobe heights
//    5, 9, 11, 15, 19 for sizes 9..33, not 5, 9, 13, 17);
//  * det = Dxx Dyy - 0.81 Dxy^2 > hessian_threshold, strict 3x3x3 maximum,
//    one Newton interpolation step kept only when |offset| <= 1 in x, y, scale;
//  * results sorted by response (descending), then size, octave, y, x.
//
// Departures from OpenCV's detect(): the orientation stage is not run, so
// KeyPoint::angle is -1 (OpenCV's orientation stage only computes the angle
// here: with the NMS margins it never deletes a keypoint), masks and
// UMat/OpenCL are not supported. See ../shared/reference/surf/ALGORITHM.md for
// the step-by-step behaviour; tests/features/fast_hessian_test.cc checks every
// reference file.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace artis::features {

/// Options of the Fast-Hessian detector. The defaults are OpenCV's SURF
/// defaults (SURF::create(100, 4, 3)); the paper uses SURF without stating
/// its parameters.
struct FastHessianOptions {
  /// Keypoints need a Hessian determinant strictly above this (compared in
  /// float, as OpenCV does). Must be finite and >= 0.
  double hessian_threshold = 100.0;
  /// Number of octaves (filter sizes double per octave). In [1, 12].
  int n_octaves = 4;
  /// Layers per octave in which maxima are searched (each octave evaluates
  /// n_octave_layers + 2 filter sizes). In [1, 32].
  int n_octave_layers = 3;

  bool Check(std::string* why = nullptr) const;
};

/// Fast-Hessian detector with scratch buffers that are reused between calls:
/// after the first frame of a given size, Detect() allocates no image-sized
/// buffer (integral image, its per-octave column-phase copies and the
/// per-thread det row rings are kept; only the output vectors may grow).
/// Work is spread with cv::parallel_for_ (OpenCV's thread pool) over the
/// integral image rows and over bands of rows per octave, each band
/// evaluating all filter layers of its rows one row at a time and running the
/// non-maximum suppression on each row while its neighbours are in cache.
/// Not thread-safe: use one instance per thread.
class FastHessianDetector {
 public:
  /// Throws std::invalid_argument when options.Check() fails.
  explicit FastHessianDetector(const FastHessianOptions& options = {});
  ~FastHessianDetector();
  FastHessianDetector(FastHessianDetector&&) noexcept;
  FastHessianDetector& operator=(FastHessianDetector&&) noexcept;

  /// Detects keypoints in `image` (CV_8UC1, CV_8UC3 BGR or CV_8UC4 BGRA; empty
  /// gives no keypoints). Throws std::invalid_argument for other types.
  /// *keypoints is replaced: pt, size, response, octave and class_id (sign of
  /// the Hessian trace, +1 / -1) as OpenCV's SURF::detect; angle = -1.
  void Detect(const cv::Mat& image, std::vector<cv::KeyPoint>* keypoints);

  const FastHessianOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: one-shot detection with a temporary detector.
std::vector<cv::KeyPoint> DetectFastHessian(
    const cv::Mat& image, const FastHessianOptions& options = {});

}  // namespace artis::features
