#include "blas_convolution.h"

#include <algorithm>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/dnn/all_layers.hpp>
#include <vector>

#ifdef ARTIS_HAVE_OPENBLAS
#include <cblas.h>
#endif

namespace artis::deep::internal {

#ifdef ARTIS_HAVE_OPENBLAS
namespace {

// The mode new instances take (set by ScopedBlasConvolution, under the
// factory's registration).
ConvolutionMode& CurrentMode() {
  static ConvolutionMode mode = ConvolutionMode::kAuto;
  return mode;
}
std::mutex& RegistrationMutex() {
  static std::mutex mutex;
  return mutex;
}

// Output columns below which images of a batch share one GEMM.
constexpr int kWideColumns = 1024;

class BlasConvolutionLayer : public cv::dnn::Layer {
 public:
  explicit BlasConvolutionLayer(const cv::dnn::LayerParams& params)
      : cv::dnn::Layer(params),
        opencv_(cv::dnn::ConvolutionLayer::create(params)),
        mode_(CurrentMode()) {
    const int group = params.get<int>("group", 1);
    covered_ = group == 1 && opencv_->kernel_size.size() == 2 &&
               opencv_->padMode.empty() && !blobs.empty() &&
               blobs[0].dims == 4 && blobs[0].type() == CV_32F &&
               (blobs.size() < 2 ||
                blobs[1].total() == static_cast<size_t>(blobs[0].size[0]));
  }

  static cv::Ptr<cv::dnn::Layer> Create(cv::dnn::LayerParams& params) {
    return cv::Ptr<cv::dnn::Layer>(new BlasConvolutionLayer(params));
  }

  bool supportBackend(int backend_id) override {
    return backend_id == cv::dnn::DNN_BACKEND_OPENCV;
  }

  bool getMemoryShapes(
      const std::vector<cv::dnn::MatShape>& inputs,
      const int required_outputs,
      std::vector<cv::dnn::MatShape>& outputs,
      std::vector<cv::dnn::MatShape>& internals) const override {
    return opencv_->getMemoryShapes(
        inputs, required_outputs, outputs, internals);
  }

  void finalize(cv::InputArrayOfArrays inputs_arr,
                cv::OutputArrayOfArrays outputs_arr) override {
    if (!decided_) {
      // Decided once, at the first setup: fusions made afterwards depend on
      // it.
      std::vector<cv::Mat> outputs;
      outputs_arr.getMatVector(outputs);
      use_blas_ = covered_ && mode_ != ConvolutionMode::kOpenCv &&
                  !outputs.empty() && outputs[0].dims == 4;
      if (use_blas_ && mode_ == ConvolutionMode::kAuto) {
        const cv::Mat& w = blobs[0];
        const double per_image = 2.0 * static_cast<double>(w.total()) *
                                 outputs[0].size[2] * outputs[0].size[3];
        use_blas_ = per_image >= kBlasMinMflop * 1e6;
      }
      decided_ = true;
    }
    if (!use_blas_) opencv_->finalize(inputs_arr, outputs_arr);
  }

  bool setActivation(const cv::Ptr<cv::dnn::ActivationLayer>& layer) override {
    if (!use_blas_) return opencv_->setActivation(layer);
    // The BLAS path applies ReLU / ReLU6 to its output (their forwardSlice);
    // other activations stay separate layers.
    if (!layer.empty() && (layer->type == "ReLU" || layer->type == "ReLU6")) {
      activation_ = layer;
      return true;
    }
    activation_.release();
    return false;
  }
  bool tryFuse(cv::Ptr<cv::dnn::Layer>& top) override {
    return !use_blas_ && opencv_->tryFuse(top);
  }
  void getScaleShift(cv::Mat& scale, cv::Mat& shift) const override {
    opencv_->getScaleShift(scale, shift);
  }
  int64 getFLOPS(const std::vector<cv::dnn::MatShape>& inputs,
                 const std::vector<cv::dnn::MatShape>& outputs) const override {
    return opencv_->getFLOPS(inputs, outputs);
  }

