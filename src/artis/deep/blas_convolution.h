#pragma once

// cv::dnn's "Convolution" layer with the product done by OpenBLAS (private to
// the deep module; chosen by CnnFeatureOptions::convolution).
//
// OpenCV 4.6's own CPU convolution reaches about 50 GFLOP/s on the 2-core
// development machine; ResNet-152 (11.5 GFLOP per 224² frame) then runs at
// about 4 fps. Debian's OpenBLAS sgemm reaches about 250 GFLOP/s there. This
// layer keeps cv::dnn as the network runtime (importers, graph, every other
// layer) and replaces only the convolution arithmetic: im2col + one sgemm per
// image (1 x 1 stride-1 convolutions need no im2col), plus the bias.
//
// Mechanism: cv::dnn::LayerFactory keeps a stack of constructors per layer
// type. ScopedBlasConvolution pushes this layer for "Convolution" while a net
// is loaded and run once (cv::dnn creates layer instances lazily, at the
// first setup), and pops it on destruction, so that nets created elsewhere in
// the process keep OpenCV's implementation. Each instance wraps OpenCV's own
// ConvolutionLayer (it parses the parameters) and falls back to it for what
// the BLAS path does not cover — grouped/depthwise convolutions, 3-D kernels,
// "SAME"/"VALID" pad modes — and, in kAuto mode, for layers below
// kBlasMinMflop per image, where OpenCV's own fused kernels win. A layer on
// the BLAS path fuses a following ReLU / ReLU6 (applied to its output with
// the activation's forwardSlice); batch norms and other activations stay
// separate layers. Results agree with OpenCV's to float
// rounding (tests/deep/cnn_features_test.cc).

#include <opencv2/dnn.hpp>

namespace artis::deep::internal {

enum class ConvolutionMode {
  kOpenCv,  ///< OpenCV's convolution (no override).
  kAuto,    ///< BLAS for layers of ≥ kBlasMinMflop per image, else OpenCV's.
  kBlas,    ///< BLAS for every layer it covers.
};

/// Layers with fewer multiply-adds than this (MFLOP per image, 2 per
/// multiply-add) keep OpenCV's convolution in kAuto mode.
constexpr double kBlasMinMflop = 50.0;

/// While alive, "Convolution" layers instantiated by cv::dnn use the BLAS
/// layer in `mode` (no effect for kOpenCv or without OpenBLAS). Not
/// re-entrant across threads: another thread that creates a net meanwhile
/// also gets the BLAS layer (which computes the same result).
class ScopedBlasConvolution {
 public:
  explicit ScopedBlasConvolution(ConvolutionMode mode);
  ~ScopedBlasConvolution();
  ScopedBlasConvolution(const ScopedBlasConvolution&) = delete;
  ScopedBlasConvolution& operator=(const ScopedBlasConvolution&) = delete;

 private:
  bool registered_ = false;
};

/// Number of convolution layers of `net` that run the BLAS path (after the
/// net has been set up by a forward pass).
int CountBlasConvolutions(cv::dnn::Net& net);

}  // namespace artis::deep::internal