  void forward(cv::InputArrayOfArrays inputs_arr,
               cv::OutputArrayOfArrays outputs_arr,
               cv::OutputArrayOfArrays internals_arr) override {
    if (!use_blas_) {
      opencv_->forward(inputs_arr, outputs_arr, internals_arr);
      return;
    }
    std::vector<cv::Mat> inputs, outputs;
    inputs_arr.getMatVector(inputs);
    outputs_arr.getMatVector(outputs);
    CV_Assert(!inputs.empty() && !outputs.empty());
    Run(inputs[0], &outputs[0]);
  }

  bool uses_blas() const { return use_blas_; }

 private:
  void Run(const cv::Mat& x, cv::Mat* y_out) {
    cv::Mat& y = *y_out;
    const cv::Mat& w = blobs[0];
    CV_Assert(x.dims == 4 && y.dims == 4 && x.type() == CV_32F &&
              x.isContinuous() && y.isContinuous() && x.size[1] == w.size[1]);
    const int n_images = x.size[0], c_in = x.size[1], h = x.size[2],
              wd = x.size[3];
    const int k_out = w.size[0], kh = w.size[2], kw = w.size[3];
    const int ho = y.size[2], wo = y.size[3];
    const int sh = static_cast<int>(opencv_->strides[0]);
    const int sw = static_cast<int>(opencv_->strides[1]);
    const int dh = static_cast<int>(opencv_->dilations[0]);
    const int dw = static_cast<int>(opencv_->dilations[1]);
    const int pt = static_cast<int>(opencv_->pads_begin[0]);
    const int pl = static_cast<int>(opencv_->pads_begin[1]);
    const int ckk = c_in * kh * kw;
    const int hw = ho * wo;
    const bool direct =
        kh == 1 && kw == 1 && sh == 1 && sw == 1 && pt == 0 && pl == 0;
    const float* bias = blobs.size() > 1 ? blobs[1].ptr<float>() : nullptr;
    // Images whose outputs are small (late layers: 14 x 14, 7 x 7) share one
    // wider GEMM: sgemm is far more efficient with ≥ ~1000 columns.
    const int group =
        hw >= kWideColumns
            ? 1
            : std::max(1, std::min(n_images, (kWideColumns + hw - 1) / hw));
    // Scratch shared by every layer run on this thread (cv::dnn runs the
    // layers of a forward pass one after the other), so that memory does not
    // grow with the number of layers.
    thread_local std::vector<float> columns;  // im2col / gathered inputs
    thread_local std::vector<float> wide;     // output of a grouped GEMM
    for (int n0 = 0; n0 < n_images; n0 += group) {
      const int g = std::min(group, n_images - n0);
      const size_t ld = static_cast<size_t>(g) * hw;
      const float* col = x.ptr<float>(n0);  // direct, one image
      float* dst = y.ptr<float>(n0);
      if (g > 1 || !direct) {
        columns.resize(static_cast<size_t>(ckk) * ld);
        for (int t = 0; t < g; ++t) {
          const float* in = x.ptr<float>(n0 + t);
          float* block = columns.data() + static_cast<size_t>(t) * hw;
          if (direct) {
            for (int c = 0; c < c_in; ++c) {
              std::copy(in + static_cast<size_t>(c) * hw,
                        in + static_cast<size_t>(c + 1) * hw,
                        block + c * ld);
            }
          } else {
            Im2Col(in,
                   c_in,
                   h,
                   wd,
                   kh,
                   kw,
                   sh,
                   sw,
                   dh,
                   dw,
                   pt,
                   pl,
                   ho,
                   wo,
                   ld,
                   block);
          }
        }
        col = columns.data();
      }
      if (g > 1) {
        wide.resize(static_cast<size_t>(k_out) * ld);
        dst = wide.data();
      }
      if (bias != nullptr) {
        for (int k = 0; k < k_out; ++k)
          std::fill(dst + k * ld, dst + (k + 1) * ld, bias[k]);
      }
      // dst (K x g·HW) = W (K x C·kh·kw) · col (C·kh·kw x g·HW) [+ bias].
      cblas_sgemm(CblasRowMajor,
                  CblasNoTrans,
                  CblasNoTrans,
                  k_out,
                  static_cast<blasint>(ld),
                  ckk,
                  1.0f,
                  w.ptr<float>(),
                  ckk,
                  col,
                  static_cast<blasint>(ld),
                  bias != nullptr ? 1.0f : 0.0f,
                  dst,
                  static_cast<blasint>(ld));
      if (g > 1) {
        for (int t = 0; t < g; ++t) {
          float* out = y.ptr<float>(n0 + t);
          for (int k = 0; k < k_out; ++k) {
            const float* src = dst + k * ld + static_cast<size_t>(t) * hw;
            std::copy(src, src + hw, out + static_cast<size_t>(k) * hw);
          }
        }
      }
      if (!activation_.empty()) {
        for (int t = 0; t < g; ++t) {
          float* out = y.ptr<float>(n0 + t);
          cv::parallel_for_(cv::Range(0, k_out), [&](const cv::Range& r) {
            activation_->forwardSlice(out + static_cast<size_t>(r.start) * hw,
                                      out + static_cast<size_t>(r.start) * hw,
                                      hw,
                                      static_cast<size_t>(hw),
                                      r.start,
                                      r.end);
          });
        }
      }
    }
  }

  // Rows (c, a, b) of the column matrix: input plane c sampled at
  // (i·sh − pt + a·dh, j·sw − pl + b·dw), 0 outside.
  static void Im2Col(const float* in,
                     int c_in,
                     int h,
                     int w,
                     int kh,
                     int kw,
                     int sh,
                     int sw,
                     int dh,
                     int dw,
                     int pt,
                     int pl,
                     int ho,
                     int wo,
                     size_t ld,
                     float* col) {
    cv::parallel_for_(cv::Range(0, c_in), [&](const cv::Range& range) {
      for (int c = range.start; c < range.end; ++c) {
        const float* plane = in + static_cast<size_t>(c) * h * w;
        for (int a = 0; a < kh; ++a) {
          for (int b = 0; b < kw; ++b) {
            float* dst = col + (static_cast<size_t>(c) * kh * kw +
                                static_cast<size_t>(a) * kw + b) *
                                   ld;
            for (int i = 0; i < ho; ++i) {
              const int yy = i * sh - pt + a * dh;
              float* row = dst + static_cast<size_t>(i) * wo;
              if (yy < 0 || yy >= h) {
                std::fill(row, row + wo, 0.0f);
                continue;
              }
              const float* src = plane + static_cast<size_t>(yy) * w;
              const int x0 = b * dw - pl;
              if (sw == 1 && x0 >= 0 && x0 + wo <= w) {
                std::copy(src + x0, src + x0 + wo, row);
                continue;
              }
              for (int j = 0; j < wo; ++j) {
                const int xx = j * sw + x0;
                row[j] = xx >= 0 && xx < w ? src[xx] : 0.0f;
              }
            }
          }
        }
      }
    });
  }

  cv::Ptr<cv::dnn::BaseConvolutionLayer> opencv_;
  cv::Ptr<cv::dnn::ActivationLayer> activation_;  // fused ReLU / ReLU6
  ConvolutionMode mode_;
  bool covered_ = false;
  bool decided_ = false;
  bool use_blas_ = false;
};

}  // namespace
#endif  // ARTIS_HAVE_OPENBLAS

ScopedBlasConvolution::ScopedBlasConvolution(ConvolutionMode mode) {
#ifdef ARTIS_HAVE_OPENBLAS
  if (mode == ConvolutionMode::kOpenCv) return;
  RegistrationMutex().lock();
  CurrentMode() = mode;
  cv::dnn::LayerFactory::registerLayer("Convolution",
                                       &BlasConvolutionLayer::Create);
  registered_ = true;
#else
  (void)mode;
#endif
}

ScopedBlasConvolution::~ScopedBlasConvolution() {
#ifdef ARTIS_HAVE_OPENBLAS
  if (!registered_) return;
  cv::dnn::LayerFactory::unregisterLayer("Convolution");
  RegistrationMutex().unlock();
#endif
}

int CountBlasConvolutions(cv::dnn::Net& net) {
  int count = 0;
#ifdef ARTIS_HAVE_OPENBLAS
  for (const auto& name : net.getLayerNames()) {
    const cv::Ptr<cv::dnn::Layer> layer = net.getLayer(net.getLayerId(name));
    const auto* blas = dynamic_cast<const BlasConvolutionLayer*>(layer.get());
    if (blas != nullptr && blas->uses_blas()) ++count;
  }
#else
  (void)net;
#endif
  return count;
}

}  // namespace artis::deep::internal
